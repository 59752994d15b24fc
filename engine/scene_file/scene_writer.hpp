#pragma once
// Writes a SceneDescription as a scene file that reads back to the same description (what a
// value's default is, it leaves out). Numbers are printed to round-trip exactly.
#include "scene_file/scene_description.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace motorka::scenefile {

nlohmann::ordered_json toJson(const SceneDescription& scene);
std::string writeSceneText(const SceneDescription& scene);

}  // namespace motorka::scenefile
