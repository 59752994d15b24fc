#include "gpu/texture.hpp"

#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/error.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace motorka::gpu {

uint32_t fullMipLevels(VkExtent2D extent) {
  uint32_t side = std::max(extent.width, extent.height), levels = 1;
  while (side > 1) {
    side /= 2;
    ++levels;
  }
  return levels;
}

namespace {

void levelBarrier(VkCommandBuffer cmd, VkImage image, uint32_t level, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess,
                  VkImageLayout oldLayout, VkImageLayout newLayout) {
  transition(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, srcStage, srcAccess, dstStage, dstAccess, oldLayout, newLayout, level, 1});
}

}  // namespace

GpuTexture createTexture(Context& ctx, const Image8& pixels, bool mipmaps, const SamplerDesc& samplerDesc,
                         const char* name) {
  if (pixels.width == 0 || pixels.height == 0) throw std::invalid_argument(std::string("texture ") + name + " is empty");
  const VkExtent2D extent{pixels.width, pixels.height};
  const auto& limits = ctx.properties().limits;
  if (extent.width > limits.maxImageDimension2D || extent.height > limits.maxImageDimension2D) {
    throw std::invalid_argument(std::string("texture ") + name + " is larger than the device allows (" +
                                std::to_string(limits.maxImageDimension2D) + " per side)");
  }
  const uint32_t levels = mipmaps ? fullMipLevels(extent) : 1;
  if (levels > 1) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), kTextureFormat, &props);
    const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    if ((props.optimalTilingFeatures & needed) != needed) {
      throw std::runtime_error("the device cannot build mipmaps for RGBA8 textures by linear blits");
    }
  }
  GpuTexture texture;
  texture.image = createImage2D(ctx, extent, kTextureFormat,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, name, levels);
  const std::string stagingName = std::string("staging for ") + name;
  Buffer staging = createHostBuffer(ctx, pixels.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, stagingName.c_str());
  std::memcpy(staging.mapped, pixels.rgba.data(), pixels.rgba.size());
  flush(ctx, staging);

  VkImage image = texture.image.get();
  ctx.submitAndWait(std::string("uploading ") + name, [&](VkCommandBuffer cmd) {
    transition(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyBufferToImage(cmd, staging.get(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

    // Each level is blitted from the one above it, which is then done and made readable.
    int32_t w = int32_t(extent.width), h = int32_t(extent.height);
    for (uint32_t level = 1; level < levels; ++level) {
      levelBarrier(cmd, image, level - 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      int32_t nw = std::max(1, w / 2), nh = std::max(1, h / 2);
      VkImageBlit blit{};
      blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
      blit.srcOffsets[1] = {w, h, 1};
      blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
      blit.dstOffsets[1] = {nw, nh, 1};
      vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                     &blit, VK_FILTER_LINEAR);
      levelBarrier(cmd, image, level - 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
      w = nw;
      h = nh;
    }
    levelBarrier(cmd, image, levels - 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  });

  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = samplerDesc.filter;
  info.mipmapMode = samplerDesc.mipmapMode;
  info.addressModeU = info.addressModeW = samplerDesc.addressMode;
  info.addressModeV = samplerDesc.addressModeV;
  info.maxLod = float(levels);
  VkSampler sampler;
  MOTORKA_VK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler), std::string(name) + " sampler");
  texture.sampler = UniqueSampler(ctx.device(), sampler);
  return texture;
}

}  // namespace motorka::gpu
