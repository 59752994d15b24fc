#include "scene_file/gltf_json_edit.hpp"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

namespace motorka::scenefile {
namespace {

uint32_t u32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

void putU32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

constexpr uint32_t kJsonChunk = 0x4E4F534Au;

}  // namespace

namespace {

// An edit that meets a value of another type than the specification's leaves the file as it was:
// tinygltf then names what is wrong, as for any other file.
bool applied(nlohmann::json& j, const std::function<bool(nlohmann::json&)>& edit) {
  try {
    return edit(j);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace

std::string editGltfJson(const std::string& bytes, const std::function<bool(nlohmann::json&)>& edit) {
  const bool binary = bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0;
  if (!binary) {
    nlohmann::json j = nlohmann::json::parse(bytes, nullptr, false);
    return !j.is_discarded() && applied(j, edit) ? j.dump() : bytes;
  }
  // GLB: a 12-byte header, then the JSON chunk (length, type, text), then the rest as it is.
  const uint64_t jsonLength = u32(bytes, 12);
  if (u32(bytes, 16) != kJsonChunk || 20 + jsonLength > bytes.size()) return bytes;
  nlohmann::json j = nlohmann::json::parse(bytes.substr(20, size_t(jsonLength)), nullptr, false);
  if (j.is_discarded() || !applied(j, edit)) return bytes;
  std::string text = j.dump();
  while (text.size() % 4) text += ' ';
  const std::string rest = bytes.substr(size_t(20 + jsonLength));
  std::string out = bytes.substr(0, 8);
  putU32(out, uint32_t(12 + 8 + text.size() + rest.size()));
  putU32(out, uint32_t(text.size()));
  putU32(out, kJsonChunk);
  return out + text + rest;
}

}  // namespace motorka::scenefile
