#include "render/pipeline_cache.hpp"

#include <algorithm>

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
    case ShadingMode::Pbr: return MOTORKA_SHADING_PBR;
    case ShadingMode::Phong: break;
  }
  return MOTORKA_SHADING_PHONG;
}

// The shader variants a key draws with (see shaders_glsl/CMakeLists.txt): each mode's vertex
// stage writes only what its fragment stage reads.
std::pair<std::string, std::string> variants(const PipelineKey& key) {
  if (key.pass != Pass::Color && key.alpha == AlphaUse::Mask) {  // cut by the caster's mask
    const std::string coloured = key.vertexColours ? "_coloured" : "";
    return {"depth_masked" + coloured + ".vert",
            (key.pass == Pass::ShadowDepth ? "depth_masked" : "planar_shadow_masked") + coloured + ".frag"};
  }
  if (key.pass == Pass::ShadowDepth) return {"depth.vert", ""};
  if (key.pass == Pass::PlanarShadow) return {"depth.vert", "planar_shadow.frag"};
  std::string base = key.shading == ShadingMode::Gouraud ? "gouraud" : "per_pixel";
  if (key.textured) base += "_textured";
  if (key.shading == ShadingMode::Gouraud) {  // vertex colours are taken in its vertex stage only
    return {base + (key.vertexColours ? "_coloured.vert" : ".vert"), base + (key.countFragments ? "_counting.frag" : ".frag")};
  }
  if (key.vertexColours) base += "_coloured";
  if (key.normalMapped) base += "_normal";  // textured only
  // Per pixel, the lights with one shadow view get their looked-up points from the vertex stage:
  // the variant with exactly that many varyings.
  const uint32_t oneView = key.shadowLightCount - key.cubeLightCount;
  if (oneView > 0) base += "_shadows" + std::to_string(oneView);
  return {base + ".vert", base + (key.countFragments ? "_counting.frag" : ".frag")};
}

// Each value at its MOTORKA_SPEC_* id (the shaders' constant_id).
std::vector<uint32_t> specializationValues(const PipelineKey& key) {
  constexpr uint32_t kSpecCount =
      1 + std::max({MOTORKA_SPEC_SHADING, MOTORKA_SPEC_DEFORM, MOTORKA_SPEC_LIGHTS, MOTORKA_SPEC_SHADOW_LIGHTS,
                    MOTORKA_SPEC_CONE_LIGHTS, MOTORKA_SPEC_EXEMPT_LIGHTS, MOTORKA_SPEC_TWO_SIDED,
                    MOTORKA_SPEC_DIRECTIONAL_LIGHTS, MOTORKA_SPEC_CUBE_LIGHTS, MOTORKA_SPEC_ALPHA, MOTORKA_SPEC_EMISSION_MAP, MOTORKA_SPEC_PBR_MAPS, MOTORKA_SPEC_POINTS});
  std::vector<uint32_t> spec(kSpecCount, 0u);
  spec[MOTORKA_SPEC_SHADING] = shadingConstant(key.shading);
  spec[MOTORKA_SPEC_DEFORM] = key.deform ? 1u : 0u;
  spec[MOTORKA_SPEC_LIGHTS] = key.lights;
  spec[MOTORKA_SPEC_SHADOW_LIGHTS] = key.shadowLightCount;
  spec[MOTORKA_SPEC_CONE_LIGHTS] = key.coneLights;
  spec[MOTORKA_SPEC_EXEMPT_LIGHTS] = key.exemptLights;
  spec[MOTORKA_SPEC_TWO_SIDED] = key.twoSided ? 1u : 0u;
  spec[MOTORKA_SPEC_DIRECTIONAL_LIGHTS] = key.directionalLights;
  spec[MOTORKA_SPEC_CUBE_LIGHTS] = key.cubeLightCount;
  spec[MOTORKA_SPEC_EMISSION_MAP] = key.emissionMap ? 1u : 0u;
  spec[MOTORKA_SPEC_PBR_MAPS] = key.pbrMaps;
  spec[MOTORKA_SPEC_POINTS] = key.topology == Topology::Points ? 1u : 0u;
  spec[MOTORKA_SPEC_ALPHA] = key.alpha == AlphaUse::Mask ? MOTORKA_ALPHA_MASK : key.alpha == AlphaUse::Blend ? MOTORKA_ALPHA_BLEND : MOTORKA_ALPHA_OPAQUE;
  return spec;
}

VkPrimitiveTopology primitiveTopology(Topology t) {
  switch (t) {
    case Topology::Triangles: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    case Topology::Lines: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case Topology::Points: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    case Topology::TriangleStrips: break;
  }
  return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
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
      driverCache_(ctx, cachePath) {}

VkShaderModule PipelineCache::module(const std::string& name) {
  if (name.empty()) return VK_NULL_HANDLE;
  auto it = modules_.find(name);
  if (it == modules_.end()) it = modules_.emplace(name, gpu::createShaderModule(ctx_, name)).first;
  return it->second.get();
}

VkPipeline PipelineCache::get(const PipelineKey& key) {
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return it->second.get();

  gpu::GraphicsPipelineDesc desc;
  auto [vertexName, fragmentName] = variants(key);
  if (key.skinned) vertexName.insert(vertexName.size() - 5, "_skinned");  // before ".vert"
  if (key.morphed) vertexName.insert(vertexName.size() - 5, "_morphed");
  if (key.instanced) vertexName.insert(vertexName.size() - 5, "_instanced");
  desc.vertex = module(vertexName);
  desc.fragment = module(fragmentName);
  desc.layout = layout_;
  desc.specialization.values = specializationValues(key);
  const bool colours = key.vertexColours;
  desc.vertexBindings = vertexBindings(colours, key.skinned, key.normalMapped);
  desc.vertexAttributes = vertexAttributes(colours, key.skinned, key.normalMapped);
  if (key.instanced) {
    // Only what the variant declares: a depth pass's stage reads no M or normal matrix.
    const bool depthOnly = key.pass != Pass::Color;
    desc.vertexBindings.push_back(instanceBinding());
    for (const VkVertexInputAttributeDescription& a : instanceAttributes(depthOnly)) desc.vertexAttributes.push_back(a);
  }
  desc.topology = primitiveTopology(key.topology);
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
