#pragma once
// The scene files that motorka carries inside itself (generated from scenes/ at build time), so
// that `--scene luxo` works from any folder and is exactly scenes/luxo.json.
namespace motorka::scenefile {

extern const char* const kLuxoSceneJson;
inline constexpr const char* kLuxoSceneName = "scenes/luxo.json";

}  // namespace motorka::scenefile
