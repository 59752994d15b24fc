#include "reference/surface_shading.hpp"

#include "scene/metal_rough.hpp"
#include "scene/shading_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace motorka::reference {
namespace {

// Texel i of n along an axis, as Vulkan's address modes find it.
uint32_t address(long i, uint32_t n, TextureWrap wrap) {
  const long size = long(n);
  switch (wrap) {
    case TextureWrap::ClampToEdge: return uint32_t(std::clamp(i, 0L, size - 1));
    case TextureWrap::MirroredRepeat: {
      const long period = ((i % (2 * size)) + 2 * size) % (2 * size);
      return uint32_t(period < size ? period : 2 * size - 1 - period);
    }
    case TextureWrap::Repeat: break;
  }
  return uint32_t(((i % size) + size) % size);
}

glm::dvec4 texel(const Texture& texture, long x, long y) {
  const Image8& image = texture.image;
  auto p = image.at(address(x, image.width, texture.wrapU), address(y, image.height, texture.wrapV));
  return glm::dvec4(p[0], p[1], p[2], p[3]) / 255.0;
}

}  // namespace

glm::dvec3 sampleTexture(const Texture& texture, glm::dvec2 uv) { return glm::dvec3(sampleTexel(texture, uv)); }

glm::dvec4 baseColour(const DrawItem& item, const Hit& hit) {
  return (item.texture ? sampleTexel(*item.texture, hit.uv) : glm::dvec4(1.0)) * hit.colour;
}

double surfaceAlpha(const DrawItem& item, const Hit& hit) { return double(item.material.alpha) * baseColour(item, hit).a; }

bool maskKeeps(const DrawItem& item, const Hit& hit) {
  // As the shader tests it: alpha / cutoff against 1, in float.
  const float cutoff = item.material.alphaCutoff;
  return !(cutoff > 0.0f) || float(item.material.alpha / cutoff) * float(baseColour(item, hit).a) >= 1.0f;
}

glm::dvec4 sampleTexel(const Texture& texture, glm::dvec2 uv) {
  const Image8& image = texture.image;
  const double x = uv.x * image.width, y = uv.y * image.height;
  if (texture.filter == TextureFilter::Nearest) return texel(texture, long(std::floor(x)), long(std::floor(y)));
  // Bilinear between the four texel centres around (x, y).
  const double fx = x - 0.5, fy = y - 0.5;
  const long x0 = long(std::floor(fx)), y0 = long(std::floor(fy));
  const double ax = fx - double(x0), ay = fy - double(y0);
  return (1 - ay) * ((1 - ax) * texel(texture, x0, y0) + ax * texel(texture, x0 + 1, y0)) +
         ay * ((1 - ax) * texel(texture, x0, y0 + 1) + ax * texel(texture, x0 + 1, y0 + 1));
}

