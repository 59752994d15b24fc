#include "gpu/pipeline.hpp"

#include "image/output_file.hpp"

#include "gpu/context.hpp"
#include "gpu/embedded_shaders.hpp"
#include "gpu/error.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <stdexcept>
#include <string>

namespace motorka::gpu {

UniqueShaderModule createShaderModule(const Context& ctx, std::string_view embeddedName) {
  const shaders::Module& module = shaders::find(embeddedName);
  if (module.words.empty() || module.words[0] != 0x07230203u) {
    throw std::runtime_error("embedded shader '" + std::string(embeddedName) + "' is not SPIR-V");
  }
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = module.words.size_bytes();
  info.pCode = module.words.data();
  VkShaderModule handle;
  MOTORKA_VK(vkCreateShaderModule(ctx.device(), &info, nullptr, &handle), "shader " + std::string(embeddedName));
  ctx.name(VK_OBJECT_TYPE_SHADER_MODULE, uint64_t(handle), module.name);
  return UniqueShaderModule(ctx.device(), handle);
}

namespace {

VkPipelineRasterizationStateCreateInfo rasterState(const GraphicsPipelineDesc& desc) {
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cullMode;
  raster.frontFace = desc.frontFace;
  raster.depthBiasEnable = (desc.depthBiasConstant != 0.0f || desc.depthBiasSlope != 0.0f) ? VK_TRUE : VK_FALSE;
  raster.depthBiasConstantFactor = desc.depthBiasConstant;
  raster.depthBiasSlopeFactor = desc.depthBiasSlope;
  raster.lineWidth = 1.0f;
  return raster;
}

VkPipelineDepthStencilStateCreateInfo depthStencilState(const GraphicsPipelineDesc& desc) {
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = desc.depthCompare;
  depth.stencilTestEnable = desc.stencilTest ? VK_TRUE : VK_FALSE;
  depth.front = depth.back = desc.stencil;
  return depth;
}

// Straight (not premultiplied) alpha over: transparent objects, drawn back to front, and planar shadows
// darken what lies beneath them.
VkPipelineColorBlendAttachmentState blendAttachment(const GraphicsPipelineDesc& desc) {
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                         VK_COLOR_COMPONENT_A_BIT;
  if (desc.alphaBlend) {
    blend.blendEnable = VK_TRUE;
    blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.colorBlendOp = VK_BLEND_OP_ADD;
    blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  return blend;
}

}  // namespace

UniquePipeline createGraphicsPipeline(const Context& ctx, const GraphicsPipelineDesc& desc, VkPipelineCache cache) {
  std::vector<VkSpecializationMapEntry> entries;
  for (uint32_t i = 0; i < desc.specialization.values.size(); ++i) {
    entries.push_back({i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
  }
  VkSpecializationInfo spec{uint32_t(entries.size()), entries.data(),
                            desc.specialization.values.size() * sizeof(uint32_t), desc.specialization.values.data()};

  std::vector<VkPipelineShaderStageCreateInfo> stages;
  auto addStage = [&](VkShaderStageFlagBits stage, VkShaderModule module) {
    if (!module) return;
    VkPipelineShaderStageCreateInfo s{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    s.stage = stage;
    s.module = module;
    s.pName = "main";
    s.pSpecializationInfo = entries.empty() ? nullptr : &spec;
    stages.push_back(s);
  };
  addStage(VK_SHADER_STAGE_VERTEX_BIT, desc.vertex);
  addStage(VK_SHADER_STAGE_FRAGMENT_BIT, desc.fragment);

  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertexInput.vertexBindingDescriptionCount = uint32_t(desc.vertexBindings.size());
  vertexInput.pVertexBindingDescriptions = desc.vertexBindings.data();
  vertexInput.vertexAttributeDescriptionCount = uint32_t(desc.vertexAttributes.size());
  vertexInput.pVertexAttributeDescriptions = desc.vertexAttributes.data();

  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = desc.topology;
  assembly.primitiveRestartEnable = desc.primitiveRestart ? VK_TRUE : VK_FALSE;

  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  const VkPipelineRasterizationStateCreateInfo raster = rasterState(desc);

  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  const VkPipelineDepthStencilStateCreateInfo depth = depthStencilState(desc);

  const VkPipelineColorBlendAttachmentState blend = blendAttachment(desc);
  const bool hasColor = desc.colorFormat != VK_FORMAT_UNDEFINED;
  VkPipelineColorBlendStateCreateInfo colorBlend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  colorBlend.attachmentCount = hasColor ? 1 : 0;
  colorBlend.pAttachments = &blend;

  std::array<VkDynamicState, 2> dynamicStates{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = uint32_t(dynamicStates.size());
  dynamic.pDynamicStates = dynamicStates.data();

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = hasColor ? 1 : 0;
  rendering.pColorAttachmentFormats = &desc.colorFormat;
  rendering.depthAttachmentFormat = desc.depthFormat;
  rendering.stencilAttachmentFormat = desc.stencilFormat;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = uint32_t(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &colorBlend;
  info.pDynamicState = &dynamic;
  info.layout = desc.layout;
  VkPipeline handle;
  MOTORKA_VK(vkCreateGraphicsPipelines(ctx.device(), cache, 1, &info, nullptr, &handle), std::string("pipeline ") + desc.name);
  ctx.name(VK_OBJECT_TYPE_PIPELINE, uint64_t(handle), desc.name);
  return UniquePipeline(ctx.device(), handle);
}

PersistentPipelineCache::PersistentPipelineCache(const Context& ctx, std::string path) : ctx_(ctx), path_(std::move(path)) {
  std::vector<char> data;
  if (!path_.empty()) {
    std::ifstream file(path_, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(file), {});
    // The header (Vulkan spec, VkPipelineCacheHeaderVersionOne) must name this device and driver.
    const auto& p = ctx.properties();
    VkPipelineCacheHeaderVersionOne header{};
    if (data.size() >= sizeof header) std::memcpy(&header, data.data(), sizeof header);
    bool matches = data.size() >= sizeof header && header.headerVersion == VK_PIPELINE_CACHE_HEADER_VERSION_ONE &&
                   header.vendorID == p.vendorID && header.deviceID == p.deviceID &&
                   std::memcmp(header.pipelineCacheUUID, p.pipelineCacheUUID, VK_UUID_SIZE) == 0;
    if (!matches) data.clear();
  }
  VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  info.initialDataSize = data.size();
  info.pInitialData = data.empty() ? nullptr : data.data();
  MOTORKA_VK(vkCreatePipelineCache(ctx.device(), &info, nullptr, &cache_),
             "pipeline cache" + (data.empty() ? std::string() : ", " + sizeText(data.size()) + " from " + path_));
  loaded_ = !data.empty();
}

PersistentPipelineCache::~PersistentPipelineCache() {
  if (!path_.empty()) {
    size_t size = 0;
    if (vkGetPipelineCacheData(ctx_.device(), cache_, &size, nullptr) == VK_SUCCESS && size > 0) {
      std::vector<char> data(size);
      if (vkGetPipelineCacheData(ctx_.device(), cache_, &size, data.data()) == VK_SUCCESS) {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
        try {
          writeOutput(path_, [&](std::FILE* file) -> std::string {
            return std::fwrite(data.data(), 1, size, file) == size ? "" : "short write";
          });
        } catch (const std::exception&) {
          // A cache that cannot be saved is only slower next time.
        }
      }
    }
  }
  vkDestroyPipelineCache(ctx_.device(), cache_, nullptr);
}

std::string defaultPipelineCachePath(const Context& ctx) {
  std::filesystem::path dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) dir = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) dir = std::filesystem::path(home) / ".cache";
  else return "";
  char id[64];
  std::snprintf(id, sizeof id, "pipelines-%04x-%04x.bin", ctx.properties().vendorID, ctx.properties().deviceID);
  return (dir / "motorka" / id).string();
}

}  // namespace motorka::gpu
