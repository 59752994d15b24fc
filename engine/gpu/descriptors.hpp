#pragma once
// Descriptor set layout, pool and writer helpers.
#include "gpu/unique.hpp"

#include <vector>
#include <vulkan/vulkan.h>

namespace motorka::gpu {

class Context;

// `name`: what the layout, pool or set is for, in error messages.
UniqueDescriptorSetLayout createDescriptorSetLayout(const Context& ctx,
                                                    const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                                    const char* name);

// A pool sized for `sets` sets of the given descriptor counts.
UniqueDescriptorPool createDescriptorPool(const Context& ctx, uint32_t sets, const std::vector<VkDescriptorPoolSize>& sizes,
                                          const char* name);

VkDescriptorSet allocateDescriptorSet(const Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                                      const char* name);

// Points `binding` of `set` at the whole of `buffer`.
void writeBufferDescriptor(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer, VkDeviceSize range = VK_WHOLE_SIZE);

// Points `binding` of `set` at a sampled image and its sampler.
void writeImageDescriptor(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler);

UniquePipelineLayout createPipelineLayout(const Context& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                          const std::vector<VkPushConstantRange>& pushConstants);

}  // namespace motorka::gpu
