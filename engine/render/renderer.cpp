#include "render/renderer.hpp"

#include "render/renderer_impl.hpp"
#include "scene/view_culling.hpp"

#include "gpu/context.hpp"
#include "gpu/descriptors.hpp"
#include "gpu/error.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/texture.hpp"
#include "interface.h"
#include "render/gpu_mesh.hpp"
#include "render/pipeline_cache.hpp"
#include "scene/metal_rough.hpp"
#include "scene/morph.hpp"
#include "scene/skin.hpp"
#include "render/shadow_maps.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace motorka::render {

namespace gi = gpu_interface;

namespace {


VkSamplerAddressMode addressMode(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case TextureWrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case TextureWrap::Repeat: break;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

gpu::SamplerDesc samplerFor(TextureFilter filter, TextureWrap wrapU, TextureWrap wrapV) {
  gpu::SamplerDesc d;
  d.filter = filter == TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  d.mipmapMode = filter == TextureFilter::Trilinear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  d.addressMode = addressMode(wrapU);
  d.addressModeV = addressMode(wrapV);
  return d;
}

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

gi::ObjectData objectData(const DrawItem& item, const glm::dvec3& eye) {
  if (!finite(item.M)) throw std::invalid_argument("object '" + item.name + "' has a transform that is not finite");
  if (!(item.material.shininess > 0.0f)) throw std::invalid_argument("material shininess must be positive (" + item.name + ")");
  gi::ObjectData o{};
  // Camera-relative rendering: the GPU sees the world translated so the eye is at the origin. The
  // translation is applied in double precision here, so an object 1e5 from the world's origin next
  // to a camera that is too keeps its float precision (one float ulp at 1e5 is about 8e-3).
  // T(-eye) * M written out: each column less eye times its w (the product's other terms are
  // exact zeros), for every object of every frame.
  glm::dmat4 M = item.M;
  for (int c = 0; c < 4; ++c) M[c] -= glm::dvec4(eye * M[c].w, 0.0);
  o.M = glm::mat4(M);
  o.normalMatrix = glm::mat4(normalMatrix(item.M));
  if (item.wave) {
    const FlagShape& f = item.wave->shape;
    o.deform = glm::vec4(float(f.W), float(f.H), float(f.D), float(f.K));
    o.deformPhase = glm::vec4(float(item.wave->phase), 0.0f, 0.0f, 0.0f);
  }
  o.deformPhase.y = item.material.normalScale;
  return o;
}

bool finite(const glm::vec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

// NaN or infinity anywhere in what the user gave is refused with one clear error.
void checkFinite(const Scene& scene, const std::vector<Light>& lights, const std::vector<DrawItem>& items) {
  const Camera& c = scene.camera;
  if (!finite(glm::vec4(glm::vec3(c.eye), 1)) || !finite(glm::vec4(glm::vec3(c.lookat), 1)) || !finite(glm::vec4(c.up, 1))) {
    throw std::invalid_argument("the camera's eye, lookat or up is not finite");
  }
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    if (!finite(l.position) || !finite(glm::vec4(l.La, 1)) || !finite(glm::vec4(l.Le, 1)) || !finite(glm::vec4(l.coneAxis, 1))) {
      throw std::invalid_argument("light " + std::to_string(i) + " has a value that is not finite");
    }
    if (l.position == glm::vec4(0.0f)) throw std::invalid_argument("light " + std::to_string(i) + " has position (0, 0, 0, 0)");
  }
  for (const DrawItem& d : items) {
    const Material& m = d.material;
    if (!finite(glm::vec4(m.ka, m.alpha)) || !finite(glm::vec4(m.kd, m.shininess)) || !finite(glm::vec4(m.ks, 1)) ||
        !finite(glm::vec4(m.emission, m.alphaCutoff))) {
      throw std::invalid_argument("object '" + d.name + "' has a material value that is not finite");
    }
  }
}

glm::dmat4 cameraClipFromWorld(const Camera& camera) { return camera.clipFromWorld(); }

// The flag's wave moves its vertices in the vertex stage: its box is the wave's, not the mesh's.
Box drawBounds(const DrawItem& item, const GpuMesh& mesh) {
  if (!item.jointMatrices.empty() || !item.morphWeights.empty()) {  // where the skin and targets put the vertices this frame (posed on the CPU)
    const MeshData posed = posedMesh(item);
    Box box{glm::dvec3(posed.vertices[0].position), glm::dvec3(posed.vertices[0].position)};
    for (const Vertex& v : posed.vertices) box.lo = glm::min(box.lo, glm::dvec3(v.position)), box.hi = glm::max(box.hi, glm::dvec3(v.position));
    return box;
  }
  if (!item.wave) return mesh.bounds;
  const FlagShape& f = item.wave->shape;
  glm::dvec3 a(0.0, 0.0, -std::abs(f.D)), b(f.W, f.H, std::abs(f.D));
  return {glm::min(a, b), glm::max(a, b)};
}

gi::FrameData frameData(const Scene& scene, const std::vector<Light>& lights, const ShadowPlan& plan,
                        const std::vector<uint32_t>& layers, float viewSize, float allocatedSize) {
  const glm::dvec3 eye(scene.camera.eye);
  const glm::dmat4 fromEye = glm::translate(glm::dmat4(1.0), eye);  // eye-relative back to world
  static_assert(kMaxLights == MOTORKA_MAX_LIGHTS, "the scene's light limit is the shaders'");  // checked by Scene::collectDraws
  gi::FrameData f{};
  f.eye = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  f.counts = glm::uvec4(uint32_t(lights.size()), 0, 0, 0);
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    glm::dvec4 p(l.position);
    glm::vec4 relative(glm::dvec3(p) - eye * p.w, p.w);  // a direction (w = 0) stays as it is
    if (p.w == 0.0) relative = glm::vec4(glm::normalize(glm::dvec3(p)), 0.0);  // the shaders take it as unit
    // pbr's falloff and smooth spot edge ride in the w of La and Le (interface.h's LightData).
    const float invRange2 = !l.photometric ? -1.0f : l.range > 0.0f ? float(1.0 / (double(l.range) * double(l.range))) : 0.0f;
    f.lights[i] = {glm::vec4(l.La, invRange2), glm::vec4(l.Le, l.testsCone() ? l.innerConeCos : -2.0f), relative,
                   glm::vec4(l.coneAxis, l.testsCone() ? l.coneCos : -2.0f), plan.perLight[i]};
  }
  for (size_t i = 0; i < plan.views.size(); ++i) {
    f.shadowViewProj[i] = glm::mat4(plan.views[i] * fromEye);
    f.shadowViewInfo[i] = glm::vec4(float(layers[i]), float(2.0 * plan.tanHalf[i] / viewSize), 0.0f, 0.0f);
    f.shadowViewCrop[i] = plan.crop[i];
  }
  f.shadowParams = glm::vec4(0.0f, scene.planarShadowOpacity, viewSize / allocatedSize, 1.0f / allocatedSize);
  return f;
}


}  // namespace

