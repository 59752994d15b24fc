#include "gpu/context.hpp"

#include "gpu/error.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace motorka::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// The loader's own messages (a layer added through VK_INSTANCE_LAYERS, a driver call that failed
// while it listed extensions) say nothing about motorka's use of Vulkan: a failure among them
// reaches motorka as the failed command's result, which it reports.
bool fromLoader(const VkDebugUtilsMessengerCallbackDataEXT* data) {
  return data->pMessageIdName && std::strcmp(data->pMessageIdName, "Loader Message") == 0;
}

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                               VkDebugUtilsMessageTypeFlagsEXT,
                                               const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT && !fromLoader(data)) {
    static_cast<ValidationLog*>(user)->add(data->pMessage ? data->pMessage : "(no message)");
  }
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onDebugMessage;
  info.pUserData = log;
  return info;
}

bool layerAvailable(const char* name) {
  uint32_t count = 0;
  MOTORKA_VK(vkEnumerateInstanceLayerProperties(&count, nullptr), "counting the instance layers");
  std::vector<VkLayerProperties> layers(count);
  MOTORKA_VK(vkEnumerateInstanceLayerProperties(&count, layers.data()), "listing the instance layers");
  return std::any_of(layers.begin(), layers.end(), [&](const auto& l) { return std::strcmp(l.layerName, name) == 0; });
}

int typeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

const char* typeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

struct Candidate {
  VkPhysicalDevice device;
  VkPhysicalDeviceProperties properties;
  int queueFamily;        // -1: no graphics queue
  std::string unusable;   // why it cannot run motorka, empty if it can
};

bool hasExtension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> all(count);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, all.data());
  return std::any_of(all.begin(), all.end(), [&](const auto& e) { return std::strcmp(e.extensionName, name) == 0; });
}

Candidate inspect(VkPhysicalDevice device, VkSurfaceKHR surface) {
  Candidate c{device, {}, -1, {}};
  vkGetPhysicalDeviceProperties(device, &c.properties);
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i) {
    VkBool32 present = VK_TRUE;
    if (surface) {
      MOTORKA_VK(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present),
                 std::string("whether ") + c.properties.deviceName + " can present to the window");
    }
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && present) {
      c.queueFamily = int(i);
      break;
    }
  }
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  if (c.properties.apiVersion < VK_API_VERSION_1_3) {
    c.unusable = "supports Vulkan " + std::to_string(VK_API_VERSION_MAJOR(c.properties.apiVersion)) + "." +
                 std::to_string(VK_API_VERSION_MINOR(c.properties.apiVersion)) + ", motorka needs 1.3";
    return c;
  }
  vkGetPhysicalDeviceFeatures2(device, &features);
  if (c.queueFamily < 0) c.unusable = surface ? "has no graphics queue that can present to the window" : "has no graphics queue";
  else if (surface && !hasExtension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) c.unusable = "cannot present (no VK_KHR_swapchain)";
  else if (!f13.dynamicRendering) c.unusable = "lacks dynamicRendering";
  else if (!f13.synchronization2) c.unusable = "lacks synchronization2";
  return c;
}

}  // namespace

ContextOptions optionsFromEnvironment() {
  ContextOptions options;
  if (const char* d = std::getenv("MOTORKA_DEVICE"); d && *d) options.device = d;
  if (const char* v = std::getenv("MOTORKA_VALIDATION"); v && std::strcmp(v, "0") != 0 && *v) options.validation = true;
  return options;
}

