// The data layout shared by the C++ renderer and the GLSL shaders: one definition, two languages.
// Every member is a vec4, uvec4 or mat4 so that std140 (frame uniform) and std430 (object storage)
// place it exactly where C++ does. Matrices are GLM/GLSL column-major, column vectors (M * v).
#ifndef MOTORKA_INTERFACE_H
#define MOTORKA_INTERFACE_H

#define MOTORKA_MAX_LIGHTS 8
#define MOTORKA_BINDING_FRAME 0
#define MOTORKA_BINDING_OBJECTS 1

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace motorka::gpu_interface {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#endif

// A light as the course has it: ambient La, emitted Le, homogeneous position (w = 0: directional).
struct LightData {
  vec4 La;
  vec4 Le;
  vec4 position;
};

// Written once per frame.
struct FrameData {
  mat4 viewProj;   // P * V, Vulkan clip space (y down, depth 0..1)
  vec4 eye;        // world-space eye position, w = 1
  uvec4 counts;    // x: number of lights in use
  LightData lights[MOTORKA_MAX_LIGHTS];
};

// One per drawn object, indexed by the push constant.
struct ObjectData {
  mat4 M;          // model matrix
  mat4 Minv;       // its inverse, composed from the inverse factors
  vec4 ka;         // rgb
  vec4 kd;         // rgb, a: alpha
  vec4 ks;         // rgb, w: shininess
};

#ifdef __cplusplus
static_assert(sizeof(LightData) == 48);
static_assert(sizeof(FrameData) == 64 + 16 + 16 + 48 * MOTORKA_MAX_LIGHTS);
static_assert(sizeof(ObjectData) == 2 * 64 + 3 * 16);
}  // namespace motorka::gpu_interface
#endif

#endif