gi::PushData Renderer::Impl::materialPush(const DrawItem& item, uint32_t index, const glm::vec3& ambientLight, ShadingMode shading) {
  gi::PushData p{};
  const Material& m = item.material;
  if (shading == ShadingMode::Pbr) {  // the metallic-roughness parameters (interface.h's PushData)
    const Material::MetalRough r = metalRoughOf(m);
    p.ambient = glm::vec4(r.baseColor * ambientLight, r.metallic);
    p.kd = glm::vec4(r.baseColor, m.alphaCutoff > 0.0f ? m.alpha / m.alphaCutoff : m.alpha);
    p.ks = glm::vec4(r.roughness, r.occlusionStrength, 0.0f, m.unlit ? 1.0f : 0.0f);
    p.object = glm::uvec4(index, glm::floatBitsToUint(m.emission));
    return p;
  }
  p.ambient = glm::vec4(m.unlit ? m.ka : m.ka * ambientLight, m.specularTint);
  p.kd = glm::vec4(m.unlit ? glm::vec3(0.0f) : m.kd, m.alphaCutoff > 0.0f ? m.alpha / m.alphaCutoff : m.alpha);
  p.ks = glm::vec4(m.unlit ? glm::vec3(0.0f) : m.ks, m.shininess);
  const glm::uvec3 emitted = glm::floatBitsToUint(m.emission);
  p.object = glm::uvec4(index, emitted);
  return p;
}



