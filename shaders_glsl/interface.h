// The data layout shared by the C++ renderer and the GLSL shaders: one definition, two languages.
// Every member is a vec4, uvec4 or mat4 so that std140 (frame uniform) and std430 (object storage)
// place it exactly where C++ does. Matrices are GLM/GLSL column-major, column vectors (M * v).
#ifndef MOTORKA_INTERFACE_H
#define MOTORKA_INTERFACE_H

#define MOTORKA_MAX_LIGHTS 8
#define MOTORKA_BINDING_FRAME 0
#define MOTORKA_BINDING_OBJECTS 1
#define MOTORKA_BINDING_COUNTERS 2  // uint counters, written by counting pipelines only
#define MOTORKA_BINDING_JOINTS 3    // mat4 per joint of the frame's skinned objects (ObjectData.skin)
#define MOTORKA_BINDING_MORPHS 4    // vec4s: per morphed object, its target weights (four a vec4), then
                                    // per target and vertex its position, normal and tangent deltas
                                    // (ObjectData.skin yzw: the first vec4, the targets, the vertices)
#define MOTORKA_SET_SHADOW_MAPS 2  // set 2, binding 0: sampler2DArrayShadow, one layer per drawn shadow view
                                   // (a one-texel stand-in while the shadow maps are being drawn)
#define MOTORKA_MAX_SHADOW_VIEWS 12    // e.g. two point lights (6 faces each), or one and six spots
#define MOTORKA_SET_TEXTURE 1  // set 1, binding 0: the object's texture, binding 1: its emission map,
                               // 2: its metallic-roughness map, 3: its occlusion map (pbr), 4: its
                               // normal map
                               // (a white texel for each it lacks)

// Shader variants (motorka_add_shaders builds each from one source with its defines): every
// mode's vertex stage writes only what its fragment stage reads.
//   depth.vert            position only: shadow maps and planar shadows
//   gouraud[_tex].vert    per-vertex colours (+ texture coordinates)
//   per_pixel[_tex].vert  world position and normal (+ texture coordinates): Phong and NPR
// Specialization constants of every variant (entries a module does not use are ignored).
#define MOTORKA_SPEC_SHADING 0   // per_pixel: 1 Phong, 2 NPR
#define MOTORKA_SHADING_GOURAUD 0
#define MOTORKA_SHADING_PHONG 1
#define MOTORKA_SHADING_NPR 2
#define MOTORKA_SHADING_PBR 3    // glTF's metallic-roughness BRDF (metal_rough.glsl)
#define MOTORKA_SPEC_DEFORM 1        // 1: the vertex stage evaluates the course's flag
#define MOTORKA_SPEC_LIGHTS 2        // the number of lights the frame has (the lighting loops' bound)
#define MOTORKA_SPEC_SHADOW_LIGHTS 3 // lights 0 .. n-1 look up shadow maps (the renderer orders them so)
#define MOTORKA_SPEC_CONE_LIGHTS 4   // bit i: light i has the angle test (0 compiles it out)
#define MOTORKA_SPEC_EXEMPT_LIGHTS 5 // bit i: light i replaces its angle test here by "faces the
                                     // light" (the object is its housing)
#define MOTORKA_SPEC_TWO_SIDED 6     // 1: an open surface, shaded on both sides
#define MOTORKA_SPEC_DIRECTIONAL_LIGHTS 7  // bit i: light i is directional (w = 0; its xyz is unit)
#define MOTORKA_SPEC_CUBE_LIGHTS 8         // of those, lights 0 .. n-1 have a cube (six views)
#define MOTORKA_SPEC_ALPHA 9               // how the fragment's alpha is used (MOTORKA_ALPHA_*)
#define MOTORKA_SPEC_EMISSION_MAP 10       // 1: the emission is multiplied by set 1's binding 1 (textured variants)
#define MOTORKA_SPEC_PBR_MAPS 11           // pbr, textured: bit 0 the metallic-roughness map, bit 1 the occlusion map
#define MOTORKA_SPEC_POINTS 12             // 1: a point list, whose vertex stage writes gl_PointSize (1)
#define MOTORKA_ALPHA_OPAQUE 0             // written as 1
#define MOTORKA_ALPHA_BLEND 1              // written, for blending: kd.a x texture x vertex colour
#define MOTORKA_ALPHA_MASK 2               // that product times 1 / cutoff: below 1 discarded, else opaque
// Skinned meshes (glTF's JOINTS_0, WEIGHTS_0) take *_skinned vertex stages: joints (uvec4) at
// location 4 and weights (vec4) at 5 from binding 2, blended from MOTORKA_BINDING_JOINTS.
// Vertex colours (glTF's COLOR_0) are a variant of their own (*_coloured.vert, and per pixel
// *_coloured.frag): a vec4 per vertex at location 3 from binding 1, which meshes without them lack.
// Counting fragments is a variant of its own (<name>_counting.frag, MOTORKA_COUNT_FRAGMENTS), not a
// specialization constant: lavapipe (Mesa 22.3) marks a storage buffer written when the SPIR-V has
// any store to it, even one that a constant compiles out, and binding a written buffer that earlier
// work still references makes it wait for all work in flight, at the first draw of every frame and
// after each descriptor set bind.


