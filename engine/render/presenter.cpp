#include "render/presenter.hpp"

#include "gpu/barriers.hpp"
#include "gpu/error.hpp"
#include "gpu/swapchain.hpp"
#include "render/overlay_impl.hpp"
#include "render/renderer_impl.hpp"

#include <array>
#include <chrono>
#include <cstring>
#include <optional>

namespace motorka::render {

struct Presenter::Impl {
  gpu::Context& ctx;
  Renderer::Impl& renderer;
  std::optional<gpu::Swapchain> swapchain;
  bool stale = false;  // suboptimal or resized: make the swapchain anew before the next frame
  bool surfaceLost = false;  // make the window's surface anew, then its swapchain

  struct FrameSync {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    gpu::UniqueFence done;
    gpu::UniqueSemaphore acquired;
    bool timed = false;  // its last frame wrote timestamps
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
    MOTORKA_VK(vkCreateCommandPool(ctx.device(), &poolInfo, nullptr, &handle), "command pool for the window's frames");
    pool = gpu::UniqueCommandPool(ctx.device(), handle);
    for (FrameSync& f : frames) {
      const std::string slot = " for window frame slot " + std::to_string(&f - frames.data());
      VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      alloc.commandPool = pool.get();
      alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      alloc.commandBufferCount = 1;
      MOTORKA_VK(vkAllocateCommandBuffers(ctx.device(), &alloc, &f.cmd), "command buffer" + slot);
      VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
      VkFence fence;
      MOTORKA_VK(vkCreateFence(ctx.device(), &fenceInfo, nullptr, &fence), "fence" + slot);
      f.done = gpu::UniqueFence(ctx.device(), fence);
      VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      VkSemaphore sem;
      MOTORKA_VK(vkCreateSemaphore(ctx.device(), &semInfo, nullptr, &sem), "acquire semaphore" + slot);
      f.acquired = gpu::UniqueSemaphore(ctx.device(), sem);
    }
  }

  ~Impl() { vkDeviceWaitIdle(ctx.device()); }

  // A frame's start: the swapchain fits the size, the slot's last use is done, an image acquired
  // and the slot's command buffer begun. Nothing (no frame) when minimized or out of date.
  std::optional<uint32_t> begin(uint32_t width, uint32_t height, uint32_t& recreations);
  // Ends the command buffer, submits it (waiting on the acquire, signalling the present) and presents.
  void end(uint32_t index);
  void waitForLast();  // the frame just submitted has finished

  // A swapchain image acquired but with nothing to show: cleared, ready to present.
  void recordClear(VkCommandBuffer cmd, VkImage image) {
    gpu::transition(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
    VkClearColorValue black{};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
    gpu::transition(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR});
  }

  // drawImage's pictures: copied from a host buffer per frame slot into a target of their own.
  std::optional<gpu::OffscreenTarget> canvas;
  std::array<gpu::Buffer, kFramesInFlight> staging;

  void recreate(VkExtent2D extent) {
    vkDeviceWaitIdle(ctx.device());
    if (surfaceLost) {
      const bool vsync = swapchain->vsync();
      swapchain.reset();  // before its surface
      ctx.recreateSurface();
      swapchain.emplace(ctx, extent, vsync);
    } else {
      swapchain->recreate(extent);
    }
    stale = surfaceLost = false;
  }