Renderer::Impl::Impl(gpu::Context& context, const std::string& pipelineCachePath) : ctx(context) {
  setLayout = gpu::createDescriptorSetLayout(
      ctx, {{MOTORKA_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kStages, nullptr},
            {MOTORKA_BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kStages, nullptr},
            {MOTORKA_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
            {MOTORKA_BINDING_JOINTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
            {MOTORKA_BINDING_MORPHS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}},
      "frame");
  shadowLayout = gpu::createDescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kStages, nullptr}}, "shadow map");
  std::vector<VkDescriptorSetLayoutBinding> textureBindings;
  for (uint32_t b = 0; b < kTextureBindings; ++b) {
    textureBindings.push_back({b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  }
  textureLayout = gpu::createDescriptorSetLayout(ctx, textureBindings, "texture");
  pipelineLayout = gpu::createPipelineLayout(ctx, {setLayout.get(), textureLayout.get(), shadowLayout.get()},
                                             {{kStages, 0, sizeof(gi::PushData)}});
  constexpr uint32_t slots = kFramesInFlight;
  pool = gpu::createDescriptorPool(ctx, 2 * slots + 1,
                                   {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slots},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4 * slots},
                                    {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, slots + 1}},
                                   "frame");
  counterBuffer = gpu::createHostBuffer(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "counters", /*forReading=*/true);
  for (Slot& slot : frames) {
    slot.set = gpu::allocateDescriptorSet(ctx, pool.get(), setLayout.get(), "frame");
    slot.shadowSet = gpu::allocateDescriptorSet(ctx, pool.get(), shadowLayout.get(), "shadow map");
    slot.frameBuffer = gpu::createHostBuffer(ctx, sizeof(gi::FrameData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame data");
    gpu::writeBufferDescriptor(ctx, slot.set, MOTORKA_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slot.frameBuffer.get());
    gpu::writeBufferDescriptor(ctx, slot.set, MOTORKA_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, counterBuffer.get());
    reserveJoints(slot, 16);
    reserveMorphs(slot, 16);
  }
  standInSet = gpu::allocateDescriptorSet(ctx, pool.get(), shadowLayout.get(), "shadow stand-in");
  pipelines.emplace(ctx, pipelineLayout.get(), pipelineCachePath);
  Image8 texel(1, 1);
  texel.set(0, 0, {255, 255, 255, 255});
  white.emplace(makeBinding(nullptr, texel, false, TextureFilter::Nearest));
  shadowStandIn.emplace(ctx, 1, 1, "shadow stand-in");
  ctx.submitAndWait("clearing the shadow stand-in", [&](VkCommandBuffer cmd) { shadowStandIn->clearForReading(cmd); });
  gpu::writeImageDescriptor(ctx, standInSet, 0, shadowStandIn->arrayView(), shadowStandIn->sampler());
}

Renderer::Impl::~Impl() { vkDeviceWaitIdle(ctx.device()); }

TextureBinding Renderer::Impl::makeBinding(std::shared_ptr<const Texture> source, const Image8& pixels, bool mipmaps,
                                           TextureFilter filter) {
  const gpu::SamplerDesc sampler = samplerFor(filter, source ? source->wrapU : TextureWrap::Repeat,
                                              source ? source->wrapV : TextureWrap::Repeat);
  return TextureBinding{std::move(source), gpu::createTexture(ctx, pixels, mipmaps, sampler, "texture")};
}

const gpu::GpuTexture& Renderer::Impl::uploaded(const std::shared_ptr<const Texture>& texture) {
  if (!texture) return white->texture;
  auto it = textures.find(texture.get());
  if (it == textures.end()) {
    try {
      it = textures.emplace(texture.get(), makeBinding(texture, texture->image, texture->mipmaps, texture->filter)).first;
    } catch (const std::bad_alloc&) {
      throw std::runtime_error("out of memory uploading texture '" + texture->name + "' (" + std::to_string(texture->image.width) +
                               "x" + std::to_string(texture->image.height) + ", " + gpu::sizeText(texture->image.rgba.size()) + ")");
    }
  }
  return it->second.texture;
}

VkDescriptorSet Renderer::Impl::textureSet(const DrawItem& item, bool drawnInPbr, bool drawnPerPixel) {
  const Material& m = item.material;
  // pbr's maps are bound (and uploaded) only where pbr draws them.
  const bool pbr = drawnInPbr && m.metalRough;
  const std::array<std::shared_ptr<const Texture>, kTextureBindings> maps{
      item.texture, m.emissionMap, pbr ? m.metalRough->metallicRoughnessMap : nullptr, pbr ? m.metalRough->occlusionMap : nullptr,
      drawnPerPixel ? m.normalMap : nullptr};
  std::array<const Texture*, kTextureBindings> key{};
  for (size_t b = 0; b < maps.size(); ++b) key[b] = maps[b].get();
  if (auto it = textureSets.find(key); it != textureSets.end()) return it->second;
  constexpr uint32_t kSetsPerPool = 64;
  if (texturePoolFree == 0) {
    texturePools.push_back(gpu::createDescriptorPool(
        ctx, kSetsPerPool, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kTextureBindings * kSetsPerPool}}, "texture"));
    texturePoolFree = kSetsPerPool;
  }
  --texturePoolFree;
  VkDescriptorSet set = gpu::allocateDescriptorSet(ctx, texturePools.back().get(), textureLayout.get(), "texture");
  for (uint32_t b = 0; b < kTextureBindings; ++b) {
    const gpu::GpuTexture& t = uploaded(maps[b]);
    gpu::writeImageDescriptor(ctx, set, b, t.image.view.get(), t.sampler.get());
  }
  return textureSets.emplace(key, set).first->second;
}

