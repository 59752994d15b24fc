#version 460
#extension GL_GOOGLE_include_directive : require
// Every shading mode's fragment stage; the mode and the texture are specialization constants.
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 wPos;
layout(location = 1) in vec3 wNormal;
layout(location = 2) in vec2 texcoord;
layout(location = 3) in vec3 gouraudModulated;
layout(location = 4) in vec3 gouraudSpecular;

layout(location = 0) out vec4 outColor;

void main() {
  // The counter's store makes depth testing happen after shading in counting pipelines, so they
  // count every rasterized fragment: what culling saves, not what early depth tests save.
  if (kCountFragments) atomicAdd(counters.fragments, 1u);
  if (kPass == MOTORKA_PASS_PLANAR_SHADOW) {
    outColor = vec4(0.0, 0.0, 0.0, frame.shadowParams.y);  // the seed's ShadowShader: dark
    return;
  }
  ObjectData obj = objects[push.objectIndex];
  vec3 texColor = kTextured ? texture(diffuseTexture, texcoord).rgb : vec3(1.0);
  vec3 color;
  if (kShading == MOTORKA_SHADING_GOURAUD) {
    color = texColor * gouraudModulated + gouraudSpecular;
  } else {
    vec3 V = normalize(frame.eye.xyz - wPos);
    vec3 N = facing(normalize(wNormal), V, obj);
    if (kShading == MOTORKA_SHADING_NPR) {
      color = toon(N, V, wPos, obj, texColor);
    } else {
      Radiance r = blinnPhong(N, V, wPos, obj);
      color = texColor * r.modulated + r.specular;
    }
  }
  outColor = vec4(color, obj.kd.a);
}
