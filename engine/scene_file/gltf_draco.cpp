#include "scene_file/gltf_draco.hpp"

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace motorka::scenefile {

// A decoded mesh may claim this many points and faces at most (a bound on what a file makes us
// allocate; the glTF accessors' own bound is their buffer).
constexpr size_t kMaxDracoElements = size_t(1) << 26;

DracoMesh decodeDracoMesh(const unsigned char* data, size_t size, const std::map<std::string, int>& ids) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) throw std::runtime_error("the Draco data does not decode: " + decoded.status().error_msg_string());
  const draco::Mesh& mesh = *decoded.value();
  DracoMesh out;
  out.points = mesh.num_points();
  if (out.points == 0 || mesh.num_faces() == 0) throw std::runtime_error("the Draco mesh has no points or no faces");
  if (out.points > kMaxDracoElements || mesh.num_faces() > kMaxDracoElements) throw std::runtime_error("the Draco mesh is too large");
  out.indices.reserve(size_t(mesh.num_faces()) * 3);
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = mesh.face(f)[k].value();
      if (i >= out.points) throw std::runtime_error("a Draco face names point " + std::to_string(i) + " of " + std::to_string(out.points));
      out.indices.push_back(i);
    }
  }
  for (const auto& [name, id] : ids) {
    const draco::PointAttribute* a = id >= 0 ? mesh.GetAttributeByUniqueId(uint32_t(id)) : nullptr;
    if (!a) throw std::runtime_error(name + ": Draco attribute " + std::to_string(id) + " does not exist");
    // glTF's component types only: draco reads its other types (a bool of any byte, 64 bits) as
    // they are declared, which a hostile file makes undefined.
    switch (a->data_type()) {
      case draco::DT_INT8: case draco::DT_UINT8: case draco::DT_INT16: case draco::DT_UINT16:
      case draco::DT_INT32: case draco::DT_UINT32: case draco::DT_FLOAT32: break;
      default: throw std::runtime_error(name + ": a Draco attribute of a type glTF does not have");
    }
    const int n = a->num_components();
    if (n < 1 || n > 4) throw std::runtime_error(name + ": Draco attribute with " + std::to_string(n) + " components");
    DracoAttribute& values = out.attributes[name];
    values.components = n;
    values.values.resize(out.points * size_t(n));
    for (draco::PointIndex p(0); p < uint32_t(out.points); ++p) {
      const draco::AttributeValueIndex v = a->mapped_index(p);
      if (v.value() >= a->size() || !a->ConvertValue<float>(v, int8_t(n), &values.values[size_t(p.value()) * size_t(n)])) {
        throw std::runtime_error(name + ": Draco point " + std::to_string(p.value()) + " has no value");
      }
    }
    for (float x : values.values) {
      if (!std::isfinite(x)) throw std::runtime_error(name + ": a Draco value is not finite");
    }
  }
  return out;
}

bool eraseDracoIndices(nlohmann::json& j) {
  bool erased = false;
  if (!j.is_object() || !j.contains("meshes") || !j["meshes"].is_array()) return false;
  for (auto& mesh : j["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (auto& p : mesh["primitives"]) {
      if (p.is_object() && p.contains("indices") && p.contains("extensions") && p["extensions"].is_object() &&
          p["extensions"].contains("KHR_draco_mesh_compression")) {
        p.erase("indices");
        erased = true;
      }
    }
  }
  return erased;
}

}  // namespace motorka::scenefile
