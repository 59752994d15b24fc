#version 460
#extension GL_GOOGLE_include_directive : require
// Per-pixel (Phong) shading, vertex stage: world position, normal and view vector go to the
// rasterizer, to be interpolated and normalized per pixel.
#include "bindings.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexcoord;

layout(location = 0) out vec3 wPos;
layout(location = 1) out vec3 wNormal;
layout(location = 2) out vec2 texcoord;

void main() {
  ObjectData obj = objects[push.objectIndex];
  vec4 world = obj.M * vec4(inPosition, 1.0);
  wPos = world.xyz / world.w;
  // Normals transform with the inverse transpose: (Minv^T n) = n * Minv in GLSL.
  wNormal = (vec4(inNormal, 0.0) * obj.Minv).xyz;
  texcoord = inTexcoord;
  gl_Position = frame.viewProj * world;
}
