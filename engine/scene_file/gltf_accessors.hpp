#pragma once
// glTF accessors read as the specification has them: a buffer view's elements (any stride), or
// zeros where the accessor names none, then its sparse substitutions; floats, normalized integers
// (unsigned to [0, 1], signed to [-1, 1]) and plain integers as their values (KHR_mesh_quantization).
// Every byte read is first checked to lie within its buffer; any problem is one GltfError line
// naming what was being read.
#include "scene/work_budget.hpp"

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <utility>
#include <vector>

namespace tinygltf {
class Model;
}

namespace motorka::scenefile {

class GltfAccessors {
 public:
  // `meter` (if given) claims each accessor's elements before they are read.
  GltfAccessors(const tinygltf::Model& model, std::string name, WorkMeter* meter = nullptr)
      : m_(model), name_(std::move(name)), meter_(meter) {}

  // count x components values, element by element; `components` must be the accessor's (1 to 16).
  std::vector<float> values(int accessor, const std::string& what, int components) const;
  template <int C>
  std::vector<glm::vec<C, float>> vectors(int accessor, const std::string& what) const {
    const std::vector<float> v = values(accessor, what, C);
    std::vector<glm::vec<C, float>> out(v.size() / C);
    for (size_t i = 0; i < out.size(); ++i)
      for (int c = 0; c < C; ++c) out[i][c] = v[i * C + size_t(c)];
    return out;
  }
  // Scalars of an unsigned integer type (indices), exactly.
  std::vector<uint32_t> unsignedScalars(int accessor, const std::string& what) const;
  // How many components the accessor's elements have (VEC3: 3), or 0 for a bad type.
  int components(int accessor, const std::string& what) const;
  size_t count(int accessor, const std::string& what) const;

  // A buffer view's bytes, checked to lie within its buffer.
  std::pair<const unsigned char*, size_t> bufferView(int index, const std::string& what) const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  struct Span {  // `count` elements of `elementSize` bytes, `stride` apart, all within a buffer
    const unsigned char* data;
    size_t count, stride, elementSize;
  };
  Span span(int bufferView, uint64_t byteOffset, uint64_t count, size_t elementSize, bool strided, const std::string& where) const;
  // Every element as doubles (integers exact), sparse substitutions applied.
  std::vector<double> decoded(int accessor, const std::string& what, int components) const;

  const tinygltf::Model& m_;
  std::string name_;
  WorkMeter* meter_;
};

}  // namespace motorka::scenefile
