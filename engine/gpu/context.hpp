#pragma once
// The Vulkan 1.3 instance, the optional validation layer with a message-counting debug messenger,
// the chosen physical device, one graphics queue and a command pool.
#include "gpu/unique.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace motorka::gpu {

class ValidationLog;

// A window surface to present to: the instance extensions it needs and how to make it. The
// Context creates it right after the instance and picks a device and queue that can present to it.
struct SurfaceSource {
  std::vector<std::string> instanceExtensions;
  std::function<VkSurfaceKHR(VkInstance)> create;
};

struct ContextOptions {
  bool validation = false;   // enable VK_LAYER_KHRONOS_validation and count its messages
  std::string device;        // force a device whose name contains this (case-insensitive)
  bool verbose = false;      // print the devices found and the choice, on stderr
  bool echoMessages = true;  // print validation messages on stderr as they arrive
  // Where messages are counted; one that outlives the Context also sees those from its destruction.
  std::shared_ptr<ValidationLog> log;
  std::optional<SurfaceSource> surface;  // set: a windowed context (swapchain enabled)
};

// Options as the user's environment sets them: MOTORKA_DEVICE and MOTORKA_VALIDATION=1.
ContextOptions optionsFromEnvironment();

// What the debug messenger saw: warnings and errors count, info and verbose messages do not.
class ValidationLog {
 public:
  explicit ValidationLog(bool echo = true) : echo_(echo) {}
  void add(std::string message);
  size_t count() const { return count_.load(); }
  std::vector<std::string> messages() const;

 private:
  std::atomic<size_t> count_{0};
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
  bool echo_ = true;
};

class Context {
 public:
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memory_; }
  std::string deviceName() const { return properties_.deviceName; }
  std::string driverDescription() const;  // driver name and info, e.g. "llvmpipe: Mesa 22.3.6 (LLVM 15.0.6)"
  bool validationEnabled() const { return validation_; }
  bool fragmentCounting() const { return fragmentCounting_; }  // fragmentStoresAndAtomics is enabled
  VkSurfaceKHR surface() const { return surface_; }  // VK_NULL_HANDLE for a headless context
  uint64_t maxAllocationSize() const { return maxAllocation_; }  // maxMemoryAllocationSize
  uint32_t timestampBits() const { return timestampBits_; }       // of the queue; 0: no timestamps

  // Validation warnings and errors seen so far (0 when validation is off).
  size_t validationMessageCount() const { return log_->count(); }
  std::vector<std::string> validationMessages() const { return log_->messages(); }

  // Records `record` into a one-time command buffer, submits it and waits for it to finish.
  // `what`: what the work is, for the error message when a call fails ("uploading vertices").
  void submitAndWait(const std::string& what, const std::function<void(VkCommandBuffer)>& record);

  // A window surface anew, after the old one was lost (VK_ERROR_SURFACE_LOST_KHR); its swapchain
  // must be gone first.
  void recreateSurface();

  // Gives an object a debug name, seen in validation messages (no-op without validation).
  void name(VkObjectType type, uint64_t handle, const char* name) const;

 private:
  void createInstance(const ContextOptions& options);
  void choosePhysicalDevice(const ContextOptions& options);
  void createDevice();
  void destroy();  // idempotent: used by the destructor and by a constructor that failed half-way

  std::shared_ptr<ValidationLog> log_;
  bool validation_ = false;
  bool fragmentCounting_ = false;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  std::function<VkSurfaceKHR(VkInstance)> makeSurface_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  std::string driverName_, driverInfo_;
  uint64_t maxAllocation_ = 0;
  uint32_t timestampBits_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  VkQueue queue_ = VK_NULL_HANDLE;
  UniqueCommandPool commandPool_;
  UniqueFence fence_;
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName_ = nullptr;
};

}  // namespace motorka::gpu
