#include "render/renderer.hpp"

#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/descriptors.hpp"
#include "gpu/error.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/texture.hpp"
#include "interface.h"
#include "render/gpu_mesh.hpp"
#include "render/pipeline_cache.hpp"
#include "render/shadow_maps.hpp"
#include "scene/shadow_views.hpp"

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace motorka::render {

namespace gi = gpu_interface;

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

struct Push {
  uint32_t objectIndex;
  uint32_t view;  // 0: the camera; k: shadow view k - 1
};

gpu::SamplerDesc samplerFor(TextureFilter filter) {
  switch (filter) {
    case TextureFilter::Nearest: return {VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST};
    case TextureFilter::Linear: return {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST};
    case TextureFilter::Trilinear: return {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR};
  }
  return {};
}

gi::ObjectData objectData(const DrawItem& item, unsigned coneExempt) {
  if (!(item.material.shininess > 0.0f)) throw std::invalid_argument("material shininess must be positive (" + item.name + ")");
  gi::ObjectData o{};
  o.M = glm::mat4(item.M);
  o.Minv = glm::mat4(item.Minv);
  o.ka = glm::vec4(item.material.ka, 1.0f);
  o.kd = glm::vec4(item.material.kd, item.material.alpha);
  o.ks = glm::vec4(item.material.ks, item.material.shininess);
  o.flags = glm::uvec4(coneExempt, item.geometry->closed() ? 0u : MOTORKA_FLAG_TWO_SIDED,
                       item.wave ? MOTORKA_DEFORM_FLAG : 0u, 0u);
  if (item.wave) {
    const FlagShape& f = item.wave->shape;
    o.deform = glm::vec4(float(f.W), float(f.H), float(f.D), float(f.K));
    o.deformPhase = glm::vec4(float(item.wave->phase), 0.0f, 0.0f, 0.0f);
  }
  return o;
}

// What the frame needs from its lights: the shadow views of map-shadowed lights and the planar
// shadow, if any.
struct ShadowPlan {
  std::vector<glm::mat4> views;
  std::vector<glm::uvec4> perLight;  // LightData.shadow
  std::optional<glm::mat4> planar;
};

ShadowPlan planShadows(const Scene& scene, const std::vector<Light>& lights) {
  ShadowPlan plan;
  for (const Light& light : lights) {
    glm::uvec4 info(0);
    if (light.shadow == ShadowTechnique::Map) {
      std::vector<glm::mat4> views = shadowViews(light);
      info = glm::uvec4(uint32_t(plan.views.size()), uint32_t(views.size()), light.hasCone() ? 1u : 0u, 0u);
      plan.views.insert(plan.views.end(), views.begin(), views.end());
    } else if (light.shadow == ShadowTechnique::Planar) {
      if (plan.planar) throw std::invalid_argument("only one light can cast planar shadows");
      plan.planar = planarShadowMatrix(scene.shadowPlane, light.position);
    }
    plan.perLight.push_back(info);
  }
  if (plan.views.size() > MOTORKA_MAX_SHADOW_VIEWS) {
    throw std::invalid_argument("too many shadow views (" + std::to_string(plan.views.size()) + ", at most " +
                                std::to_string(MOTORKA_MAX_SHADOW_VIEWS) + ": a point light takes 6, a cone light 1)");
  }
  return plan;
}

gi::FrameData frameData(const Scene& scene, const std::vector<Light>& lights, const ShadowPlan& plan, float mapSize) {
  if (lights.size() > MOTORKA_MAX_LIGHTS) throw std::invalid_argument("a scene has at most 8 lights");
  gi::FrameData f{};
  f.viewProj = scene.camera.projection() * scene.camera.view();
  f.eye = glm::vec4(scene.camera.eye, 1.0f);
  f.counts = glm::uvec4(uint32_t(lights.size()), 0, 0, 0);
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    f.lights[i] = {glm::vec4(l.La, 0.0f), glm::vec4(l.Le, 0.0f), l.position,
                   glm::vec4(l.coneAxis, l.testsCone() ? l.coneCos : -2.0f), plan.perLight[i]};
  }
  for (size_t i = 0; i < plan.views.size(); ++i) f.shadowViewProj[i] = plan.views[i];
  f.planarShadow = plan.planar.value_or(glm::mat4(1.0f));
  f.shadowParams = glm::vec4(1.0f / mapSize, scene.planarShadowOpacity, 0.0f, 0.0f);
  return f;
}

