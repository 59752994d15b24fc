#pragma once
// The renderer's insides, shared by the headless path (Renderer::render) and the presenter that
// shows frames in a window: one way to draw a frame, whichever way it leaves.
#include "gpu/context.hpp"
#include "gpu/descriptors.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/texture.hpp"
#include "render/gpu_mesh.hpp"
#include "render/pipeline_cache.hpp"
#include "render/renderer.hpp"
#include "render/shadow_maps.hpp"
#include "render/shadow_plan.hpp"
#include "scene/shadow_resolution.hpp"
#include "scene/view_culling.hpp"
#include "interface.h"

#include <functional>

#include <array>
#include <map>
#include <optional>
#include <unordered_map>

namespace motorka::render {

constexpr uint32_t kFramesInFlight = 2;
// Timestamps per frame slot: the frame's start and end, then (a split view) the end of the shadow
// pass and of each part.
constexpr uint32_t kQueriesPerSlot = 3 + uint32_t(kMaxSplitParts);
constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

struct TextureBinding {
  std::shared_ptr<const Texture> source;  // keeps the address from being reused while cached
  gpu::GpuTexture texture;
};

struct Renderer::Impl {
  // What a frame in flight owns: the host-written data the GPU reads while the CPU writes the next.
  struct Slot {
    gpu::Buffer frameBuffer;
    gpu::Buffer objectBuffer;
    size_t objectCapacity = 0;
    gpu::Buffer jointBuffer;  // the frame's skinned objects' joint matrices
    size_t jointCapacity = 0;
    gpu::Buffer morphBuffer;  // the frame's morphed objects' weights and deltas (MOTORKA_BINDING_MORPHS)
    size_t morphCapacity = 0;  // vec4s
    gpu::Buffer instanceBuffer;  // the frame's instanced draws' InstanceData (a vertex buffer, kInstanceBinding)
    size_t instanceCapacity = 0;
    VkDescriptorSet set = VK_NULL_HANDLE;        // set 0: frame, objects, counters
    VkDescriptorSet shadowSet = VK_NULL_HANDLE;  // set 2: the shadow maps (or the stand-in)
    const ShadowMaps* boundShadows = nullptr;
    uint64_t shadowGeneration = 0;
    uint32_t timedParts = 0;  // the split parts its last timed frame wrote timestamps for
  };

  struct Draw {
    uint32_t index;  // into the object buffer
    const GpuMesh* mesh;
    VkDescriptorSet texture;
    const DrawItem* item;
    Box bounds;              // object space, the flag's wave included
    glm::dmat4 cameraClip;   // object to the camera's clip space, composed in double
    gpu_interface::PushData push;  // the material and the object's index (clip set per view)
    uint32_t exemptLights;         // bit i: light i's angle test is "faces the light" here (its housing)
  };

  // The frame being drawn, from prepare() to record().
  struct Frame {
    uint32_t slot = 0;
    std::vector<DrawItem> items;
    std::vector<Draw> opaque, transparent, casters;
    std::vector<gpu_interface::ObjectData> objects;  // what upload() wrote to the slot's object buffer (instances copy from it)
    ShadowPlan shadow;  // the lights' shadow views (world to each view's clip space), in the shaders' order
    std::vector<std::vector<uint32_t>> viewCasters;  // per view: the casters (into `casters`) it can see
    // per view, beside viewCasters: the coarser level each caster is drawn with (null: its whole mesh)
    std::vector<std::vector<const CasterLevel*>> viewCasterLevels;
    uint32_t shadowSize = 0;                        // texels per side that the views draw this frame
    std::vector<uint32_t> viewLayer;                // per view: its layer of the maps (drawn views only)
    uint32_t shadowLayers = 0;                      // layers in use: the views drawn
    // The lights are in the shaders' order (cube-mapped, single-view mapped, the rest):
    uint32_t shadowLightCount = 0, cubeLightCount = 0;      // lights 0 .. n-1 have maps / a cube of them
    uint32_t coneLights = 0, directionalLights = 0; // bit i: light i has the angle test / is directional
    glm::dmat4 planarClip{1.0};                     // world to clip through the planar shadow
    bool planar = false, depthGreater = true, cullBackFaces = true, count = false, timed = false, instancing = true;
    bool shadowed = false;  // a shadow view or the planar shadow: the casters are drawn
    uint32_t lights = 0;  // how many the frame has (a specialization constant of its pipelines)
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    uint32_t width = 0, height = 0;
    std::vector<RenderOptions::SplitPart> parts;  // a split view's parts (empty: one frame)
    uint32_t partWidth = 0;                       // each part's width; the frame's width when not split
    glm::vec4 divider{0.0f};
    glm::vec4 clearColor{0.0f};
    float clearDepth = 0.0f;
    glm::vec3 ambientLight{0.0f};        // the sum of the lights' La
    glm::vec3 ambientLightLinear{0.0f};  // pbr's: of each La decoded from sRGB
    // A frame like a new one that keeps its lists' memory: a frame of many objects would
    // otherwise map and fault in megabytes anew each time.
    void reset();
  };

