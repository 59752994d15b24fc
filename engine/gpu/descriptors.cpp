#include "gpu/descriptors.hpp"

#include "gpu/context.hpp"
#include "gpu/error.hpp"

namespace motorka::gpu {

UniqueDescriptorSetLayout createDescriptorSetLayout(const Context& ctx,
                                                    const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                                    const char* name) {
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = uint32_t(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout;
  MOTORKA_VK(vkCreateDescriptorSetLayout(ctx.device(), &info, nullptr, &layout), std::string(name) + " set layout");
  return UniqueDescriptorSetLayout(ctx.device(), layout);
}

UniqueDescriptorPool createDescriptorPool(const Context& ctx, uint32_t sets, const std::vector<VkDescriptorPoolSize>& sizes,
                                          const char* name) {
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = sets;
  info.poolSizeCount = uint32_t(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool;
  MOTORKA_VK(vkCreateDescriptorPool(ctx.device(), &info, nullptr, &pool),
             std::string(name) + " descriptor pool, " + std::to_string(sets) + " sets");
  return UniqueDescriptorPool(ctx.device(), pool);
}

VkDescriptorSet allocateDescriptorSet(const Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                                      const char* name) {
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pool;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set;
  MOTORKA_VK(vkAllocateDescriptorSets(ctx.device(), &info, &set), std::string(name) + " descriptor set");
  return set;
}

void writeBufferDescriptor(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer, VkDeviceSize range) {
  VkDescriptorBufferInfo bufferInfo{buffer, 0, range};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = &bufferInfo;
  vkUpdateDescriptorSets(ctx.device(), 1, &write, 0, nullptr);
}

void writeImageDescriptor(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler) {
  VkDescriptorImageInfo imageInfo{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &imageInfo;
  vkUpdateDescriptorSets(ctx.device(), 1, &write, 0, nullptr);
}

UniquePipelineLayout createPipelineLayout(const Context& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                          const std::vector<VkPushConstantRange>& pushConstants) {
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = uint32_t(sets.size());
  info.pSetLayouts = sets.data();
  info.pushConstantRangeCount = uint32_t(pushConstants.size());
  info.pPushConstantRanges = pushConstants.data();
  VkPipelineLayout layout;
  MOTORKA_VK(vkCreatePipelineLayout(ctx.device(), &info, nullptr, &layout), "pipeline layout");
  return UniquePipelineLayout(ctx.device(), layout);
}

}  // namespace motorka::gpu
