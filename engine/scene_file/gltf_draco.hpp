#pragma once
// KHR_draco_mesh_compression: a primitive's compressed buffer view decoded by Debian's libdraco
// into its attributes (as floats, normalized integers mapped as glTF maps them) and triangles,
// each attribute named by the extension's glTF attribute name.
#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace motorka::scenefile {

struct DracoAttribute {
  int components = 0;
  std::vector<float> values;  // points x components
};

struct DracoMesh {
  size_t points = 0;
  std::map<std::string, DracoAttribute> attributes;
  std::vector<uint32_t> indices;  // three per face, each below `points`
};

// `ids`: glTF attribute name -> Draco unique attribute id. Throws std::runtime_error with one line
// (without the file's name) when the bytes do not decode or an id names no attribute.
DracoMesh decodeDracoMesh(const unsigned char* data, size_t size, const std::map<std::string, int>& ids);

// Each Draco-compressed primitive's `indices` erased from the file's JSON (true if any was): their
// accessors have no buffer view (the Draco data holds the triangles), which tinygltf refuses
// unless it decodes Draco itself (see gltf_json_edit.hpp).
bool eraseDracoIndices(nlohmann::json& gltf);

}  // namespace motorka::scenefile