void ValidationLog::add(std::string message) {
  constexpr size_t kShown = 10;  // the first few say what is wrong; the rest are counted
  size_t seen = count_.load();
  if (echo_ && seen < kShown) std::fprintf(stderr, "motorka: validation: %s\n", message.c_str());
  if (echo_ && seen == kShown) std::fprintf(stderr, "motorka: validation: (further messages are counted, not shown)\n");
  std::lock_guard lock(mutex_);
  messages_.push_back(std::move(message));
  ++count_;
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

Context::Context(const ContextOptions& options) {
  log_ = options.log ? options.log : std::make_shared<ValidationLog>(options.echoMessages);
  try {
    createInstance(options);
    choosePhysicalDevice(options);
    createDevice();
  } catch (...) {
    destroy();
    throw;
  }
}

Context::~Context() { destroy(); }

void Context::destroy() {
  fence_.reset();
  commandPool_.reset();
  if (device_) vkDestroyDevice(device_, nullptr);
  device_ = VK_NULL_HANDLE;
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  surface_ = VK_NULL_HANDLE;
  if (instance_) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

void Context::createInstance(const ContextOptions& options) {
  validation_ = options.validation;
  if (validation_ && !layerAvailable(kValidationLayer)) {
    throw std::runtime_error(std::string(kValidationLayer) +
                             " is not installed (Debian package vulkan-validationlayers)");
  }
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "motorka";
  app.pEngineName = "motorka";
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers, extensions;
  if (options.surface) {
    for (const std::string& e : options.surface->instanceExtensions) extensions.push_back(e.c_str());
  }
  VkDebugUtilsMessengerCreateInfoEXT debugInfo = messengerInfo(log_.get());
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  if (validation_) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    info.pNext = &debugInfo;  // also catches messages from instance creation and destruction
  }
  info.pApplicationInfo = &app;
  info.enabledLayerCount = uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkResult result = vkCreateInstance(&info, nullptr, &instance_);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER) {
    throw VulkanError(result, "no Vulkan 1.3 driver found (install mesa-vulkan-drivers for lavapipe)");
  }
  check(result, "vkCreateInstance", validation_ ? "instance with the validation layer" : "instance");
  if (validation_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    check(create(instance_, &debugInfo, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT", "validation messenger");
    setObjectName_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
  }
  if (options.surface) {
    makeSurface_ = options.surface->create;
    surface_ = options.surface->create(instance_);
    if (!surface_) throw std::runtime_error("cannot create a window surface");
  }
}

void Context::choosePhysicalDevice(const ContextOptions& options) {
  uint32_t count = 0;
  VkResult result = vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  if (result == VK_ERROR_INITIALIZATION_FAILED || (result == VK_SUCCESS && count == 0)) {
    // A driver that fails to start (lavapipe under a low memory limit) reads the same as none.
    throw std::runtime_error("vkEnumeratePhysicalDevices found no device that starts (install mesa-vulkan-drivers for "
                             "lavapipe; under a memory limit the driver itself may fail to start)");
  }
  check(result, "vkEnumeratePhysicalDevices", "counting the devices");
  std::vector<VkPhysicalDevice> devices(count);
  MOTORKA_VK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "listing the devices");

  std::vector<Candidate> candidates;
  for (VkPhysicalDevice d : devices) candidates.push_back(inspect(d, surface_));
  if (options.verbose) {
    for (const Candidate& c : candidates) {
      std::fprintf(stderr, "motorka: device: %s (%s)%s%s\n", c.properties.deviceName, typeName(c.properties.deviceType),
                   c.unusable.empty() ? "" : ": ", c.unusable.c_str());
    }
  }
  const Candidate* chosen = nullptr;
  if (!options.device.empty()) {
    std::string wanted = lower(options.device);
    for (const Candidate& c : candidates) {
      if (lower(c.properties.deviceName).find(wanted) == std::string::npos) continue;
      if (!c.unusable.empty()) throw std::runtime_error("device '" + std::string(c.properties.deviceName) + "' " + c.unusable);
      chosen = &c;
      break;
    }
    if (!chosen) {
      std::string names;
      for (const Candidate& c : candidates) names += (names.empty() ? "" : ", ") + std::string(c.properties.deviceName);
      throw std::runtime_error("no Vulkan device matches '" + options.device + "' (found: " + names + ")");
    }
  } else {
    for (const Candidate& c : candidates) {
      if (!c.unusable.empty()) continue;
      if (!chosen || typeRank(c.properties.deviceType) > typeRank(chosen->properties.deviceType)) chosen = &c;
    }
    if (!chosen) throw std::runtime_error("no Vulkan device supports Vulkan 1.3 with dynamic rendering and synchronization2");
  }
  physical_ = chosen->device;
  properties_ = chosen->properties;
  queueFamily_ = uint32_t(chosen->queueFamily);
  uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(chosen->device, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(chosen->device, &familyCount, families.data());
  timestampBits_ = families[queueFamily_].timestampValidBits;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

  VkPhysicalDeviceMaintenance3Properties maintenance3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES, &maintenance3};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vkGetPhysicalDeviceProperties2(physical_, &props2);
  maxAllocation_ = maintenance3.maxMemoryAllocationSize;
  driverName_ = driver.driverName;
  driverInfo_ = driver.driverInfo;
  if (options.verbose) {
    std::fprintf(stderr, "motorka: using %s (%s), %s\n", properties_.deviceName, typeName(properties_.deviceType),
                 driverDescription().c_str());
  }
}

std::string Context::driverDescription() const { return driverName_ + ": " + driverInfo_; }

void Context::createDevice() {
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  // Optional: counting shaded fragments with an atomic counter (tests and the benchmark). The
  // pipeline-statistics query would do, but lavapipe 22.3 crashes executing one.
  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(physical_, &supported);
  features.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
  fragmentCounting_ = supported.fragmentStoresAndAtomics == VK_TRUE;

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  const char* swapchain = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  if (surface_) {
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &swapchain;
  }
  MOTORKA_VK(vkCreateDevice(physical_, &info, nullptr, &device_), std::string("device on ") + properties_.deviceName);
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueFamily_;
  VkCommandPool pool;
  MOTORKA_VK(vkCreateCommandPool(device_, &poolInfo, nullptr, &pool), "command pool for uploads and frames");
  commandPool_ = UniqueCommandPool(device_, pool);

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  MOTORKA_VK(vkCreateFence(device_, &fenceInfo, nullptr, &fence), "fence for uploads and frames");
  fence_ = UniqueFence(device_, fence);
}

void Context::submitAndWait(const std::string& what, const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = commandPool_.get();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd;
  MOTORKA_VK(vkAllocateCommandBuffers(device_, &alloc, &cmd), "command buffer for " + what);
  struct Free {
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer cmd;
    ~Free() { vkFreeCommandBuffers(device, pool, 1, &cmd); }
  } freeLater{device_, commandPool_.get(), cmd};

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  MOTORKA_VK(vkBeginCommandBuffer(cmd, &begin), "commands for " + what);
  record(cmd);
  MOTORKA_VK(vkEndCommandBuffer(cmd), "commands for " + what);

  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  VkFence fence = fence_.get();
  MOTORKA_VK(vkQueueSubmit2(queue_, 1, &submit, fence), what);
  if (const VkResult waited = vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX); waited != VK_SUCCESS) {
    // The work may still be running: the command buffer and what it reads are freed only after it.
    vkDeviceWaitIdle(device_);
    fail(waited, "vkWaitForFences", "waiting for " + what);
  }
  MOTORKA_VK(vkResetFences(device_, 1, &fence), "after " + what);
}

void Context::recreateSurface() {
  if (!makeSurface_) throw std::logic_error("recreateSurface: a headless context has no surface");
  vkDestroySurfaceKHR(instance_, surface_, nullptr);
  surface_ = makeSurface_(instance_);
  if (!surface_) throw std::runtime_error("cannot create the window surface again after it was lost");
  VkBool32 supported = VK_FALSE;
  MOTORKA_VK(vkGetPhysicalDeviceSurfaceSupportKHR(physical_, queueFamily_, surface_, &supported),
             "checking the new window surface");
  if (!supported) throw std::runtime_error("the device cannot present to the window's new surface");
}

void Context::name(VkObjectType type, uint64_t handle, const char* objectName) const {
  if (!setObjectName_ || !handle) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = objectName;
  setObjectName_(device_, &info);
}

}  // namespace motorka::gpu
