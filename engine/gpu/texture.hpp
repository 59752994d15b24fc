#pragma once
// Sampled 2D textures: upload through a staging buffer, an optional mip chain made by blits, and
// the sampler that goes with them.
#include "gpu/memory.hpp"
#include "image/image.hpp"

namespace motorka::gpu {

class Context;

constexpr VkFormat kTextureFormat = VK_FORMAT_R8G8B8A8_UNORM;  // unencoded, like the colour target

struct SamplerDesc {
  VkFilter filter = VK_FILTER_NEAREST;                      // magnification and minification
  VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  VkSamplerAddressMode addressMode = VK_SAMPLER_ADDRESS_MODE_REPEAT;    // u (and w)
  VkSamplerAddressMode addressModeV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
};

struct GpuTexture {
  Image image;  // in SHADER_READ_ONLY_OPTIMAL after upload
  UniqueSampler sampler;
};

// The number of levels of a full mip chain for `extent` (1 + floor(log2(max side))).
uint32_t fullMipLevels(VkExtent2D extent);

// Uploads `pixels`; with `mipmaps`, builds every level by linear blits (the format must support
// linear blits, which lavapipe and desktop GPUs do for RGBA8).
GpuTexture createTexture(Context& ctx, const Image8& pixels, bool mipmaps, const SamplerDesc& sampler, const char* name);

}  // namespace motorka::gpu
