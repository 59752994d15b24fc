#include "render/renderer.hpp"

#include "gpu/context.hpp"
#include "gpu/descriptors.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/pipeline.hpp"
#include "gpu/texture.hpp"
#include "interface.h"
#include "render/gpu_mesh.hpp"

#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace motorka::render {

namespace gi = gpu_interface;

namespace {

// What makes two pipelines differ; only the keys a scene uses are ever built.
struct PipelineKey {
  ShadingMode shading;
  bool textured;
  bool cullBack;
  Topology topology;
  bool depthGreater;
  auto operator<=>(const PipelineKey&) const = default;
};

uint32_t shadingConstant(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Gouraud: return MOTORKA_SHADING_GOURAUD;
    case ShadingMode::Npr: return MOTORKA_SHADING_NPR;
    case ShadingMode::Phong: break;
  }
  return MOTORKA_SHADING_PHONG;
}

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

gi::FrameData frameData(const Scene& scene, const std::vector<Light>& lights) {
  if (lights.size() > MOTORKA_MAX_LIGHTS) throw std::invalid_argument("a scene has at most 8 lights");
  gi::FrameData f{};
  f.viewProj = scene.camera.projection() * scene.camera.view();
  f.eye = glm::vec4(scene.camera.eye, 1.0f);
  f.counts = glm::uvec4(uint32_t(lights.size()), 0, 0, 0);
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    f.lights[i] = {glm::vec4(l.La, 0.0f), glm::vec4(l.Le, 0.0f), l.position,
                   glm::vec4(l.coneAxis, l.hasCone() ? l.coneCos : -2.0f)};
  }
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
  gpu::UniqueDescriptorSetLayout setLayout, textureLayout;
  gpu::UniquePipelineLayout pipelineLayout;
  gpu::UniqueDescriptorPool pool;
  std::vector<gpu::UniqueDescriptorPool> texturePools;
  uint32_t texturePoolFree = 0;
  std::unordered_map<const Texture*, TextureBinding> textures;
  std::optional<TextureBinding> white;  // bound for untextured objects
  VkDescriptorSet set = VK_NULL_HANDLE;
  gpu::Buffer frameBuffer;
  gpu::Buffer objectBuffer;
  size_t objectCapacity = 0;
  gpu::UniqueShaderModule vertex, fragment;
  std::map<PipelineKey, gpu::UniquePipeline> pipelines;
  // Holding the geometry keeps its address from being reused by another while the mesh is cached.
  std::unordered_map<const Geometry*, std::pair<std::shared_ptr<const Geometry>, GpuMesh>> meshes;
  std::optional<gpu::OffscreenTarget> target;
  FrameStats stats;

  explicit Impl(gpu::Context& context) : ctx(context) {
    constexpr VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    setLayout = gpu::createDescriptorSetLayout(
        ctx, {{MOTORKA_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},
              {MOTORKA_BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr}});
    textureLayout = gpu::createDescriptorSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    pipelineLayout =
        gpu::createPipelineLayout(ctx, {setLayout.get(), textureLayout.get()}, {{stages, 0, sizeof(uint32_t)}});
    pool = gpu::createDescriptorPool(
        ctx, 1, {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}});
    set = gpu::allocateDescriptorSet(ctx, pool.get(), setLayout.get());
    frameBuffer = gpu::createHostBuffer(ctx, sizeof(gi::FrameData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame data");
    gpu::writeBufferDescriptor(ctx, set, MOTORKA_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frameBuffer.get());
    vertex = gpu::createShaderModule(ctx, "surface.vert");
    fragment = gpu::createShaderModule(ctx, "surface.frag");
    Image8 texel(1, 1);
    texel.set(0, 0, {255, 255, 255, 255});
    white.emplace(makeBinding(nullptr, texel, false, TextureFilter::Nearest));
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

  VkPipeline pipeline(const PipelineKey& key) {
    auto it = pipelines.find(key);
    if (it != pipelines.end()) return it->second.get();
    gpu::GraphicsPipelineDesc desc;
    desc.vertex = vertex.get();
    desc.fragment = fragment.get();
    desc.layout = pipelineLayout.get();
    desc.specialization.values = {shadingConstant(key.shading), key.textured ? 1u : 0u};
    desc.vertexBindings = {vertexBinding()};
    desc.vertexAttributes = vertexAttributes();
    desc.topology = key.topology == Topology::Triangles ? VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST
                                                        : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    desc.primitiveRestart = key.topology == Topology::TriangleStrips;
    // Tessellation winds front faces counter-clockwise in world space; the projection's y flip
    // keeps them counter-clockwise in Vulkan's framebuffer coordinates.
    desc.cullMode = key.cullBack ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
    desc.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    desc.depthCompare = key.depthGreater ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL;
    desc.colorFormat = gpu::kColorFormat;
    desc.depthFormat = gpu::kDepthFormat;
    desc.name = "surface";
    return pipelines.emplace(key, gpu::createGraphicsPipeline(ctx, desc)).first->second.get();
  }

  Image8 render(const Scene& scene, uint32_t width, uint32_t height) {
    if (width == 0 || height == 0) throw std::invalid_argument("image size must be at least 1x1");
    if (!target || target->extent().width != width || target->extent().height != height) {
      target.reset();
      target.emplace(ctx, VkExtent2D{width, height});
    }
    std::vector<DrawItem> draws = scene.collectDraws();
    reserveObjects(draws.size());

    gi::FrameData frame = frameData(scene, scene.resolveLights());
    std::memcpy(frameBuffer.mapped, &frame, sizeof frame);
    gpu::flush(ctx, frameBuffer);
    auto* objects = static_cast<gi::ObjectData*>(objectBuffer.mapped);
    for (size_t i = 0; i < draws.size(); ++i) objects[i] = objectData(draws[i], scene.coneExemptMask(draws[i].object));
    gpu::flush(ctx, objectBuffer);

    stats = {};
    struct Prepared {
      const GpuMesh* mesh;
      VkPipeline pipeline;
      VkDescriptorSet texture;
    };
    std::vector<Prepared> prepared;
    for (const DrawItem& d : draws) {
      const GpuMesh& m = mesh(d.geometry);
      PipelineKey key{d.shading, d.texture != nullptr, d.geometry->closed(), m.topology, scene.camera.depthGreater()};
      prepared.push_back({&m, pipeline(key), textureSet(d.texture)});
    }

    ctx.submitAndWait([&](VkCommandBuffer cmd) {
      target->beginFrame(cmd);
      VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      color.imageView = target->color().view.get();
      color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      color.clearValue.color = {{scene.clearColor.r, scene.clearColor.g, scene.clearColor.b, scene.clearColor.a}};
      VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      depth.imageView = target->depth().view.get();
      depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
      depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      depth.clearValue.depthStencil = {scene.camera.clearDepth(), 0};
      VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
      rendering.renderArea = {{0, 0}, {width, height}};
      rendering.layerCount = 1;
      rendering.colorAttachmentCount = 1;
      rendering.pColorAttachments = &color;
      rendering.pDepthAttachment = &depth;
      vkCmdBeginRendering(cmd, &rendering);

      VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
      VkRect2D scissor{{0, 0}, {width, height}};
      vkCmdSetViewport(cmd, 0, 1, &viewport);
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), 0, 1, &set, 0, nullptr);
      VkPipeline bound = VK_NULL_HANDLE;
      VkDescriptorSet boundTexture = VK_NULL_HANDLE;
      for (uint32_t i = 0; i < prepared.size(); ++i) {
        if (prepared[i].pipeline != bound) {
          vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, prepared[i].pipeline);
          bound = prepared[i].pipeline;
        }
        if (prepared[i].texture != boundTexture) {
          vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), MOTORKA_SET_TEXTURE, 1,
                                  &prepared[i].texture, 0, nullptr);
          boundTexture = prepared[i].texture;
        }
        const GpuMesh& m = *prepared[i].mesh;
        vkCmdPushConstants(cmd, pipelineLayout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(uint32_t), &i);
        VkDeviceSize offset = 0;
        VkBuffer vb = m.vertices.get();
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
        vkCmdBindIndexBuffer(cmd, m.indices.get(), 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, m.indexCount, 1, 0, 0, 0);
        ++stats.drawCalls;
        stats.triangles += m.triangleCount;
      }
      vkCmdEndRendering(cmd);
      target->recordReadback(cmd);
    });
    stats.pipelines = pipelines.size();
    return target->read(ctx);
  }
};

Renderer::Renderer(gpu::Context& ctx) : impl_(std::make_unique<Impl>(ctx)) {}
Renderer::~Renderer() = default;

Image8 Renderer::render(const Scene& scene, uint32_t width, uint32_t height) { return impl_->render(scene, width, height); }
const FrameStats& Renderer::lastFrame() const { return impl_->stats; }

}  // namespace motorka::render
