#include "gpu/offscreen_target.hpp"

#include "gpu/barriers.hpp"
#include "gpu/context.hpp"

#include <cstring>

namespace motorka::gpu {

namespace {

VkImageAspectFlags depthAspects(VkFormat format) {
  return format == kDepthStencilFormat ? VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT
                                       : VK_IMAGE_ASPECT_DEPTH_BIT;
}

}  // namespace

OffscreenTarget::OffscreenTarget(const Context& ctx, VkExtent2D extent, VkFormat depthFormat)
    : color_(createImage2D(ctx, extent, kColorFormat,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                               VK_IMAGE_USAGE_TRANSFER_DST_BIT,  // the demo's composed pictures are copied in
                           VK_IMAGE_ASPECT_COLOR_BIT, "offscreen colour")),
      depth_(createImage2D(ctx, extent, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                           depthAspects(depthFormat), "offscreen depth")),
      readback_(createHostBuffer(ctx, VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 "readback", /*forReading=*/true)) {}

void OffscreenTarget::beginFrame(VkCommandBuffer cmd) const {
  // The previous frame's copy or blit out of it (or nothing) -> colour writes; old contents are not needed.
  transition(cmd, {color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
  constexpr VkPipelineStageFlags2 depthStages =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  transition(cmd, {depth_.get(), depthAspects(depth_.format), depthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   depthStages,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL});
}

void OffscreenTarget::recordReadback(VkCommandBuffer cmd) const {
  transition(cmd, {color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
  VkBufferImageCopy region{};
  region.bufferRowLength = 0;  // tightly packed: row pitch = width * 4 bytes
  region.bufferImageHeight = 0;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {color_.extent.width, color_.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, color_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.get(), 1, &region);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
}

Image8 OffscreenTarget::read(const Context& ctx) const {
  invalidate(ctx, readback_);
  // R8G8B8A8 in memory is the PNG's byte order: no swizzle. Copied straight into a new vector,
  // not into a zeroed one: clearing megabytes per frame first cost capture as much as the copy.
  Image8 image;
  image.width = color_.extent.width;
  image.height = color_.extent.height;
  const auto* bytes = static_cast<const uint8_t*>(readback_.mapped);
  image.rgba.assign(bytes, bytes + size_t(image.width) * image.height * 4);
  return image;
}

}  // namespace motorka::gpu
