#pragma once
// Reads a scene file (docs/scenes.md) into a SceneDescription, checking every key, type and range.
// Any problem is one SceneFileError: FILE:LINE:COLUMN: JSON.PATH: what is wrong.
#include "scene_file/scene_description.hpp"
#include "scene_file/scene_file_error.hpp"

#include <string>

namespace motorka::scenefile {

// A scene file is text; one larger than this is refused (and /dev/zero read no further).
inline constexpr size_t kMaxSceneFileBytes = size_t(64) << 20;

struct ReadOptions {
  // Check that mesh and texture files exist (relative paths are taken from the scene file's folder).
  bool checkFiles = true;
};

// `file` names the text in errors; relative paths in it are taken from its folder.
SceneDescription readSceneText(const std::string& text, const std::string& file, const ReadOptions& options = {});
SceneDescription readSceneFile(const std::string& path, const ReadOptions& options = {});

// Did-you-mean: the candidate closest to `word` when it is close enough to be a typo, else "".
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace motorka::scenefile
