#pragma once
// Turns a Scene into a frame. Vulkan stays behind this interface: callers see scenes and images.
#include "image/image.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <memory>

namespace motorka::gpu {
class Context;
}

namespace motorka::render {

struct FrameStats {
  size_t drawCalls = 0;
  size_t triangles = 0;
  size_t pipelines = 0;  // pipelines created so far (one per key the scenes used)
};

class Renderer {
 public:
  explicit Renderer(gpu::Context& ctx);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders `scene` at width x height (the camera's aspect is taken as given) and reads it back.
  Image8 render(const Scene& scene, uint32_t width, uint32_t height);
  const FrameStats& lastFrame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motorka::render
