// Recording a prepared frame: its passes in one ordered list (each shadow view's depth, then the
// colour pass's opaque objects, planar shadows and transparent objects), the pipeline key of each
// draw, and the commands.
#include "render/renderer_impl.hpp"

#include "gpu/barriers.hpp"
#include "scene/transform.hpp"

namespace motorka::render {

namespace gi = gpu_interface;

namespace {

void setViewport(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
  VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace

ShadingMode Renderer::Impl::partShading(const Draw& d, uint32_t part) const {
  return frame.parts.empty() ? d.item->shading : frame.parts[part].shading;
}

PipelineKey Renderer::Impl::colorKey(const Draw& d, ShadingMode shading) const {
  PipelineKey key;
  // Points and lines are unlit (their material's colour): NPR's silhouette test needs a surface's
  // normal, so they take Phong's unlit colour, which is the same colour.
  key.shading = isPointsOrLines(d.mesh->topology) && shading == ShadingMode::Npr ? ShadingMode::Phong : shading;
  key.emissionMap = d.item->material.emissionMap != nullptr;
  if (const auto& r = d.item->material.metalRough; r && shading == ShadingMode::Pbr) {
    key.pbrMaps = (r->metallicRoughnessMap ? 1u : 0u) | (r->occlusionMap ? 2u : 0u);
  }
  // Gouraud lights its vertices with their own normals: a normal map is for the per-pixel modes.
  key.normalMapped = shading != ShadingMode::Gouraud && d.item->material.normalMap && d.mesh->hasTangents;
  key.textured = d.item->texture != nullptr || key.emissionMap || key.pbrMaps != 0 || key.normalMapped;  // maps need the texture coordinates
  key.vertexColours = d.mesh->hasColours;
  key.skinned = !d.item->jointMatrices.empty() && d.mesh->hasSkin;
  key.morphed = !d.item->morphWeights.empty() && d.mesh->morphTargets > 0;
  key.alpha = d.item->material.alphaCutoff > 0.0f ? AlphaUse::Mask : AlphaUse::Opaque;
  key.cullBack = frame.cullBackFaces && d.item->geometry->closed();
  key.mirrored = key.cullBack && mirrors(d.item->M);
  key.topology = d.mesh->topology;
  key.depthGreater = frame.depthGreater;
  key.depthFormat = frame.depthFormat;
  key.countFragments = frame.count;
  key.deform = d.item->wave.has_value();
  key.shadowLightCount = frame.shadowLightCount;
  key.coneLights = frame.coneLights;
  key.exemptLights = d.exemptLights;
  key.twoSided = !d.item->geometry->closed();
  key.directionalLights = frame.directionalLights;
  key.cubeLightCount = frame.cubeLightCount;
  key.lights = frame.lights;
  return key;
}

PipelineKey Renderer::Impl::opaqueKey(const Draw& d, uint32_t part) const {
  PipelineKey key = colorKey(d, partShading(d, part));
  if (frame.planar && d.item->planarShadowReceiver) key.stencil = Stencil::Mark;
  return key;
}

PipelineKey Renderer::Impl::transparentKey(const Draw& d, uint32_t part) const {
  PipelineKey key = colorKey(d, partShading(d, part));
  key.blend = true;
  key.alpha = AlphaUse::Blend;
  key.cullBack = false;  // the far side of a transparent solid shows through its near side
  return key;
}

PipelineKey Renderer::Impl::planarShadowKey(const Draw& caster) const {
  PipelineKey key;
  key.pass = Pass::PlanarShadow;
  key.topology = caster.mesh->topology;
  key.depthGreater = frame.depthGreater;
  key.stencil = Stencil::Once;  // each pixel of the receiver darkened once, however many casters cover it
  key.depthFormat = frame.depthFormat;
  key.deform = caster.item->wave.has_value();
  key.skinned = !caster.item->jointMatrices.empty() && caster.mesh->hasSkin;
  key.morphed = !caster.item->morphWeights.empty() && caster.mesh->morphTargets > 0;
  maskedCaster(caster, key);
  return key;
}

// An alpha-masked caster is drawn through its mask (vertex colours only where the mask reads them).
void Renderer::Impl::maskedCaster(const Draw& caster, PipelineKey& key) {
  if (caster.item->material.alphaCutoff > 0.0f) {
    key.alpha = AlphaUse::Mask;
    key.vertexColours = caster.mesh->hasColours;
  }
}

PipelineKey Renderer::Impl::shadowDepthKey(const Draw& caster) const {
  PipelineKey key;
  key.pass = Pass::ShadowDepth;
  key.topology = caster.mesh->topology;
  key.depthFormat = kShadowFormat;
  key.deform = caster.item->wave.has_value();
  // A closed solid's nearest surface seen from the light is a front face, so its back faces
  // cannot change the map: culled, they cost no binning or rasterization.
  key.cullBack = frame.cullBackFaces && caster.item->geometry->closed();
  key.mirrored = key.cullBack && mirrors(caster.item->M);
  key.skinned = !caster.item->jointMatrices.empty() && caster.mesh->hasSkin;
  key.morphed = !caster.item->morphWeights.empty() && caster.mesh->morphTargets > 0;
  maskedCaster(caster, key);
  return key;
}

void Renderer::Impl::Frame::reset() {
  std::vector<DrawItem> keptItems = std::move(items);
  std::vector<Draw> keptOpaque = std::move(opaque), keptTransparent = std::move(transparent), keptCasters = std::move(casters);
  std::vector<gpu_interface::ObjectData> keptObjects = std::move(objects);
  *this = Frame{};
  objects = std::move(keptObjects);
  items = std::move(keptItems);
  opaque = std::move(keptOpaque);
  transparent = std::move(keptTransparent);
  casters = std::move(keptCasters);
  for (auto* list : {&opaque, &transparent, &casters}) list->clear();
  items.clear();
}

std::vector<Renderer::Impl::PassRef> Renderer::Impl::passes() const {
  std::vector<PassRef> list;
  for (uint32_t view = 0; view < frame.viewCasters.size(); ++view) {
    if (!frame.viewCasters[view].empty()) list.push_back({FramePass::ShadowView, view});  // skipped: read as lit
  }
  // The colour pass once, or once per part of a split view.
  for (uint32_t part = 0; part < std::max<size_t>(frame.parts.size(), 1); ++part) {
    list.push_back({FramePass::Opaque, 0, part});
    if (frame.planar) list.push_back({FramePass::PlanarShadow, 0, part});
    list.push_back({FramePass::Transparent, 0, part});
  }
  return list;
}

size_t Renderer::Impl::drawCount(const PassRef& pass) const {
  switch (pass.kind) {
    case FramePass::ShadowView: return frame.viewCasters[pass.view].size();
    case FramePass::Opaque: return frame.opaque.size();
    case FramePass::PlanarShadow: return frame.casters.size();
    case FramePass::Transparent: return frame.transparent.size();
  }
  return 0;
}

Renderer::Impl::PassDraw Renderer::Impl::passDraw(const PassRef& pass, size_t k) const {
  switch (pass.kind) {
    case FramePass::ShadowView: {
      const Draw& d = frame.casters[frame.viewCasters[pass.view][k]];
      return {&d, shadowDepthKey(d), frame.shadow.views[pass.view] * d.item->M, frame.viewCasterLevels[pass.view][k]};
    }
    case FramePass::Opaque: return {&frame.opaque[k], opaqueKey(frame.opaque[k], pass.part), frame.opaque[k].cameraClip};
    // The course's ShadowShader: every caster flattened onto the plane from the light, dark, only
    // where the plane was drawn, each pixel once.
    case FramePass::PlanarShadow: {
      const Draw& d = frame.casters[k];
      return {&d, planarShadowKey(d), frame.planarClip * d.item->M};
    }
    case FramePass::Transparent:
      return {&frame.transparent[k], transparentKey(frame.transparent[k], pass.part), frame.transparent[k].cameraClip};
  }
  throw std::logic_error("unknown pass");
}

VkPipeline Renderer::Impl::firstPipeline(const std::vector<PassRef>& list) {
  for (const PassRef& pass : list) {
    if (drawCount(pass) > 0) return pipelines->get(passDraw(pass, 0).key);
  }
  return VK_NULL_HANDLE;
}

void Renderer::Impl::beginShadowView(VkCommandBuffer cmd, uint32_t view) {
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = shadowMaps->layerView(frame.viewLayer[view]);
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {0.0f, 0};  // reversed-Z: far
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {frame.shadowSize, frame.shadowSize}};
  rendering.layerCount = 1;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  setViewport(cmd, frame.shadowSize, frame.shadowSize);
}

void Renderer::Impl::beginColorPass(VkCommandBuffer cmd, uint32_t part) {
  const bool split = !frame.parts.empty();
  const uint32_t x = split ? frame.parts[part].x : 0;
  // The first part's pass covers the whole image, so that the dividers are cleared too; each
  // later part's covers its own rectangle, cleared as a frame of its own would be.
  const bool whole = part == 0;
  if (whole) target->beginFrame(cmd);
  const glm::vec4 background = split && whole ? frame.divider : frame.clearColor;
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = target->color().view.get();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{background.r, background.g, background.b, background.a}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = target->depth().view.get();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {frame.clearDepth, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = whole ? VkRect2D{{0, 0}, {frame.width, frame.height}} : VkRect2D{{int32_t(x), 0}, {frame.partWidth, frame.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  rendering.pStencilAttachment = target->hasStencil() ? &depth : nullptr;
  vkCmdBeginRendering(cmd, &rendering);
  if (split && whole) {
    VkClearAttachment clear{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
    clear.clearValue.color = {{frame.clearColor.r, frame.clearColor.g, frame.clearColor.b, frame.clearColor.a}};
    const VkClearRect rect{{{int32_t(x), 0}, {frame.partWidth, frame.height}}, 0, 1};
    vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
  }
  VkViewport viewport{float(x), 0.0f, float(frame.partWidth), float(frame.height), 0.0f, 1.0f};
  VkRect2D scissor{{int32_t(x), 0}, {frame.partWidth, frame.height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void Renderer::Impl::record(VkCommandBuffer cmd, bool readback, const std::function<void(VkCommandBuffer)>& beforeReadback) {
  Slot& slot = frames[frame.slot];
  const uint32_t firstQuery = kQueriesPerSlot * frame.slot;
  const uint32_t split = uint32_t(frame.parts.size());
  const std::vector<PassRef> passes = this->passes();
  // lavapipe (Mesa 22.3) begins each command buffer with no sample count and sets the framebuffer
  // again at the first pipeline bind, which hands the clears of a pass begun before it to the
  // rasterizer as a scene of their own: every tile cleared, then every tile drawn. With the first
  // pipeline bound before the first pass begins, each tile is cleared and drawn in one visit
  // (docs/performance.md). Binding it again later changes nothing.
  if (VkPipeline first = firstPipeline(passes)) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, first);
  if (frame.timed) {
    vkCmdResetQueryPool(cmd, timestamps.get(), firstQuery, kQueriesPerSlot);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_NONE, timestamps.get(), firstQuery);
  }
  size_t instances = 0;  // at most every draw of every pass (before the set is bound: it may grow)
  for (const PassRef& pass : passes) instances += drawCount(pass);
  if (frame.instancing) bindInstances(cmd, slot, instances);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), 0, 1, &slot.set, 0, nullptr);
  const bool shadowViews = passes.front().kind == FramePass::ShadowView;
  if (shadowViews) {
    // The depth pass's vertex stage declares set 2 too: the stand-in while the maps are written.
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), MOTORKA_SET_SHADOW_MAPS, 1,
                            &standInSet, 0, nullptr);
    shadowMaps->beginWriting(cmd);
  }
  DrawState state;
  std::vector<PassDraw>& list = passList;
  for (const PassRef& pass : passes) {
    if (pass.kind == FramePass::ShadowView) {
      beginShadowView(cmd, pass.view);
    } else if (pass.kind == FramePass::Opaque) {  // a colour pass begins (the first: the maps are done)
      if (pass.part == 0) {
        if (shadowViews) shadowMaps->beginReading(cmd);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), MOTORKA_SET_SHADOW_MAPS, 1,
                                &slot.shadowSet, 0, nullptr);
        if (frame.timed && split) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps.get(), firstQuery + 2);
      }
      beginColorPass(cmd, pass.part);
      state = DrawState{VK_NULL_HANDLE, VK_NULL_HANDLE, nullptr, VK_NULL_HANDLE, state.instances};
    }
    list.clear();
    for (size_t k = 0, n = drawCount(pass); k < n; ++k) list.push_back(passDraw(pass, k));
    for (size_t k = 0; k < list.size();) {
      size_t end = k + 1;
      while (frame.instancing && end < list.size() && sameBatch(list[k], list[end])) ++end;
      draw(cmd, &list[k], uint32_t(end - k), state);
      for (; k < end; ++k) {
        if (pass.kind == FramePass::ShadowView) {
          ++stats.shadowDraws;
          stats.shadowTriangles += list[k].level ? list[k].level->level.triangles : list[k].draw->mesh->triangleCount;
        }
        stats.planarShadows += pass.kind == FramePass::PlanarShadow ? 1 : 0;
      }
    }
    if (pass.kind == FramePass::ShadowView) {
      vkCmdEndRendering(cmd);
      ++stats.shadowViews;
    }
    if (pass.kind == FramePass::Transparent) {  // a colour pass ends
      vkCmdEndRendering(cmd);
      if (frame.timed && split) {
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps.get(), firstQuery + 3 + pass.part);
      }
    }
  }
  if (state.instances > 0) gpu::flush(ctx, slot.instanceBuffer);
  slot.timedParts = frame.timed ? split : 0;
  if (beforeReadback) beforeReadback(cmd);
  if (readback) target->recordReadback(cmd);
  if (frame.timed) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps.get(), firstQuery + 1);
  if (frame.count) {
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  }
  stats.pipelines = pipelines->size();
  stats.pipelineMilliseconds = pipelines->creationMilliseconds();
}

}  // namespace motorka::render
