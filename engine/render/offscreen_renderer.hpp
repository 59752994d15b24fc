#pragma once
// The engine for programs of their own (examples/hello_scene): a headless device and a Renderer in
// one object, with no Vulkan in sight. Frames are rendered offscreen and read back as images.
#include "image/image.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace motorka::render {

struct OffscreenOptions {
  // The environment comes first (MOTORKA_DEVICE, MOTORKA_VALIDATION=1), these on top.
  bool validation = false;  // Khronos validation layer on; messages are counted (validationMessages)
  std::string device;       // a device whose name contains this, e.g. "llvmpipe"; empty: the best one
  std::string pipelineCache;  // a file to keep compiled pipelines in between runs; empty: none
};

class OffscreenRenderer {
 public:
  // Throws std::runtime_error with one line when no Vulkan 1.3 device is found.
  explicit OffscreenRenderer(const OffscreenOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The camera's aspect is set to width / height, and objects with a target error are
  // tessellated for this frame's height.
  Image8 render(Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options = {});
  const FrameStats& lastFrame() const;
  // The renderer underneath, for what draws frames of its own on it (budget::BudgetRenderer).
  Renderer& renderer();
  std::string deviceName() const;
  size_t validationMessages() const;  // warnings and errors so far (0 without validation)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motorka::render
