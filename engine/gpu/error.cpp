#include "gpu/error.hpp"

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

void check(VkResult result, const char* call, std::source_location where) {
  if (result == VK_SUCCESS) return;
  std::string file = std::filesystem::path(where.file_name()).filename().string();
  throw VulkanError(result, std::string(call) + " failed with " + resultName(result) + " (" + file + ":" +
                                std::to_string(where.line()) + ")");
}

}  // namespace motorka::gpu
