#pragma once
// Buffers and images with one allocation each (enough at motorka's scale), memory types chosen by
// required plus preferred flags: lavapipe has one type for everything, discrete GPUs several.
#include "gpu/unique.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vulkan/vulkan.h>

namespace motorka::gpu {

class Context;

// The index of a memory type allowed by `typeBits` that has every `required` flag, preferring one
// that also has every `preferred` flag; nullopt when none has the required flags.
std::optional<uint32_t> chooseMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                                         VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred);

struct Buffer {
  UniqueBuffer buffer;
  UniqueMemory memory;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers stay mapped for their lifetime
  bool coherent = true;
  std::string name;  // what it holds, for error messages

  VkBuffer get() const { return buffer.get(); }
};

struct BufferDesc {
  VkDeviceSize size = 0;
  VkBufferUsageFlags usage = 0;
  VkMemoryPropertyFlags required = 0;
  VkMemoryPropertyFlags preferred = 0;
  const char* name = "buffer";
};

Buffer createBuffer(const Context& ctx, const BufferDesc& desc);

// A host-visible buffer for the CPU to write every frame (coherent if possible, cached if it must read).
Buffer createHostBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* name,
                        bool forReading = false);

// Makes the device's writes visible to the host (a no-op for coherent memory).
void invalidate(const Context& ctx, const Buffer& buffer);
// Makes the host's writes visible to the device (a no-op for coherent memory).
void flush(const Context& ctx, const Buffer& buffer);

// A device-local buffer filled with `bytes` through a staging buffer.
Buffer uploadBuffer(Context& ctx, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage, const char* name);

struct Image {
  UniqueImage image;
  UniqueMemory memory;
  UniqueImageView view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  uint32_t mipLevels = 1;
  uint32_t layers = 1;

  VkImage get() const { return image.get(); }
};

// A 2D device-local image with a view over its whole `aspect` and all `mipLevels`.
Image createImage2D(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkImageAspectFlags aspect, const char* name, uint32_t mipLevels = 1);

// A 2D array image (`layers` layers, one mip) with a 2D_ARRAY view over all of them.
Image createImageArray(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                       VkImageAspectFlags aspect, uint32_t layers, const char* name);

// A 2D view of one layer of an array image (to render into it).
UniqueImageView createLayerView(const Context& ctx, const Image& image, uint32_t layer, VkImageAspectFlags aspect,
                                const char* name);

}  // namespace motorka::gpu
