// libFuzzer target: the glTF loader (tinygltf's parser, compiled from Debian's header and
// instrumented, and motorka's checks of every accessor) accepts a .gltf or .glb or refuses it with
// one GltfError line, never crashes, hangs or reads out of bounds, whatever the bytes (Draco data
// and animations included). What it accepts becomes a scene, posed at two times, whose every index
// names a vertex and whose vertex colours, if any, are one per vertex within [0, 1].
#include "scene_file/gltf_loader.hpp"

#include <cmath>
#include <glm/vector_relational.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace motorka;
  using namespace motorka::scenefile;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  GltfContent content;
  // A budget well inside libFuzzer's memory limit: what a file claims past it is refused, not made.
  WorkMeter meter({0, uint64_t(256) << 20});
  try {
    content = parseGltf(bytes, "fuzz.gltf", "", {.externalFiles = false, .meter = &meter});
  } catch (const GltfError& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos || what.rfind("fuzz.gltf: ", 0) != 0) __builtin_trap();
    return 0;
  }
  if (content.roots.empty() || content.lights.size() > kMaxLightsInGltf) __builtin_trap();
  Scene scene = gltfScene(std::move(content));
  scene.animate(0.0, 0.75);
  scene.animate(0.75, 1e6);
  for (const DrawItem& draw : scene.collectDraws()) {
    const MeshData mesh = draw.geometry->mesh();
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) __builtin_trap();
    if (!mesh.colours.empty() && mesh.colours.size() != mesh.vertices.size()) __builtin_trap();
    for (const glm::vec4& c : mesh.colours) {
      if (!(glm::all(glm::greaterThanEqual(c, glm::vec4(0.0f))) && glm::all(glm::lessThanEqual(c, glm::vec4(1.0f))))) __builtin_trap();
    }
    for (uint32_t index : mesh.indices) {
      if (index >= mesh.vertices.size()) __builtin_trap();
    }
    for (const Vertex& v : mesh.vertices) {
      for (int c = 0; c < 3; ++c) {
        if (!(std::abs(v.position[c]) <= float(kMaxCoordinate))) __builtin_trap();
      }
    }
  }
  scene.resolveLights();
  return 0;
}
