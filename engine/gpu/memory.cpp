#include "gpu/memory.hpp"

#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/error.hpp"

#include <cstring>

namespace motorka::gpu {
namespace {

struct Allocation {
  UniqueMemory memory;
  VkMemoryPropertyFlags flags;
};

Allocation allocate(const Context& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags required,
                    VkMemoryPropertyFlags preferred, const char* name) {
  std::optional<uint32_t> type = chooseMemoryType(ctx.memoryProperties(), req.memoryTypeBits, required, preferred);
  if (!type) throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "no memory type has the required properties");
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = req.size;
  info.memoryTypeIndex = *type;
  VkDeviceMemory memory;
  MOTORKA_VK(vkAllocateMemory(ctx.device(), &info, nullptr, &memory), std::string(name) + ", " + sizeText(req.size));
  return {UniqueMemory(ctx.device(), memory), ctx.memoryProperties().memoryTypes[*type].propertyFlags};
}

}  // namespace

std::optional<uint32_t> chooseMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                                         VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
  std::optional<uint32_t> fallback;
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (!fallback) fallback = i;
  }
  return fallback;
}

Buffer createBuffer(const Context& ctx, const BufferDesc& desc) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = desc.size;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer handle;
  MOTORKA_VK(vkCreateBuffer(ctx.device(), &info, nullptr, &handle), std::string(desc.name) + ", " + sizeText(desc.size));
  Buffer buffer;
  buffer.buffer = UniqueBuffer(ctx.device(), handle);
  buffer.size = desc.size;
  buffer.name = desc.name;
  ctx.name(VK_OBJECT_TYPE_BUFFER, uint64_t(handle), desc.name);

  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), handle, &req);
  Allocation a = allocate(ctx, req, desc.required, desc.preferred, desc.name);
  buffer.memory = std::move(a.memory);
  MOTORKA_VK(vkBindBufferMemory(ctx.device(), handle, buffer.memory.get(), 0), desc.name);
  if (a.flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
    MOTORKA_VK(vkMapMemory(ctx.device(), buffer.memory.get(), 0, VK_WHOLE_SIZE, 0, &buffer.mapped), desc.name);
    buffer.coherent = (a.flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  }
  return buffer;
}

Buffer createHostBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* name,
                        bool forReading) {
  BufferDesc desc{size, usage, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                  forReading ? VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_HOST_CACHED_BIT)
                             : VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_HOST_COHERENT_BIT),
                  name};
  return createBuffer(ctx, desc);
}

void invalidate(const Context& ctx, const Buffer& buffer) {
  if (buffer.coherent) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = buffer.memory.get();
  range.size = VK_WHOLE_SIZE;
  MOTORKA_VK(vkInvalidateMappedMemoryRanges(ctx.device(), 1, &range), "reading " + buffer.name);
}

void flush(const Context& ctx, const Buffer& buffer) {
  if (buffer.coherent) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = buffer.memory.get();
  range.size = VK_WHOLE_SIZE;
  MOTORKA_VK(vkFlushMappedMemoryRanges(ctx.device(), 1, &range), "writing " + buffer.name);
}

Buffer uploadBuffer(Context& ctx, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage, const char* name) {
  const std::string stagingName = std::string("staging for ") + name;
  Buffer staging = createHostBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, stagingName.c_str());
  std::memcpy(staging.mapped, bytes, size);
  flush(ctx, staging);
  Buffer target = createBuffer(ctx, {size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, 0,
                                     VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name});
  ctx.submitAndWait(std::string("uploading ") + name, [&](VkCommandBuffer cmd) {
    VkBufferCopy copy{0, 0, size};
    vkCmdCopyBuffer(cmd, staging.get(), target.get(), 1, &copy);
    // Submission order spans later submissions on this queue: this makes the copy visible to them.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  });
  return target;
}

namespace {

Image createImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                  VkImageAspectFlags aspect, const char* name, uint32_t mipLevels, uint32_t layers,
                  VkImageViewType viewType) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = mipLevels;
  info.arrayLayers = layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage handle;
  MOTORKA_VK(vkCreateImage(ctx.device(), &info, nullptr, &handle),
             std::string(name) + ", " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                 (layers > 1 ? " x " + std::to_string(layers) + " layers" : std::string()));
  Image image;
  image.image = UniqueImage(ctx.device(), handle);
  image.format = format;
  image.extent = extent;
  image.mipLevels = mipLevels;
  image.layers = layers;
  ctx.name(VK_OBJECT_TYPE_IMAGE, uint64_t(handle), name);

  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), handle, &req);
  image.memory = allocate(ctx, req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name).memory;
  MOTORKA_VK(vkBindImageMemory(ctx.device(), handle, image.memory.get(), 0), name);

  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = handle;
  viewInfo.viewType = viewType;
  viewInfo.format = format;
  viewInfo.subresourceRange = {aspect, 0, mipLevels, 0, layers};
  VkImageView view;
  MOTORKA_VK(vkCreateImageView(ctx.device(), &viewInfo, nullptr, &view), std::string("view of ") + name);
  image.view = UniqueImageView(ctx.device(), view);
  return image;
}

}  // namespace

Image createImage2D(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkImageAspectFlags aspect, const char* name, uint32_t mipLevels) {
  return createImage(ctx, extent, format, usage, aspect, name, mipLevels, 1, VK_IMAGE_VIEW_TYPE_2D);
}

Image createImageArray(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                       VkImageAspectFlags aspect, uint32_t layers, const char* name) {
  return createImage(ctx, extent, format, usage, aspect, name, 1, layers, VK_IMAGE_VIEW_TYPE_2D_ARRAY);
}

UniqueImageView createLayerView(const Context& ctx, const Image& image, uint32_t layer, VkImageAspectFlags aspect,
                                const char* name) {
  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image.get();
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = image.format;
  viewInfo.subresourceRange = {aspect, 0, 1, layer, 1};
  VkImageView view;
  MOTORKA_VK(vkCreateImageView(ctx.device(), &viewInfo, nullptr, &view),
             "view of " + std::string(name) + " layer " + std::to_string(layer));
  return UniqueImageView(ctx.device(), view);
}

}  // namespace motorka::gpu