const GpuMesh& Renderer::Impl::mesh(const std::shared_ptr<const Geometry>& geometry, const std::string& name) {
  auto it = meshes.find(geometry.get());
  if (it == meshes.end()) {
    const MeshSize size = geometry->size();
    checkMeshFits(size, meshLimits(ctx), name);
    try {
      it = meshes.emplace(geometry.get(), std::make_pair(geometry, uploadGeometry(ctx, *geometry))).first;
    } catch (const std::bad_alloc&) {
      const bool surface = !geometry->grid().empty();  // a parametric surface, tessellated to this size
      throw std::runtime_error("out of memory building the mesh of '" + name + "' (" + std::to_string(size.vertices) +
                               " vertices, " + gpu::sizeText(size.vertices * sizeof(Vertex) + 3 * size.indices * sizeof(uint32_t)) +
                               ")" + (surface ? ": lower its tessellation" : ""));
    }
  }
  return it->second.second;
}

void Renderer::Impl::ensureTarget(uint32_t width, uint32_t height, VkFormat depthFormat) {
  const auto& limits = ctx.properties().limits;
  if (width > limits.maxImageDimension2D || height > limits.maxImageDimension2D) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds the device's limit of " + std::to_string(limits.maxImageDimension2D));
  }
  if (target && target->extent().width == width && target->extent().height == height &&
      target->depthFormat() == depthFormat) {
    return;
  }
  vkDeviceWaitIdle(ctx.device());  // a frame in flight may still use the old target
  target.reset();
  target.emplace(ctx, VkExtent2D{width, height}, depthFormat);
}

