// libFuzzer target: the scene-file reader accepts a scene or refuses it with one SceneFileError,
// never crashes, hangs or reads out of bounds, whatever the bytes; and what it accepts, written
// back out, reads back to the same scene (load -> save -> load).
#include "scene_file/scene_reader.hpp"
#include "scene_file/scene_writer.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace motorka::scenefile;
  std::string text(reinterpret_cast<const char*>(data), size);
  SceneDescription scene;
  try {
    scene = readSceneText(text, "fuzz.json", {.checkFiles = false});
  } catch (const SceneFileError& e) {
    // One line, placed inside the text.
    if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
    if (e.line < 1 || e.column < 1) __builtin_trap();
    return 0;
  }
  if (scene.lights.size() > kMaxLights) __builtin_trap();
  try {
    if (!(readSceneText(writeSceneText(scene), "saved.json", {.checkFiles = false}) == scene)) __builtin_trap();
  } catch (const SceneFileError&) {
    __builtin_trap();  // what was accepted must be written so that it is accepted again
  }
  return 0;
}
