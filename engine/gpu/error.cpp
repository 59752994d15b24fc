#include "gpu/error.hpp"

#include <cstdio>
#include <filesystem>

namespace motorka::gpu {

const char* resultName(VkResult result) {
  switch (result) {
#define MOTORKA_RESULT(name) \
  case name:                 \
    return #name;
    MOTORKA_RESULT(VK_SUCCESS)
    MOTORKA_RESULT(VK_NOT_READY)
    MOTORKA_RESULT(VK_TIMEOUT)
    MOTORKA_RESULT(VK_INCOMPLETE)
    MOTORKA_RESULT(VK_SUBOPTIMAL_KHR)
    MOTORKA_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    MOTORKA_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    MOTORKA_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    MOTORKA_RESULT(VK_ERROR_DEVICE_LOST)
    MOTORKA_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    MOTORKA_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    MOTORKA_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    MOTORKA_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    MOTORKA_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    MOTORKA_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    MOTORKA_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    MOTORKA_RESULT(VK_ERROR_FRAGMENTED_POOL)
    MOTORKA_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    MOTORKA_RESULT(VK_ERROR_SURFACE_LOST_KHR)
    MOTORKA_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    MOTORKA_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
#undef MOTORKA_RESULT
    default:
      return "VkResult(unknown)";
  }
}

std::string describeResult(VkResult result) {
  switch (result) {
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "out of host memory";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "out of device memory";
    case VK_ERROR_INITIALIZATION_FAILED: return "initialization failed";
    case VK_ERROR_DEVICE_LOST: return "device lost";
    case VK_ERROR_MEMORY_MAP_FAILED: return "memory cannot be mapped";
    case VK_ERROR_SURFACE_LOST_KHR: return "window surface lost";
    case VK_ERROR_OUT_OF_DATE_KHR: return "swapchain out of date";
    case VK_ERROR_TOO_MANY_OBJECTS: return "too many objects";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "format not supported";
    case VK_ERROR_OUT_OF_POOL_MEMORY: return "descriptor pool exhausted";
    case VK_ERROR_FRAGMENTED_POOL: return "descriptor pool fragmented";
    default: return resultName(result);
  }
}

std::string sizeText(unsigned long long bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double value = double(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 3) {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

void fail(VkResult result, const char* call, const std::string& making, std::source_location where) {
  const std::string text = call;
  const std::string name = text.substr(0, text.find('('));
  const std::string file = std::filesystem::path(where.file_name()).filename().string();
  throw VulkanError(result, name + " (" + making + "): " + describeResult(result), file + ":" + std::to_string(where.line()));
}

}  // namespace motorka::gpu
