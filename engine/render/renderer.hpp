#pragma once
// Turns a Scene into a frame. Vulkan stays behind this interface: callers see scenes and images.
//
// The frame is made of the passes the scene needs, and no others: a shadow pass (depth from every
// view of every light that casts map shadows) only if some light does; the opaque pass; the seed's
// planar shadows (with a stencil) only if some light casts them; a blended pass for materials with
// alpha < 1, drawn back to front, only if there are any.
#include "image/image.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace motorka::gpu {
class Context;
}

namespace motorka::render {

struct RenderOptions {
  bool cullBackFaces = true;     // false: closed solids too are drawn without culling (to compare)
  bool viewCulling = true;       // false: every object is drawn, seen or not (scene/view_culling.hpp; to compare)
  bool instancing = true;        // false: one draw per object, never one for many that share a mesh (to compare)
  bool countFragments = false;   // count the main pass's fragment shader invocations (slower)
  uint32_t shadowMapSize = 0;    // texels per side of each shadow view; 0: sized to the image (below)
  double shadowDensity = 1.0;    // with shadowMapSize 0: shadow texels per screen pixel, along a line
                                 // (the rule is in scene/shadow_resolution.hpp)
  bool coarseCasters = true;     // false: casters keep their whole tessellation in the depth pass (to compare)
  bool measureGpuTime = false;   // timestamp queries around the frame's commands
  bool readBack = true;          // false: render() returns an empty image (for timing the rendering alone)
  // The split view: the frame drawn once per part, side by side in one pass over the shadow maps,
  // each part splitWidth wide at its x with every object in the part's shading mode (the camera's
  // aspect should be the part's); what lies between the parts is splitDivider's colour. Each part
  // is the frame rendered alone at splitWidth x height, but for the interpolation's last rounding
  // at the viewport's offset (one step of 1/255 in a few pixels).
  struct SplitPart {
    uint32_t x = 0;
    ShadingMode shading = ShadingMode::Phong;
  };
  std::vector<SplitPart> split;  // empty: one frame, each object in its own mode
  uint32_t splitWidth = 0;
  glm::vec4 splitDivider{230 / 255.0f, 230 / 255.0f, 230 / 255.0f, 1.0f};
};

constexpr size_t kMaxSplitParts = 3;

struct FrameStats {
  size_t drawCalls = 0;          // draw commands of the frame (an instanced draw counts once)
  size_t triangles = 0;
  size_t culledDraws = 0;        // objects left out: outside the camera's view and every shadow's
  size_t instancedObjects = 0;   // draws of objects made as instances of a shared draw (all passes)
  size_t pipelines = 0;         // pipelines created so far (one per key the scenes used)
  double pipelineMilliseconds = 0.0;  // time spent creating them so far
  size_t shadowViews = 0;       // depth passes rendered from lights
  size_t shadowViewsSkipped = 0;  // shadow views that saw no caster: not cleared, not drawn
  size_t shadowDraws = 0;       // casters drawn into shadow views (after culling against each view)
  size_t shadowTriangles = 0;   // the triangles those draws had (coarser caster levels counted as drawn)
  uint32_t shadowMapSize = 0;   // texels per side that this frame's shadow views drew
  size_t planarShadows = 0;     // casters flattened onto the shadow plane
  size_t transparentDraws = 0;  // objects in the blended pass
  size_t texturedDraws = 0;     // objects drawn by a pipeline that samples a texture
  uint64_t fragmentInvocations = 0;  // with countFragments, on a device that can count
  double gpuMilliseconds = -1.0;     // with measureGpuTime, where the queue has timestamps; else < 0
  // With a split view and gpuMilliseconds: each part's time, its colour pass and the shared shadow pass.
  std::vector<double> splitGpuMilliseconds;
  double cpuMilliseconds = 0.0;      // motorka's own work for the frame: preparing and recording it
};

class Renderer {
 public:
  // pipelineCachePath: a file to keep compiled pipelines in between runs (empty: none).
  explicit Renderer(gpu::Context& ctx, const std::string& pipelineCachePath = "");
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders `scene` at width x height (the camera's aspect is taken as given) and reads it back.
  Image8 render(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options = {});
  const FrameStats& lastFrame() const;
  // Drops cached meshes and textures that no scene holds any more (after rebuilding a scene).
  void releaseUnused();
  bool pipelineCacheLoaded() const;  // the pipeline cache file existed and matched this device

  struct Impl;

 private:
  friend class Presenter;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motorka::render