namespace {

// The normal map's normal at the hit, as the fragment stage makes it (surface.frag's mappedNormal).
glm::dvec3 mappedNormal(const DrawItem& item, const Hit& hit, const glm::dvec3& N) {
  const glm::dvec3 t = glm::dvec3(hit.tangent) - N * glm::dot(N, glm::dvec3(hit.tangent));
  const double length = glm::length(t);
  const glm::dvec3 T = length > 0 ? t / length : glm::dvec3(0.0);
  const glm::dvec3 B = glm::cross(N, T) * (hit.tangent.w < 0 ? -1.0 : 1.0);
  glm::dvec3 m = sampleTexture(*item.material.normalMap, hit.uv) * 2.0 - 1.0;
  m.x *= double(item.material.normalScale);
  m.y *= double(item.material.normalScale);
  const glm::dvec3 turned = T * m.x + B * m.y + N * m.z;
  return glm::dot(turned, turned) > 0 ? glm::normalize(turned) : N;
}

// pbr at the hit as the fragment stage makes it (shaders_glsl/surface.frag, metalRoughColour): the
// textures filtered as stored, then decoded; the linear sum encoded to sRGB.
glm::dvec3 metalRoughRadiance(const DrawItem& item, unsigned coneExempt, const std::vector<Light>& lights, const glm::dvec3& N,
                              const glm::dvec3& V, const Hit& hit) {
  const Material& m = item.material;
  const Material::MetalRough r = metalRoughOf(m);
  const glm::dvec3 sampled = item.texture ? sampleTexture(*item.texture, hit.uv) : glm::dvec3(1.0);
  MetalRoughPoint p;
  p.base = glm::dvec3(r.baseColor) * srgbToLinear(sampled) * glm::dvec3(hit.colour);
  p.metallic = r.metallic;
  p.roughness = r.roughness;
  if (r.metallicRoughnessMap) {
    const glm::dvec3 mr = sampleTexture(*r.metallicRoughnessMap, hit.uv);
    p.metallic *= mr.b;
    p.roughness *= mr.g;
  }
  if (r.occlusionMap) p.occlusion = 1.0 + double(r.occlusionStrength) * (sampleTexture(*r.occlusionMap, hit.uv).r - 1.0);
  const glm::dvec3 emitted = glm::dvec3(m.emission) * (m.emissionMap ? srgbToLinear(sampleTexture(*m.emissionMap, hit.uv)) : glm::dvec3(1.0));
  const glm::dvec3 reflected = m.unlit ? p.base : metalRough(N, V, hit.position, p, lights, coneExempt);
  return linearToSrgb(reflected + emitted);
}

}  // namespace

glm::dvec3 unlitColour(const DrawItem& item, const glm::dvec4& vertexColour, glm::dvec2 uv) {
  const Material& m = item.material;
  const glm::dvec3 tex = item.texture ? sampleTexture(*item.texture, uv) : glm::dvec3(1.0);
  const glm::dvec3 glow = m.emissionMap ? sampleTexture(*m.emissionMap, uv) : glm::dvec3(1.0);
  if (item.shading == ShadingMode::Pbr) {
    const glm::dvec3 base = glm::dvec3(metalRoughOf(m).baseColor) * srgbToLinear(tex) * glm::dvec3(vertexColour);
    return linearToSrgb(base + glm::dvec3(m.emission) * (m.emissionMap ? srgbToLinear(glow) : glm::dvec3(1.0)));
  }
  return glm::dvec3(m.ka) * tex * glm::dvec3(vertexColour) + glm::dvec3(m.emission) * glow;
}

glm::dvec3 surfaceRadiance(const DrawItem& item, unsigned coneExempt, const std::vector<Light>& lights, const Ray& ray,
                           const Hit& hit) {
  const glm::dvec3 V = glm::normalize(ray.origin - hit.position);
  glm::dvec3 N = hit.normal;
  // A normal map in every mode: Gouraud's frame is measured against what the map shows too.
  if (item.material.normalMap && hit.tangent != glm::dvec4(0.0)) N = mappedNormal(item, hit, N);
  if (!item.geometry->closed() && glm::dot(N, V) < 0) N = -N;  // open surfaces: two-sided, as the shaders
  if (item.shading == ShadingMode::Pbr) return metalRoughRadiance(item, coneExempt, lights, N, V, hit);
  const Material& m = item.material;
  const glm::dvec3 texColor(baseColour(item, hit));
  const glm::dvec3 emitted = glm::dvec3(m.emission) * (m.emissionMap ? sampleTexture(*m.emissionMap, hit.uv) : glm::dvec3(1.0));
  if (m.unlit) {  // as the renderer draws it: ambient = ka, kd = ks = 0
    Material dark = m;
    dark.kd = dark.ks = glm::vec3(0.0f);
    if (item.shading == ShadingMode::Npr) return toon(N, V, hit.position, dark, lights, coneExempt, texColor) + emitted;
    return glm::dvec3(m.ka) * texColor + emitted;
  }
  if (item.shading == ShadingMode::Npr) return toon(N, V, hit.position, m, lights, coneExempt, texColor) + emitted;
  return blinnPhong(N, V, hit.position, m, lights, coneExempt, texColor) + emitted;
}

}  // namespace motorka::reference
