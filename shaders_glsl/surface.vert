#version 460
#extension GL_GOOGLE_include_directive : require
// Every shading mode's vertex stage. Gouraud shades here (per vertex) and the rasterizer
// interpolates colours; Phong and NPR pass world position, normal and texture coordinates on, to
// be interpolated and shaded per pixel.
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexcoord;

layout(location = 0) out vec3 wPos;
layout(location = 1) out vec3 wNormal;
layout(location = 2) out vec2 texcoord;
layout(location = 3) out vec3 gouraudModulated;
layout(location = 4) out vec3 gouraudSpecular;

// The course's flag, evaluated here from (u, v) = the texture coordinates so that its animation
// costs no re-tessellation or upload per frame: (uW, vH, D sin(uK + phase)), normal
// (-K D cos(uK + phase), 0, W). The same equation as Flag::eval (geometry/surfaces.cpp); a device
// test checks that the two agree.
void flag(ObjectData obj, vec2 uv, out vec3 position, out vec3 normal) {
  float W = obj.deform.x, H = obj.deform.y, D = obj.deform.z, K = obj.deform.w;
  float arg = uv.x * K + obj.deformPhase.x;
  position = vec3(uv.x * W, uv.y * H, D * sin(arg));
  normal = normalize(vec3(-K * D * cos(arg), 0.0, W));
}

void main() {
  ObjectData obj = objects[push.objectIndex];
  vec3 position = inPosition, normal = inNormal;
  if (obj.flags.z == MOTORKA_DEFORM_FLAG) flag(obj, inTexcoord, position, normal);
  vec4 world = obj.M * vec4(position, 1.0);
  wPos = world.xyz / world.w;
  // Normals transform with the inverse transpose; the cofactor form survives zero scales.
  wNormal = mat3(obj.normalMatrix) * normal;
  texcoord = inTexcoord;
  gouraudModulated = vec3(0.0);
  gouraudSpecular = vec3(0.0);
  if (kPass == MOTORKA_PASS_SHADOW_DEPTH) {
    gl_Position = frame.shadowViewProj[push.view - 1u] * world;
    return;
  }
  if (kPass == MOTORKA_PASS_PLANAR_SHADOW) {
    gl_Position = frame.viewProj * (frame.planarShadow * world);
    return;
  }
  if (kShading == MOTORKA_SHADING_GOURAUD) {
    vec3 V = normalize(frame.eye.xyz - wPos);
    vec3 N = facing(normalize(wNormal), V, obj);
    Radiance r = blinnPhong(N, V, wPos, obj);
    gouraudModulated = r.modulated;
    gouraudSpecular = r.specular;
  }
  gl_Position = frame.viewProj * world;
}