void Renderer::Impl::reserveMorphs(Slot& slot, size_t vec4s) {
  if (vec4s <= slot.morphCapacity && slot.morphBuffer.get()) return;
  slot.morphCapacity = std::max<size_t>(vec4s, 16);
  slot.morphBuffer = gpu::createHostBuffer(ctx, slot.morphCapacity * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "morph targets");
  gpu::writeBufferDescriptor(ctx, slot.set, MOTORKA_BINDING_MORPHS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slot.morphBuffer.get());
}

void Renderer::Impl::reserveJoints(Slot& slot, size_t count) {
  if (count <= slot.jointCapacity && slot.jointBuffer.get()) return;
  slot.jointCapacity = std::max<size_t>(count, 16);
  slot.jointBuffer = gpu::createHostBuffer(ctx, slot.jointCapacity * sizeof(glm::mat4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "joints");
  gpu::writeBufferDescriptor(ctx, slot.set, MOTORKA_BINDING_JOINTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slot.jointBuffer.get());
}

void Renderer::Impl::reserveObjects(Slot& slot, size_t count) {
  if (count <= slot.objectCapacity && slot.objectBuffer.get()) return;
  slot.objectCapacity = std::max<size_t>(count, 16);
  slot.objectBuffer = gpu::createHostBuffer(ctx, slot.objectCapacity * sizeof(gi::ObjectData),
                                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "object data");
  gpu::writeBufferDescriptor(ctx, slot.set, MOTORKA_BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                             slot.objectBuffer.get());
}

void Renderer::Impl::prepare(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options,
                             uint32_t slotIndex) {
  if (width == 0 || height == 0) throw std::invalid_argument("image size must be at least 1x1");
  Slot& slot = frames[slotIndex];
  frame.reset();
  std::vector<Light> lights = scene.resolveLights();
  ShadowPlan plan = planShadows(scene, lights, MOTORKA_MAX_SHADOW_VIEWS);
  if (options.viewCulling) {
    culling.cameraClip = cameraClipFromWorld(scene.camera);
    culling.casterViews = plan.views;
    if (plan.planar) culling.casterViews.push_back(culling.cameraClip * glm::dmat4(*plan.planar));
    culling.keepAllCasters = plan.cubeLightMask != 0;  // a point light's one view is fitted to every caster
    collectVisibleDraws(scene, culling, frame.items);
  } else {
    frame.items = scene.collectDraws();
    culling.culled = 0;
  }
  checkFinite(scene, lights, frame.items);
  setUpFrame(scene, width, height, options, slotIndex, plan.planar.has_value(), uint32_t(lights.size()));
  frame.shadowed = !plan.views.empty() || plan.planar.has_value();  // else no pass draws casters
  collectFrameDraws(scene, lights);
  if (plan.planar) frame.planarClip = cameraClipFromWorld(scene.camera) * glm::dmat4(*plan.planar);
  orderLights(plan, lights);
  frame.shadow = std::move(plan);
  planShadowViews(options);
  bindShadowMaps(slot);
  upload(scene, lights, slot);
  stats.culledDraws = culling.culled;
}

void Renderer::Impl::setUpFrame(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options,
                                uint32_t slotIndex, bool planar, uint32_t lightCount) {
  frame.slot = slotIndex;
  frame.planar = planar;
  frame.lights = lightCount;
  frame.depthFormat = frame.planar ? gpu::kDepthStencilFormat : gpu::kDepthFormat;
  frame.width = width;
  frame.height = height;
  frame.parts = options.split;
  frame.partWidth = frame.parts.empty() ? width : options.splitWidth;
  frame.divider = options.splitDivider;
  if (frame.parts.size() > kMaxSplitParts) throw std::invalid_argument("a split view has at most 3 parts");
  for (const RenderOptions::SplitPart& part : frame.parts) {
    if (frame.partWidth == 0 || part.x + frame.partWidth > width) throw std::invalid_argument("a split view's part lies outside the image");
  }
  frame.clearColor = scene.clearColor;
  frame.clearDepth = scene.camera.clearDepth();
  frame.depthGreater = scene.camera.depthGreater();
  frame.cullBackFaces = options.cullBackFaces;
  frame.instancing = options.instancing;
  frame.count = options.countFragments && ctx.fragmentCounting();
  frame.timed = options.measureGpuTime && ctx.timestampBits() > 0;
  if (frame.timed && !timestamps) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = kQueriesPerSlot * kFramesInFlight;
    VkQueryPool queries;
    MOTORKA_VK(vkCreateQueryPool(ctx.device(), &info, nullptr, &queries), "GPU timestamps");
    timestamps = gpu::UniqueQueryPool(ctx.device(), queries);
    timestampPeriodNs = ctx.properties().limits.timestampPeriod;
  }
  ensureTarget(width, height, frame.depthFormat);
  reserveObjects(frames[slotIndex], frame.items.size());
  size_t joints = 0;
  for (const DrawItem& item : frame.items) joints += item.jointMatrices.size();
  reserveJoints(frames[slotIndex], joints);
}

