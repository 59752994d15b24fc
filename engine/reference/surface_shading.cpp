#include "reference/surface_shading.hpp"

#include "scene/shading_model.hpp"

#include <cmath>
#include <glm/geometric.hpp>

namespace motorka::reference {
namespace {

glm::dvec3 texel(const Image8& image, long x, long y) {
  auto wrap = [](long i, uint32_t n) { return uint32_t(((i % long(n)) + long(n)) % long(n)); };
  auto p = image.at(wrap(x, image.width), wrap(y, image.height));
  return glm::dvec3(p[0], p[1], p[2]) / 255.0;
}

}  // namespace

glm::dvec3 sampleTexture(const Texture& texture, glm::dvec2 uv) {
  const Image8& image = texture.image;
  const double x = uv.x * image.width, y = uv.y * image.height;
  if (texture.filter == TextureFilter::Nearest) return texel(image, long(std::floor(x)), long(std::floor(y)));
  // Bilinear between the four texel centres around (x, y).
  const double fx = x - 0.5, fy = y - 0.5;
  const long x0 = long(std::floor(fx)), y0 = long(std::floor(fy));
  const double ax = fx - double(x0), ay = fy - double(y0);
  return (1 - ay) * ((1 - ax) * texel(image, x0, y0) + ax * texel(image, x0 + 1, y0)) +
         ay * ((1 - ax) * texel(image, x0, y0 + 1) + ax * texel(image, x0 + 1, y0 + 1));
}

glm::dvec3 surfaceRadiance(const DrawItem& item, unsigned coneExempt, const std::vector<Light>& lights, const Ray& ray,
                           const Hit& hit) {
  const glm::dvec3 V = glm::normalize(ray.origin - hit.position);
  glm::dvec3 N = hit.normal;
  if (!item.geometry->closed() && glm::dot(N, V) < 0) N = -N;  // open surfaces: two-sided, as the shaders
  const glm::dvec3 texColor = item.texture ? sampleTexture(*item.texture, hit.uv) : glm::dvec3(1.0);
  if (item.shading == ShadingMode::Npr) return toon(N, V, hit.position, item.material, lights, coneExempt, texColor);
  return blinnPhong(N, V, hit.position, item.material, lights, coneExempt, texColor);
}

}  // namespace motorka::reference
