// VK_LAYER_MOTORKA_fault: a Vulkan layer for the tests that counts every call that can fail and
// fails one of them. Loaded like the validation layer (VK_INSTANCE_LAYERS, a manifest in the build
// tree); listed first, it sits above the validation layer, so a creation it fails never reaches the
// validation layer or the driver, and what the validation layer reports leaked at vkDestroyDevice is
// what the program made and did not destroy. A failed wait still waits before it returns its error.
//
// Environment:
//   MOTORKA_FAULT_LOG=FILE      append one line per counted call: "K<TAB>command<TAB>errors it may
//                               return" (a dry run when nothing is failed), and "K<TAB>command<TAB>
//                               failed with ERROR" for the failed one
//   MOTORKA_FAULT_AT=K          fail the K-th counted call (1-based) ...
//   MOTORKA_FAULT_RESULT=ERROR  ... with this error; a call that may not return it is not failed
//                               (the log says so)
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace {

enum ErrorBit : uint32_t {
  kErr_OUT_OF_HOST_MEMORY = 1,
  kErr_OUT_OF_DEVICE_MEMORY = 2,
  kErr_DEVICE_LOST = 4,
  kErr_OUT_OF_DATE_KHR = 8,
  kErr_SURFACE_LOST_KHR = 16,
};

struct ErrorName {
  uint32_t bit;
  VkResult result;
  const char* name;
};
constexpr ErrorName kErrors[] = {
    {kErr_OUT_OF_HOST_MEMORY, VK_ERROR_OUT_OF_HOST_MEMORY, "VK_ERROR_OUT_OF_HOST_MEMORY"},
    {kErr_OUT_OF_DEVICE_MEMORY, VK_ERROR_OUT_OF_DEVICE_MEMORY, "VK_ERROR_OUT_OF_DEVICE_MEMORY"},
    {kErr_DEVICE_LOST, VK_ERROR_DEVICE_LOST, "VK_ERROR_DEVICE_LOST"},
    {kErr_OUT_OF_DATE_KHR, VK_ERROR_OUT_OF_DATE_KHR, "VK_ERROR_OUT_OF_DATE_KHR"},
    {kErr_SURFACE_LOST_KHR, VK_ERROR_SURFACE_LOST_KHR, "VK_ERROR_SURFACE_LOST_KHR"},
};

struct CommandInfo {
  const char* name;
  bool device;      // dispatched through a VkDevice, VkQueue or VkCommandBuffer
  uint32_t errors;  // ErrorBits the specification allows this command to return
};

// What the environment asks for, read once.
struct Plan {
  uint64_t failAt = 0;  // 0: fail nothing
  VkResult result = VK_SUCCESS;
  uint32_t resultBit = 0;
  int log = -1;  // a file descriptor, not a FILE: nothing on the heap outlives the layer's unloading
};

const Plan& plan() {
  static const Plan p = [] {
    Plan q;
    if (const char* at = std::getenv("MOTORKA_FAULT_AT"); at && *at) q.failAt = std::strtoull(at, nullptr, 10);
    if (const char* r = std::getenv("MOTORKA_FAULT_RESULT"); r && *r) {
      for (const ErrorName& e : kErrors) {
        if (std::strcmp(e.name, r) == 0) {
          q.result = e.result;
          q.resultBit = e.bit;
        }
      }
      if (!q.resultBit) std::fprintf(stderr, "VK_LAYER_MOTORKA_fault: unknown MOTORKA_FAULT_RESULT %s\n", r);
    } else {
      q.result = VK_ERROR_OUT_OF_HOST_MEMORY;
      q.resultBit = kErr_OUT_OF_HOST_MEMORY;
    }
    if (const char* path = std::getenv("MOTORKA_FAULT_LOG"); path && *path) {
      q.log = open(path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    }
    return q;
  }();
  return p;
}

std::atomic<uint64_t> g_calls{0};
std::mutex g_logMutex;

VkResult faultAt(uint32_t command);

// The next layer's entry points, per dispatch key (the loader's table pointer at the start of every
// dispatchable handle: an instance and its physical devices share one, a device and its queues and
// command buffers another).
struct Dispatch {
  VkInstance instance = VK_NULL_HANDLE;
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
  PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;
  PFN_vkDestroyInstance destroyInstance = nullptr;
  PFN_vkDestroyDevice destroyDevice = nullptr;
  std::vector<PFN_vkVoidFunction> next;
};

std::mutex g_dispatchMutex;
std::unordered_map<void*, Dispatch>& dispatches() {
  static std::unordered_map<void*, Dispatch> map;
  return map;
}

template <class Handle>
void* keyOf(Handle handle) {
  return *reinterpret_cast<void**>(handle);
}

template <class Handle>
Dispatch& dispatchOf(Handle handle) {
  std::lock_guard lock(g_dispatchMutex);
  return dispatches().at(keyOf(handle));
}

template <class Handle>
PFN_vkVoidFunction nextOf(Handle handle, uint32_t command) {
  return dispatchOf(handle).next[command];
}

#include "fault_layer_commands.inc"

VkResult faultAt(uint32_t command) {
  const Plan& p = plan();
  const CommandInfo& info = kCommands[command];
  const uint64_t k = ++g_calls;
  const bool fail = k == p.failAt && (info.errors & p.resultBit);
  if (p.log >= 0) {
    // One write per line, straight to the file: a line survives a crash right after it.
    char line[512];
    int n = std::snprintf(line, sizeof line, "%llu\t%s\t", static_cast<unsigned long long>(k), info.name);
    for (const ErrorName& e : kErrors) {
      if (fail && e.bit == p.resultBit) n += std::snprintf(line + n, sizeof line - size_t(n), "failed with %s", e.name);
      if (!fail && (info.errors & e.bit)) n += std::snprintf(line + n, sizeof line - size_t(n), "%s,", e.name);
    }
    if (!fail) --n;  // the last comma
    if (!fail && k == p.failAt) n += std::snprintf(line + n, sizeof line - size_t(n), "\tnot failed: the command may not return that error");
    line[n++] = '\n';
    std::lock_guard lock(g_logMutex);
    if (write(p.log, line, size_t(n)) != n) std::fprintf(stderr, "VK_LAYER_MOTORKA_fault: cannot write the log\n");
  }
  return fail ? p.result : VK_SUCCESS;
}

uint32_t commandId(const char* name) {
  for (uint32_t i = 0; i < kCommandCount; ++i) {
    if (std::strcmp(kCommands[i].name, name) == 0) return i;
  }
  return kCommandCount;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL layerGetInstanceProcAddr(VkInstance instance, const char* name);
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL layerGetDeviceProcAddr(VkDevice device, const char* name);

VKAPI_ATTR VkResult VKAPI_CALL layerCreateInstance(const VkInstanceCreateInfo* info, const VkAllocationCallbacks* allocator,
                                                    VkInstance* instance) {
  auto* link = static_cast<const VkLayerInstanceCreateInfo*>(info->pNext);
  while (link && !(link->sType == VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO && link->function == VK_LAYER_LINK_INFO)) {
    link = static_cast<const VkLayerInstanceCreateInfo*>(link->pNext);
  }
  if (!link) return VK_ERROR_INITIALIZATION_FAILED;
  PFN_vkGetInstanceProcAddr nextGet = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  if (VkResult injected = faultAt(kCmd_vkCreateInstance); injected != VK_SUCCESS) return injected;
  const_cast<VkLayerInstanceCreateInfo*>(link)->u.pLayerInfo = link->u.pLayerInfo->pNext;
  auto create = reinterpret_cast<PFN_vkCreateInstance>(nextGet(VK_NULL_HANDLE, "vkCreateInstance"));
  VkResult result = create(info, allocator, instance);
  if (result != VK_SUCCESS) return result;
  Dispatch d;
  d.instance = *instance;
  d.getInstanceProcAddr = nextGet;
  d.destroyInstance = reinterpret_cast<PFN_vkDestroyInstance>(nextGet(*instance, "vkDestroyInstance"));
  d.next.resize(kCommandCount);
  for (uint32_t i = 0; i < kCommandCount; ++i) {
    if (!kCommands[i].device) d.next[i] = nextGet(*instance, kCommands[i].name);
  }
  std::lock_guard lock(g_dispatchMutex);
  dispatches()[keyOf(*instance)] = std::move(d);
  return VK_SUCCESS;
}

// The handle's dispatch, taken out of the table (its handle is being destroyed).
template <class Handle>
Dispatch takeDispatch(Handle handle) {
  std::lock_guard lock(g_dispatchMutex);
  auto it = dispatches().find(keyOf(handle));
  Dispatch d = std::move(it->second);
  dispatches().erase(it);
  return d;
}

VKAPI_ATTR void VKAPI_CALL layerDestroyInstance(VkInstance instance, const VkAllocationCallbacks* allocator) {
  if (instance) takeDispatch(instance).destroyInstance(instance, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL layerCreateDevice(VkPhysicalDevice physical, const VkDeviceCreateInfo* info,
                                                  const VkAllocationCallbacks* allocator, VkDevice* device) {
  auto* link = static_cast<const VkLayerDeviceCreateInfo*>(info->pNext);
  while (link && !(link->sType == VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO && link->function == VK_LAYER_LINK_INFO)) {
    link = static_cast<const VkLayerDeviceCreateInfo*>(link->pNext);
  }
  if (!link) return VK_ERROR_INITIALIZATION_FAILED;
  PFN_vkGetInstanceProcAddr nextGetInstance = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  PFN_vkGetDeviceProcAddr nextGet = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
  if (VkResult injected = faultAt(kCmd_vkCreateDevice); injected != VK_SUCCESS) return injected;
  const_cast<VkLayerDeviceCreateInfo*>(link)->u.pLayerInfo = link->u.pLayerInfo->pNext;
  VkInstance instance = dispatchOf(physical).instance;
  auto create = reinterpret_cast<PFN_vkCreateDevice>(nextGetInstance(instance, "vkCreateDevice"));
  VkResult result = create(physical, info, allocator, device);
  if (result != VK_SUCCESS) return result;
  Dispatch d;
  d.getDeviceProcAddr = nextGet;
  d.destroyDevice = reinterpret_cast<PFN_vkDestroyDevice>(nextGet(*device, "vkDestroyDevice"));
  d.next.resize(kCommandCount);
  for (uint32_t i = 0; i < kCommandCount; ++i) {
    if (kCommands[i].device) d.next[i] = nextGet(*device, kCommands[i].name);
  }
  std::lock_guard lock(g_dispatchMutex);
  dispatches()[keyOf(*device)] = std::move(d);
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL layerDestroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
  if (device) takeDispatch(device).destroyDevice(device, allocator);
}

PFN_vkVoidFunction own(const char* name) {
  struct Entry {
    const char* name;
    PFN_vkVoidFunction function;
  };
  static const Entry entries[] = {
      {"vkGetInstanceProcAddr", reinterpret_cast<PFN_vkVoidFunction>(layerGetInstanceProcAddr)},
      {"vkGetDeviceProcAddr", reinterpret_cast<PFN_vkVoidFunction>(layerGetDeviceProcAddr)},
      {"vkCreateInstance", reinterpret_cast<PFN_vkVoidFunction>(layerCreateInstance)},
      {"vkDestroyInstance", reinterpret_cast<PFN_vkVoidFunction>(layerDestroyInstance)},
      {"vkCreateDevice", reinterpret_cast<PFN_vkVoidFunction>(layerCreateDevice)},
      {"vkDestroyDevice", reinterpret_cast<PFN_vkVoidFunction>(layerDestroyDevice)},
  };
  for (const Entry& e : entries) {
    if (std::strcmp(e.name, name) == 0) return e.function;
  }
  return nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL layerGetInstanceProcAddr(VkInstance instance, const char* name) {
  if (PFN_vkVoidFunction f = own(name)) return f;
  if (!instance) return nullptr;
  Dispatch& d = dispatchOf(instance);
  const uint32_t id = commandId(name);
  // A wrapper only where the next layer has the command: the program must see what is there.
  if (id < kCommandCount && !kCommands[id].device && d.next[id]) return kWrappers[id];
  return d.getInstanceProcAddr(instance, name);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL layerGetDeviceProcAddr(VkDevice device, const char* name) {
  if (std::strcmp(name, "vkGetDeviceProcAddr") == 0 || std::strcmp(name, "vkDestroyDevice") == 0) return own(name);
  Dispatch& d = dispatchOf(device);
  const uint32_t id = commandId(name);
  if (id < kCommandCount && kCommands[id].device && d.next[id]) return kWrappers[id];
  return d.getDeviceProcAddr(device, name);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* version) {
  if (!version || version->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT) return VK_ERROR_INITIALIZATION_FAILED;
  if (version->loaderLayerInterfaceVersion > 2) version->loaderLayerInterfaceVersion = 2;
  version->pfnGetInstanceProcAddr = layerGetInstanceProcAddr;
  version->pfnGetDeviceProcAddr = layerGetDeviceProcAddr;
  version->pfnGetPhysicalDeviceProcAddr = nullptr;
  return VK_SUCCESS;
}