void Renderer::Impl::collectFrameDraws(const Scene& scene, const std::vector<Light>& lights) {
  // Opaque objects in tree order; transparent ones back to front (sorted in upload()).
  const glm::dmat4 cameraClip = cameraClipFromWorld(scene.camera);
  glm::vec3 ambientLight(0.0f);  // the ambient term is the same at every point: summed once here
  frame.ambientLightLinear = glm::vec3(0.0f);  // pbr's: each La decoded from sRGB (scene/metal_rough.hpp)
  for (const Light& l : lights) ambientLight += l.La, frame.ambientLightLinear += glm::vec3(ambientRadiance(l));
  frame.ambientLight = ambientLight;
  // A split view's part drawn in pbr (per pixel): every item's pbr maps (normal maps) are bound.
  bool pbrPart = false, perPixelPart = false;
  for (const RenderOptions::SplitPart& part : frame.parts) {
    pbrPart |= part.shading == ShadingMode::Pbr;
    perPixelPart |= part.shading != ShadingMode::Gouraud;
  }
  for (uint32_t i = 0; i < frame.items.size(); ++i) {
    const DrawItem& item = frame.items[i];
    const GpuMesh& gpuMesh = mesh(item.geometry, item.name);
    Draw d{i, &gpuMesh, textureSet(item, pbrPart || item.shading == ShadingMode::Pbr, perPixelPart || item.shading != ShadingMode::Gouraud), &item, drawBounds(item, gpuMesh), cameraClip * item.M,
           materialPush(item, i, item.shading == ShadingMode::Pbr ? frame.ambientLightLinear : ambientLight, item.shading),
           scene.coneExemptMask(item.object)};
    if (item.inView) (item.material.transparent() ? frame.transparent : frame.opaque).push_back(d);
    if (item.castsShadow && frame.shadowed) frame.casters.push_back(d);
  }
  if (frame.instancing) {
    groupDraws(frame.opaque, true);
    groupDraws(frame.casters, false);
  }
}

// Each morphed item's block in the slot's morph buffer: its weights (four a vec4), then its mesh's
// deltas; the block's first vec4, target and vertex counts left in frame.objects[i].skin.yzw.
// Returns the vec4s written.
size_t Renderer::Impl::writeMorphs(Slot& slot) {
  frame.objects.assign(frame.items.size(), gi::ObjectData{});
  std::vector<const GpuMesh*> meshesOf(frame.items.size(), nullptr);
  size_t total = 0;
  for (size_t i = 0; i < frame.items.size(); ++i) {
    if (frame.items[i].morphWeights.empty()) continue;
    const GpuMesh& m = mesh(frame.items[i].geometry, frame.items[i].name);
    if (m.morphTargets == 0) continue;
    meshesOf[i] = &m;
    total += (m.morphTargets + 3) / 4 + m.morphDeltas.size();
  }
  if (total == 0) return 0;
  reserveMorphs(slot, total);
  auto* out = static_cast<glm::vec4*>(slot.morphBuffer.mapped);
  size_t at = 0;
  for (size_t i = 0; i < frame.items.size(); ++i) {
    const GpuMesh* m = meshesOf[i];
    if (!m) continue;
    frame.objects[i].skin = glm::uvec4(0u, uint32_t(at), m->morphTargets, m->morphVertices);
    const std::vector<float>& w = frame.items[i].morphWeights;
    for (uint32_t t = 0; t < (m->morphTargets + 3) / 4; ++t, ++at) {
      glm::vec4 four(0.0f);
      for (uint32_t k = 0; k < 4; ++k) four[int(k)] = 4 * t + k < w.size() && 4 * t + k < m->morphTargets ? w[4 * t + k] : 0.0f;
      out[at] = four;
    }
    std::memcpy(out + at, m->morphDeltas.data(), m->morphDeltas.size() * sizeof(glm::vec4));
    at += m->morphDeltas.size();
  }
  return at;
}

