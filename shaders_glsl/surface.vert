#version 460
#extension GL_GOOGLE_include_directive : require
// Every vertex stage, one variant per interface (see interface.h), so that each writes only what
// its fragment stage reads:
//   MOTORKA_DEPTH_ONLY  the clip position only (shadow maps, planar shadows); with
//                       MOTORKA_ALPHA_MASKED the texture coordinates (and vertex colours) too,
//                       for an alpha-masked caster's mask;
//   MOTORKA_GOURAUD     shaded here, per vertex: the lit colour (with a texture, the part it
//                       multiplies and the specular part apart);
//   MOTORKA_PER_PIXEL   world position and normal, shaded per pixel (Phong, NPR);
//   MOTORKA_TEXTURED    with either of the last two: the texture coordinates too;
//   MOTORKA_VERTEX_COLOURS  with either: the vertex's colour multiplies the material's (Gouraud:
//                       here; per pixel: handed on);
//   MOTORKA_NORMAL_MAPPED   per pixel, textured: the world tangent too, for the normal map.
// The object-to-clip matrix comes composed from the CPU (push.draw.clip); world positions are
// camera-relative (the eye at the origin), as the lights in the frame's data are.
#include "bindings.glsl"
#if defined(MOTORKA_GOURAUD)
#include "lighting.glsl"
#elif defined(MOTORKA_VERTEX_SHADOWS)
#include "shadows.glsl"
#endif

// An instanced draw (MOTORKA_INSTANCED) takes each instance's clip matrix, object record index
// and (but for depth) M and normal matrix as instance-rate vertex attributes (InstanceData):
// lavapipe fetches those once per instance, where an index by gl_InstanceIndex into a storage
// buffer is gathered per lane. A single draw reads the push constants and its object record.
#if defined(MOTORKA_INSTANCED)
layout(location = 6) in mat4 instanceClip;
layout(location = 10) in uint instanceObject;
#if !defined(MOTORKA_DEPTH_ONLY)
layout(location = 11) in mat4 instanceM;
layout(location = 15) in mat3 instanceNormalMatrix;
#endif
uint objectIndex() { return instanceObject; }
mat4 clipMatrix() { return instanceClip; }
#else
uint objectIndex() { return push.draw.object.x; }
mat4 clipMatrix() { return push.draw.clip; }
#endif
#undef OBJECT
#define OBJECT objects[objectIndex()]
#if !defined(MOTORKA_DEPTH_ONLY)
#if defined(MOTORKA_INSTANCED)
mat4 objectM() { return instanceM; }
mat3 objectNormalMatrix() { return instanceNormalMatrix; }
#else
mat4 objectM() { return OBJECT.M; }
mat3 objectNormalMatrix() { return mat3(OBJECT.normalMatrix); }
#endif
#endif

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexcoord;
#if defined(MOTORKA_VERTEX_COLOURS)
layout(location = 3) in vec4 inColour;
#endif
#if defined(MOTORKA_SKINNED)
layout(location = 4) in uvec4 inJoints;
layout(location = 5) in vec4 inWeights;
#endif
#if defined(MOTORKA_NORMAL_MAPPED)
layout(location = 18) in vec4 inTangent;   // after the instanced attributes (6 .. 17)
layout(location = 12) out vec4 wTangent;   // xyz: world tangent; w: handedness x the normal map's scale
#endif

#if defined(MOTORKA_GOURAUD) && defined(MOTORKA_TEXTURED)
layout(location = 0) out vec4 gouraudModulated;  // rgb: what the texture multiplies; a: alpha
layout(location = 1) out vec3 gouraudSpecular;
#elif defined(MOTORKA_GOURAUD)
layout(location = 0) out vec4 gouraudColor;  // untextured: the whole colour, one varying; a: alpha
#elif defined(MOTORKA_PER_PIXEL)
layout(location = 0) out vec3 wPos;
layout(location = 1) out vec3 wNormal;
#endif
#if defined(MOTORKA_TEXTURED) || defined(MOTORKA_ALPHA_MASKED)
layout(location = 2) out vec2 texcoord;
#endif
#if defined(MOTORKA_VERTEX_COLOURS) && (defined(MOTORKA_PER_PIXEL) || defined(MOTORKA_ALPHA_MASKED))
layout(location = 11) out vec4 vertexColour;  // after the most shadowClips (3 .. 3 + MOTORKA_MAX_LIGHTS - 1)
#endif
#if defined(MOTORKA_VERTEX_SHADOWS)
// Per light with one shadow view (lights kCubeShadowLights .. kShadowLights - 1, as many as the
// variant's MOTORKA_VERTEX_SHADOWS), its looked-up point in that view's clip space (shadowClip).
layout(location = 3) out vec4 shadowClips[MOTORKA_VERTEX_SHADOWS];
#endif

