#pragma once
// Shader modules from the embedded SPIR-V, and a graphics pipeline builder with readable toggles
// for dynamic rendering (no render pass objects).
#include "gpu/unique.hpp"

#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

namespace motorka::gpu {

class Context;

UniqueShaderModule createShaderModule(const Context& ctx, std::string_view embeddedName);

// Specialization constants for one stage: constant_id i takes values[i] (32-bit each).
struct Specialization {
  std::vector<uint32_t> values;
};

struct GraphicsPipelineDesc {
  VkShaderModule vertex = VK_NULL_HANDLE;
  VkShaderModule fragment = VK_NULL_HANDLE;
  Specialization specialization;  // shared by both stages
  VkPipelineLayout layout = VK_NULL_HANDLE;

  std::vector<VkVertexInputBindingDescription> vertexBindings;
  std::vector<VkVertexInputAttributeDescription> vertexAttributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  bool primitiveRestart = true;

  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  float depthBiasConstant = 0.0f, depthBiasSlope = 0.0f;  // bias enabled when either is non-zero

  bool depthTest = true;
  bool depthWrite = true;
  VkCompareOp depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reversed-Z

  bool alphaBlend = false;  // SRC_ALPHA, ONE_MINUS_SRC_ALPHA

  bool stencilTest = false;
  VkStencilOpState stencil{};  // front and back alike

  VkFormat colorFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: depth-only
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  VkFormat stencilFormat = VK_FORMAT_UNDEFINED;  // the depth format again when it has a stencil
  const char* name = "pipeline";
};

// Viewport and scissor are dynamic state.
UniquePipeline createGraphicsPipeline(const Context& ctx, const GraphicsPipelineDesc& desc,
                                      VkPipelineCache cache = VK_NULL_HANDLE);

// A VkPipelineCache kept in a file between runs: loaded when the file was written by the same
// device and driver (its header says so), saved back on destruction through a temporary file.
// An empty path keeps the cache in memory only.
class PersistentPipelineCache {
 public:
  PersistentPipelineCache(const Context& ctx, std::string path);
  ~PersistentPipelineCache();
  PersistentPipelineCache(const PersistentPipelineCache&) = delete;
  PersistentPipelineCache& operator=(const PersistentPipelineCache&) = delete;
  VkPipelineCache get() const { return cache_; }
  bool loaded() const { return loaded_; }  // the file existed and matched this device

 private:
  const Context& ctx_;
  std::string path_;
  VkPipelineCache cache_ = VK_NULL_HANDLE;
  bool loaded_ = false;
};

// Where the CLI keeps its pipeline cache: $XDG_CACHE_HOME/motorka (or ~/.cache/motorka), one file
// per device; empty when neither is set.
std::string defaultPipelineCachePath(const Context& ctx);

}  // namespace motorka::gpu
