#include "reference/ray_caster.hpp"

#include "geometry/surfaces.hpp"
#include "scene/shading_model.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <stdexcept>

namespace motorka::reference {
namespace {

// Object-space intersection with a unit sphere or the [-1,1]^2 z = 0 rectangle: the ray goes to
// object space through Minv (an affine map keeps the ray parameter t), the normal comes back
// through Minv^T.
std::optional<double> hitObjectSpace(const ParamSurface& surface, const glm::dvec3& o, const glm::dvec3& d) {
  if (dynamic_cast<const Sphere*>(&surface)) {
    double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
    double disc = b * b - a * c;
    if (disc < 0) return std::nullopt;
    double s = std::sqrt(disc);
    // The smaller root unless the origin is inside; the numerically stable form avoids cancellation.
    double q = -b - std::copysign(s, b);
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > 1e-9) return t0;
    if (t1 > 1e-9) return t1;
    return std::nullopt;
  }
  if (dynamic_cast<const Plane*>(&surface)) {
    if (d.z == 0) return std::nullopt;
    double t = -o.z / d.z;
    if (t <= 1e-9) return std::nullopt;
    glm::dvec3 p = o + t * d;
    if (std::abs(p.x) > 1 || std::abs(p.y) > 1) return std::nullopt;
    return t;
  }
  throw std::invalid_argument("the reference renderer has no intersection for this surface");
}

glm::dvec3 objectNormal(const ParamSurface& surface, const glm::dvec3& p) {
  if (dynamic_cast<const Sphere*>(&surface)) return p;
  return {0, 0, 1};
}

}  // namespace

Ray pixelRay(const Camera& camera, uint32_t width, uint32_t height, double x, double y) {
  // The same basis as lookAtView (its rows), including its fallback for a parallel up vector.
  glm::dmat4 V(lookAtView(camera.eye, camera.lookat, camera.up));
  glm::dvec3 u(V[0][0], V[1][0], V[2][0]), v(V[0][1], V[1][1], V[2][1]), w(V[0][2], V[1][2], V[2][2]);
  double tanHalf = std::tan(double(camera.fov) / 2.0);
  double ndcX = 2.0 * (x + 0.5) / width - 1.0;
  double ndcY = 2.0 * (y + 0.5) / height - 1.0;  // Vulkan: +y is down
  glm::dvec3 dir = ndcX * tanHalf * double(camera.aspect) * u - ndcY * tanHalf * v - w;
  return {glm::dvec3(camera.eye), dir};
}

std::optional<Hit> intersect(const std::vector<DrawItem>& draws, const Ray& ray) {
  std::optional<Hit> best;
  for (size_t i = 0; i < draws.size(); ++i) {
    auto* geometry = dynamic_cast<const SurfaceGeometry*>(draws[i].geometry.get());
    if (!geometry) throw std::invalid_argument("the reference renderer needs parametric surfaces");
    glm::dmat4 Minv(draws[i].Minv);
    glm::dvec3 o(Minv * glm::dvec4(ray.origin, 1.0));
    glm::dvec3 d(Minv * glm::dvec4(ray.direction, 0.0));
    std::optional<double> t = hitObjectSpace(geometry->surface(), o, d);
    if (!t || (best && *t >= best->t)) continue;
    glm::dvec3 n = objectNormal(geometry->surface(), o + *t * d);
    glm::dvec3 worldNormal = glm::transpose(glm::dmat3(Minv)) * n;
    best = Hit{*t, ray.origin + *t * ray.direction, glm::normalize(worldNormal), int(i)};
  }
  return best;
}

ReferenceImage render(const Scene& scene, uint32_t width, uint32_t height) {
  ReferenceImage image{width, height, std::vector<int>(size_t(width) * height, -1),
                       std::vector<glm::dvec3>(size_t(width) * height, glm::dvec3(scene.clearColor))};
  std::vector<DrawItem> draws = scene.collectDraws();
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      Ray ray = pixelRay(scene.camera, width, height, x, y);
      std::optional<Hit> hit = intersect(draws, ray);
      if (!hit) continue;
      size_t i = size_t(y) * width + x;
      image.item[i] = hit->item;
      glm::dvec3 V = glm::normalize(ray.origin - hit->position);
      image.radiance[i] = blinnPhong(hit->normal, V, hit->position, draws[size_t(hit->item)].material, scene.lights);
    }
  }
  return image;
}

}  // namespace motorka::reference