struct TextureBinding {
  std::shared_ptr<const Texture> source;  // keeps the address from being reused while cached
  gpu::GpuTexture texture;
  VkDescriptorSet set;
};

}  // namespace

struct Renderer::Impl {
  gpu::Context& ctx;
  gpu::UniqueDescriptorSetLayout setLayout, textureLayout, shadowLayout;
  gpu::UniquePipelineLayout pipelineLayout;
  gpu::UniqueDescriptorPool pool;
  VkDescriptorSet set = VK_NULL_HANDLE;
  // Set 2: the stand-in while drawing shadow maps (the depth pass's vertex stage declares the
  // sampler too), the shadow maps when shading.
  VkDescriptorSet standInSet = VK_NULL_HANDLE, shadowSet = VK_NULL_HANDLE;
  std::vector<gpu::UniqueDescriptorPool> texturePools;
  uint32_t texturePoolFree = 0;
  std::unordered_map<const Texture*, TextureBinding> textures;
  std::optional<TextureBinding> white;  // bound for untextured objects
  gpu::Buffer frameBuffer;
  gpu::Buffer counterBuffer;
  gpu::Buffer objectBuffer;
  size_t objectCapacity = 0;
  std::optional<PipelineCache> pipelines;
  // Holding the geometry keeps its address from being reused by another while the mesh is cached.
  std::unordered_map<const Geometry*, std::pair<std::shared_ptr<const Geometry>, GpuMesh>> meshes;
  std::optional<ShadowMaps> shadowStandIn;  // one texel, bound when no light casts map shadows
  std::optional<ShadowMaps> shadowMaps;
  const ShadowMaps* boundShadows = nullptr;
  std::optional<gpu::OffscreenTarget> target;
  FrameStats stats;

