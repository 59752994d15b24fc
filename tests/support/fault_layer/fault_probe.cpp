// A tiny Vulkan program for the fault layer's test: it makes a known list of fallible calls and
// prints each one's result ("command<TAB>VK_..."), one line per call, in order. A failed instance,
// physical-device list or device ends it (nothing after could be made); any other failure only
// skips what needed the failed object, so that every later call still shows that it was not failed.
#include <vulkan/vulkan.h>

#include <cstdio>
#include <vector>

namespace {

const char* name(VkResult r) {
  switch (r) {
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    default: return "other";
  }
}

bool report(const char* call, VkResult r) {
  std::printf("%s\t%s\n", call, name(r));
  return r == VK_SUCCESS;
}

}  // namespace

int main() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instanceInfo.pApplicationInfo = &app;
  VkInstance instance;
  if (!report("vkCreateInstance", vkCreateInstance(&instanceInfo, nullptr, &instance))) return 0;

  uint32_t count = 0;
  if (!report("vkEnumeratePhysicalDevices", vkEnumeratePhysicalDevices(instance, &count, nullptr)) || count == 0) {
    vkDestroyInstance(instance, nullptr);
    return 0;
  }
  std::vector<VkPhysicalDevice> physical(count);
  if (!report("vkEnumeratePhysicalDevices", vkEnumeratePhysicalDevices(instance, &count, physical.data()))) {
    vkDestroyInstance(instance, nullptr);
    return 0;
  }

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  VkDevice device;
  if (!report("vkCreateDevice", vkCreateDevice(physical[0], &deviceInfo, nullptr, &device))) {
    vkDestroyInstance(instance, nullptr);
    return 0;
  }

  VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bufferInfo.size = 256;
  bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  VkBuffer buffers[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
  for (VkBuffer& b : buffers) {
    if (!report("vkCreateBuffer", vkCreateBuffer(device, &bufferInfo, nullptr, &b))) b = VK_NULL_HANDLE;
  }
  VkMemoryAllocateInfo memoryInfo{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  memoryInfo.allocationSize = 4096;
  memoryInfo.memoryTypeIndex = 0;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  if (!report("vkAllocateMemory", vkAllocateMemory(device, &memoryInfo, nullptr, &memory))) memory = VK_NULL_HANDLE;
  if (memory && buffers[0]) report("vkBindBufferMemory", vkBindBufferMemory(device, buffers[0], memory, 0));

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  if (report("vkCreateFence", vkCreateFence(device, &fenceInfo, nullptr, &fence))) {
    report("vkWaitForFences", vkWaitForFences(device, 1, &fence, VK_TRUE, 0));
    report("vkResetFences", vkResetFences(device, 1, &fence));
  }
  report("vkDeviceWaitIdle", vkDeviceWaitIdle(device));

  vkDestroyFence(device, fence, nullptr);
  vkFreeMemory(device, memory, nullptr);
  for (VkBuffer b : buffers) vkDestroyBuffer(device, b, nullptr);
  vkDestroyDevice(device, nullptr);
  vkDestroyInstance(instance, nullptr);
  return 0;
}
