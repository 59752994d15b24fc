#include "render/pipeline_cache.hpp"

#include <chrono>

#include "gpu/offscreen_target.hpp"
#include "interface.h"
#include "render/gpu_mesh.hpp"

namespace motorka::render {
namespace {

uint32_t shadingConstant(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Gouraud: return MOTORKA_SHADING_GOURAUD;
    case ShadingMode::Npr: return MOTORKA_SHADING_NPR;
    case ShadingMode::Phong: break;
  }
  return MOTORKA_SHADING_PHONG;
}

uint32_t passConstant(Pass pass) {
  switch (pass) {
    case Pass::ShadowDepth: return MOTORKA_PASS_SHADOW_DEPTH;
    case Pass::PlanarShadow: return MOTORKA_PASS_PLANAR_SHADOW;
    case Pass::Color: break;
  }
  return MOTORKA_PASS_COLOR;
}

// Shadow maps: the caster's depth pushed away from the light (reversed-Z: toward 0), by a
// constant and by the polygon's slope, so a lit surface does not shadow itself (acne).
constexpr float kShadowBiasConstant = -2.0f, kShadowBiasSlope = -2.5f;
// Planar shadows lie on the plane they fall on: pulled toward the camera so they do not z-fight.
constexpr float kPlanarBiasConstant = 4.0f, kPlanarBiasSlope = 1.0f;

}  // namespace

PipelineCache::PipelineCache(const gpu::Context& ctx, VkPipelineLayout layout, const std::string& cachePath)
    : ctx_(ctx),
      layout_(layout),
      vertex_(gpu::createShaderModule(ctx, "surface.vert")),
      fragment_(gpu::createShaderModule(ctx, "surface.frag")),
      driverCache_(ctx, cachePath) {}

VkPipeline PipelineCache::get(const PipelineKey& key) {
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return it->second.get();

  gpu::GraphicsPipelineDesc desc;
  desc.vertex = vertex_.get();
  desc.fragment = key.pass == Pass::ShadowDepth ? VK_NULL_HANDLE : fragment_.get();
  desc.layout = layout_;
  desc.specialization.values = {shadingConstant(key.shading), key.textured ? 1u : 0u, passConstant(key.pass),
                                key.countFragments ? 1u : 0u, key.shadowMaps ? 1u : 0u, key.lights};
  desc.vertexBindings = {vertexBinding()};
  desc.vertexAttributes = vertexAttributes();
  desc.topology = key.topology == Topology::Triangles ? VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST
                                                      : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  desc.primitiveRestart = key.topology == Topology::TriangleStrips;
  // Tessellation winds front faces counter-clockwise in world space; the projection's y flip
  // keeps them counter-clockwise in Vulkan's framebuffer coordinates.
  desc.cullMode = key.cullBack ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
  desc.frontFace = key.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
  desc.depthCompare = key.depthGreater ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL;
  desc.depthWrite = !key.blend && key.pass != Pass::PlanarShadow;
  desc.alphaBlend = key.blend || key.pass == Pass::PlanarShadow;
  desc.depthFormat = key.depthFormat;
  desc.stencilFormat = key.depthFormat == gpu::kDepthStencilFormat ? key.depthFormat : VK_FORMAT_UNDEFINED;
  desc.colorFormat = key.pass == Pass::ShadowDepth ? VK_FORMAT_UNDEFINED : gpu::kColorFormat;
  desc.name = key.pass == Pass::ShadowDepth ? "shadow depth" : key.pass == Pass::PlanarShadow ? "planar shadow" : "surface";
  if (key.pass == Pass::ShadowDepth) {
    desc.depthBiasConstant = kShadowBiasConstant;
    desc.depthBiasSlope = kShadowBiasSlope;
  } else if (key.pass == Pass::PlanarShadow) {
    float sign = key.depthGreater ? 1.0f : -1.0f;
    desc.depthBiasConstant = sign * kPlanarBiasConstant;
    desc.depthBiasSlope = sign * kPlanarBiasSlope;
  }
  if (key.stencil != Stencil::None) {
    desc.stencilTest = true;
    VkStencilOpState& s = desc.stencil;
    s.compareMask = s.writeMask = 0xFF;
    s.reference = 1;
    s.failOp = s.depthFailOp = VK_STENCIL_OP_KEEP;
    if (key.stencil == Stencil::Mark) {
      s.compareOp = VK_COMPARE_OP_ALWAYS;
      s.passOp = VK_STENCIL_OP_REPLACE;
    } else {
      s.compareOp = VK_COMPARE_OP_EQUAL;
      s.passOp = VK_STENCIL_OP_INCREMENT_AND_CLAMP;
    }
  }
  auto start = std::chrono::steady_clock::now();
  gpu::UniquePipeline pipeline = gpu::createGraphicsPipeline(ctx_, desc, driverCache_.get());
  creationMs_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return pipelines_.emplace(key, std::move(pipeline)).first->second.get();
}

}  // namespace motorka::render
