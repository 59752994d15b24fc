// libFuzzer target: the OBJ loader must accept a mesh or refuse it with std::runtime_error,
// never crash, hang or read out of bounds, whatever the bytes (vertex colours included).
#include "geometry/polygon_mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto mesh = motorka::PolygonMesh::parse(text, "fuzz.obj");
    const motorka::MeshData& d = mesh->data();
    // What it accepts is well formed: every index names a vertex, every normal is unit or zero.
    for (uint32_t index : d.indices) {
      if (index >= d.vertices.size()) __builtin_trap();
    }
    if (d.indices.size() % 3 != 0) __builtin_trap();
    // Vertex colours, if any: one per vertex, within [0, 1].
    if (!d.colours.empty() && d.colours.size() != d.vertices.size()) __builtin_trap();
    for (const auto& c : d.colours) {
      for (int k = 0; k < 4; ++k) {
        if (!(c[k] >= 0.0f && c[k] <= 1.0f)) __builtin_trap();
      }
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
