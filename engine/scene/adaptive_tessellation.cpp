#include "scene/adaptive_tessellation.hpp"

#include "geometry/surfaces.hpp"
#include "scene/work_budget.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace motorka {

using std::numbers::pi;

int chordTessellation(double radiusPixels, double maxPixels) {
  if (!(radiusPixels > 0) || maxPixels >= radiusPixels) return kMinAdaptiveN;
  double n = pi / std::acos(1.0 - maxPixels / radiusPixels);
  return std::clamp(int(std::ceil(n - 1e-9)), kMinAdaptiveN, kMaxAdaptiveN);
}

int highlightTessellation(double shininess, double maxLoss) {
  if (maxLoss >= 1.0) return kMinAdaptiveN;
  double n = pi / std::acos(std::pow(1.0 - maxLoss, 1.0 / shininess));
  return std::clamp(int(std::ceil(n - 1e-9)), kMinAdaptiveN, kMaxAdaptiveN);
}

std::shared_ptr<const Geometry> retessellate(const Geometry& g, int n, int reference) {
  if (auto* s = dynamic_cast<const SurfaceGeometry*>(&g)) {
    auto scaled = [&](int k) { return std::max(1, int(std::lround(double(k) * n / reference))); };
    return std::make_shared<SurfaceGeometry>(s->surfacePtr(), scaled(s->n()), scaled(s->m()), s->closed());
  }
  if (auto* c = dynamic_cast<const CompositeGeometry*>(&g)) {
    std::vector<CompositeGeometry::Part> parts = c->parts();
    for (auto& part : parts) {
      part.N = std::max(1, int(std::lround(double(part.N) * n / reference)));
      part.M = std::max(1, int(std::lround(double(part.M) * n / reference)));
    }
    return std::make_shared<CompositeGeometry>(parts, c->closed());
  }
  return nullptr;  // meshes keep their triangles
}

// The tessellation a geometry was built with (the larger of its N and M, or of its parts').
int currentTessellation(const Geometry& g) {
  if (auto* s = dynamic_cast<const SurfaceGeometry*>(&g)) return std::max(s->n(), s->m());
  if (auto* c = dynamic_cast<const CompositeGeometry*>(&g)) {
    int n = 1;
    for (const auto& part : c->parts()) n = std::max({n, part.N, part.M});
    return n;
  }
  return 0;
}

bool isFlat(const Geometry& g) {
  const auto* surface = dynamic_cast<const SurfaceGeometry*>(&g);
  return surface && (dynamic_cast<const Plane*>(&surface->surface()) || dynamic_cast<const Disc*>(&surface->surface()));
}

double boundingRadius(const Geometry& g) {
  double r = 0;
  std::shared_ptr<const Geometry> coarse = retessellate(g, 8, std::max(1, currentTessellation(g)));
  for (const Vertex& v : (coarse ? coarse->mesh() : g.mesh()).vertices) r = std::max(r, double(glm::length(v.position)));
  return r;
}

namespace {


double radiusOnScreen(const Scene& scene, const DrawItem& d, double objectRadius, double focalPixels) {
  glm::dvec3 centre(d.M[3]);
  double scale = std::max({glm::length(glm::dvec3(d.M[0])), glm::length(glm::dvec3(d.M[1])), glm::length(glm::dvec3(d.M[2]))});
  double radius = objectRadius * scale;
  double distance = std::max(glm::length(centre - scene.camera.eye) - radius, double(scene.camera.nearPlane));
  return radius / distance * focalPixels;
}

// The N that keeps draw `d`'s chord error (and, for Gouraud, its highlight loss) under `target`.
AdaptiveChoice chooseTessellation(const Scene& scene, const DrawItem& d, double focalPixels, double target) {
  const double radiusPixels = radiusOnScreen(scene, d, boundingRadius(*d.geometry), focalPixels);
  // A flat surface has no chord error; only per-vertex lighting asks it for vertices.
  const bool flat = isFlat(*d.geometry);
  int n = flat ? kMinAdaptiveN : chordTessellation(radiusPixels, target);
  if (d.shading == ShadingMode::Gouraud) n = std::max(n, highlightTessellation(d.material.shininess, target));
  return {d.name, radiusPixels, n};
}

double focalPixels(const Scene& scene, uint32_t height) {
  return double(height) / 2.0 / std::tan(double(scene.camera.fov) / 2.0);
}

// The triangles a draw makes at the N chosen for it, against the process's budget: a target error
// chooses N per frame (up to kMaxAdaptiveN), past what the file's n and m claimed when it loaded.
void claimDrawn(WorkMeter& meter, const DrawItem& d, const Geometry& drawn) {
  meter.claimTriangles(drawn.size().triangles, "'" + d.name + "' at the tessellation its target error asks");
}

}  // namespace

double projectedRadiusPixels(const Scene& scene, const DrawItem& d, double objectRadius, uint32_t height) {
  return radiusOnScreen(scene, d, objectRadius, focalPixels(scene, height));
}

std::vector<AdaptiveChoice> tessellateForError(Scene& scene, uint32_t width, uint32_t height, double target) {
  std::vector<AdaptiveChoice> choices;
  (void)width;
  WorkMeter meter(processWorkBudget());
  for (const DrawItem& d : scene.collectDraws()) {
    auto* object = const_cast<Object*>(d.object);  // the scene is ours to change; draws only point into it
    int reference = currentTessellation(*d.geometry);
    if (reference == 0) {
      claimDrawn(meter, d, *d.geometry);
      continue;
    }
    AdaptiveChoice choice = chooseTessellation(scene, d, focalPixels(scene, height), target);
    object->geometry = retessellate(*d.geometry, choice.n, reference);
    claimDrawn(meter, d, *object->geometry);
    choices.push_back(choice);
  }
  return choices;
}

std::vector<AdaptiveChoice> applyTargetErrors(Scene& scene, uint32_t height) {
  std::vector<AdaptiveChoice> choices;
  bool any = false;  // most scenes have no target: they pay one walk, not a draw list
  for (auto& object : scene.objects) object->forEach([&any](Object& o) { any = any || o.targetError.has_value(); });
  if (!any) return choices;
  WorkMeter meter(processWorkBudget());
  for (const DrawItem& d : scene.collectDraws()) {
    auto* object = const_cast<Object*>(d.object);
    int reference = currentTessellation(*d.geometry);
    if (!object->targetError || reference == 0) {
      claimDrawn(meter, d, *d.geometry);
      continue;
    }
    AdaptiveChoice choice = chooseTessellation(scene, d, focalPixels(scene, height), *object->targetError);
    // The mesh is rebuilt (and uploaded again) only when its N changes.
    auto retessellated = retessellate(*d.geometry, choice.n, reference);
    claimDrawn(meter, d, *retessellated);
    if (currentTessellation(*retessellated) != reference) object->geometry = retessellated;
    choices.push_back(choice);
  }
  return choices;
}

}  // namespace motorka
