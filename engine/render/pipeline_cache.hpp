#pragma once
// One pipeline per key a scene actually uses, built on first use and kept.
#include "geometry/mesh_data.hpp"
#include "gpu/pipeline.hpp"
#include "scene/shading_model.hpp"

#include <map>

namespace motorka::render {

enum class Pass { Color, ShadowDepth, PlanarShadow };
enum class Stencil {
  None,
  Mark,  // write 1 where drawn (the shadow plane)
  Once,  // draw only where 1, then bump it to 2: each pixel darkened once (planar shadows)
};

// How a colour pass uses the fragment's alpha (MOTORKA_ALPHA_* in interface.h).
enum class AlphaUse { Opaque, Blend, Mask };

struct PipelineKey {
  Pass pass = Pass::Color;
  ShadingMode shading = ShadingMode::Phong;
  bool textured = false;
  bool vertexColours = false;  // the mesh has them: binding 1, the *_coloured variants
  bool skinned = false;        // binding 2 and the *_skinned vertex stages
  bool morphed = false;        // morph targets: the *_morphed vertex stages (after _skinned)
  AlphaUse alpha = AlphaUse::Opaque;
  bool emissionMap = false;  // textured: the emission is multiplied by the emission map
  uint32_t pbrMaps = 0;      // pbr, textured: MOTORKA_SPEC_PBR_MAPS's bits
  bool normalMapped = false;  // per pixel, textured: the normal map and the mesh's tangents (kTangentBinding)
  bool cullBack = false;
  bool mirrored = false;  // the object's transform mirrors: its front faces wind clockwise
  Topology topology = Topology::TriangleStrips;
  bool depthGreater = true;  // reversed-Z
  bool blend = false;        // transparent: alpha blended, no depth writes
  Stencil stencil = Stencil::None;
  bool deform = false;      // the vertex stage evaluates the course's flag
  bool twoSided = false;    // an open surface: the normal turns toward the viewer
  bool countFragments = false;
  bool instanced = false;   // per-instance data as vertex attributes (the *_instanced vertex stages)
  uint32_t shadowLightCount = 0;  // lights 0 .. n-1 look up shadow maps (the others' lookups are compiled out)
  uint32_t coneLights = 0;    // bit i: light i has the angle test (else it is compiled out)
  uint32_t exemptLights = 0;  // bit i: light i's angle test is "faces the light" on this object (its housing)
  uint32_t directionalLights = 0;  // bit i: light i is directional (its direction is the same everywhere)
  uint32_t cubeLightCount = 0;    // of those, lights 0 .. n-1 have a cube of them
  uint32_t lights = 0;        // the frame's light count, compiled in as the lighting loops' bound
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  auto operator<=>(const PipelineKey&) const = default;
};

class PipelineCache {
 public:
  // cachePath: the file the driver's pipeline cache persists in (empty: in memory only).
  PipelineCache(const gpu::Context& ctx, VkPipelineLayout layout, const std::string& cachePath);
  VkPipeline get(const PipelineKey& key);
  size_t size() const { return pipelines_.size(); }
  bool loadedFromDisk() const { return driverCache_.loaded(); }
  // Wall time spent in vkCreateGraphicsPipelines so far: what a warm cache could save at most.
  double creationMilliseconds() const { return creationMs_; }

 private:
  const gpu::Context& ctx_;
  VkPipelineLayout layout_;
  VkShaderModule module(const std::string& name);

  std::map<std::string, gpu::UniqueShaderModule> modules_;  // the variants in use, loaded on first use
  gpu::PersistentPipelineCache driverCache_;
  std::map<PipelineKey, gpu::UniquePipeline> pipelines_;
  double creationMs_ = 0.0;
};

}  // namespace motorka::render
