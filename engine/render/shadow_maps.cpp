#include "render/shadow_maps.hpp"

#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/error.hpp"

namespace motorka::render {
namespace {

constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 kShaderStages =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;

}  // namespace

ShadowMaps::ShadowMaps(const gpu::Context& ctx, uint32_t size, uint32_t layers, const char* name)
    : image_(gpu::createImageArray(ctx, {size, size}, kShadowFormat,
                                   VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                       VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                   VK_IMAGE_ASPECT_DEPTH_BIT, layers, name)),
      size_(size) {
  for (uint32_t i = 0; i < layers; ++i) layerViews_.push_back(gpu::createLayerView(ctx, image_, i, VK_IMAGE_ASPECT_DEPTH_BIT, name));
  // Reversed-Z: a point is lit when its depth is >= the nearest caster's. Linear filtering of a
  // comparison sampler blends four comparisons (hardware PCF), where the format allows it.
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), kShadowFormat, &props);
  bool linear = props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.compareEnable = VK_TRUE;
  info.compareOp = VK_COMPARE_OP_GREATER_OR_EQUAL;
  // The view has one level, so any maxLod samples level 0; above 0 it lets lavapipe drop mip
  // selection from the lookups (it keeps it when maxLod is 0: per-lane level sizes for textureGrad).
  info.maxLod = 1.0f;
  VkSampler sampler;
  MOTORKA_VK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler), std::string(name) + " comparison sampler");
  sampler_ = gpu::UniqueSampler(ctx.device(), sampler);
}

void ShadowMaps::beginWriting(VkCommandBuffer cmd) const {
  gpu::transition(cmd, {image_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, kShaderStages, 0, kDepthStages,
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                        VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL});
}

void ShadowMaps::beginReading(VkCommandBuffer cmd) const {
  gpu::transition(cmd, {image_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                        kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

void ShadowMaps::clearForReading(VkCommandBuffer cmd) const {
  gpu::transition(cmd, {image_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_NONE, 0,
                        VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
  VkClearDepthStencilValue far{0.0f, 0};
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, layers()};
  vkCmdClearDepthStencilImage(cmd, image_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &range);
  gpu::transition(cmd, {image_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                        VK_ACCESS_2_TRANSFER_WRITE_BIT, kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

}  // namespace motorka::render
