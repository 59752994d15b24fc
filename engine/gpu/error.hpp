#pragma once
// Vulkan failures become exceptions that carry the VkResult, the call and where it was made.
#include <source_location>
#include <stdexcept>
#include <string>
#include <vulkan/vulkan.h>

namespace motorka::gpu {

class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const std::string& what) : std::runtime_error(what), result_(result) {}
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

const char* resultName(VkResult result);

// Throws VulkanError unless `result` is VK_SUCCESS.
void check(VkResult result, const char* call, std::source_location where = std::source_location::current());

}  // namespace motorka::gpu

#define MOTORKA_VK(call) ::motorka::gpu::check((call), #call)
