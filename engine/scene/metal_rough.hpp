#pragma once
// glTF 2.0's metallic-roughness BRDF (the specification's appendix B) with KHR_lights_punctual's
// units, on the CPU in double precision: the same sums the pbr fragment stage makes
// (shaders_glsl/metal_rough.glsl), for tests and the reference renderer.
//   f = (1 - F) c_diff / pi + F D V,  c_diff = base (1 - metallic),  F0 = mix(0.04, base, metallic),
//   F = F0 + (1 - F0)(1 - |V.H|)^5,  alpha = roughness^2,
//   D = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2)                       (GGX, N.H > 0)
//   V = 1 / ((|N.L| + sqrt(alpha^2 + (1 - alpha^2)(N.L)^2)) (|N.V| + sqrt(alpha^2 + (1 - alpha^2)(N.V)^2)))
//       (height-correlated Smith, the 4 N.L N.V folded in; 0 unless H.L > 0 and H.V > 0)
//   L_out = sum over lights of f E N.L (N.L > 0) + ambient base occlusion + emission.
// E is what the light delivers: a glTF light's intensity (candela; a directional light's lux) times
// its colour, over d^2 and inside its range window (1 - (d / range)^4 clamped to [0, 1]) and its spot's
// smooth cone ((cos - cos outer) / (cos inner - cos outer), clamped, squared); a course light's
// pi Le, Le decoded from sRGB (no falloff): the irradiance under which a white Lambertian surface
// shows Le, as the course's kd Le cos does. Every La is decoded too (lightIrradiance, ambientRadiance). Colours are linear: the base colour and emission textures are decoded from
// sRGB, and the sum encoded to sRGB for the colour target, which stores what it is given.
#include "scene/light.hpp"
#include "scene/material.hpp"
#include "scene/shading_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <span>