  // The offscreen frame to the swapchain image: a blit converts RGBA to the surface's BGRA.
  // With `readBack` the frame was already copied out, which left it in TRANSFER_SRC.
  void recordBlit(VkCommandBuffer cmd, const gpu::Image& color, VkImage image, bool readBack) {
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

void Presenter::setVsync(bool vsync) {
  if (vsync == impl_->swapchain->vsync()) return;
  impl_->swapchain->setVsync(vsync);
  impl_->stale = true;
}

bool Presenter::vsync() const { return impl_->swapchain->vsync(); }

std::optional<uint32_t> Presenter::Impl::begin(uint32_t width, uint32_t height, uint32_t& recreations) {
  if (width == 0 || height == 0) return std::nullopt;  // minimized: nothing to present
  VkExtent2D current = swapchain->extent();
  if (stale || surfaceLost || current.width != width || current.height != height) {
    recreate({width, height});
    ++recreations;
  }
  FrameSync& f = frames[next];
  VkFence done = f.done.get();
  MOTORKA_VK(vkWaitForFences(ctx.device(), 1, &done, VK_TRUE, UINT64_MAX), "waiting for the window's frame before last");
  uint32_t index = 0;
  gpu::SwapStatus acquired = swapchain->acquire(f.acquired.get(), index);
  if (acquired == gpu::SwapStatus::OutOfDate || acquired == gpu::SwapStatus::SurfaceLost) {
    // Nothing was signalled: try again next frame with a new swapchain (on a new surface).
    (acquired == gpu::SwapStatus::SurfaceLost ? surfaceLost : stale) = true;
    return std::nullopt;
  }
  if (acquired == gpu::SwapStatus::Suboptimal) stale = true;
  MOTORKA_VK(vkResetFences(ctx.device(), 1, &done), "starting a window frame");
  MOTORKA_VK(vkResetCommandBuffer(f.cmd, 0), "reusing a window frame's commands");
  VkCommandBufferBeginInfo beginInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  beginInfo.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  MOTORKA_VK(vkBeginCommandBuffer(f.cmd, &beginInfo), "recording a window frame");
  return index;
}

void Presenter::Impl::end(uint32_t index) {
  FrameSync& f = frames[next];
  MOTORKA_VK(vkEndCommandBuffer(f.cmd), "recording a window frame");
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = f.acquired.get();
  wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = swapchain->presentSemaphore(index);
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
  MOTORKA_VK(vkQueueSubmit2(ctx.queue(), 1, &submit, f.done.get()), "drawing a window frame");
  gpu::SwapStatus presented = swapchain->present(index);
  if (presented == gpu::SwapStatus::SurfaceLost) surfaceLost = true;
  else if (presented != gpu::SwapStatus::Ok) stale = true;
}

void Presenter::Impl::waitForLast() {
  VkFence done = frames[next].done.get();
  MOTORKA_VK(vkWaitForFences(ctx.device(), 1, &done, VK_TRUE, UINT64_MAX), "waiting for the last window frame");
}

bool Presenter::drawFrame(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options,
                          bool capture) {
  Impl& p = *impl_;
  std::optional<uint32_t> index = p.begin(width, height, recreations_);
  if (!index) return false;
  Impl::FrameSync& f = p.frames[p.next];
  // The slot's previous frame has finished (begin waited for it): its GPU time is there.
  if (f.timed) {
    if (auto ms = p.renderer.slotGpuMilliseconds(p.next)) gpuMs_ = *ms;
    if (std::vector<double> parts = p.renderer.slotSplitMilliseconds(p.next); !parts.empty()) splitMs_ = std::move(parts);
  }
  f.timed = options.measureGpuTime && p.ctx.timestampBits() > 0;
  const auto start = std::chrono::steady_clock::now();
  // The frame is drawn at the swapchain's size (which the surface may have fixed).
  VkExtent2D extent = p.swapchain->extent();
  p.renderer.prepare(scene, extent.width, extent.height, options, p.next);
  const gpu::Image& color = p.renderer.target->color();
  if (overlay_) {
    p.renderer.record(f.cmd, capture, [&](VkCommandBuffer cmd) { overlay_->impl_->record(cmd, color.view.get(), color.extent); });
  } else {
    p.renderer.record(f.cmd, capture);
  }
  p.recordBlit(f.cmd, color, p.swapchain->image(*index), capture);
  cpuMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  p.end(*index);
  if (capture) {
    p.waitForLast();
    p.renderer.finish();
    capture_ = p.renderer.target->read(p.ctx);
  }
  p.next = (p.next + 1) % kFramesInFlight;
  return true;
}

bool Presenter::drawImage(const Image8& image, bool capture) {
  Impl& p = *impl_;
  std::optional<uint32_t> index = p.begin(image.width, image.height, recreations_);
  if (!index) return false;
  Impl::FrameSync& f = p.frames[p.next];
  VkExtent2D extent = p.swapchain->extent();
  if (extent.width != image.width || extent.height != image.height) {
    // The surface fixed another size: show nothing this time (the caller composes anew at the new size).
    p.recordClear(f.cmd, p.swapchain->image(*index));
    p.end(*index);
    p.next = (p.next + 1) % kFramesInFlight;
    return false;
  }
  if (!p.canvas || p.canvas->extent().width != extent.width || p.canvas->extent().height != extent.height) {
    vkDeviceWaitIdle(p.ctx.device());
    p.canvas.emplace(p.ctx, extent);
  }
  gpu::Buffer& staging = p.staging[p.next];
  if (staging.size < image.rgba.size()) {
    staging = gpu::createHostBuffer(p.ctx, image.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "presented picture");
  }
  std::memcpy(staging.mapped, image.rgba.data(), image.rgba.size());
  gpu::flush(p.ctx, staging);
  const gpu::Image& color = p.canvas->color();
  gpu::transition(f.cmd, {color.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0,
                          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyBufferToImage(f.cmd, staging.get(), color.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  gpu::transition(f.cmd, {color.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
  if (overlay_) overlay_->impl_->record(f.cmd, color.view.get(), color.extent);
  if (capture) p.canvas->recordReadback(f.cmd);
  p.recordBlit(f.cmd, color, p.swapchain->image(*index), capture);
  p.end(*index);
  if (capture) {
    p.waitForLast();
    capture_ = p.canvas->read(p.ctx);
  }
  p.next = (p.next + 1) % kFramesInFlight;
  return true;
}

}  // namespace motorka::render