  explicit Impl(gpu::Context& context) : ctx(context) {
    setLayout = gpu::createDescriptorSetLayout(
        ctx, {{MOTORKA_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kStages, nullptr},
              {MOTORKA_BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kStages, nullptr},
              {MOTORKA_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    shadowLayout = gpu::createDescriptorSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kStages, nullptr}});
    textureLayout = gpu::createDescriptorSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    pipelineLayout = gpu::createPipelineLayout(ctx, {setLayout.get(), textureLayout.get(), shadowLayout.get()},
                                               {{kStages, 0, sizeof(Push)}});
    pool = gpu::createDescriptorPool(ctx, 3,
                                     {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                                      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2}});
    set = gpu::allocateDescriptorSet(ctx, pool.get(), setLayout.get());
    standInSet = gpu::allocateDescriptorSet(ctx, pool.get(), shadowLayout.get());
    shadowSet = gpu::allocateDescriptorSet(ctx, pool.get(), shadowLayout.get());
    frameBuffer = gpu::createHostBuffer(ctx, sizeof(gi::FrameData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame data");
    gpu::writeBufferDescriptor(ctx, set, MOTORKA_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frameBuffer.get());
    counterBuffer = gpu::createHostBuffer(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "counters", /*forReading=*/true);
    gpu::writeBufferDescriptor(ctx, set, MOTORKA_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, counterBuffer.get());
    pipelines.emplace(ctx, pipelineLayout.get());
    Image8 texel(1, 1);
    texel.set(0, 0, {255, 255, 255, 255});
    white.emplace(makeBinding(nullptr, texel, false, TextureFilter::Nearest));
    shadowStandIn.emplace(ctx, 1, 1);
    ctx.submitAndWait([&](VkCommandBuffer cmd) { shadowStandIn->clearForReading(cmd); });
    gpu::writeImageDescriptor(ctx, standInSet, 0, shadowStandIn->arrayView(), shadowStandIn->sampler());
    bindShadows(*shadowStandIn);
  }

  void bindShadows(const ShadowMaps& maps) {
    if (boundShadows == &maps) return;
    gpu::writeImageDescriptor(ctx, shadowSet, 0, maps.arrayView(), maps.sampler());
    boundShadows = &maps;
  }

  TextureBinding makeBinding(std::shared_ptr<const Texture> source, const Image8& pixels, bool mipmaps,
                             TextureFilter filter) {
    constexpr uint32_t kSetsPerPool = 64;
    if (texturePoolFree == 0) {
      texturePools.push_back(
          gpu::createDescriptorPool(ctx, kSetsPerPool, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSetsPerPool}}));
      texturePoolFree = kSetsPerPool;
    }
    --texturePoolFree;
    TextureBinding b{std::move(source), gpu::createTexture(ctx, pixels, mipmaps, samplerFor(filter), "texture"),
                     gpu::allocateDescriptorSet(ctx, texturePools.back().get(), textureLayout.get())};
    gpu::writeImageDescriptor(ctx, b.set, 0, b.texture.image.view.get(), b.texture.sampler.get());
    return b;
  }

  VkDescriptorSet textureSet(const std::shared_ptr<const Texture>& texture) {
    if (!texture) return white->set;
    auto it = textures.find(texture.get());
    if (it == textures.end()) {
      it = textures.emplace(texture.get(), makeBinding(texture, texture->image, texture->mipmaps, texture->filter)).first;
    }
    return it->second.set;
  }

  void reserveObjects(size_t count) {
    if (count <= objectCapacity && objectBuffer.get()) return;
    objectCapacity = std::max<size_t>(count, 16);
    objectBuffer = gpu::createHostBuffer(ctx, objectCapacity * sizeof(gi::ObjectData),
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "object data");
    gpu::writeBufferDescriptor(ctx, set, MOTORKA_BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, objectBuffer.get());
  }

  const GpuMesh& mesh(const std::shared_ptr<const Geometry>& geometry) {
    auto it = meshes.find(geometry.get());
    if (it == meshes.end()) {
      it = meshes.emplace(geometry.get(), std::make_pair(geometry, uploadMesh(ctx, geometry->mesh()))).first;
    }
    return it->second.second;
  }

  void ensureTarget(uint32_t width, uint32_t height, VkFormat depthFormat) {
    const auto& limits = ctx.properties().limits;
    if (width > limits.maxImageDimension2D || height > limits.maxImageDimension2D) {
      throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                  " exceeds the device's limit of " + std::to_string(limits.maxImageDimension2D));
    }
    if (target && target->extent().width == width && target->extent().height == height &&
        target->depthFormat() == depthFormat) {
      return;
    }
    target.reset();
    target.emplace(ctx, VkExtent2D{width, height}, depthFormat);
  }

  void ensureShadowMaps(uint32_t views, uint32_t size) {
    if (views == 0) {
      bindShadows(*shadowStandIn);
      return;
    }
    if (!shadowMaps || shadowMaps->layers() != views || shadowMaps->size() != size) {
      boundShadows = nullptr;
      shadowMaps.reset();
      shadowMaps.emplace(ctx, size, views);
    }
    bindShadows(*shadowMaps);
  }

  struct Draw {
    uint32_t index;  // into the object buffer
    const GpuMesh* mesh;
    VkDescriptorSet texture;
    const DrawItem* item;
  };

  void draw(VkCommandBuffer cmd, const Draw& d, VkPipeline pipeline, uint32_t view, VkPipeline& bound,
            VkDescriptorSet& boundTexture) {
    if (pipeline != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      bound = pipeline;
    }
    if (d.texture != boundTexture) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), MOTORKA_SET_TEXTURE, 1,
                              &d.texture, 0, nullptr);
      boundTexture = d.texture;
    }
    Push push{d.index, view};
    vkCmdPushConstants(cmd, pipelineLayout.get(), kStages, 0, sizeof push, &push);
    VkDeviceSize offset = 0;
    VkBuffer vb = d.mesh->vertices.get();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, d.mesh->indices.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, d.mesh->indexCount, 1, 0, 0, 0);
    ++stats.drawCalls;
    stats.triangles += d.mesh->triangleCount;
  }

  static void setViewport(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
  }

  void recordShadowPass(VkCommandBuffer cmd, const std::vector<Draw>& casters, uint32_t views) {
    shadowMaps->beginWriting(cmd);
    VkPipeline bound = VK_NULL_HANDLE;
    VkDescriptorSet boundTexture = VK_NULL_HANDLE;
    for (uint32_t view = 0; view < views; ++view) {
      VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      depth.imageView = shadowMaps->layerView(view);
      depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
      depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      depth.clearValue.depthStencil = {0.0f, 0};  // reversed-Z: far
      VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
      rendering.renderArea = {{0, 0}, {shadowMaps->size(), shadowMaps->size()}};
      rendering.layerCount = 1;
      rendering.pDepthAttachment = &depth;
      vkCmdBeginRendering(cmd, &rendering);
      setViewport(cmd, shadowMaps->size(), shadowMaps->size());
      for (const Draw& d : casters) {
        PipelineKey key;
        key.pass = Pass::ShadowDepth;
        key.topology = d.mesh->topology;
        key.depthFormat = kShadowFormat;
        draw(cmd, d, pipelines->get(key), view + 1, bound, boundTexture);
      }
      vkCmdEndRendering(cmd);
      ++stats.shadowViews;
    }
    shadowMaps->beginReading(cmd);
  }

  Image8 render(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options) {
    if (width == 0 || height == 0) throw std::invalid_argument("image size must be at least 1x1");
    std::vector<DrawItem> items = scene.collectDraws();
    std::vector<Light> lights = scene.resolveLights();
    ShadowPlan plan = planShadows(scene, lights);
    const bool planar = plan.planar.has_value();
    const VkFormat depthFormat = planar ? gpu::kDepthStencilFormat : gpu::kDepthFormat;
    ensureTarget(width, height, depthFormat);
    ensureShadowMaps(uint32_t(plan.views.size()), options.shadowMapSize);
    reserveObjects(items.size());

    gi::FrameData frame = frameData(scene, lights, plan, float(options.shadowMapSize));
    std::memcpy(frameBuffer.mapped, &frame, sizeof frame);
    gpu::flush(ctx, frameBuffer);
    auto* objects = static_cast<gi::ObjectData*>(objectBuffer.mapped);
    for (size_t i = 0; i < items.size(); ++i) objects[i] = objectData(items[i], scene.coneExemptMask(items[i].object));
    gpu::flush(ctx, objectBuffer);

    // Opaque objects in tree order; transparent ones back to front by the view depth of their origin.
    std::vector<Draw> opaque, transparent, casters;
    for (uint32_t i = 0; i < items.size(); ++i) {
      Draw d{i, &mesh(items[i].geometry), textureSet(items[i].texture), &items[i]};
      (items[i].material.alpha < 1.0f ? transparent : opaque).push_back(d);
      if (items[i].castsShadow) casters.push_back(d);
    }
    const glm::dmat4 V(scene.camera.view());
    auto viewDepth = [&](const Draw& d) { return (V * d.item->M * glm::dvec4(0, 0, 0, 1)).z; };
    std::stable_sort(transparent.begin(), transparent.end(),
                     [&](const Draw& a, const Draw& b) { return viewDepth(a) < viewDepth(b); });  // farthest (most negative z) first

    stats = {};
    stats.transparentDraws = transparent.size();
    const bool count = options.countFragments && ctx.fragmentCounting();
    if (count) {
      std::memset(counterBuffer.mapped, 0, 16);
      gpu::flush(ctx, counterBuffer);
    }

    ctx.submitAndWait([&](VkCommandBuffer cmd) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), 0, 1, &set, 0, nullptr);
      if (!plan.views.empty()) {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), MOTORKA_SET_SHADOW_MAPS, 1,
                                &standInSet, 0, nullptr);
        recordShadowPass(cmd, casters, uint32_t(plan.views.size()));
      }
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), MOTORKA_SET_SHADOW_MAPS, 1,
                              &shadowSet, 0, nullptr);

      target->beginFrame(cmd);
      VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      color.imageView = target->color().view.get();
      color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      color.clearValue.color = {{scene.clearColor.r, scene.clearColor.g, scene.clearColor.b, scene.clearColor.a}};
      VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      depth.imageView = target->depth().view.get();
      depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
      depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      depth.clearValue.depthStencil = {scene.camera.clearDepth(), 0};
      VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
      rendering.renderArea = {{0, 0}, {width, height}};
      rendering.layerCount = 1;
      rendering.colorAttachmentCount = 1;
      rendering.pColorAttachments = &color;
      rendering.pDepthAttachment = &depth;
      rendering.pStencilAttachment = target->hasStencil() ? &depth : nullptr;
      vkCmdBeginRendering(cmd, &rendering);
      setViewport(cmd, width, height);

      VkPipeline bound = VK_NULL_HANDLE;
      VkDescriptorSet boundTexture = VK_NULL_HANDLE;
      auto colorKey = [&](const Draw& d) {
        PipelineKey key;
        key.shading = d.item->shading;
        key.textured = d.item->texture != nullptr;
        key.cullBack = options.cullBackFaces && d.item->geometry->closed();
        key.topology = d.mesh->topology;
        key.depthGreater = scene.camera.depthGreater();
        key.depthFormat = depthFormat;
        key.countFragments = count;
        return key;
      };
      for (const Draw& d : opaque) {
        PipelineKey key = colorKey(d);
        if (planar && d.item->planarShadowReceiver) key.stencil = Stencil::Mark;
        draw(cmd, d, pipelines->get(key), 0, bound, boundTexture);
      }
      if (planar) {
        // The seed's ShadowShader: every caster flattened onto the plane from the light, dark,
        // only where the plane was drawn, each pixel once.
        for (const Draw& d : casters) {
          PipelineKey key;
          key.pass = Pass::PlanarShadow;
          key.topology = d.mesh->topology;
          key.depthGreater = scene.camera.depthGreater();
          key.stencil = Stencil::Once;
          key.depthFormat = depthFormat;
          draw(cmd, d, pipelines->get(key), 0, bound, boundTexture);
          ++stats.planarShadows;
        }
      }
      for (const Draw& d : transparent) {
        PipelineKey key = colorKey(d);
        key.blend = true;
        key.cullBack = false;  // the far side of a transparent solid shows through its near side
        draw(cmd, d, pipelines->get(key), 0, bound, boundTexture);
      }
      vkCmdEndRendering(cmd);
      target->recordReadback(cmd);
      if (count) {
        gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
      }
    });
    if (count) {
      gpu::invalidate(ctx, counterBuffer);
      stats.fragmentInvocations = *static_cast<const uint32_t*>(counterBuffer.mapped);
    }
    stats.pipelines = pipelines->size();
    return target->read(ctx);
  }
};

Renderer::Renderer(gpu::Context& ctx) : impl_(std::make_unique<Impl>(ctx)) {}
Renderer::~Renderer() = default;

Image8 Renderer::render(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options) {
  return impl_->render(scene, width, height, options);
}
const FrameStats& Renderer::lastFrame() const { return impl_->stats; }

}  // namespace motorka::render
