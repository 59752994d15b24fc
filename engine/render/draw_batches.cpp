// Instanced draws: objects that share a mesh, a pipeline and a material are drawn by one command,
// each instance's clip matrix, object record, M and normal matrix in the slot's instance buffer
// (InstanceData), which the *_instanced vertex stages read as instance-rate attributes.
// The draw lists are grouped first, each group where its first member was: the colour pass's
// opaque objects and the casters; the blended pass keeps its back-to-front order and batches only
// neighbours.
#include "render/renderer_impl.hpp"

#include "gpu/descriptors.hpp"
#include "scene/transform.hpp"

#include <algorithm>
#include <cstring>

namespace motorka::render {

namespace gi = gpu_interface;

namespace {

// What must agree for two draws to be instances of one: the mesh, the texture set, and (where the
// pass reads it) the material.
struct GroupKey {
  const GpuMesh* mesh;
  VkDescriptorSet texture;
  uint32_t variant;  // what else picks a draw's pipeline: mirrored, the planar shadow's receiver, housings
  std::array<uint32_t, 15> material{};
  bool operator==(const GroupKey&) const = default;
};

struct GroupHash {
  size_t operator()(const GroupKey& k) const {
    size_t h = std::hash<const void*>{}(k.mesh) ^ (std::hash<const void*>{}(k.texture) << 1) ^ (size_t(k.variant) << 7);
    for (uint32_t v : k.material) h = h * 1000003u ^ v;
    return h;
  }
};

// The push constants' material: ambient, kd, ks and the emitted colour (object.yzw).
std::array<uint32_t, 15> materialBits(const gi::PushData& p) {
  std::array<uint32_t, 15> bits{};
  std::memcpy(bits.data(), &p.ambient, 12 * sizeof(uint32_t));
  std::memcpy(bits.data() + 12, &p.object.y, 3 * sizeof(uint32_t));
  return bits;
}

bool sameMaterial(const gi::PushData& a, const gi::PushData& b) { return materialBits(a) == materialBits(b); }

}  // namespace

void Renderer::Impl::groupDraws(std::vector<Draw>& draws, bool colour) {
  auto keyOf = [colour](const Draw& d) {
    const bool material = colour || d.item->material.alphaCutoff > 0.0f;  // a depth pass reads it only through a mask
    const uint32_t variant = (mirrors(d.item->M) ? 1u : 0u) | (d.item->planarShadowReceiver ? 2u : 0u) | (d.exemptLights << 2);
    GroupKey key{d.mesh, material ? d.texture : VK_NULL_HANDLE, variant, {}};
    if (material) key.material = materialBits(d.push);
    return key;
  };
  std::unordered_map<GroupKey, uint32_t, GroupHash> groups;
  std::vector<uint32_t> group(draws.size());
  bool grouped = true;  // each group one run already: nothing moves
  GroupKey previous{};
  for (size_t i = 0; i < draws.size(); ++i) {
    const GroupKey key = keyOf(draws[i]);
    if (i > 0 && key == previous) {  // a run of one kind costs no lookup
      group[i] = group[i - 1];
      continue;
    }
    auto [it, added] = groups.emplace(key, uint32_t(groups.size()));
    grouped = grouped && added;
    group[i] = it->second;
    previous = key;
  }
  if (grouped) return;
  std::vector<uint32_t> order(draws.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return group[a] < group[b]; });
  std::vector<Draw> sorted;
  sorted.reserve(draws.size());
  for (uint32_t i : order) sorted.push_back(draws[i]);
  draws = std::move(sorted);
}

bool Renderer::Impl::sameBatch(const PassDraw& a, const PassDraw& b) {
  if (a.key.skinned || a.key.morphed) return false;  // no instanced twin: each has joints or weights of its own
  if (a.draw->mesh != b.draw->mesh || a.level != b.level || !(a.key == b.key)) return false;
  if (a.key.pass != Pass::Color && a.key.alpha != AlphaUse::Mask) return true;  // depth alone: no material read
  return a.draw->texture == b.draw->texture && sameMaterial(a.draw->push, b.draw->push);
}

