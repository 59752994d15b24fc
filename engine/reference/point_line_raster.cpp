#include "reference/point_line_raster.hpp"

#include "reference/surface_shading.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace motorka::reference {
namespace {

struct Projected {
  glm::dvec2 window;  // pixels, y down
  double w;           // clip w (> 0 in front of the eye)
  glm::dvec3 world;
};

// Window coordinates that name pixels (or lie just outside): others are no pixel at all, and the
// casts to a pixel index are defined only for them.
bool nearImage(const glm::dvec2& p, const ReferenceImage& image) {
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x > -2.0 && p.y > -2.0 && p.x < double(image.width) + 2.0 &&
         p.y < double(image.height) + 2.0;
}

// The pixels [lo, hi] a segment's box covers, clamped to the image (its ends may lie far outside).
std::pair<glm::dvec2, glm::dvec2> clampedBox(const glm::dvec2& a, const glm::dvec2& b, const ReferenceImage& image) {
  const glm::dvec2 top(double(image.width) - 1.0, double(image.height) - 1.0);
  return {glm::clamp(glm::floor(glm::min(a, b) - 1.0), glm::dvec2(0.0), top), glm::clamp(glm::ceil(glm::max(a, b) + 1.0), glm::dvec2(0.0), top)};
}

struct Raster {
  const Scene& scene;
  ReferenceImage& image;
  glm::dmat4 clip = scene.camera.clipFromWorld();

  Projected project(const glm::dvec3& world) const {
    const glm::dvec4 c = clip * glm::dvec4(world, 1.0);  // clipFromWorld holds T(-eye)
    return {{(c.x / c.w * 0.5 + 0.5) * image.width, (c.y / c.w * 0.5 + 0.5) * image.height}, c.w, world};
  }
  // A fragment at pixel (x, y), `world` its point: drawn where it is nearer than the surface there.
  void fragment(long x, long y, const glm::dvec3& world, const glm::dvec3& colour, int item) const {
    if (x < 0 || y < 0 || x >= long(image.width) || y >= long(image.height)) return;
    const size_t i = size_t(y) * image.width + size_t(x);
    const double distance = glm::length(world - glm::dvec3(scene.camera.eye));
    if (!(distance < image.distance[i])) return;
    image.distance[i] = distance;
    image.radiance[i] = colour;
    image.item[i] = item;
  }
};

}  // namespace

void rasterizePointsAndLines(const Scene& scene, const std::vector<DrawItem>& draws, ReferenceImage& image) {
  Raster raster{scene, image};
  const double nearPlane = double(scene.camera.nearPlane);
  for (size_t d = 0; d < draws.size(); ++d) {
    const DrawItem& item = draws[d];
    if (!item.inView) continue;
    MeshData mesh = item.geometry->mesh();
    if (!isPointsOrLines(mesh.topology)) continue;
    auto vertexAt = [&](uint32_t k) { return glm::dvec3(item.M * glm::dvec4(glm::dvec3(mesh.vertices[k].position), 1.0)); };
    auto colourAt = [&](uint32_t k) { return mesh.colours.empty() ? glm::dvec4(1.0) : glm::dvec4(mesh.colours[k]); };
    if (mesh.topology == Topology::Points) {
      for (uint32_t k : mesh.indices) {
        const Projected p = raster.project(vertexAt(k));
        if (!(p.w > nearPlane) || !nearImage(p.window, image)) continue;
        raster.fragment(long(std::floor(p.window.x)), long(std::floor(p.window.y)), p.world,
                        unlitColour(item, colourAt(k), mesh.vertices[k].texcoord), int(d));
      }
      continue;
    }
    for (size_t e = 0; e + 1 < mesh.indices.size(); e += 2) {
      const uint32_t ka = mesh.indices[e], kb = mesh.indices[e + 1];
      const Projected a = raster.project(vertexAt(ka)), b = raster.project(vertexAt(kb));
      if (!(a.w > nearPlane && b.w > nearPlane)) continue;  // a segment through the near plane: left out
      const glm::dvec2 along = b.window - a.window;
      const double length2 = glm::dot(along, along);
      if (!(length2 > 0) || !std::isfinite(length2)) continue;
      const auto [lo, hi] = clampedBox(a.window, b.window, image);
      for (long y = long(lo.y); y <= long(hi.y); ++y)
        for (long x = long(lo.x); x <= long(hi.x); ++x) {
          const glm::dvec2 c(double(x) + 0.5, double(y) + 0.5);
          const double s = glm::dot(c - a.window, along) / length2;  // along the segment, 0 to 1
          const glm::dvec2 offset = c - (a.window + s * along);
          if (s < 0.0 || s > 1.0 || glm::dot(offset, offset) >= 0.25) continue;
          // Perspective-correct: the window's s in the segment's own parameter.
          const double t = (s / b.w) / ((1.0 - s) / a.w + s / b.w);
          const glm::dvec2 uv = glm::mix(glm::dvec2(mesh.vertices[ka].texcoord), glm::dvec2(mesh.vertices[kb].texcoord), t);
          raster.fragment(x, y, glm::mix(a.world, b.world, t), unlitColour(item, glm::mix(colourAt(ka), colourAt(kb), t), glm::vec2(uv)), int(d));
        }
    }
  }
}

}  // namespace motorka::reference
