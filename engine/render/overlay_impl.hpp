#pragma once
// The overlay's Vulkan side, for the Presenter.
#include "gpu/context.hpp"
#include "render/overlay.hpp"

#include <vulkan/vulkan.h>

namespace motorka::render {

struct Overlay::Impl {
  explicit Impl(gpu::Context& context);
  ~Impl();
  // Dear ImGui's Vulkan objects, if its backend started (also after a start that failed part way).
  void shutDownBackend();
  // Draws this frame's ImGui draw data over `view` (kColorFormat, COLOR_ATTACHMENT_OPTIMAL before
  // and after), whose image is `extent`.
  void record(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent);

  gpu::Context& ctx;
  gpu::UniqueDescriptorPool pool;
  gpu::UniqueRenderPass renderPass;
  gpu::UniqueFramebuffer framebuffer;
  VkImageView framebufferView = VK_NULL_HANDLE;
  VkExtent2D framebufferExtent{};
};

}  // namespace motorka::render
