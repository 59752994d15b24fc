#pragma once
// The window's swapchain: a UNORM surface format to match the headless target's colour space,
// FIFO (vsync) or MAILBOX/IMMEDIATE, and a present semaphore per image (reusing one semaphore
// across images is the known validation error this avoids). Out-of-date and suboptimal are values.
#include "gpu/unique.hpp"

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace motorka::gpu {

class Context;

enum class SwapStatus { Ok, Suboptimal, OutOfDate, SurfaceLost };

class Swapchain {
 public:
  Swapchain(const Context& ctx, VkExtent2D wanted, bool vsync);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Makes the swapchain anew for the window's current size (the device must be idle).
  void recreate(VkExtent2D wanted);
  void setVsync(bool vsync) { vsync_ = vsync; }  // takes effect at the next recreate
  bool vsync() const { return vsync_; }

  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  VkPresentModeKHR presentMode() const { return presentMode_; }
  size_t imageCount() const { return images_.size(); }
  VkImage image(uint32_t index) const { return images_[index]; }
  VkSemaphore presentSemaphore(uint32_t index) const { return presentReady_[index].get(); }
  std::string describe() const;  // e.g. "B8G8R8A8_UNORM, FIFO, 3 images"

  SwapStatus acquire(VkSemaphore signal, uint32_t& index);
  // Presents image `index` once its present semaphore is signalled.
  SwapStatus present(uint32_t index);

 private:
  void create(VkExtent2D wanted, VkSwapchainKHR old);
  void destroy();

  const Context& ctx_;
  bool vsync_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
  std::vector<VkImage> images_;
  std::vector<UniqueSemaphore> presentReady_;
};

}  // namespace motorka::gpu
