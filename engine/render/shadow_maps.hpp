#pragma once
// The shadow pass's target: one depth layer per shadow view (a cone light has one, a point light
// six), sampled through one comparison sampler. Made only when some light casts map shadows; a
// one-texel stand-in is bound otherwise.
#include "gpu/memory.hpp"

#include <vector>

namespace motorka::render {

constexpr VkFormat kShadowFormat = VK_FORMAT_D32_SFLOAT;

class ShadowMaps {
 public:
  // `size` x `size` texels per layer; `layers` >= 1.
  ShadowMaps(const gpu::Context& ctx, uint32_t size, uint32_t layers, const char* name);

  uint32_t size() const { return size_; }
  uint32_t layers() const { return uint32_t(layerViews_.size()); }
  VkImageView layerView(uint32_t layer) const { return layerViews_[layer].get(); }
  VkImageView arrayView() const { return image_.view.get(); }
  VkSampler sampler() const { return sampler_.get(); }
  VkImage image() const { return image_.get(); }

  // Before the depth passes: every layer to depth-attachment use.
  void beginWriting(VkCommandBuffer cmd) const;
  // After them: every layer to be sampled by the shaders.
  void beginReading(VkCommandBuffer cmd) const;
  // For the stand-in: cleared to the far plane (reversed-Z: 0) and made readable, once.
  void clearForReading(VkCommandBuffer cmd) const;

 private:
  gpu::Image image_;
  std::vector<gpu::UniqueImageView> layerViews_;
  gpu::UniqueSampler sampler_;
  uint32_t size_;
};

}  // namespace motorka::render
