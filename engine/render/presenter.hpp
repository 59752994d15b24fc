#pragma once
// Shows the renderer's frames in a window: the same frame as `motorka render` (drawn into the same
// offscreen target by the same code), blitted to a swapchain image and presented, with two frames
// in flight. Vulkan stays behind this interface.
#include "image/image.hpp"
#include "render/renderer.hpp"

#include <memory>
#include <vector>
#include <string>

namespace motorka::render {

class Overlay;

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

  // Drawn over every frame from now on, before it is shown or captured (null: none).
  void setOverlay(Overlay* overlay) { overlay_ = overlay; }
  // FIFO (on) or MAILBOX/IMMEDIATE (off): the swapchain is made anew before the next frame.
  void setVsync(bool vsync);
  bool vsync() const;

  // Presents a picture made on the CPU (the demo's split view, an error map) at the window's size
  // (its own size; the window is expected to match), with the overlay over it. As drawFrame.
  bool drawImage(const Image8& image, bool capture);

  // drawFrame's last measured times: the GPU's (with RenderOptions::measureGpuTime; from the
  // frame that last used the same slot, so a frame or two behind; < 0 until there is one) and the
  // CPU's preparing and recording.
  double lastGpuMilliseconds() const { return gpuMs_; }
  double lastCpuMilliseconds() const { return cpuMs_; }
  // A split view's parts' GPU times (RenderOptions::split), as of the last frame whose results are in.
  const std::vector<double>& lastSplitMilliseconds() const { return splitMs_; }

  const Image8& capture() const { return capture_; }
  std::string describe() const;       // surface format, present mode, images
  uint32_t recreations() const { return recreations_; }  // swapchains made after the first
  void waitIdle();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Image8 capture_;
  Overlay* overlay_ = nullptr;
  double gpuMs_ = -1.0, cpuMs_ = 0.0;
  std::vector<double> splitMs_;
  uint32_t recreations_ = 0;
};

}  // namespace motorka::render