// The course's flag, evaluated here from (u, v) = the texture coordinates so that its animation
// costs no re-tessellation or upload per frame: (uW, vH, D sin(uK + phase)), normal
// (-K D cos(uK + phase), 0, W). The same equation as Flag::eval (geometry/surfaces.cpp); a device
// test checks that the two agree. Compiled in only for the flag's pipelines (kDeform).
void flag(vec2 uv, out vec3 position, out vec3 normal) {
  vec4 shape = OBJECT.deform;  // W, H, D, K
  float arg = uv.x * shape.w + OBJECT.deformPhase.x;
  position = vec3(uv.x * shape.x, uv.y * shape.y, shape.z * sin(arg));
  normal = normalize(vec3(-shape.w * shape.z * cos(arg), 0.0, shape.x));
}

void main() {
  vec3 position = inPosition, normal = inNormal;
#if defined(MOTORKA_NORMAL_MAPPED)
  vec3 tangent = inTangent.xyz;
#endif
  if (kDeform) flag(inTexcoord, position, normal);
#if defined(MOTORKA_MORPHED)
  // glTF's morph targets (scene/morph.hpp), before the skin: each target's deltas times its weight.
  {
    const uint first = OBJECT.skin.y, targets = OBJECT.skin.z, vertices = OBJECT.skin.w;
    const uint deltas = first + (targets + 3u) / 4u;
    for (uint t = 0u; t < targets; ++t) {
      const float w = morphs[first + t / 4u][t % 4u];
      const uint at = deltas + 3u * (t * vertices + uint(gl_VertexIndex));
      position += w * morphs[at].xyz;
      normal += w * morphs[at + 1u].xyz;
#if defined(MOTORKA_NORMAL_MAPPED)
      tangent += w * morphs[at + 2u].xyz;
#endif
    }
  }
#endif
#if defined(MOTORKA_SKINNED)
  // Linear-blend skinning (scene/skin.hpp): the weighted sum of the vertex's joint matrices.
  uint first = OBJECT.skin.x;
  mat4 skin = inWeights.x * joints[first + inJoints.x] + inWeights.y * joints[first + inJoints.y] +
              inWeights.z * joints[first + inJoints.z] + inWeights.w * joints[first + inJoints.w];
  position = (skin * vec4(position, 1.0)).xyz;
  normal = mat3(skin) * normal;
#if defined(MOTORKA_NORMAL_MAPPED)
  tangent = mat3(skin) * tangent;
#endif
#endif
  gl_Position = clipMatrix() * vec4(position, 1.0);
  if (kPoints) gl_PointSize = 1.0;  // a point list must say its size
#if !defined(MOTORKA_DEPTH_ONLY)
  vec4 world = objectM() * vec4(position, 1.0);
  vec3 worldPos = world.xyz / world.w;
  // Normals transform with the inverse transpose; the cofactor form survives zero scales.
  vec3 worldNormal = objectNormalMatrix() * normal;
#endif
#if defined(MOTORKA_GOURAUD)
  vec3 V = normalize(frame.eye.xyz - worldPos);
  vec3 N = facing(normalize(worldNormal), V);
  Surface s = objectSurface();
  Radiance r = blinnPhong(N, V, worldPos, s);
  float alpha = push.draw.kd.a;
#if defined(MOTORKA_VERTEX_COLOURS)
  // As a texture's colour is taken (lighting.glsl): it multiplies ka and kd, and tints ks.
  r.modulated *= inColour.rgb;
  r.specular *= specularTexColor(inColour.rgb, s.tint);
  alpha *= inColour.a;
#endif
#if defined(MOTORKA_TEXTURED)
  gouraudModulated = vec4(r.modulated, alpha);
  gouraudSpecular = r.specular;
#else
  gouraudColor = vec4(r.modulated + r.specular, alpha);
#endif
#elif defined(MOTORKA_PER_PIXEL)
  wPos = worldPos;
  wNormal = worldNormal;
#if defined(MOTORKA_NORMAL_MAPPED)
  // A tangent lies in the surface: it goes with M itself (the normal with its cofactor).
  wTangent = vec4(mat3(objectM()) * tangent, inTangent.w * OBJECT.deformPhase.y);
#endif
#if defined(MOTORKA_VERTEX_SHADOWS)
  vec3 unitNormal = normalize(worldNormal);
  for (uint i = kCubeShadowLights; i < kShadowLights; ++i)
    shadowClips[i - kCubeShadowLights] = shadowClip(i, oneViewShadowView(i), worldPos, unitNormal);
#endif
#endif
#if defined(MOTORKA_TEXTURED) || defined(MOTORKA_ALPHA_MASKED)
  texcoord = inTexcoord;
#endif
#if defined(MOTORKA_VERTEX_COLOURS) && (defined(MOTORKA_PER_PIXEL) || defined(MOTORKA_ALPHA_MASKED))
  vertexColour = inColour;
#endif
}