  Impl(gpu::Context& context, const std::string& pipelineCachePath);
  ~Impl();

  // Host work for a frame: draw lists, uploads on first use, the slot's buffers. The slot's
  // previous frame must have finished. Its steps, in order:
  void prepare(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options, uint32_t slot);
  // The frame's settings, the timestamp pool on first use, the target and the slot's object buffer.
  void setUpFrame(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options, uint32_t slot,
                  bool planar, uint32_t lightCount);
  // The opaque, transparent and caster draws (meshes and textures uploaded on first use).
  void collectFrameDraws(const Scene& scene, const std::vector<Light>& lights);
  // Point lights narrowed to one view where their casters fit, then the lights and the plan in the
  // shaders' order (the draws' housing masks renamed with them).
  void orderLights(ShadowPlan& plan, std::vector<Light>& lights);
  // The shadow maps the views need (or the stand-in) bound in the slot's set.
  void bindShadowMaps(Slot& slot);
  // The frame's and objects' data into the slot's buffers, the transparent draws sorted back to
  // front, the counters cleared, the frame's statistics begun.
  void upload(const Scene& scene, const std::vector<Light>& lights, Slot& slot);
  // Records the prepared frame into the offscreen target (and, with readback, copies it out).
  // `beforeReadback` records more over the finished colour target (the demo's overlay).
  void record(VkCommandBuffer cmd, bool readback, const std::function<void(VkCommandBuffer)>& beforeReadback = {});
  // After the recorded frame has finished on the GPU: results that come back to the host.
  void finish();
  // The GPU time of the last frame recorded in `slot`, once its submission has finished (no wait);
  // nothing when it was not timed or its results are not there.
  std::optional<double> slotGpuMilliseconds(uint32_t slot);
  // The same for each part of a split view (empty: not split, not timed or not there).
  std::vector<double> slotSplitMilliseconds(uint32_t slot);
  // The slot's timestamps (`count` of them), waiting for them or not; nothing when not there.
  std::optional<std::vector<uint64_t>> slotTicks(uint32_t slot, uint32_t count, bool wait);
  double ticksToMs(uint64_t from, uint64_t to) const;
  Image8 render(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options);

