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

void main() {
  ObjectData obj = objects[push.objectIndex];
  vec4 world = obj.M * vec4(inPosition, 1.0);
  wPos = world.xyz / world.w;
  // Normals transform with the inverse transpose: (Minv^T n) = n * Minv in GLSL.
  wNormal = (vec4(inNormal, 0.0) * obj.Minv).xyz;
  texcoord = inTexcoord;
  gouraudModulated = vec3(0.0);
  gouraudSpecular = vec3(0.0);
  if (kShading == MOTORKA_SHADING_GOURAUD) {
    vec3 V = normalize(frame.eye.xyz - wPos);
    vec3 N = facing(normalize(wNormal), V, obj);
    Radiance r = blinnPhong(N, V, wPos, obj);
    gouraudModulated = r.modulated;
    gouraudSpecular = r.specular;
  }
  gl_Position = frame.viewProj * world;
}
