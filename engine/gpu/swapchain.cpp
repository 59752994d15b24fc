#include "gpu/swapchain.hpp"

#include "gpu/context.hpp"
#include "gpu/error.hpp"

#include <algorithm>

namespace motorka::gpu {
namespace {

// UNORM first: frames are stored unencoded, as in the headless PNGs (see offscreen_target.hpp).
VkSurfaceFormatKHR chooseFormat(const std::vector<VkSurfaceFormatKHR>& formats) {
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
    for (const auto& f : formats) {
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    }
  }
  return formats.front();
}

VkPresentModeKHR chooseMode(const std::vector<VkPresentModeKHR>& modes, bool vsync) {
  if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // always supported
  for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
    if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

const char* modeName(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "IMMEDIATE";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "MAILBOX";
    case VK_PRESENT_MODE_FIFO_KHR: return "FIFO";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "FIFO_RELAXED";
    default: return "other";
  }
}

}  // namespace

Swapchain::Swapchain(const Context& ctx, VkExtent2D wanted, bool vsync) : ctx_(ctx), vsync_(vsync) {
  try {
    create(wanted, VK_NULL_HANDLE);
  } catch (...) {
    destroy();  // a constructor that throws runs no destructor
    throw;
  }
}

Swapchain::~Swapchain() { destroy(); }

void Swapchain::destroy() {
  presentReady_.clear();
  if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

void Swapchain::recreate(VkExtent2D wanted) {
  VkSwapchainKHR old = swapchain_;
  swapchain_ = VK_NULL_HANDLE;
  presentReady_.clear();
  try {
    create(wanted, old);
  } catch (...) {
    vkDestroySwapchainKHR(ctx_.device(), old, nullptr);  // retired or not, it is ours to destroy
    throw;
  }
  vkDestroySwapchainKHR(ctx_.device(), old, nullptr);
}

void Swapchain::create(VkExtent2D wanted, VkSwapchainKHR old) {
  VkPhysicalDevice physical = ctx_.physicalDevice();
  VkSurfaceKHR surface = ctx_.surface();
  VkSurfaceCapabilitiesKHR caps;
  MOTORKA_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface, &caps), "reading the window's capabilities");
  uint32_t count = 0;
  MOTORKA_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, nullptr), "counting the window's formats");
  std::vector<VkSurfaceFormatKHR> formats(count);
  MOTORKA_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, formats.data()), "listing the window's formats");
  MOTORKA_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &count, nullptr), "counting the present modes");
  std::vector<VkPresentModeKHR> modes(count);
  MOTORKA_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &count, modes.data()), "listing the present modes");
  if (formats.empty()) throw std::runtime_error("the window surface offers no formats");
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
    throw std::runtime_error("the window surface cannot be a transfer destination");
  }

  VkSurfaceFormatKHR format = chooseFormat(formats);
  presentMode_ = chooseMode(modes, vsync_);
  if (caps.currentExtent.width != UINT32_MAX) {
    extent_ = caps.currentExtent;
  } else {
    extent_ = {std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width),
               std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
  }
  uint32_t images = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) images = std::min(images, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface;
  info.minImageCount = images;
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;  // frames are blitted in from the offscreen target
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = presentMode_;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  MOTORKA_VK(vkCreateSwapchainKHR(ctx_.device(), &info, nullptr, &swapchain_),
             "swapchain, " + std::to_string(extent_.width) + "x" + std::to_string(extent_.height) + ", " +
                 std::to_string(images) + " images");
  format_ = format.format;

  MOTORKA_VK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &count, nullptr), "counting the swapchain's images");
  images_.resize(count);
  MOTORKA_VK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &count, images_.data()), "listing the swapchain's images");
  for (uint32_t i = 0; i < count; ++i) {
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore;
    MOTORKA_VK(vkCreateSemaphore(ctx_.device(), &semaphoreInfo, nullptr, &semaphore),
               "semaphore for presenting swapchain image " + std::to_string(i));
    presentReady_.emplace_back(ctx_.device(), semaphore);
  }
}

std::string Swapchain::describe() const {
  const char* f = format_ == VK_FORMAT_B8G8R8A8_UNORM ? "B8G8R8A8_UNORM"
                  : format_ == VK_FORMAT_R8G8B8A8_UNORM ? "R8G8B8A8_UNORM"
                                                        : "a non-UNORM format (colours may differ from PNGs)";
  return std::string(f) + ", " + modeName(presentMode_) + ", " + std::to_string(images_.size()) + " images";
}

SwapStatus Swapchain::acquire(VkSemaphore signal, uint32_t& index) {
  VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, signal, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return SwapStatus::OutOfDate;
  if (r == VK_ERROR_SURFACE_LOST_KHR) return SwapStatus::SurfaceLost;
  if (r == VK_SUBOPTIMAL_KHR) return SwapStatus::Suboptimal;
  check(r, "vkAcquireNextImageKHR", "acquiring a swapchain image");
  return SwapStatus::Ok;
}

SwapStatus Swapchain::present(uint32_t index) {
  VkSemaphore wait = presentReady_[index].get();
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &index;
  VkResult r = vkQueuePresentKHR(ctx_.queue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return SwapStatus::OutOfDate;
  if (r == VK_ERROR_SURFACE_LOST_KHR) return SwapStatus::SurfaceLost;
  if (r == VK_SUBOPTIMAL_KHR) return SwapStatus::Suboptimal;
  check(r, "vkQueuePresentKHR", "presenting swapchain image " + std::to_string(index));
  return SwapStatus::Ok;
}

}  // namespace motorka::gpu
