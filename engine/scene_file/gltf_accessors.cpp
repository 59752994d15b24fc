#include "scene_file/gltf_accessors.hpp"

#include "scene_file/gltf_loader.hpp"

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace motorka::scenefile {
namespace {

// An accessor without a buffer view is all zeros (before its sparse values): its count is not
// bounded by any buffer, so it is bounded here.
constexpr uint64_t kMaxUnbackedElements = uint64_t(1) << 24;

size_t componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

template <typename T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// One component; normalized integers as the specification maps them (signed: max(c / MAX, -1)).
double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return double(load<float>(p));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double c = load<int8_t>(p);
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? load<uint16_t>(p) / 65535.0 : load<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double c = load<int16_t>(p);
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return normalized ? load<uint32_t>(p) / 4294967295.0 : load<uint32_t>(p);
    default: return normalized ? std::max(load<int32_t>(p) / 2147483647.0, -1.0) : load<int32_t>(p);
  }
}

}  // namespace

void GltfAccessors::fail(const std::string& message) const { throw GltfError(name_ + ": " + message); }

int GltfAccessors::components(int index, const std::string& what) const {
  if (index < 0 || size_t(index) >= m_.accessors.size()) fail(what + ": accessor " + std::to_string(index) + " does not exist");
  return std::max(0, tinygltf::GetNumComponentsInType(uint32_t(m_.accessors[size_t(index)].type)));
}

size_t GltfAccessors::count(int index, const std::string& what) const {
  components(index, what);
  return m_.accessors[size_t(index)].count;
}

GltfAccessors::Span GltfAccessors::span(int bufferView, uint64_t byteOffset, uint64_t count, size_t element, bool strided,
                                        const std::string& where) const {
  if (bufferView < 0 || size_t(bufferView) >= m_.bufferViews.size()) fail(where + ": buffer view " + std::to_string(bufferView) + " does not exist");
  const tinygltf::BufferView& bv = m_.bufferViews[size_t(bufferView)];
  if (bv.buffer < 0 || size_t(bv.buffer) >= m_.buffers.size()) fail(where + ": its buffer view names no buffer");
  const std::vector<unsigned char>& buffer = m_.buffers[size_t(bv.buffer)].data;
  const uint64_t stride = strided && bv.byteStride != 0 ? bv.byteStride : element;
  if (stride < element) fail(where + ": byteStride " + std::to_string(stride) + " is smaller than an element");
  if (count == 0) fail(where + ": no elements");
  // All in 64 bits; each term is bounded by a size_t read from the file, so nothing wraps.
  const uint64_t viewEnd = uint64_t(bv.byteOffset) + uint64_t(bv.byteLength);
  const uint64_t first = uint64_t(bv.byteOffset) + byteOffset;
  if (bv.byteOffset > buffer.size() || bv.byteLength > buffer.size() || viewEnd > buffer.size()) {
    fail(where + ": its buffer view reaches past the buffer's " + std::to_string(buffer.size()) + " bytes");
  }
  if (byteOffset > viewEnd || count > (viewEnd - std::min(first, viewEnd)) / stride + 1 ||
      first + stride * (count - 1) + element > viewEnd) {
    fail(where + ": " + std::to_string(count) + " elements reach past its buffer view");
  }
  return {buffer.data() + first, size_t(count), size_t(stride), element};
}

std::pair<const unsigned char*, size_t> GltfAccessors::bufferView(int index, const std::string& what) const {
  if (index < 0 || size_t(index) >= m_.bufferViews.size()) fail(what + ": buffer view " + std::to_string(index) + " does not exist");
  const size_t length = m_.bufferViews[size_t(index)].byteLength;
  const Span s = span(index, 0, 1, std::max<size_t>(length, 1), false, what);
  return {s.data, length};
}

std::vector<double> GltfAccessors::decoded(int index, const std::string& what, int expected) const {
  const int n = components(index, what);
  const tinygltf::Accessor& a = m_.accessors[size_t(index)];
  const std::string where = what + " (accessor " + std::to_string(index) + ")";
  const size_t size = componentSize(a.componentType);
  if (size == 0 || n <= 0) fail(where + ": unknown component type or element type");
  if (n != expected) fail(where + ": expected " + std::to_string(expected) + " components, the accessor has " + std::to_string(n));
  if (a.count == 0) fail(where + ": no elements");
  const size_t element = size * size_t(n);
  if (meter_) {
    try {
      // Read as doubles, kept as floats.
      meter_->claimBytes(uint64_t(a.count) * uint64_t(n) * (sizeof(double) + sizeof(float)), where + " (" + std::to_string(a.count) + " elements)");
    } catch (const BudgetError& e) {
      fail(e.what());
    }
  }
  std::vector<double> out;
  if (a.bufferView >= 0) {
    const Span s = span(a.bufferView, a.byteOffset, a.count, element, true, where);
    out.resize(s.count * size_t(n));
    for (size_t i = 0; i < s.count; ++i)
      for (int c = 0; c < n; ++c) out[i * size_t(n) + size_t(c)] = component(s.data + i * s.stride + size * size_t(c), a.componentType, a.normalized);
  } else {
    if (a.count > kMaxUnbackedElements) fail(where + ": " + std::to_string(a.count) + " elements without a buffer view");
    out.assign(a.count * size_t(n), 0.0);
  }
  if (a.sparse.isSparse) {
    const auto& sp = a.sparse;
    if (sp.count <= 0 || size_t(sp.count) > a.count) fail(where + ": sparse count " + std::to_string(sp.count) + " is not within 1 .. count");
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) fail(where + ": a sparse byteOffset is negative");
    const int indexType = sp.indices.componentType;
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      fail(where + ": sparse indices must be unsigned bytes, shorts or ints");
    }
    const Span indices = span(sp.indices.bufferView, uint64_t(sp.indices.byteOffset), uint64_t(sp.count), componentSize(indexType), false, where + " sparse indices");
    const Span values = span(sp.values.bufferView, uint64_t(sp.values.byteOffset), uint64_t(sp.count), element, false, where + " sparse values");
    double previous = -1.0;
    for (size_t k = 0; k < indices.count; ++k) {
      const double i = component(indices.data + k * indices.stride, indexType, false);
      if (i <= previous || i >= double(a.count)) fail(where + ": sparse index " + std::to_string(uint64_t(i)) + " is out of order or past the count");
      previous = i;
      for (int c = 0; c < n; ++c) {
        out[size_t(i) * size_t(n) + size_t(c)] = component(values.data + k * values.stride + size * size_t(c), a.componentType, a.normalized);
      }
    }
  }
  return out;
}

std::vector<float> GltfAccessors::values(int index, const std::string& what, int expected) const {
  const std::vector<double> d = decoded(index, what, expected);
  std::vector<float> out(d.size());
  for (size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i])) fail(what + ": element " + std::to_string(i / size_t(expected)) + " is not finite");
    out[i] = float(d[i]);
  }
  return out;
}

std::vector<uint32_t> GltfAccessors::unsignedScalars(int index, const std::string& what) const {
  components(index, what);
  const int type = m_.accessors[size_t(index)].componentType;
  if ((type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) || m_.accessors[size_t(index)].normalized) {
    fail(what + ": must be unsigned bytes, shorts or ints");
  }
  const std::vector<double> d = decoded(index, what, 1);
  std::vector<uint32_t> out(d.size());
  for (size_t i = 0; i < d.size(); ++i) out[i] = uint32_t(d[i]);
  return out;
}

}  // namespace motorka::scenefile
