#include "reference/reference_renderer.hpp"

#include "reference/point_line_raster.hpp"

#include "reference/surface_shading.hpp"
#include "reference/traced_scene.hpp"
#include "scene/shading_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace motorka::reference {
namespace {

using Clock = std::chrono::steady_clock;
constexpr uint32_t kTile = 16;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Tracer {
  const Scene& scene;
  const std::vector<DrawItem>& draws;
  const std::vector<Light>& lights;
  const TracedScene& traced;
  const bool transparency = traced.anyTransparent(), casters = traced.anyCaster();

  // The lights at `hit`, each one that an occlusion ray finds blocked with Le = 0; `blocker`, when
  // given, receives the draw that blocks the first one so found (else it is left as it is).
  std::vector<Light> unblocked(const Hit& hit, int* blocker = nullptr) const {
    std::vector<Light> visible = lights;
    for (Light& light : visible) {
      if (light.shadow == ShadowTechnique::None || !casters) continue;
      const glm::dvec3 toLight = lightVector(light, hit.position);
      if (glm::dot(toLight, toLight) == 0.0) continue;
      // toLight spans the whole way to a point light (t < 1); a directional light is at infinity.
      const double tMax = light.position.w == 0.0f ? std::numeric_limits<double>::infinity() : 1.0;
      if (const std::optional<Hit> block = traced.nearest({hit.position, toLight}, tMax, TracedScene::Filter::Casters)) {
        light.Le = glm::vec3(0.0f);
        if (blocker && *blocker < 0) *blocker = block->item;
      }
    }
    return visible;
  }

  glm::dvec3 shade(const Ray& ray, const Hit& hit, int* blocker = nullptr) const {
    const DrawItem& item = draws[size_t(hit.item)];
    return surfaceRadiance(item, scene.coneExemptMask(item.object), unblocked(hit, blocker), ray, hit);
  }

  void pixel(uint32_t width, uint32_t height, uint32_t x, uint32_t y, ReferenceImage& image) const {
    const Ray ray = pixelRay(scene.camera, width, height, x, y);
    const size_t i = size_t(y) * width + x;
    const std::optional<Hit> opaque = traced.nearest(ray, std::numeric_limits<double>::infinity(), TracedScene::Filter::Opaque);
    if (opaque) {
      image.distance[i] = glm::length(opaque->position - glm::dvec3(scene.camera.eye));
      image.item[i] = opaque->item;
      image.radiance[i] = shade(ray, *opaque, &image.shadowedBy[i]);
    }
    if (!transparency) return;
    const std::vector<Hit> panes =
        traced.transparentHits(ray, opaque ? opaque->t : std::numeric_limits<double>::infinity());
    if (panes.empty()) return;
    // Back to front, as blending composites them: each fragment and each result clamped to [0, 1].
    glm::dvec3 behind = glm::clamp(image.radiance[i], 0.0, 1.0);
    for (auto pane = panes.rbegin(); pane != panes.rend(); ++pane) {
      const double alpha = std::clamp(surfaceAlpha(draws[size_t(pane->item)], *pane), 0.0, 1.0);
      behind = glm::clamp(alpha * glm::clamp(shade(ray, *pane), 0.0, 1.0) + (1 - alpha) * behind, 0.0, 1.0);
    }
    image.radiance[i] = behind;
    image.item[i] = panes.front().item;
  }
};

}  // namespace

ReferenceImage render(const Scene& scene, uint32_t width, uint32_t height, std::atomic<uint32_t>* rowsDone,
                      ReferenceStats* stats) {
  ReferenceImage image{width, height, std::vector<int>(size_t(width) * height, -1),
                       std::vector<glm::dvec3>(size_t(width) * height, glm::dvec3(scene.clearColor)),
                       std::vector<int>(size_t(width) * height, -1),
                       std::vector<double>(size_t(width) * height, std::numeric_limits<double>::infinity())};
  const auto start = Clock::now();
  const std::vector<DrawItem> draws = scene.collectDraws();
  const std::vector<Light> lights = scene.resolveLights();
  const TracedScene traced(draws, scene.camera, height);
  const double built = secondsSince(start);
  const Tracer tracer{scene, draws, lights, traced};

  const uint32_t tilesX = (width + kTile - 1) / kTile, tilesY = (height + kTile - 1) / kTile;
  std::atomic<uint32_t> nextTile{0};
  std::atomic<uint64_t> pixelsDone{0};
  const unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), tilesX * tilesY));
  auto work = [&] {
    for (uint32_t tile; (tile = nextTile.fetch_add(1)) < tilesX * tilesY;) {
      const uint32_t x0 = tile % tilesX * kTile, y0 = tile / tilesX * kTile;
      const uint32_t x1 = std::min(width, x0 + kTile), y1 = std::min(height, y0 + kTile);
      for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = x0; x < x1; ++x) tracer.pixel(width, height, x, y, image);
      const uint64_t done = pixelsDone.fetch_add(uint64_t(x1 - x0) * (y1 - y0)) + uint64_t(x1 - x0) * (y1 - y0);
      if (rowsDone) rowsDone->store(uint32_t(done / width), std::memory_order_relaxed);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  rasterizePointsAndLines(scene, draws, image);
  if (stats) *stats = {built, secondsSince(start) - built, traced.triangles(), threads};
  return image;
}

Image8 toImage(const ReferenceImage& reference) {
  Image8 image(reference.width, reference.height);
  for (size_t i = 0; i < reference.radiance.size(); ++i) {
    for (size_t k = 0; k < 3; ++k) {
      image.rgba[i * 4 + k] = uint8_t(std::lround(std::clamp(reference.radiance[i][int(k)], 0.0, 1.0) * 255.0));
    }
    image.rgba[i * 4 + 3] = 255;
  }
  return image;
}

}  // namespace motorka::reference
