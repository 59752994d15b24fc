#pragma once
// synchronization2 barrier helpers as free functions.
#include <vulkan/vulkan.h>

namespace motorka::gpu {

struct ImageTransition {
  VkImage image;
  VkImageAspectFlags aspect;
  VkPipelineStageFlags2 srcStage;
  VkAccessFlags2 srcAccess;
  VkPipelineStageFlags2 dstStage;
  VkAccessFlags2 dstAccess;
  VkImageLayout oldLayout;
  VkImageLayout newLayout;
  uint32_t baseMip = 0;                        // the mip levels it applies to
  uint32_t mipCount = VK_REMAINING_MIP_LEVELS;
};

void transition(VkCommandBuffer cmd, const ImageTransition& t);

// A global memory barrier, e.g. to make transfer writes visible to the host.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace motorka::gpu
