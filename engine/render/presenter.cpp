#include "render/presenter.hpp"

#include "gpu/barriers.hpp"
#include "gpu/error.hpp"
#include "gpu/swapchain.hpp"
#include "render/renderer_impl.hpp"

#include <array>

namespace motorka::render {

struct Presenter::Impl {
  gpu::Context& ctx;
  Renderer::Impl& renderer;
  std::optional<gpu::Swapchain> swapchain;
  bool stale = false;  // suboptimal or resized: make the swapchain anew before the next frame

  struct FrameSync {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    gpu::UniqueFence done;
    gpu::UniqueSemaphore acquired;
  };
  gpu::UniqueCommandPool pool;
  std::array<FrameSync, kFramesInFlight> frames;
  uint32_t next = 0;

  Impl(gpu::Context& context, Renderer::Impl& r, VkExtent2D extent, bool vsync) : ctx(context), renderer(r) {
    swapchain.emplace(ctx, extent, vsync);
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = ctx.queueFamily();
    VkCommandPool handle;
    MOTORKA_VK(vkCreateCommandPool(ctx.device(), &poolInfo, nullptr, &handle));
    pool = gpu::UniqueCommandPool(ctx.device(), handle);
    for (FrameSync& f : frames) {
      VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      alloc.commandPool = pool.get();
      alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      alloc.commandBufferCount = 1;
      MOTORKA_VK(vkAllocateCommandBuffers(ctx.device(), &alloc, &f.cmd));
      VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
      VkFence fence;
      MOTORKA_VK(vkCreateFence(ctx.device(), &fenceInfo, nullptr, &fence));
      f.done = gpu::UniqueFence(ctx.device(), fence);
      VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      VkSemaphore sem;
      MOTORKA_VK(vkCreateSemaphore(ctx.device(), &semInfo, nullptr, &sem));
      f.acquired = gpu::UniqueSemaphore(ctx.device(), sem);
    }
  }

  ~Impl() { vkDeviceWaitIdle(ctx.device()); }

  void recreate(VkExtent2D extent) {
    vkDeviceWaitIdle(ctx.device());
    swapchain->recreate(extent);
    stale = false;
  }

  // The offscreen frame to the swapchain image: a blit converts RGBA to the surface's BGRA.
  // With `readBack` the frame was already copied out, which left it in TRANSFER_SRC.
  void recordBlit(VkCommandBuffer cmd, VkImage image, bool readBack) {
    const gpu::Image& color = renderer.target->color();
    if (!readBack) {
      gpu::transition(cmd, {color.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
    }
    // The acquire semaphore is waited at the blit stage; the layout change happens after it.
    gpu::transition(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, 0, VK_PIPELINE_STAGE_2_BLIT_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
    VkExtent2D e = color.extent;
    VkImageBlit blit{};
    blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[1] = blit.dstOffsets[1] = {int32_t(e.width), int32_t(e.height), 1};
    vkCmdBlitImage(cmd, color.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &blit, VK_FILTER_NEAREST);
    gpu::transition(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR});
  }
};

Presenter::Presenter(gpu::Context& ctx, Renderer& renderer, uint32_t width, uint32_t height, bool vsync)
    : impl_(std::make_unique<Impl>(ctx, *renderer.impl_, VkExtent2D{width, height}, vsync)) {}

Presenter::~Presenter() = default;

std::string Presenter::describe() const { return impl_->swapchain->describe(); }

void Presenter::waitIdle() { vkDeviceWaitIdle(impl_->ctx.device()); }

bool Presenter::drawFrame(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options,
                          bool capture) {
  Impl& p = *impl_;
  if (width == 0 || height == 0) return false;  // minimized: nothing to present
  VkExtent2D current = p.swapchain->extent();
  if (p.stale || current.width != width || current.height != height) {
    p.recreate({width, height});
    ++recreations_;
  }
  Impl::FrameSync& f = p.frames[p.next];
  VkFence done = f.done.get();
  MOTORKA_VK(vkWaitForFences(p.ctx.device(), 1, &done, VK_TRUE, UINT64_MAX));

  uint32_t index = 0;
  gpu::SwapStatus acquired = p.swapchain->acquire(f.acquired.get(), index);
  if (acquired == gpu::SwapStatus::OutOfDate) {
    p.stale = true;  // nothing was signalled: try again next frame with a new swapchain
    return false;
  }
  if (acquired == gpu::SwapStatus::Suboptimal) p.stale = true;

  // The frame is drawn at the swapchain's size (which the surface may have fixed).
  VkExtent2D extent = p.swapchain->extent();
  p.renderer.prepare(scene, extent.width, extent.height, options, p.next);
  MOTORKA_VK(vkResetFences(p.ctx.device(), 1, &done));
  MOTORKA_VK(vkResetCommandBuffer(f.cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  MOTORKA_VK(vkBeginCommandBuffer(f.cmd, &begin));
  p.renderer.record(f.cmd, capture);
  p.recordBlit(f.cmd, p.swapchain->image(index), capture);
  MOTORKA_VK(vkEndCommandBuffer(f.cmd));

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = f.acquired.get();
  wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = p.swapchain->presentSemaphore(index);
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = f.cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  MOTORKA_VK(vkQueueSubmit2(p.ctx.queue(), 1, &submit, done));

  gpu::SwapStatus presented = p.swapchain->present(index);
  if (presented != gpu::SwapStatus::Ok) p.stale = true;
  p.next = (p.next + 1) % kFramesInFlight;

  if (capture) {
    MOTORKA_VK(vkWaitForFences(p.ctx.device(), 1, &done, VK_TRUE, UINT64_MAX));
    p.renderer.finish();
    capture_ = p.renderer.target->read(p.ctx);
  }
  return true;
}

}  // namespace motorka::render
