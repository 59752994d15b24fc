#pragma once
// The scene files that motorka carries inside itself (generated from scenes/ at build time), so
// that `--scene luxo` and `--scene gallery` work from any folder and are exactly the files.
namespace motorka::scenefile {

extern const char* const kLuxoSceneJson;
inline constexpr const char* kLuxoSceneName = "scenes/luxo.json";
extern const char* const kGallerySceneJson;
inline constexpr const char* kGallerySceneName = "scenes/gallery.json";

}  // namespace motorka::scenefile