void Renderer::Impl::upload(const Scene& scene, const std::vector<Light>& lights, Slot& slot) {
  const bool mapped = frame.shadowLayers > 0;
  gi::FrameData data = frameData(scene, lights, frame.shadow, frame.viewLayer, float(std::max(frame.shadowSize, 1u)),
                                 float(mapped ? shadowMaps->size() : 1u));
  std::memcpy(slot.frameBuffer.mapped, &data, sizeof data);
  gpu::flush(ctx, slot.frameBuffer);
  auto* objects = static_cast<gi::ObjectData*>(slot.objectBuffer.mapped);
  auto* joints = static_cast<glm::mat4*>(slot.jointBuffer.mapped);
  uint32_t joint = 0;
  const size_t morphs = writeMorphs(slot);
  for (size_t i = 0; i < frame.items.size(); ++i) {
    gi::ObjectData& o = frame.objects[i];
    const glm::uvec3 morph(o.skin.y, o.skin.z, o.skin.w);  // writeMorphs' block of this item
    o = objectData(frame.items[i], glm::dvec3(scene.camera.eye));
    o.skin = glm::uvec4(joint, morph);
    for (const glm::mat4& J : frame.items[i].jointMatrices) joints[joint++] = J;
  }
  if (morphs > 0) gpu::flush(ctx, slot.morphBuffer);
  if (!frame.objects.empty()) std::memcpy(objects, frame.objects.data(), frame.objects.size() * sizeof(gi::ObjectData));
  gpu::flush(ctx, slot.objectBuffer);
  if (joint > 0) gpu::flush(ctx, slot.jointBuffer);

  const glm::dmat4 V(scene.camera.view());
  auto viewDepth = [&](const Draw& d) { return (V * d.item->M * glm::dvec4(0, 0, 0, 1)).z; };
  std::stable_sort(frame.transparent.begin(), frame.transparent.end(),
                   [&](const Draw& a, const Draw& b) { return viewDepth(a) < viewDepth(b); });  // farthest (most negative z) first
  if (frame.count) {
    std::memset(counterBuffer.mapped, 0, 16);
    gpu::flush(ctx, counterBuffer);
  }
  stats = {};
  stats.transparentDraws = frame.transparent.size();
  stats.texturedDraws = size_t(std::count_if(frame.items.begin(), frame.items.end(), [](const DrawItem& i) { return i.texture != nullptr; }));
  stats.shadowMapSize = frame.shadowLayers > 0 ? frame.shadowSize : 0;
  stats.shadowViewsSkipped = frame.shadow.views.size() - frame.shadowLayers;
}

void Renderer::Impl::finish() {
  if (frame.timed) {
    const uint32_t parts = uint32_t(frame.parts.size());
    const std::vector<uint64_t> ticks = *slotTicks(frame.slot, parts ? 3 + parts : 2, true);
    stats.gpuMilliseconds = ticksToMs(ticks[0], ticks[1]);
    stats.splitGpuMilliseconds.clear();
    // Each part: the shared shadow pass and its own colour pass.
    for (uint32_t k = 0; k < parts; ++k) {
      stats.splitGpuMilliseconds.push_back(ticksToMs(ticks[0], ticks[2]) + ticksToMs(ticks[k == 0 ? 2 : 2 + k], ticks[3 + k]));
    }
  }
  if (frame.count) {
    gpu::invalidate(ctx, counterBuffer);
    stats.fragmentInvocations = *static_cast<const uint32_t*>(counterBuffer.mapped);
  }
}

