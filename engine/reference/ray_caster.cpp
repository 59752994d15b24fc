#include "reference/ray_caster.hpp"

#include "reference/surface_shading.hpp"

#include "geometry/surfaces.hpp"
#include "scene/shading_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <stdexcept>

namespace motorka::reference {
namespace {

constexpr double kEpsilon = 1e-9;

struct LocalHit {
  double t;
  glm::dvec3 normal;  // in the surface's frame, the direction its orientation calls front
  glm::dvec2 uv;      // the surface's parameters, for texturing
};

// The smallest root of a t^2 + b t + c = 0 above kEpsilon that `accept` takes, if any.
template <class Accept>
std::optional<double> quadraticRoot(double a, double b, double c, Accept accept) {
  double t0, t1;
  if (std::abs(a) < 1e-300) {
    if (b == 0) return std::nullopt;
    t0 = t1 = -c / b;
  } else {
    double disc = b * b - 4 * a * c;
    if (disc < 0) return std::nullopt;
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
    t0 = q / a;
    t1 = q != 0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
  }
  for (double t : {t0, t1}) {
    if (t > kEpsilon && accept(t)) return t;
  }
  return std::nullopt;
}

double angle01(double x, double y) {  // the u of U = 2 pi u from (cos U, sin U)
  double a = std::atan2(y, x) / (2 * 3.14159265358979323846);
  return a < 0 ? a + 1 : a;
}

// Closed-form intersections in each surface's own frame (the equations of geometry/surfaces.hpp).
std::optional<LocalHit> hitSurface(const ParamSurface& surface, const glm::dvec3& o, const glm::dvec3& d) {
  if (dynamic_cast<const Sphere*>(&surface)) {
    auto t = quadraticRoot(glm::dot(d, d), 2 * glm::dot(o, d), glm::dot(o, o) - 1.0, [](double) { return true; });
    if (!t) return std::nullopt;
    glm::dvec3 p = o + *t * d;
    return LocalHit{*t, p, {angle01(p.x, p.y), std::acos(std::clamp(p.z, -1.0, 1.0)) / 3.14159265358979323846}};
  }
  if (dynamic_cast<const Plane*>(&surface) || dynamic_cast<const Disc*>(&surface)) {
    if (d.z == 0) return std::nullopt;
    double t = -o.z / d.z;
    if (t <= kEpsilon) return std::nullopt;
    glm::dvec3 p = o + t * d;
    if (dynamic_cast<const Plane*>(&surface)) {
      if (std::abs(p.x) > 1 || std::abs(p.y) > 1) return std::nullopt;
      return LocalHit{t, {0, 0, 1}, {(p.x + 1) / 2, (p.y + 1) / 2}};
    }
    double r = std::hypot(p.x, p.y);
    if (r > 1) return std::nullopt;
    return LocalHit{t, {0, 0, 1}, {angle01(p.x, p.y), r}};
  }
  if (dynamic_cast<const Cylinder*>(&surface)) {  // x^2 + z^2 = 1, |y| <= 1
    auto inside = [&](double t) { return std::abs(o.y + t * d.y) <= 1.0; };
    auto t = quadraticRoot(d.x * d.x + d.z * d.z, 2 * (o.x * d.x + o.z * d.z), o.x * o.x + o.z * o.z - 1, inside);
    if (!t) return std::nullopt;
    glm::dvec3 p = o + *t * d;
    return LocalHit{*t, {p.x, 0, p.z}, {angle01(p.x, p.z), (p.y + 1) / 2}};
  }
  if (auto* bowl = dynamic_cast<const Paraboloid*>(&surface)) {  // y = x^2 + z^2, r <= rim
    double rim = bowl->rimRadius();
    auto inside = [&](double t) { return o.y + t * d.y <= rim * rim; };
    auto t = quadraticRoot(d.x * d.x + d.z * d.z, 2 * (o.x * d.x + o.z * d.z) - d.y, o.x * o.x + o.z * o.z - o.y, inside);
    if (!t) return std::nullopt;
    glm::dvec3 p = o + *t * d;
    return LocalHit{*t, glm::normalize(glm::dvec3(2 * p.x, -1, 2 * p.z)), {angle01(p.x, p.z), std::hypot(p.x, p.z) / rim}};
  }
  throw std::invalid_argument("the reference renderer has no closed-form intersection for this surface (torus, flag)");
}

struct GeometryHit {
  double t;
  glm::dvec3 normal;  // in the geometry's frame
  glm::dvec2 uv;
};

std::optional<GeometryHit> hitGeometry(const Geometry& geometry, const glm::dvec3& o, const glm::dvec3& d) {
  if (auto* s = dynamic_cast<const SurfaceGeometry*>(&geometry)) {
    auto h = hitSurface(s->surface(), o, d);
    if (!h) return std::nullopt;
    return GeometryHit{h->t, h->normal, h->uv};
  }
  if (auto* c = dynamic_cast<const CompositeGeometry*>(&geometry)) {
    std::optional<GeometryHit> best;
    for (const CompositeGeometry::Part& part : c->parts()) {
      glm::dmat4 P(part.placement), Pinv = glm::inverse(P);
      auto h = hitSurface(*part.surface, glm::dvec3(Pinv * glm::dvec4(o, 1)), glm::dvec3(Pinv * glm::dvec4(d, 0)));
      if (h && (!best || h->t < best->t)) {
        best = GeometryHit{h->t, glm::transpose(glm::dmat3(Pinv)) * h->normal, h->uv};
      }
    }
    return best;
  }
  throw std::invalid_argument("the reference renderer needs parametric surfaces (not meshes)");
}

}  // namespace

std::optional<Hit> intersect(const std::vector<DrawItem>& draws, const Ray& ray) {
  std::optional<Hit> best;
  for (size_t i = 0; i < draws.size(); ++i) {
    glm::dmat4 Minv(draws[i].Minv);
    glm::dvec3 o(Minv * glm::dvec4(ray.origin, 1.0));
    glm::dvec3 d(Minv * glm::dvec4(ray.direction, 0.0));
    auto h = hitGeometry(*draws[i].geometry, o, d);  // an affine map keeps the ray parameter t
    if (!h || (best && h->t >= best->t)) continue;
    glm::dvec3 worldNormal = glm::transpose(glm::dmat3(Minv)) * h->normal;
    best = Hit{h->t, ray.origin + h->t * ray.direction, glm::normalize(worldNormal), int(i), h->uv};
  }
  return best;
}

namespace {

// Exact shadows by closed-form shadow rays: a light that casts shadows (by any technique) reaches
// the point only if no shadow-casting surface lies between them.
glm::dvec3 shade(const Scene& scene, const std::vector<DrawItem>& draws, const std::vector<Light>& lights,
                 const Ray& ray, const Hit& hit) {
  const DrawItem& item = draws[size_t(hit.item)];
  glm::dvec3 N = hit.normal;
  if (!item.geometry->closed() && glm::dot(N, ray.origin - hit.position) < 0) N = -N;
  std::vector<Light> visible = lights;
  for (Light& light : visible) {
    if (light.shadow == ShadowTechnique::None) continue;
    glm::dvec3 toLight = lightVector(light, hit.position);
    double distance = light.position.w == 0.0f ? 1e300 : 1.0;  // toLight spans the whole way to a point light
    Ray shadowRay{hit.position + 1e-6 * N, toLight};
    for (const DrawItem& other : draws) {
      if (!other.castsShadow) continue;
      std::vector<DrawItem> one{other};
      auto blocker = intersect(one, shadowRay);
      if (blocker && blocker->t < distance) {
        light.Le = glm::vec3(0.0f);
        break;
      }
    }
  }
  return surfaceRadiance(item, scene.coneExemptMask(item.object), visible, ray, hit);
}

}  // namespace

ReferenceImage renderClosedForm(const Scene& scene, uint32_t width, uint32_t height) {
  ReferenceImage image{width, height, std::vector<int>(size_t(width) * height, -1),
                       std::vector<glm::dvec3>(size_t(width) * height, glm::dvec3(scene.clearColor))};
  std::vector<DrawItem> draws = scene.collectDraws();
  std::vector<Light> lights = scene.resolveLights();
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      Ray ray = pixelRay(scene.camera, width, height, x, y);
      std::optional<Hit> hit = intersect(draws, ray);
      if (!hit) continue;
      size_t i = size_t(y) * width + x;
      image.item[i] = hit->item;
      image.radiance[i] = shade(scene, draws, lights, ray, *hit);
    }
  }
  return image;
}

}  // namespace motorka::reference
