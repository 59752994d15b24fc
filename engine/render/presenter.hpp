#pragma once
// Shows the renderer's frames in a window: the same frame as `motorka render` (drawn into the same
// offscreen target by the same code), blitted to a swapchain image and presented, with two frames
// in flight. Vulkan stays behind this interface.
#include "image/image.hpp"
#include "render/renderer.hpp"

#include <memory>
#include <string>

namespace motorka::render {

class Presenter {
 public:
  // The context must have been made with a window surface (ContextOptions::surface).
  Presenter(gpu::Context& ctx, Renderer& renderer, uint32_t width, uint32_t height, bool vsync);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // Draws and presents `scene` at the window's framebuffer size (width x height). A size of 0
  // (a minimized window) draws nothing and returns false. The swapchain is made anew when the size
  // changes or the surface reports it out of date or suboptimal. With `capture`, the frame is also
  // read back (waiting for it) and kept for capture().
  bool drawFrame(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options, bool capture);

  const Image8& capture() const { return capture_; }
  std::string describe() const;       // surface format, present mode, images
  uint32_t recreations() const { return recreations_; }  // swapchains made after the first
  void waitIdle();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Image8 capture_;
  uint32_t recreations_ = 0;
};

}  // namespace motorka::render
