// glTF 2.0's metallic-roughness BRDF (its appendix B) with KHR_lights_punctual's falloff: the
// formulas of engine/scene/metal_rough.hpp, term for term, in float (see there for what they are).
// Included by the per-pixel fragment stage after lighting.glsl. Colours are linear here: the base
// colour and emission textures are decoded from sRGB, the result encoded for the colour target.

const float kPi = 3.14159265358979;
const float kMinRoughness = 0.045;  // metal_rough.hpp's kMinRoughness

vec3 srgbToLinear(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

struct MetalRoughPoint {
  vec3 base;  // linear
  float metallic, roughness, occlusion;
};

// sRGB's curve continued past 1 (metal_rough.hpp's srgbToLinearBeyondOne).
vec3 srgbToLinearBeyondOne(vec3 c) {
  c = max(c, vec3(0.0));
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

// lightIrradiance: a photometric light's Le; a course light's (La.w < 0) pi Le, decoded.
vec3 lightIrradiance(uint i) {
  vec3 Le = frame.lights[i].Le.rgb;
  return frame.lights[i].La.w < 0.0 ? kPi * srgbToLinearBeyondOne(Le) : Le;
}

// lightFalloff: 1 for a course light (La.w < 0) and a directional one; a photometric point light's
// inverse square in its range window (La.w = 1 / range^2); a spot's smooth edge (Le.w above
// cone.w). Selects on the light's values (see addBlinnPhong).
float lightFalloff(uint i, vec3 worldPos) {
  float invRange2 = frame.lights[i].La.w;
  if (hasBit(kDirectionalLights, i)) return 1.0;
  vec3 toLight = frame.lights[i].position.xyz - worldPos;
  float d2 = dot(toLight, toLight);
  float scaled = d2 * invRange2;
  float window = clamp(1.0 - scaled * scaled, 0.0, 1.0) / max(d2, 1e-30);
  float attenuation = invRange2 < 0.0 ? 1.0 : window;
  float outerCos = frame.lights[i].cone.w, innerCos = frame.lights[i].Le.w;
  float cd = dot(-toLight * inversesqrt(max(d2, 1e-37)), frame.lights[i].cone.xyz);
  float t = clamp((cd - outerCos) / max(0.001, innerCos - outerCos), 0.0, 1.0);
  return attenuation * (innerCos > outerCos ? t * t : 1.0);
}

vec3 metalRoughBrdfCos(vec3 N, vec3 V, vec3 L, MetalRoughPoint p) {
  float NL = dot(N, L);
  float NV = abs(dot(N, V));
  vec3 H = unitOrZero(L + V);
  float NH = dot(N, H), VH = dot(V, H), LH = dot(L, H);
  float r = clamp(p.roughness, kMinRoughness, 1.0);
  float a2 = r * r * r * r;
  vec3 f0 = mix(vec3(0.04), p.base, p.metallic);
  vec3 F = f0 + (1.0 - f0) * pow(1.0 - abs(VH), 5.0);
  float denom = NH * NH * (a2 - 1.0) + 1.0;
  float D = float(NH > 0.0) * a2 / (kPi * denom * denom);
  float vis = float(LH > 0.0 && VH > 0.0) /
              ((abs(NL) + sqrt(a2 + (1.0 - a2) * NL * NL)) * (NV + sqrt(a2 + (1.0 - a2) * NV * NV)));
  vec3 diffuse = (1.0 - F) * p.base * ((1.0 - p.metallic) / kPi);
  return (diffuse + F * (D * vis)) * max(NL, 0.0);
}

void addMetalRough(uint i, float shadow, vec3 N, vec3 V, vec3 worldPos, MetalRoughPoint p, inout vec3 r) {
  vec3 L = towardLight(i, worldPos);
  float E = lightReaches(i, worldPos, N) * shadow * lightFalloff(i, worldPos);
  if (!hasBit(kDirectionalLights, i)) E *= float(dot(L, L) > 0.0);  // a point light on the surface
  r += metalRoughBrdfCos(N, V, L, p) * lightIrradiance(i) * E;
}

// `ambient`: the sum of the lights' decoded La times the base colour (the push constants' with the
// texture's and vertex colours' part multiplied in).
vec3 metalRough(vec3 N, vec3 V, vec3 worldPos, MetalRoughPoint p, vec3 ambient) {
  vec3 r = ambient * p.occlusion;
#define MOTORKA_METAL_ROUGH_STEP(i, shadow) addMetalRough(i, shadow, N, V, worldPos, p, r)
  MOTORKA_FOR_EACH_LIGHT(MOTORKA_METAL_ROUGH_STEP);
  return r;
}
