#include "bench_peer.hpp"

#include "bench/statistics.hpp"
#include "bench_sweep.hpp"
#include "context_options.hpp"
#include "geometry/polygon_mesh.hpp"
#include "gpu/context.hpp"
#include "render/renderer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <stdexcept>

namespace motorka::app {
namespace {
using Clock = std::chrono::steady_clock;
}

int runPeer(const GlobalOptions& global, const BenchOptions& options) {
  Size size = parseSize(options.size);
  ShadingMode mode = parseShading(options.shading);
  if (mode == ShadingMode::Npr) throw std::invalid_argument("the peer workload is gouraud or phong");
  if (!(options.seconds > 0 && options.seconds <= 3600)) throw std::invalid_argument("--seconds must be in (0, 3600]");
  // Loaded as a closed solid: its back faces are culled, as the peers (vkmark, glmark2) cull them.
  auto mesh = PolygonMesh::load(options.mesh, /*closed=*/true);
  gpu::Context ctx(contextOptions(global));
  render::Renderer renderer(ctx);
  // The mesh framed to its bounding sphere, spinning at 36 degrees per second about y.
  Scene scene;
  scene.clearColor = {0.0f, 0.0f, 0.0f, 1.0f};
  scene.camera.setAspect(float(size.width) / float(size.height));
  scene.lights.push_back({glm::vec3(0.1f), glm::vec3(0.9f), glm::vec4(1.0f, 1.0f, 1.0f, 0.0f)});
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Vertex& v : mesh->data().vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  const float radius = std::max(glm::length(hi - lo) / 2, 1e-12f);
  auto object = std::make_unique<Object>();
  object->geometry = mesh;
  object->material = {glm::vec3(0.1f), glm::vec3(0.6f, 0.6f, 0.7f), glm::vec3(0.4f), 40.0f};
  object->shading = mode;
  object->transform.axis = {0, 1, 0};
  object->transform.scale = glm::vec3(1.0f / radius);
  Object& spun = scene.add(std::move(object));
  scene.camera.eye = {0.0, 0.0, 1.0 / std::sin(double(scene.camera.fov) / 2) * 1.05};
  scene.camera.nearPlane = 0.05f;
  scene.camera.farPlane = 10.0f;
  const glm::vec3 centre = (lo + hi) / 2.0f;
  render::RenderOptions ro;
  ro.readBack = false;
  std::vector<double> wall;
  auto start = Clock::now();
  for (int frame = 0;; ++frame) {
    double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (t > options.seconds) break;
    spun.transform.angle = float(t * 36.0 * std::numbers::pi / 180.0);
    // Rotate about the mesh's centre: R(p - centre) / radius.
    spun.transform.translation = -glm::dvec3(glm::mat3(spun.transform.matrix()) * centre);
    auto f0 = Clock::now();
    renderer.render(scene, size.width, size.height, ro);
    if (frame >= 5) wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - f0).count());
  }
  bench::Summary s = bench::summarize(wall);
  // The peers draw the same triangles with back faces culled, one frame in flight.
  std::printf("%s, %s, %ux%u, %zu triangles, %zu vertices, indexed, back faces culled: %.3f ms per frame median, "
              "%.3f ms p95 (%zu frames, %s)\n",
              options.mesh.c_str(), modeName(mode), size.width, size.height, mesh->data().triangleCount(),
              mesh->data().vertices.size(), s.median, s.p95, s.count, ctx.deviceName().c_str());
  return 0;
}

}  // namespace motorka::app