namespace motorka {

// The pbr parameters of a material: its glTF ones, else base colour kd, metallic 0 and the roughness
// whose Blinn-Phong exponent is its shininess (s = 2 / r^4 - 2, the usual equivalence).
inline Material::MetalRough metalRoughOf(const Material& m) {
  if (m.metalRough) return *m.metalRough;
  Material::MetalRough out;
  out.baseColor = m.kd;
  out.metallic = 0.0f;
  out.roughness = float(std::pow(2.0 / (std::max(double(m.shininess), 1.0) + 2.0), 0.25));
  return out;
}

// sRGB's transfer function (IEC 61966-2-1) and its inverse, per component, on [0, 1].
inline double srgbToLinear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
inline double linearToSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
inline glm::dvec3 srgbToLinear(const glm::dvec3& c) { return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)}; }
// The same curve continued past 1 (a light's Le may exceed 1), 0 below 0.
inline double srgbToLinearBeyondOne(double c) {
  c = std::max(c, 0.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
inline glm::dvec3 srgbToLinearBeyondOne(const glm::dvec3& c) {
  return {srgbToLinearBeyondOne(c.r), srgbToLinearBeyondOne(c.g), srgbToLinearBeyondOne(c.b)};
}

// What a light gives per unit of N.L, before its falloff: a photometric light's Le (lux or candela
// times its colour, linear); a course light's Le is a display value, what a white diffuse surface
// facing it shows: the irradiance pi Le, Le decoded from sRGB. Ambient light (La) is a display
// value for every light: decoded.
inline glm::dvec3 lightIrradiance(const Light& light) {
  return light.photometric ? glm::dvec3(light.Le) : std::numbers::pi * srgbToLinearBeyondOne(glm::dvec3(light.Le));
}
inline glm::dvec3 ambientRadiance(const Light& light) { return srgbToLinearBeyondOne(glm::dvec3(light.La)); }
inline glm::dvec3 linearToSrgb(const glm::dvec3& c) { return {linearToSrgb(c.r), linearToSrgb(c.g), linearToSrgb(c.b)}; }

// How much of lightIrradiance reaches `worldPos`, its shadow and angle test aside: all of a course
// light's and a directional one's; a photometric point light's inverse square in its range
// window; times a spot's smooth edge.
inline double lightFalloff(const Light& light, const glm::dvec3& worldPos) {
  if (light.position.w == 0.0f) return 1.0;
  const glm::dvec3 toLight = glm::dvec3(light.position) - worldPos;
  const double d2 = glm::dot(toLight, toLight);
  double attenuation = 1.0;
  if (light.photometric) {
    if (!(d2 > 0.0)) return 0.0;
    const double r = double(light.range);
    const double window = r > 0.0 ? std::clamp(1.0 - std::pow(d2 / (r * r), 2.0), 0.0, 1.0) : 1.0;
    attenuation = window / d2;
  }
  if (light.testsCone() && light.coneCos < light.innerConeCos && d2 > 0.0) {
    const double cd = glm::dot(-toLight / std::sqrt(d2), glm::dvec3(light.coneAxis));
    const double scale = 1.0 / std::max(0.001, double(light.innerConeCos) - double(light.coneCos));
    const double t = std::clamp((cd - double(light.coneCos)) * scale, 0.0, 1.0);
    attenuation *= t * t;
  }
  return attenuation;
}

// Roughness below this is taken as it: a mirror's GGX lobe is narrower than float resolves (the
// fragment stage's D would cancel to 0 / 0 near N.H = 1).
inline constexpr double kMinRoughness = 0.045;

inline glm::dvec3 metalRoughBrdfCos(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L, const glm::dvec3& base,
                                    double metallic, double roughnessGiven) {
  const double roughness = std::clamp(roughnessGiven, kMinRoughness, 1.0);
  const double NL = glm::dot(N, L);
  if (!(NL > 0.0)) return glm::dvec3(0.0);
  const double NV = std::abs(glm::dot(N, V));
  const glm::dvec3 halfway = L + V;
  const double length = glm::length(halfway);
  const glm::dvec3 H = length > 0.0 ? halfway / length : glm::dvec3(0.0);  // as the fragment stage: no lobe
  const double NH = glm::dot(N, H), VH = glm::dot(V, H), LH = glm::dot(L, H);
  const double alpha = roughness * roughness, a2 = alpha * alpha;
  const glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), base, metallic);
  const glm::dvec3 F = f0 + (glm::dvec3(1.0) - f0) * std::pow(1.0 - std::abs(VH), 5.0);
  const double denom = NH * NH * (a2 - 1.0) + 1.0;
  const double D = NH > 0.0 ? a2 / (std::numbers::pi * denom * denom) : 0.0;
  const double vis = (LH > 0.0 && VH > 0.0) ? 1.0 / ((NL + std::sqrt(a2 + (1.0 - a2) * NL * NL)) * (NV + std::sqrt(a2 + (1.0 - a2) * NV * NV)))
                                            : 0.0;
  const glm::dvec3 diffuse = (glm::dvec3(1.0) - F) * base * (1.0 - metallic) / std::numbers::pi;
  return (diffuse + F * D * vis) * NL;
}

// A surface point's parameters after its textures: linear base colour, metallic, roughness, occlusion.
struct MetalRoughPoint {
  glm::dvec3 base{1.0};
  double metallic = 0.0, roughness = 1.0, occlusion = 1.0;
};

// The linear radiance toward V: every light (lightIrradiance, falloff, angle test or housing rule;
// a shadowed light arrives with Le = 0) through the BRDF, plus ambient = sum of the decoded La x
// base x occlusion.
inline glm::dvec3 metalRough(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& worldPos, const MetalRoughPoint& p,
                             std::span<const Light> lights, unsigned coneExempt = 0) {
  glm::dvec3 radiance(0.0);
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    radiance += ambientRadiance(light) * p.base * p.occlusion;
    const glm::dvec3 toLight = lightVector(light, worldPos);
    if (glm::dot(toLight, toLight) == 0.0 || !lightReaches(light, worldPos, N, (coneExempt & (1u << i)) != 0)) continue;
    const glm::dvec3 L = glm::normalize(toLight);
    radiance += metalRoughBrdfCos(N, V, L, p.base, p.metallic, p.roughness) * lightIrradiance(light) * lightFalloff(light, worldPos);
  }
  return radiance;
}

}  // namespace motorka
