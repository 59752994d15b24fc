// The frame's shadows once its draws are known: the lights in the shaders' order, each view
// cropped to what it must cover, sized to the image and given the casters it sees, and the maps
// those views need. The planning itself is pure (render/shadow_plan.hpp); this is what applies
// it to the renderer's draws and GPU caches.
#include "render/renderer_impl.hpp"

#include "gpu/descriptors.hpp"

#include <algorithm>
#include <bit>

namespace motorka::render {

void Renderer::Impl::orderLights(ShadowPlan& plan, std::vector<Light>& lights) {
  if (plan.cubeLightMask != 0) {
    std::vector<glm::dvec3> corners;
    for (const Draw& d : frame.casters) {
      for (int k = 0; k < 8; ++k) {
        glm::dvec3 p((k & 1) ? d.bounds.hi.x : d.bounds.lo.x, (k & 2) ? d.bounds.hi.y : d.bounds.lo.y,
                     (k & 4) ? d.bounds.hi.z : d.bounds.lo.z);
        corners.push_back(glm::dvec3(d.item->M * glm::dvec4(p, 1.0)));
      }
    }
    encloseCasters(plan, lights, corners);
  }
  // The lights in the shaders' order, and the masks that name them by index with them.
  const std::vector<uint32_t> order = shaderLightOrder(plan);
  plan = reorder(plan, order);
  std::vector<Light> ordered;
  for (uint32_t i : order) ordered.push_back(lights[i]);
  lights = std::move(ordered);
  for (std::vector<Draw>* list : {&frame.opaque, &frame.transparent, &frame.casters}) {
    for (Draw& d : *list) d.exemptLights = reorderMask(d.exemptLights, order);
  }
  for (size_t i = 0; i < lights.size(); ++i) {
    frame.coneLights |= lights[i].testsCone() ? 1u << i : 0u;
    frame.directionalLights |= lights[i].position.w == 0.0f ? 1u << i : 0u;
  }
  frame.shadowLightCount = uint32_t(std::popcount(plan.shadowLightMask));  // lights 0 .. n-1 in this order
  frame.cubeLightCount = uint32_t(std::popcount(plan.cubeLightMask));
}

void Renderer::Impl::bindShadowMaps(Slot& slot) {
  ensureShadowMaps(frame.shadowLayers, frame.shadowSize);
  const ShadowMaps& maps = frame.shadowLayers > 0 ? *shadowMaps : *shadowStandIn;
  if (slot.boundShadows != &maps || slot.shadowGeneration != shadowGeneration) {
    gpu::writeImageDescriptor(ctx, slot.shadowSet, 0, maps.arrayView(), maps.sampler());
    slot.boundShadows = &maps;
    slot.shadowGeneration = shadowGeneration;
  }
}

void Renderer::Impl::planShadowViews(const RenderOptions& options) {
  ShadowPlan& plan = frame.shadow;
  const size_t views = plan.views.size();
  frame.viewCasters.assign(views, {});
  if (views == 0) return;
  std::vector<ShadowReceiver> receivers;
  for (const std::vector<Draw>* list : {&frame.opaque, &frame.transparent}) {
    for (const Draw& d : *list) {
      if (auto r = shadowReceiver(d.item->M, d.cameraClip, d.bounds)) receivers.push_back(std::move(*r));
    }
  }
  // A split view's parts each see the whole view volume: the rule sizes the maps for one part.
  const double pixelsPerNdcArea = double(frame.partWidth) * double(frame.height) / 4.0;
  ShadowResolutionRule rule;
  rule.density = options.shadowDensity;
  rule.cap = std::min(kMaxShadowMapSize, ctx.properties().limits.maxImageDimension2D);
  plan.crop.assign(views, glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
  std::vector<double> sizes;
  for (size_t v = 0; v < views; ++v) {
    cullCasters(v);
    if (frame.viewCasters[v].empty()) continue;
    NdcRect casters;
    for (uint32_t c : frame.viewCasters[v]) {
      casters.add(footprint(plan.views[v] * frame.casters[c].item->M, frame.casters[c].bounds));
    }
    const ShadowCoverage coverage = shadowCoverage(plan.views[v], casters, receivers);
    if (coverage.inView.empty()) {  // its casters shadow nothing that the camera sees
      frame.viewCasters[v].clear();
      continue;
    }
    const ShadowCrop crop = cropShadowView(coverage, pixelsPerNdcArea, rule);
    plan.views[v] = crop.cropFromView * plan.views[v];
    plan.tanHalf[v] *= crop.half;
    plan.crop[v] = crop.rect;
    cullCasters(v);
    sizes.push_back(crop.size);
  }
  // A size the caller fixes is bounded by the device alone; the rule's by its cap.
  frame.shadowSize = options.shadowMapSize > 0 ? std::min(options.shadowMapSize, ctx.properties().limits.maxImageDimension2D)
                                               : shadowMapSize(sizes, rule);
  assignShadowLayers(options.coarseCasters);
}

void Renderer::Impl::cullCasters(size_t view) {
  frame.viewCasters[view].clear();
  for (uint32_t c = 0; c < frame.casters.size(); ++c) {
    const Draw& d = frame.casters[c];
    if (!outsideView(frame.shadow.views[view] * d.item->M, d.bounds)) frame.viewCasters[view].push_back(c);
  }
}

void Renderer::Impl::assignShadowLayers(bool coarseCasters) {
  const size_t views = frame.shadow.views.size();
  // Each light's views that see no caster: skipped, and lit wherever the lookups land in them.
  for (glm::uvec4& info : frame.shadow.perLight) {
    for (uint32_t f = 0; f < info.y; ++f) info.w |= frame.viewCasters[info.x + f].empty() ? 1u << f : 0u;
  }
  // Each caster as coarse as the view's texels allow.
  frame.viewCasterLevels.assign(views, {});
  for (size_t v = 0; v < views; ++v) {
    for (uint32_t c : frame.viewCasters[v]) {
      frame.viewCasterLevels[v].push_back(coarseCasters ? casterLevel(frame.casters[c], frame.shadow.views[v], frame.shadowSize) : nullptr);
    }
  }
  // Only the drawn views get layers of the maps.
  frame.viewLayer.assign(views, 0);
  for (size_t v = 0; v < views; ++v) {
    if (!frame.viewCasters[v].empty()) frame.viewLayer[v] = frame.shadowLayers++;
  }
}

const CasterLevel* Renderer::Impl::casterLevel(const Draw& caster, const glm::dmat4& view, uint32_t size) {
  // A wave moves the vertices in the vertex stage: the grid's straight lines are not straight there.
  if (caster.item->wave.has_value()) return nullptr;
  GpuMesh& gpuMesh = meshes.at(caster.item->geometry.get()).second;
  makeCasterLevels(ctx, gpuMesh, *caster.item->geometry);
  size_t best = gpuMesh.casterLevels.size();
  for (size_t l = 0; l < gpuMesh.casterLevels.size(); ++l) {
    const GridLevel& level = gpuMesh.casterLevels[l].level;
    if ((best == gpuMesh.casterLevels.size() || level.triangles < gpuMesh.casterLevels[best].level.triangles) &&
        deviationInTexels(view, caster.item->M, caster.bounds, level.deviation, level.distance, size) <=
            kCasterDeviationTexels) {
      best = l;
    }
  }
  return best < gpuMesh.casterLevels.size() ? &gpuMesh.casterLevels[best] : nullptr;
}

void Renderer::Impl::ensureShadowMaps(uint32_t views, uint32_t size) {
  // The maps grow and never shrink: a frame draws into the first size x size texels of each layer,
  // so an animation or a resized window does not reallocate them frame after frame.
  if (views == 0 || (shadowMaps && shadowMaps->layers() >= views && shadowMaps->size() >= size)) return;
  if (shadowMaps) views = std::max(views, shadowMaps->layers()), size = std::max(size, shadowMaps->size());
  vkDeviceWaitIdle(ctx.device());  // a frame in flight may still sample the old maps
  shadowMaps.reset();
  shadowMaps.emplace(ctx, size, views, "shadow maps");
  ++shadowGeneration;
}

}  // namespace motorka::render
