#pragma once
// A headless render target: a colour image, a D32_SFLOAT depth image, and a host buffer that the
// colour is copied into for reading back.
//
// Colour space: the target is R8G8B8A8_UNORM and shaded values are written to it unchanged, as
// the course's OpenGL framework writes them to its default framebuffer (no sRGB encoding). So the
// PNG holds exactly round(255 * radiance) and motorka's frames look like the course's. An _SRGB
// target would brighten every mid-tone (0.5 would become 188 instead of 128); tests check the
// UNORM choice pixel by pixel against the CPU's Blinn-Phong value.
#include "gpu/memory.hpp"
#include "image/image.hpp"

#include <vulkan/vulkan.h>

namespace motorka::gpu {

class Context;

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kDepthStencilFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;  // only for planar shadows

class OffscreenTarget {
 public:
  // depthFormat: kDepthFormat, or kDepthStencilFormat when a pass needs the stencil.
  OffscreenTarget(const Context& ctx, VkExtent2D extent, VkFormat depthFormat = kDepthFormat);

  VkExtent2D extent() const { return color_.extent; }
  VkFormat depthFormat() const { return depth_.format; }
  bool hasStencil() const { return depth_.format == kDepthStencilFormat; }
  const Image& color() const { return color_; }
  const Image& depth() const { return depth_; }

  // Layout transitions into attachment use (contents discarded).
  void beginFrame(VkCommandBuffer cmd) const;
  // Colour to transfer source, copy into the readback buffer, and make it visible to the host.
  void recordReadback(VkCommandBuffer cmd) const;
  // The pixels of the last recorded readback, after its submission has finished.
  Image8 read(const Context& ctx) const;

 private:
  Image color_;
  Image depth_;
  Buffer readback_;
};

}  // namespace motorka::gpu
