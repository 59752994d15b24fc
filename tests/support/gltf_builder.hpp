#pragma once
// Writes small glTF 2.0 files for the tests: one binary buffer that accessors are appended to,
// and the JSON around it, as a .gltf with the buffer embedded (data URI) or beside it, or a .glb.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace motorka::test {

class GltfBuilder {
 public:
  nlohmann::json json = {{"asset", {{"version", "2.0"}}}};

  // Appends raw bytes to the buffer (4-byte aligned) and returns their offset.
  size_t append(const void* data, size_t bytes) {
    while (bin_.size() % 4) bin_.push_back(0);
    const size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    return offset;
  }
  // Appends `count` elements of `type` ("VEC3", "SCALAR", ...) and returns the accessor's index.
  int accessor(const void* data, size_t bytes, int componentType, const char* type, size_t count) {
    const size_t offset = append(data, bytes);
    json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    json["accessors"].push_back({{"bufferView", json["bufferViews"].size() - 1}, {"componentType", componentType},
                                 {"type", type}, {"count", count}});
    return int(json["accessors"].size() - 1);
  }
  int vec3s(const std::vector<glm::vec3>& v) { return accessor(v.data(), v.size() * 12, 5126, "VEC3", v.size()); }
  int vec2s(const std::vector<glm::vec2>& v) { return accessor(v.data(), v.size() * 8, 5126, "VEC2", v.size()); }
  int indices(const std::vector<uint32_t>& v) { return accessor(v.data(), v.size() * 4, 5125, "SCALAR", v.size()); }
  int vec4s(const std::vector<glm::vec4>& v) { return accessor(v.data(), v.size() * 16, 5126, "VEC4", v.size()); }
  int indices16(const std::vector<uint16_t>& v) { return accessor(v.data(), v.size() * 2, 5123, "SCALAR", v.size()); }

  int add(const char* list, nlohmann::json item) {
    json[list].push_back(std::move(item));
    return int(json[list].size() - 1);
  }
  void scene(std::vector<int> roots) { json["scenes"] = {{{"nodes", roots}}}; json["scene"] = 0; }

  // The .gltf text with the buffer as a data URI.
  std::string embedded() const {
    nlohmann::json j = withBuffer("data:application/octet-stream;base64," + base64(bin_));
    return j.dump(1);
  }
  // The .gltf text naming `binName` (written with writeBin) as its buffer.
  std::string external(const std::string& binName) const { return withBuffer(binName).dump(1); }
  void writeBin(const std::string& path) const { std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bin_.data()), std::streamsize(bin_.size())); }
  // The .glb bytes: header, JSON chunk, BIN chunk.
  std::string glb() const {
    nlohmann::json j = json;
    j["buffers"] = {{{"byteLength", bin_.size()}}};
    std::string text = j.dump();
    while (text.size() % 4) text += ' ';
    std::vector<uint8_t> bin = bin_;
    while (bin.size() % 4) bin.push_back(0);
    std::string out;
    auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    out += "glTF";
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534Au);  // JSON
    out += text;
    u32(uint32_t(bin.size()));
    u32(0x004E4942u);  // BIN
    out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
    return out;
  }
  static std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
      uint32_t v = uint32_t(bytes[i]) << 16;
      if (i + 1 < bytes.size()) v |= uint32_t(bytes[i + 1]) << 8;
      if (i + 2 < bytes.size()) v |= bytes[i + 2];
      out += digits[(v >> 18) & 63];
      out += digits[(v >> 12) & 63];
      out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
      out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
  }

 private:
  nlohmann::json withBuffer(const std::string& uri) const {
    nlohmann::json j = json;
    j["buffers"] = {{{"byteLength", bin_.size()}, {"uri", uri}}};
    return j;
  }
  std::vector<uint8_t> bin_;
};

// A unit cube ([-1, 1]^3): 24 vertices with normals and texture coordinates, 36 indices, outward
// (counter-clockwise) faces.
struct CubeArrays {
  std::vector<glm::vec3> p, n;
  std::vector<glm::vec2> uv;
  std::vector<uint32_t> idx;
};
inline CubeArrays cubeArrays() {
  CubeArrays c;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      glm::vec3 normal(0.0f);
      normal[axis] = float(sign);
      glm::vec3 u(0.0f), v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);  // keeps cross(u, v) = normal
      const uint32_t base = uint32_t(c.p.size());
      for (auto [a, d] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        c.p.push_back(normal + float(a) * u + float(d) * v);
        c.n.push_back(normal);
        c.uv.push_back({0.5f * float(a + 1), 0.5f * float(d + 1)});
      }
      c.idx.insert(c.idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return c;
}

// The cube as a glTF mesh primitive. Returns the primitive's JSON.
inline nlohmann::json cubePrimitive(GltfBuilder& b, bool normals = true, bool texcoords = true) {
  const CubeArrays c = cubeArrays();
  nlohmann::json attributes = {{"POSITION", b.vec3s(c.p)}};
  if (normals) attributes["NORMAL"] = b.vec3s(c.n);
  if (texcoords) attributes["TEXCOORD_0"] = b.vec2s(c.uv);
  return {{"attributes", attributes}, {"indices", b.indices(c.idx)}};
}

// A square facing +z from (x0, y0) to (x1, y1) at depth z, its corners in the order lower left,
// lower right, upper right, upper left (two counter-clockwise triangles), with normals and the
// texture coordinates (0, 1), (1, 1), (1, 0), (0, 0) (v down the image, as glTF's run).
inline nlohmann::json quadPrimitive(GltfBuilder& b, float x0, float y0, float x1, float y1, float z = 0.0f) {
  const std::vector<glm::vec3> p{{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  const std::vector<glm::vec3> n(4, glm::vec3(0, 0, 1));
  const std::vector<glm::vec2> uv{{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  return {{"attributes", {{"POSITION", b.vec3s(p)}, {"NORMAL", b.vec3s(n)}, {"TEXCOORD_0", b.vec2s(uv)}}},
          {"indices", b.indices({0, 1, 2, 0, 2, 3})}};
}

}  // namespace motorka::test