void Renderer::Impl::bindInstances(VkCommandBuffer cmd, Slot& slot, size_t count) {
  if (count > slot.instanceCapacity || !slot.instanceBuffer.get()) {
    slot.instanceCapacity = std::max<size_t>(count, 16);
    slot.instanceBuffer = gpu::createHostBuffer(ctx, slot.instanceCapacity * sizeof(gi::InstanceData), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                                "instances");
  }
  const VkBuffer buffer = slot.instanceBuffer.get();
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, kInstanceBinding, 1, &buffer, &offset);  // kept through every pipeline bind
}

void Renderer::Impl::draw(VkCommandBuffer cmd, const PassDraw* batch, uint32_t count, DrawState& state) {
  const Draw& d = *batch->draw;
  gi::PushData push = d.push;
  // A split view's part in another mode than the item's, one of them pbr: pbr reads other values.
  if (batch->key.pass == Pass::Color && (batch->key.shading == ShadingMode::Pbr) != (d.item->shading == ShadingMode::Pbr)) {
    const bool pbr = batch->key.shading == ShadingMode::Pbr;
    push = materialPush(*d.item, d.index, pbr ? frame.ambientLightLinear : frame.ambientLight, batch->key.shading);
  }
  VkPipeline pipeline;
  uint32_t firstInstance = 0;
  if (count == 1) {
    pipeline = pipelines->get(batch->key);
    push.clip = glm::mat4(batch->clip);
  } else {
    PipelineKey key = batch->key;
    key.instanced = true;
    pipeline = pipelines->get(key);
    auto* instances = static_cast<gi::InstanceData*>(frames[frame.slot].instanceBuffer.mapped) + state.instances;
    const bool depthOnly = key.pass != Pass::Color;  // its stage reads no M or normal matrix
    for (uint32_t i = 0; i < count; ++i) {
      gi::InstanceData& instance = instances[i];
      const uint32_t object = batch[i].draw->index;
      instance.clip = glm::mat4(batch[i].clip);
      instance.object = glm::uvec4(object, 0u, 0u, 0u);
      if (depthOnly) continue;
      instance.M = frame.objects[object].M;
      instance.normalMatrix = frame.objects[object].normalMatrix;
    }
    firstInstance = state.instances;
    state.instances += count;
    stats.instancedObjects += count;
  }
  if (pipeline != state.pipeline) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    state.pipeline = pipeline;
  }
  if (d.texture != state.texture) {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout.get(), MOTORKA_SET_TEXTURE, 1, &d.texture, 0, nullptr);
    state.texture = d.texture;
  }
  vkCmdPushConstants(cmd, pipelineLayout.get(), kStages, 0, sizeof push, &push);
  if (d.mesh != state.mesh) {
    const VkDeviceSize offsets[2] = {0, 0};
    const VkBuffer buffers[2] = {d.mesh->vertices.get(), d.mesh->colours.get()};
    vkCmdBindVertexBuffers(cmd, 0, d.mesh->hasColours ? 2 : 1, buffers, offsets);
    if (d.mesh->hasSkin) {
      const VkBuffer skin = d.mesh->skin.get();
      vkCmdBindVertexBuffers(cmd, 2, 1, &skin, offsets);
    }
    if (d.mesh->hasTangents) {
      const VkBuffer tangents = d.mesh->tangents.get();
      vkCmdBindVertexBuffers(cmd, kTangentBinding, 1, &tangents, offsets);
    }
    state.mesh = d.mesh;
  }
  const CasterLevel* level = batch->level;
  const VkBuffer indices = level ? d.mesh->casterIndices.get() : d.mesh->indices.get();
  if (indices != state.indices) {
    vkCmdBindIndexBuffer(cmd, indices, 0, VK_INDEX_TYPE_UINT32);
    state.indices = indices;
  }
  vkCmdDrawIndexed(cmd, level ? level->indexCount : d.mesh->indexCount, count, level ? level->firstIndex : 0, 0, firstInstance);
  ++stats.drawCalls;
  stats.triangles += size_t(count) * (level ? level->level.triangles : d.mesh->triangleCount);
}

}  // namespace motorka::render