std::optional<std::vector<uint64_t>> Renderer::Impl::slotTicks(uint32_t slot, uint32_t count, bool wait) {
  if (!timestamps) return std::nullopt;
  std::vector<uint64_t> ticks(count);
  const VkQueryResultFlags flags = VK_QUERY_RESULT_64_BIT | (wait ? VK_QUERY_RESULT_WAIT_BIT : 0);
  const VkResult r = vkGetQueryPoolResults(ctx.device(), timestamps.get(), kQueriesPerSlot * slot, count, count * sizeof(uint64_t),
                                           ticks.data(), sizeof(uint64_t), flags);
  if (r == VK_NOT_READY) return std::nullopt;
  gpu::check(r, "vkGetQueryPoolResults", "reading the GPU timestamps");
  return ticks;
}

double Renderer::Impl::ticksToMs(uint64_t from, uint64_t to) const {
  const uint32_t bits = ctx.timestampBits();
  const uint64_t mask = bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;
  return double((to - from) & mask) * timestampPeriodNs * 1e-6;
}

std::optional<double> Renderer::Impl::slotGpuMilliseconds(uint32_t slot) {
  const auto ticks = slotTicks(slot, 2, false);
  return ticks ? std::optional(ticksToMs((*ticks)[0], (*ticks)[1])) : std::nullopt;
}

std::vector<double> Renderer::Impl::slotSplitMilliseconds(uint32_t slot) {
  const uint32_t parts = frames[slot].timedParts;
  const auto ticks = parts ? slotTicks(slot, 3 + parts, false) : std::nullopt;
  std::vector<double> ms;
  for (uint32_t k = 0; ticks && k < parts; ++k) {
    ms.push_back(ticksToMs((*ticks)[0], (*ticks)[2]) + ticksToMs((*ticks)[k == 0 ? 2 : 2 + k], (*ticks)[3 + k]));
  }
  return ms;
}

Image8 Renderer::Impl::render(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options) {
  auto start = std::chrono::steady_clock::now();
  prepare(scene, width, height, options, 0);
  double recording = 0.0;
  ctx.submitAndWait("drawing the frame", [&](VkCommandBuffer cmd) {
    record(cmd, options.readBack);
    recording = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  });
  finish();
  stats.cpuMilliseconds = recording;
  return options.readBack ? target->read(ctx) : Image8();
}

Renderer::Renderer(gpu::Context& ctx, const std::string& pipelineCachePath)
    : impl_(std::make_unique<Impl>(ctx, pipelineCachePath)) {}

bool Renderer::pipelineCacheLoaded() const { return impl_->pipelines->loadedFromDisk(); }
Renderer::~Renderer() = default;

Image8 Renderer::render(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options) {
  return impl_->render(scene, width, height, options);
}
const FrameStats& Renderer::lastFrame() const { return impl_->stats; }

void Renderer::releaseUnused() {
  // The cache's own reference is the last one: no scene can draw it again. The GPU may still be
  // reading it for a frame in flight, so wait first.
  vkDeviceWaitIdle(impl_->ctx.device());
  std::erase_if(impl_->meshes, [](const auto& entry) { return entry.second.first.use_count() == 1; });
  std::erase_if(impl_->textures, [](const auto& entry) { return entry.second.source.use_count() == 1; });
  // A set whose textures went is not drawn with again (its descriptors stay in their pool).
  std::erase_if(impl_->textureSets, [&](const auto& entry) {
    auto gone = [&](const Texture* t) { return t && !impl_->textures.count(t); };
    return std::any_of(entry.first.begin(), entry.first.end(), gone);
  });
}

}  // namespace motorka::render
