#pragma once
// Dear ImGui's draw lists over a finished frame (the demo's overlay): the ImGui Vulkan backend
// (Debian's libimgui-dev, built from the sources it ships) with a render pass of its own that loads
// the frame and draws on top, before the frame is shown or captured. The caller owns the ImGui
// context and its platform backend (GLFW) and builds the frame's UI; a Presenter given this
// overlay draws ImGui::GetDrawData() of the frame. Vulkan stays behind this interface.
#include <memory>

namespace motorka::gpu {
class Context;
}

namespace motorka::render {

class Overlay {
 public:
  // Needs a current ImGui context; uploads the font atlas.
  explicit Overlay(gpu::Context& ctx);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  void newFrame();  // the renderer backend's part of ImGui's new frame

  struct Impl;

 private:
  friend class Presenter;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motorka::render