  // Set 1 for an object: its texture (binding 0) and its material's emission map (binding 1),
  // a white texel for either that it lacks.
  // Set 1 for a draw: its texture, emission map, (pbr) metallic-roughness and occlusion maps and
  // its normal map.
  static constexpr uint32_t kTextureBindings = 5;
  VkDescriptorSet textureSet(const DrawItem& item, bool drawnInPbr, bool drawnPerPixel);
  // The per-draw push constants but for the clip matrix, which depends on the view: the material
  // as `shading` reads it (pbr reads the metallic-roughness parameters), the object's index.
  static gpu_interface::PushData materialPush(const DrawItem& item, uint32_t index, const glm::vec3& ambientLight, ShadingMode shading);
  const gpu::GpuTexture& uploaded(const std::shared_ptr<const Texture>& texture);
  TextureBinding makeBinding(std::shared_ptr<const Texture> source, const Image8& pixels, bool mipmaps,
                             TextureFilter filter);
  const GpuMesh& mesh(const std::shared_ptr<const Geometry>& geometry, const std::string& name);
  // The coarsest level of the caster's mesh that moves nothing in the view by more than
  // kCasterDeviationTexels (null: none, the whole mesh); the levels are made on first use.
  const CasterLevel* casterLevel(const Draw& caster, const glm::dmat4& view, uint32_t size);
  void ensureTarget(uint32_t width, uint32_t height, VkFormat depthFormat);
  void ensureShadowMaps(uint32_t views, uint32_t size);
  void reserveObjects(Slot& slot, size_t count);
  void reserveJoints(Slot& slot, size_t count);
  void reserveMorphs(Slot& slot, size_t vec4s);
  size_t writeMorphs(Slot& slot);
  // The shading of a draw in a part of the frame: the part's mode in a split view, else its own.
  ShadingMode partShading(const Draw& d, uint32_t part) const;
  PipelineKey colorKey(const Draw& d, ShadingMode shading) const;
  PipelineKey opaqueKey(const Draw& d, uint32_t part) const;       // colorKey, marking planar shadows' receivers
  PipelineKey transparentKey(const Draw& d, uint32_t part) const;  // colorKey, blended, both sides
  PipelineKey shadowDepthKey(const Draw& caster) const;
  PipelineKey planarShadowKey(const Draw& caster) const;  // flattened onto the receiver, dark, stencilled
  static void maskedCaster(const Draw& caster, PipelineKey& key);
  // The frame's passes in recording order: each shadow view that has casters (its depth), then the
  // colour pass in three parts (opaque objects, planar shadows, transparent objects). record() walks
  // them, and firstPipeline() takes the first draw's pipeline from the same list.
  enum class FramePass { ShadowView, Opaque, PlanarShadow, Transparent };
  struct PassRef {
    FramePass kind;
    uint32_t view = 0;  // the shadow view's index
    uint32_t part = 0;  // the split view's part
  };
  // One draw of a pass: what it draws, with which pipeline, through which clip matrix, with which
  // coarser caster level (null: the whole mesh).
  struct PassDraw {
    const Draw* draw;
    PipelineKey key;
    glm::dmat4 clip;
    const CasterLevel* level = nullptr;
  };
  std::vector<PassRef> passes() const;
  size_t drawCount(const PassRef& pass) const;
  PassDraw passDraw(const PassRef& pass, size_t k) const;
  // The pipeline of the first draw in `list` (null: the frame draws nothing).
  VkPipeline firstPipeline(const std::vector<PassRef>& list);
  void beginShadowView(VkCommandBuffer cmd, uint32_t view);
  // The colour pass of the whole frame, or of a split view's part (the first one clears the
  // dividers too).
  void beginColorPass(VkCommandBuffer cmd, uint32_t part);
  // What the command buffer has bound, so that a draw binds only what changes.
  struct DrawState {
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkDescriptorSet texture = VK_NULL_HANDLE;
    const GpuMesh* mesh = nullptr;
    VkBuffer indices = VK_NULL_HANDLE;
    uint32_t instances = 0;  // instance records written so far this frame
  };
  // Draws batch[0 .. count): one draw, or (count > 1) one instanced draw of them all. A draw with
  // a caster level draws its triangles over the mesh's vertices instead of the mesh's own.
  void draw(VkCommandBuffer cmd, const PassDraw* batch, uint32_t count, DrawState& state);
  // Whether b can be another instance of a's draw (draw_batches.cpp).
  static bool sameBatch(const PassDraw& a, const PassDraw& b);
  // Reorders `draws` so that those that could share an instanced draw follow each other, each
  // group where its first draw was (colour: the material counts; else only an alpha mask's).
  static void groupDraws(std::vector<Draw>& draws, bool colour);
  // The slot's instance buffer, room for `count` made, bound at kInstanceBinding.
  void bindInstances(VkCommandBuffer cmd, Slot& slot, size_t count);
  // Sizes the frame's shadow views to the image (scene/shadow_resolution.hpp), culls the casters
  // against each view and marks the views that see none in frame.shadow.perLight[i].w: those are
  // skipped (no clear, no draw).
  void planShadowViews(const RenderOptions& options);
  // frame.viewCasters[view]: the casters whose box reaches into the view.
  void cullCasters(size_t view);
  // The views' skipped bits, their casters' levels and their layers of the maps.
  void assignShadowLayers(bool coarseCasters);

  gpu::Context& ctx;
  gpu::UniqueDescriptorSetLayout setLayout, textureLayout, shadowLayout;
  gpu::UniquePipelineLayout pipelineLayout;
  gpu::UniqueDescriptorPool pool;
  std::array<Slot, kFramesInFlight> frames;
  VkDescriptorSet standInSet = VK_NULL_HANDLE;  // set 2 while drawing shadow maps: their vertex stage declares it too
  gpu::Buffer counterBuffer;
  gpu::UniqueQueryPool timestamps;  // kQueriesPerSlot per frame slot, made on first use
  double timestampPeriodNs = 0.0;   // 0: the queue has no timestamps
  std::vector<gpu::UniqueDescriptorPool> texturePools;
  uint32_t texturePoolFree = 0;
  std::unordered_map<const Texture*, TextureBinding> textures;
  std::map<std::array<const Texture*, kTextureBindings>, VkDescriptorSet> textureSets;  // by its maps
  std::optional<TextureBinding> white;  // what an object without a texture or emission map samples
  std::optional<PipelineCache> pipelines;
  // Holding the geometry keeps its address from being reused by another while the mesh is cached.
  std::unordered_map<const Geometry*, std::pair<std::shared_ptr<const Geometry>, GpuMesh>> meshes;
  std::optional<ShadowMaps> shadowStandIn;  // one texel, bound when no light casts map shadows
  std::optional<ShadowMaps> shadowMaps;
  uint64_t shadowGeneration = 0;  // bumped when shadowMaps is made anew
  std::optional<gpu::OffscreenTarget> target;
  FrameStats stats;
  Frame frame;
  ViewCulling culling;          // the frame's, its scratch kept
  std::vector<PassDraw> passList;  // record()'s, kept likewise
};

}  // namespace motorka::render
