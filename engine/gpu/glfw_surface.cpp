#include "gpu/glfw_surface.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace motorka::gpu {

SurfaceSource glfwSurfaceSource(void* glfwWindow) {
  SurfaceSource source;
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  for (uint32_t i = 0; names && i < count; ++i) source.instanceExtensions.emplace_back(names[i]);
  auto* window = static_cast<GLFWwindow*>(glfwWindow);
  source.create = [window](VkInstance instance) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    if (glfwCreateWindowSurface(instance, window, nullptr, &surface) != VK_SUCCESS) return VkSurfaceKHR(VK_NULL_HANDLE);
    return surface;
  };
  return source;
}

}  // namespace motorka::gpu
