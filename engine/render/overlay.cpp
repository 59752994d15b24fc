#include "render/overlay_impl.hpp"

#include "gpu/error.hpp"
#include "gpu/offscreen_target.hpp"
#include "render/renderer_impl.hpp"

#include <imgui.h>
#include <imgui_impl_vulkan.h>
#include <stdexcept>
#include <cstring>
#include <unordered_set>

namespace motorka::render {

namespace {

// Dear ImGui's backend reports a failed call by its result alone: its fallible calls go through
// Recorded<>, which keeps the failed command, so that the error line can name it.
PFN_vkVoidFunction g_imguiFailedCall = nullptr;

template <auto Fn>
struct Recorded;
template <class... A, VkResult (*Fn)(A...)>
struct Recorded<Fn> {
  static VKAPI_ATTR VkResult VKAPI_CALL call(A... a) {
    const VkResult result = Fn(a...);
    if (result != VK_SUCCESS) g_imguiFailedCall = reinterpret_cast<PFN_vkVoidFunction>(Fn);
    return result;
  }
};

// The backend frees a buffer and its memory before it makes larger ones; when making them fails it
// keeps the freed handles and frees them again at shutdown. Its buffers and memory go through
// these, which free only what is still alive.
std::unordered_set<VkBuffer> g_imguiBuffers;
std::unordered_set<VkDeviceMemory> g_imguiMemory;

VKAPI_ATTR VkResult VKAPI_CALL createBufferForImGui(VkDevice device, const VkBufferCreateInfo* info,
                                                   const VkAllocationCallbacks* allocator, VkBuffer* buffer) {
  const VkResult result = Recorded<vkCreateBuffer>::call(device, info, allocator, buffer);
  if (result == VK_SUCCESS) g_imguiBuffers.insert(*buffer);
  return result;
}
VKAPI_ATTR void VKAPI_CALL destroyBufferForImGui(VkDevice device, VkBuffer buffer, const VkAllocationCallbacks* allocator) {
  if (g_imguiBuffers.erase(buffer)) vkDestroyBuffer(device, buffer, allocator);
}
VKAPI_ATTR VkResult VKAPI_CALL allocateMemoryForImGui(VkDevice device, const VkMemoryAllocateInfo* info,
                                                     const VkAllocationCallbacks* allocator, VkDeviceMemory* memory) {
  const VkResult result = Recorded<vkAllocateMemory>::call(device, info, allocator, memory);
  if (result == VK_SUCCESS) g_imguiMemory.insert(*memory);
  return result;
}
VKAPI_ATTR void VKAPI_CALL freeMemoryForImGui(VkDevice device, VkDeviceMemory memory, const VkAllocationCallbacks* allocator) {
  if (g_imguiMemory.erase(memory)) vkFreeMemory(device, memory, allocator);
}

struct ImGuiFunction {
  const char* name;
  PFN_vkVoidFunction ours;    // what the backend calls
  PFN_vkVoidFunction vulkan;  // the command it stands for
};
#define MOTORKA_RECORDED(f) \
  {#f, reinterpret_cast<PFN_vkVoidFunction>(&Recorded<f>::call), reinterpret_cast<PFN_vkVoidFunction>(f)}
const ImGuiFunction kImGuiFunctions[] = {
    {"vkCreateBuffer", reinterpret_cast<PFN_vkVoidFunction>(createBufferForImGui), reinterpret_cast<PFN_vkVoidFunction>(vkCreateBuffer)},
    {"vkDestroyBuffer", reinterpret_cast<PFN_vkVoidFunction>(destroyBufferForImGui), nullptr},
    {"vkAllocateMemory", reinterpret_cast<PFN_vkVoidFunction>(allocateMemoryForImGui), reinterpret_cast<PFN_vkVoidFunction>(vkAllocateMemory)},
    {"vkFreeMemory", reinterpret_cast<PFN_vkVoidFunction>(freeMemoryForImGui), nullptr},
    MOTORKA_RECORDED(vkAllocateDescriptorSets),
    MOTORKA_RECORDED(vkBindBufferMemory),
    MOTORKA_RECORDED(vkBindImageMemory),
    MOTORKA_RECORDED(vkCreateDescriptorSetLayout),
    MOTORKA_RECORDED(vkCreateGraphicsPipelines),
    MOTORKA_RECORDED(vkCreateImage),
    MOTORKA_RECORDED(vkCreateImageView),
    MOTORKA_RECORDED(vkCreatePipelineLayout),
    MOTORKA_RECORDED(vkCreateSampler),
    MOTORKA_RECORDED(vkCreateShaderModule),
    MOTORKA_RECORDED(vkFlushMappedMemoryRanges),
    MOTORKA_RECORDED(vkMapMemory),
};
#undef MOTORKA_RECORDED

PFN_vkVoidFunction imguiFunction(const char* name, void* user) {
  const gpu::Context& ctx = *static_cast<const gpu::Context*>(user);
  for (const ImGuiFunction& f : kImGuiFunctions) {
    if (std::strcmp(f.name, name) == 0) return f.ours;
  }
  PFN_vkVoidFunction f = vkGetDeviceProcAddr(ctx.device(), name);
  return f ? f : vkGetInstanceProcAddr(ctx.instance(), name);
}

void checkImGuiResult(VkResult result) {
  if (result >= 0) return;
  const char* call = "a call";
  for (const ImGuiFunction& f : kImGuiFunctions) {
    if (f.vulkan && f.vulkan == g_imguiFailedCall) call = f.name;
  }
  g_imguiFailedCall = nullptr;
  throw gpu::VulkanError(result, std::string(call) + " (Dear ImGui's overlay): " + gpu::describeResult(result),
                         std::string("imgui_impl_vulkan:") + call);
}
}  // namespace

Overlay::Impl::Impl(gpu::Context& context) : ctx(context) {
  if (!ImGui::GetCurrentContext()) throw std::logic_error("Overlay needs a current ImGui context");
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  poolInfo.maxSets = 4;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &size;
  VkDescriptorPool handle;
  MOTORKA_VK(vkCreateDescriptorPool(ctx.device(), &poolInfo, nullptr, &handle), "overlay descriptor pool");
  pool = gpu::UniqueDescriptorPool(ctx.device(), handle);

  // One subpass that keeps the finished frame (load, store) and leaves it as it found it.
  VkAttachmentDescription color{};
  color.format = gpu::kColorFormat;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  // The frame's own writes come first; what follows (the blit, the readback) waits on this pass's
  // colour writes with its own barrier.
  VkSubpassDependency before{};
  before.srcSubpass = VK_SUBPASS_EXTERNAL;
  before.dstSubpass = 0;
  before.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  before.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  before.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  before.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo passInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  passInfo.attachmentCount = 1;
  passInfo.pAttachments = &color;
  passInfo.subpassCount = 1;
  passInfo.pSubpasses = &subpass;
  passInfo.dependencyCount = 1;
  passInfo.pDependencies = &before;
  VkRenderPass pass;
  MOTORKA_VK(vkCreateRenderPass(ctx.device(), &passInfo, nullptr, &pass), "overlay render pass");
  renderPass = gpu::UniqueRenderPass(ctx.device(), pass);

  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = ctx.instance();
  init.PhysicalDevice = ctx.physicalDevice();
  init.Device = ctx.device();
  init.QueueFamily = ctx.queueFamily();
  init.Queue = ctx.queue();
  init.DescriptorPool = pool.get();
  init.Subpass = 0;
  init.MinImageCount = kFramesInFlight;
  init.ImageCount = kFramesInFlight;  // its vertex buffers rotate with the Presenter's frames
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = checkImGuiResult;
  if (!ImGui_ImplVulkan_LoadFunctions(imguiFunction, &ctx)) throw std::runtime_error("the overlay's Vulkan functions did not load");
  try {
    if (!ImGui_ImplVulkan_Init(&init, renderPass.get())) throw std::runtime_error("the overlay's Vulkan backend did not start");
    ctx.submitAndWait("uploading the overlay's font", [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
  } catch (...) {
    shutDownBackend();  // a constructor that throws runs no destructor
    throw;
  }
}

void Overlay::Impl::shutDownBackend() {
  // The backend's data is there from the start of its Init, before any object it makes.
  if (ImGui::GetIO().BackendRendererUserData) ImGui_ImplVulkan_Shutdown();
}

Overlay::Impl::~Impl() {
  vkDeviceWaitIdle(ctx.device());
  shutDownBackend();
}

void Overlay::Impl::record(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent) {
  ImDrawData* data = ImGui::GetDrawData();
  if (!data || data->CmdListsCount == 0) return;
  if (view != framebufferView || extent.width != framebufferExtent.width || extent.height != framebufferExtent.height) {
    // A new target (the window was resized): the old framebuffer may still be in flight.
    vkDeviceWaitIdle(ctx.device());
    framebuffer.reset();
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = renderPass.get();
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer handle;
    MOTORKA_VK(vkCreateFramebuffer(ctx.device(), &info, nullptr, &handle),
               "overlay framebuffer, " + std::to_string(extent.width) + "x" + std::to_string(extent.height));
    framebuffer = gpu::UniqueFramebuffer(ctx.device(), handle);
    framebufferView = view;
    framebufferExtent = extent;
  }
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = renderPass.get();
  begin.framebuffer = framebuffer.get();
  begin.renderArea = {{0, 0}, extent};
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(data, cmd);
  vkCmdEndRenderPass(cmd);
}

Overlay::Overlay(gpu::Context& ctx) : impl_(std::make_unique<Impl>(ctx)) {}
Overlay::~Overlay() = default;
void Overlay::newFrame() { ImGui_ImplVulkan_NewFrame(); }

}  // namespace motorka::render
