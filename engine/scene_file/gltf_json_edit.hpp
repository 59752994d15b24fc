#pragma once
// A glTF file's JSON edited before tinygltf reads it, for what tinygltf refuses although the
// specification allows it (gltf_draco.hpp, gltf_meshopt.hpp): the .gltf text, or a .glb's JSON
// chunk with the header's lengths made right and the BIN chunk as it was.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace motorka::scenefile {

// `edit` returns whether it changed anything. Bytes that do not parse, or that `edit` leaves as
// they are, come back unchanged (tinygltf then says what is wrong, if anything is).
std::string editGltfJson(const std::string& bytes, const std::function<bool(nlohmann::json&)>& edit);

}  // namespace motorka::scenefile
