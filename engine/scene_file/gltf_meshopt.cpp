#include "scene_file/gltf_meshopt.hpp"

#include "scene_file/gltf_loader.hpp"

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <meshoptimizer.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace motorka::scenefile {
namespace {

constexpr const char* kNames[] = {"EXT_meshopt_compression", "KHR_meshopt_compression"};

// A decoded view may be this much larger than its compressed bytes at most, and this large at
// most: a bound on what a file makes us allocate (the codec's best ratio on real data is far below).
constexpr uint64_t kMaxRatio = 4096, kMaxDecodedBytes = uint64_t(512) << 20;

const tinygltf::Value* extensionOf(const tinygltf::ExtensionMap& extensions) {
  for (const char* name : kNames) {
    if (auto it = extensions.find(name); it != extensions.end()) return &it->second;
  }
  return nullptr;
}

uint64_t integer(const tinygltf::Value& v, const char* key, bool required, const std::string& what) {
  const tinygltf::Value& x = v.Get(key);
  if (!x.IsInt() && !x.IsNumber()) {
    if (required) throw GltfError(what + ": " + key + " is missing");
    return 0;
  }
  const double d = x.GetNumberAsDouble();
  if (!(d >= 0) || d > 9.0e15 || d != double(uint64_t(d))) throw GltfError(what + ": " + key + " is not a count of bytes or elements");
  return uint64_t(d);
}

std::string text(const tinygltf::Value& v, const char* key, const char* fallback) {
  const tinygltf::Value& x = v.Get(key);
  return x.IsString() ? x.Get<std::string>() : fallback;
}

// The filters, as meshoptimizer's decoders apply them in place.
void unfilter(const std::string& filter, std::vector<unsigned char>& data, size_t count, size_t stride, const std::string& what) {
  if (filter == "NONE") return;
  if (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) return meshopt_decodeFilterOct(data.data(), count, stride);
  if (filter == "QUATERNION" && stride == 8) return meshopt_decodeFilterQuat(data.data(), count, stride);
  if (filter == "EXPONENTIAL" && stride % 4 == 0) return meshopt_decodeFilterExp(data.data(), count, stride);
  throw GltfError(what + ": filter " + filter + " with byteStride " + std::to_string(stride) + " is not in the extension");
}

std::vector<unsigned char> decode(const tinygltf::Model& m, const tinygltf::Value& ext, const std::string& what, WorkMeter* meter) {
  const uint64_t buffer = integer(ext, "buffer", true, what), offset = integer(ext, "byteOffset", false, what);
  const uint64_t length = integer(ext, "byteLength", true, what), stride = integer(ext, "byteStride", true, what);
  const uint64_t count = integer(ext, "count", true, what);
  const std::string mode = text(ext, "mode", "ATTRIBUTES"), filter = text(ext, "filter", "NONE");
  if (buffer >= m.buffers.size()) throw GltfError(what + ": buffer " + std::to_string(buffer) + " does not exist");
  const std::vector<unsigned char>& source = m.buffers[size_t(buffer)].data;
  if (offset > source.size() || length > source.size() - offset) throw GltfError(what + ": its compressed bytes reach past buffer " + std::to_string(buffer));
  if (stride == 0 || count == 0) throw GltfError(what + ": no elements");
  if (count > kMaxDecodedBytes / stride || count * stride > kMaxRatio * length + 4096) {
    throw GltfError(what + ": " + std::to_string(count) + " elements are more than its compressed bytes can hold");
  }
  if (meter) {
    try {
      meter->claimBytes(count * stride, what);
    } catch (const BudgetError& e) {
      throw GltfError(e.what());
    }
  }
  std::vector<unsigned char> out(size_t(count * stride));
  const unsigned char* bytes = source.data() + offset;
  int result = -1;
  if (mode == "ATTRIBUTES") {
    if (stride % 4 != 0 || stride > 256) throw GltfError(what + ": ATTRIBUTES need a byteStride of 4 to 256 in steps of 4");
    result = meshopt_decodeVertexBuffer(out.data(), size_t(count), size_t(stride), bytes, size_t(length));
    if (result == 0) unfilter(filter, out, size_t(count), size_t(stride), what);
  } else if (mode == "TRIANGLES" || mode == "INDICES") {
    if (stride != 2 && stride != 4) throw GltfError(what + ": indices need a byteStride of 2 or 4");
    if (filter != "NONE") throw GltfError(what + ": indices take no filter");
    if (mode == "TRIANGLES") {
      if (count % 3 != 0) throw GltfError(what + ": TRIANGLES need a count that is a multiple of 3");
      result = meshopt_decodeIndexBuffer(out.data(), size_t(count), size_t(stride), bytes, size_t(length));
    } else {
      result = meshopt_decodeIndexSequence(out.data(), size_t(count), size_t(stride), bytes, size_t(length));
    }
  } else {
    throw GltfError(what + ": unknown mode '" + mode + "'");
  }
  if (result != 0) throw GltfError(what + ": the compressed bytes do not decode (meshoptimizer says " + std::to_string(result) + ")");
  return out;
}

}  // namespace

bool stubMeshoptFallbacks(nlohmann::json& j) {
  if (!j.is_object() || !j.contains("buffers") || !j["buffers"].is_array()) return false;
  bool stubbed = false;
  for (auto& b : j["buffers"]) {
    if (!b.is_object() || !b.contains("extensions") || !b["extensions"].is_object()) continue;
    for (const char* name : kNames) {
      const auto& e = b["extensions"];
      // "fallback" is a boolean; any other value (a string, a number) is not a fallback buffer.
      if (e.contains(name) && e[name].is_object() && e[name].contains("fallback") && e[name]["fallback"] == true) {
        b["uri"] = "data:application/octet-stream;base64,AAAAAA==";
        b["byteLength"] = 4;
        stubbed = true;
      }
    }
  }
  return stubbed;
}

void decodeMeshoptViews(tinygltf::Model& m, const std::string& name, WorkMeter* meter) {
  const size_t views = m.bufferViews.size();
  for (size_t i = 0; i < views; ++i) {
    const tinygltf::Value* ext = extensionOf(m.bufferViews[i].extensions);
    if (!ext) continue;
    const std::string what = name + ": buffer view " + std::to_string(i) + " (meshopt)";
    if (!ext->IsObject()) throw GltfError(what + ": the extension is not an object");
    std::vector<unsigned char> decoded = decode(m, *ext, what, meter);
    tinygltf::Buffer buffer;
    buffer.data = std::move(decoded);
    m.buffers.push_back(std::move(buffer));
    tinygltf::BufferView& view = m.bufferViews[i];
    view.buffer = int(m.buffers.size() - 1);
    view.byteOffset = 0;
    view.byteLength = m.buffers.back().data.size();
    view.byteStride = size_t(integer(*ext, "byteStride", true, what));
    if (view.byteStride == 2 || view.byteStride == 4) {
      // Index views carry no stride in the core specification.
      const std::string mode = text(*ext, "mode", "ATTRIBUTES");
      if (mode != "ATTRIBUTES") view.byteStride = 0;
    }
  }
}

}  // namespace motorka::scenefile
