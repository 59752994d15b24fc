#pragma once
// A glTF mesh compressed with EXT_meshopt_compression, for the tests: each attribute's and the
// indices' bytes encoded by meshoptimizer (ATTRIBUTES and TRIANGLES modes) into buffer 0, their
// buffer views pointing into a fallback buffer 1 that has no bytes (as gltfpack writes them).
#include "support/gltf_builder.hpp"

#include <meshoptimizer.h>

namespace motorka::test {

struct MeshoptFile {
  GltfBuilder builder;
  nlohmann::json primitive;
  size_t fallbackBytes = 0;
  // The .gltf text: buffer 0 embedded, buffer 1 the fallback.
  std::string embedded() const {
    nlohmann::json j = nlohmann::json::parse(builder.embedded());
    j["buffers"].push_back({{"byteLength", fallbackBytes}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    return j.dump(1);
  }
};

inline MeshoptFile meshoptCube(const CubeArrays& c) {
  MeshoptFile f;
  GltfBuilder& b = f.builder;
  auto view = [&](const void* data, size_t count, size_t stride, const char* mode) {
    std::vector<unsigned char> packed;
    if (std::string(mode) == "ATTRIBUTES") {
      packed.resize(meshopt_encodeVertexBufferBound(count, stride));
      packed.resize(meshopt_encodeVertexBuffer(packed.data(), packed.size(), data, count, stride));
    } else {
      packed.resize(meshopt_encodeIndexBufferBound(count, c.p.size()));
      packed.resize(meshopt_encodeIndexBuffer(packed.data(), packed.size(), static_cast<const unsigned int*>(data), count));
    }
    const size_t offset = b.append(packed.data(), packed.size());
    const size_t at = f.fallbackBytes;
    f.fallbackBytes += count * stride;
    return b.add("bufferViews", {{"buffer", 1}, {"byteOffset", at}, {"byteLength", count * stride},
                                 {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", packed.size()},
                                                                              {"byteStride", stride}, {"count", count}, {"mode", mode}}}}}});
  };
  auto accessor = [&](int v, int type, const char* shape, size_t count) {
    return b.add("accessors", {{"bufferView", v}, {"componentType", type}, {"type", shape}, {"count", count}});
  };
  const size_t n = c.p.size();
  f.primitive = {{"attributes", {{"POSITION", accessor(view(c.p.data(), n, 12, "ATTRIBUTES"), 5126, "VEC3", n)},
                                 {"NORMAL", accessor(view(c.n.data(), n, 12, "ATTRIBUTES"), 5126, "VEC3", n)},
                                 {"TEXCOORD_0", accessor(view(c.uv.data(), n, 8, "ATTRIBUTES"), 5126, "VEC2", n)}}},
                 {"indices", accessor(view(c.idx.data(), c.idx.size(), 4, "TRIANGLES"), 5125, "SCALAR", c.idx.size())}};
  b.json["extensionsUsed"].push_back("EXT_meshopt_compression");
  b.json["extensionsRequired"].push_back("EXT_meshopt_compression");
  return f;
}

}  // namespace motorka::test
