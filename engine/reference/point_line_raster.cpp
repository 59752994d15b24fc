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
        if (!(p.w > nearPlane)) continue;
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
      if (!(length2 > 0)) continue;
      const glm::dvec2 lo = glm::floor(glm::min(a.window, b.window) - 1.0), hi = glm::ceil(glm::max(a.window, b.window) + 1.0);
      for (long y = long(std::max(lo.y, 0.0)); y <= long(std::min(hi.y, double(image.height) - 1)); ++y)
        for (long x = long(std::max(lo.x, 0.0)); x <= long(std::min(hi.x, double(image.width) - 1)); ++x) {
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
