#pragma once
// Vulkan failures become exceptions that say which command failed, what motorka was making with it
// and how it failed, in one line: "vkAllocateMemory (shadow map, 2.3 MiB): out of device memory".
// The source location is kept beside the message (site()), not in it.
#include <source_location>
#include <stdexcept>
#include <string>
#include <vulkan/vulkan.h>

namespace motorka::gpu {

class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const std::string& what, std::string site = {})
      : std::runtime_error(what), result_(result), site_(std::move(site)) {}
  VkResult result() const { return result_; }
  // "file.cpp:LINE" of the failed call; empty for errors not raised by a call.
  const std::string& site() const { return site_; }

 private:
  VkResult result_;
  std::string site_;
};

const char* resultName(VkResult result);
// How a user would say it: "out of device memory", "device lost", "swapchain out of date".
std::string describeResult(VkResult result);
// "640 B", "12.0 KiB", "2.3 MiB", "1.5 GiB".
std::string sizeText(unsigned long long bytes);

// Throws VulkanError for the command `call` (its name, or the text of the call: the name is what
// precedes the first '('), making `making`.
[[noreturn]] void fail(VkResult result, const char* call, const std::string& making,
                       std::source_location where = std::source_location::current());

// Throws VulkanError unless `result` is VK_SUCCESS.
inline void check(VkResult result, const char* call, const std::string& making,
                  std::source_location where = std::source_location::current()) {
  if (result != VK_SUCCESS) fail(result, call, making, where);
}

}  // namespace motorka::gpu

// MOTORKA_VK(vkCreateImage(...), "shadow map"): the description is built only when the call fails.
#define MOTORKA_VK(call, making)                                                            \
  do {                                                                                      \
    if (const VkResult motorka_vk_result = (call); motorka_vk_result != VK_SUCCESS) {       \
      ::motorka::gpu::fail(motorka_vk_result, #call, (making));                             \
    }                                                                                       \
  } while (false)