#ifdef __cplusplus
#include <glm/glm.hpp>
namespace motorka::gpu_interface {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#endif

// A light as the course has it: ambient La, emitted Le, homogeneous position (w = 0: directional).
struct LightData {
  vec4 La;  // w: pbr's falloff: < 0 none (a course light), else Le / d^2 in a window, w = 1 / range^2 (0: no range)
  vec4 Le;  // w: pbr's spot: the cosine of the inner cone (full light), above cone.w for a smooth edge
  vec4 position;  // camera-relative; a directional light's xyz (w = 0) normalized
  vec4 cone;  // xyz: unit axis, w: cosine of the half-angle; w <= -1: no cone (the angle test)
  uvec4 shadow;  // x: first shadow view, y: views (0 none, 1 a cone's map, 6 a point light's cube),
                 // z: 1 if points outside the map are in shadow (a cone light: behind its housing),
                 // w: bit f set: view x + f saw no caster and was not drawn (all lit)
};

// Written once per frame.
struct FrameData {
  vec4 eye;        // world-space eye position, w = 1
  uvec4 counts;    // x: number of lights in use
  LightData lights[MOTORKA_MAX_LIGHTS];
  mat4 shadowViewProj[MOTORKA_MAX_SHADOW_VIEWS];  // light clip space, reversed-Z like the camera
  vec4 shadowViewInfo[MOTORKA_MAX_SHADOW_VIEWS];  // per view: x: its layer of the maps (only drawn
                                                  // views have one); y: a map texel's world size per
                                                  // unit of clip w (2 tan(half fov) / S, cropped)
  vec4 shadowViewCrop[MOTORKA_MAX_SHADOW_VIEWS];  // per view: xy: the centre of its map's square in
                                                  // the light's whole view (NDC), z: its half side
  vec4 shadowParams;  // x: unused; y: planar shadow opacity; z: S / the maps' allocated size, where S
                      // is the frame's shadow views' size; w: 1 / allocated size (the PCF step)
};

// Per draw, in push constants (128 bytes, the least every device has): the object-to-clip
// matrix, composed on the CPU in double precision (camera-relative: P * V * T(-eye) * M, or a
// shadow view's matrix times M), and the material. Push constants are uniform to the driver, so
// lavapipe reads them once per draw instead of gathering a storage buffer record per lane.
// pbr reads the same members as the metallic-roughness parameters: ambient rgb: the base colour
// times the sum of the lights' La, a: metallic; kd rgb: the base colour (linear); ks x: roughness,
// y: occlusion strength, w: 1 for an unlit material.
struct PushData {
  mat4 clip;
  vec4 ambient;    // rgb: ka * the sum of the lights' La; a: the material's specular tint
  vec4 kd;         // rgb, a: alpha (MOTORKA_ALPHA_MASK: alpha / cutoff)
  vec4 ks;         // rgb, w: shininess
  uvec4 object;    // x: index into the object records; yzw: the emitted colour's rgb as float bits,
                   // added after lighting and texturing
};

// One per drawn object, indexed by PushData.object.x: what the vertex stage needs per vertex.
struct ObjectData {
  mat4 M;          // model matrix, camera-relative
  mat4 normalMatrix;  // upper 3x3: sign(det) * cofactor(M): the inverse transpose up to a positive
                      // factor, and defined for a zero scale too (a flattened solid keeps its normals)
  vec4 deform;     // the flag: W, H, D, K
  vec4 deformPhase;  // x: the flag's phase; y: the normal map's scale (Material::normalScale)
  uvec4 skin;        // x: a skinned object's first joint matrix (the *_skinned vertex stages); yzw: a
                     // morphed object's block of morphs (MOTORKA_BINDING_MORPHS, *_morphed stages)
};

// One per instance of an instanced draw (objects that share a mesh, a pipeline and a material:
// one draw command for them all), written per pass as the draw is recorded, read as instance-rate
// vertex attributes (the *_instanced vertex stages, locations 6 on; binding 3).
struct InstanceData {
  mat4 clip;          // PushData.clip of the instance's own draw
  mat4 M;             // its ObjectData.M (depth passes: not written, not read)
  mat4 normalMatrix;  // its ObjectData.normalMatrix, the upper 3x3 read (likewise)
  uvec4 object;       // x: its object record (the flag's shape, a skin's joints)
};

#ifdef __cplusplus
static_assert(sizeof(LightData) == 80);
static_assert(sizeof(InstanceData) == 3 * 64 + 16);
static_assert(sizeof(FrameData) == 16 + 16 + 80 * MOTORKA_MAX_LIGHTS + 64 * MOTORKA_MAX_SHADOW_VIEWS +
                                       2 * 16 * MOTORKA_MAX_SHADOW_VIEWS + 16);
static_assert(sizeof(ObjectData) == 2 * 64 + 3 * 16);
static_assert(sizeof(PushData) == 128);
}  // namespace motorka::gpu_interface
#endif

#endif
