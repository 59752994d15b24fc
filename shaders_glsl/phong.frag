#version 460
#extension GL_GOOGLE_include_directive : require
// Per-pixel (Phong) shading, fragment stage.
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 wPos;
layout(location = 1) in vec3 wNormal;
layout(location = 2) in vec2 texcoord;

layout(location = 0) out vec4 outColor;

void main() {
  ObjectData obj = objects[push.objectIndex];
  vec3 N = normalize(wNormal);
  vec3 V = normalize(frame.eye.xyz - wPos);
  outColor = vec4(blinnPhong(N, V, wPos, obj), obj.kd.a);
}
