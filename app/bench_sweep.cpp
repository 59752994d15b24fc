#include "bench_sweep.hpp"

#include "image/png_queue.hpp"
#include "bench_budget.hpp"
#include "budget/budget_renderer.hpp"
#include "progress_line.hpp"

#include "image/error_map.hpp"

#include "gpu/context.hpp"
#include "image/image.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "scene/adaptive_tessellation.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene_source.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace motorka::app {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kErrorTime = 2.5;  // the frame whose error is measured
constexpr double kSphereShininess = 60.0;
constexpr double kTimeStep = 1.0 / 30.0;

void progress(size_t done, size_t total, const std::string& what, double elapsed) {
  const int width = 30;
  int filled = int(double(done) / double(total) * width);
  double eta = done > 0 ? elapsed / double(done) * double(total - done) : 0.0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu  %-40s elapsed %s  ETA %s ", std::string(size_t(filled), '#').c_str(),
               std::string(size_t(width - filled), '.').c_str(), done, total, what.c_str(), duration(elapsed).c_str(),
               done > 0 ? duration(eta).c_str() : "?");
  std::fflush(stderr);
  progressLineOpened();
}

template <typename T>
bool selected(const std::vector<T>& chosen, const T& value) {
  return std::find(chosen.begin(), chosen.end(), value) != chosen.end();
}

}  // namespace

const char* modeName(ShadingMode m) { return shadingModeName(m); }
const char* shadowName(ShadowTechnique t) {
  return t == ShadowTechnique::None ? "none" : t == ShadowTechnique::Planar ? "planar" : "map";
}
const char* lampName(LampShadow l) { return l == LampShadow::Map ? "map" : "cone"; }
const char* rowShading(const Config& c) {
  if (c.againstPbr) return c.mode == ShadingMode::Gouraud ? "gouraud_vs_pbr" : "phong_vs_pbr";
  return c.maxFlip > 0 ? "budget" : modeName(c.mode);
}
namespace {

// <scene label>_<shading>_<N or E=target>_<size>_<shadows>_<lamp>[_density<D>]
std::string configName(const Config& c) {
  const std::string n = c.maxFlip > 0         ? "F=" + densityName(c.maxFlip)
                        : c.targetError > 0 ? "E=" + std::to_string(c.targetError).substr(0, 4)
                                            : std::to_string(c.n);
  const std::string density = c.shadowDensity > 0 ? "_density" + densityName(c.shadowDensity) : "";
  return sceneLabel(c.scene) + "_" + rowShading(c) + "_" + n + "_" + sizeName(c.size) + "_" + shadowName(c.shadows) + "_" +
         lampName(c.lamp) + density;
}

}  // namespace

std::string errorMapName(const Config& c) { return "error_" + configName(c) + ".png"; }
std::string frameName(const Config& c) { return "frame_" + configName(c) + ".png"; }

std::string referenceName(const Config& c) {
  // Gouraud and Phong approximate exact Blinn-Phong; NPR approximates the exact toon rule, pbr the
  // exact metallic-roughness BRDF (and so do the course's modes in a row against it). A budget row
  // keeps the scene's own modes (an NPR object stays NPR): its reference is the scene's own.
  return "reference_" + sceneLabel(c.scene) + "_" + sizeName(c.size) + "_" + shadowName(c.shadows) + "_" + lampName(c.lamp) +
         (c.maxFlip > 0                                  ? "_budget"
          : c.mode == ShadingMode::Npr                   ? "_toon"
          : c.mode == ShadingMode::Pbr || c.againstPbr ? "_pbr"
                                                         : "") +
         ".png";
}

std::string sceneLabel(const std::string& scene) { return scene == "sphere" ? scene : sceneStem(scene); }

void checkBenchScene(const std::string& scene) {
  if (scene == "sphere") return;
  checkSceneName(scene);
}

namespace {

// Does the scene draw any parametric surface (so that N changes it)?
bool hasSurfaces(const Scene& scene) {
  bool any = false;
  std::vector<DrawItem> draws = scene.collectDraws();
  for (const DrawItem& d : draws) {
    any |= dynamic_cast<const SurfaceGeometry*>(d.geometry.get()) != nullptr ||
           dynamic_cast<const CompositeGeometry*>(d.geometry.get()) != nullptr;
  }
  return any;
}

}  // namespace

std::string densityName(double density) {
  std::ostringstream text;
  text << density;  // the shortest form that reads back: 0.5, 2, 1.25
  return text.str();
}

std::string sizeName(Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

std::string duration(double seconds) {
  char text[32];
  int s = int(std::lround(seconds));
  std::snprintf(text, sizeof text, s >= 60 ? "%dm%02ds" : "%ds", s >= 60 ? s / 60 : s, s % 60);
  return text;
}

Scene buildScene(const Config& c, std::string* choice) {
  Scene scene;
  // A budget row's N is its plan's; 32 is what the plan retessellates from (composites keep their proportions).
  const int n = c.targetError > 0 ? 16 : c.maxFlip > 0 ? 32 : c.n;
  if (c.scene == "sphere") {
    scene = makeHighlightSphereScene(n);
  } else if (c.scene == "luxo") {
    LuxoOptions luxo;
    luxo.tessellation = n;
    luxo.shadows = c.shadows;
    luxo.lampShadow = c.lamp;
    scene = makeLuxoScene(luxo);
  } else {  // another built-in scene or a file, with its own lights and shadows
    SceneRequest request;
    request.scene = c.scene;
    if (n > 0) request.tessellation = n;
    scene = makeScene(request);
  }
  if (c.maxFlip == 0) scene.setShading(c.mode);
  scene.camera.setAspect(float(c.size.width) / float(c.size.height));
  if (c.targetError > 0) {
    // Chosen for the frame whose error is measured; the choice is kept for the timed frames.
    scene.animate(0.0, kErrorTime);
    for (const AdaptiveChoice& a : tessellateForError(scene, c.size.width, c.size.height, c.targetError)) {
      *choice += (choice->empty() ? "" : " ") + a.object + "=" + std::to_string(a.n);
    }
  }
  return scene;
}

std::vector<Config> plan(const SweepSelection& s) {
  const bool q = s.quick;
  const std::vector<std::string> scenes = s.scenes.empty() ? std::vector<std::string>{"sphere", "luxo"} : s.scenes;
  // A glTF's sweep has pbr among its default modes: the model it was authored for.
  auto modesOf = [&s](const std::string& scene) {
    if (!s.modes.empty()) return s.modes;
    std::vector<ShadingMode> all{ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr};
    if (scenefile::isGltfPath(scene)) all.push_back(ShadingMode::Pbr);
    return all;
  };
  const std::vector<ShadingMode> modes = modesOf("");
  const std::vector<int> tessellations = !s.tessellations.empty() ? s.tessellations
                                         : q ? std::vector<int>{4, 16, 64}
                                             : std::vector<int>(budget::kTessellationLadder.begin(), budget::kTessellationLadder.end());
  const std::vector<Size> sizes = !s.sizes.empty() ? s.sizes
                                  : q ? std::vector<Size>{{320, 240}}
                                      : std::vector<Size>{{640, 480}, {1280, 720}};
  std::vector<Config> configs;
  // Each scene once, in the order given; a scene of meshes only is swept at its own geometry.
  std::vector<std::string> order;
  for (const std::string& scene : scenes)
    if (!selected(order, scene)) order.push_back(scene);
  std::vector<std::string> withSurfaces;
  for (const std::string& scene : order) {
    bool surfaces = true;
    if (scene != "sphere" && scene != "luxo") {
      SceneRequest request;
      request.scene = scene;
      surfaces = hasSurfaces(makeScene(request));
    }
    if (surfaces) withSurfaces.push_back(scene);
    for (Size size : sizes)
      for (ShadingMode mode : modesOf(scene)) {
        if (!surfaces) {
          configs.push_back({scene, mode, 0, size});
          continue;
        }
        for (int n : tessellations) configs.push_back({scene, mode, n, size});
      }
  }
  if (selected(scenes, std::string("luxo"))) {
    // The shadow techniques and the lamp's cone against its map, at one tessellation and size.
    const int n = s.tessellations.empty() ? (q ? 16 : 32) : s.tessellations[s.tessellations.size() / 2];
    for (ShadingMode mode : modes)
      for (ShadowTechnique shadows : {ShadowTechnique::None, ShadowTechnique::Planar, ShadowTechnique::Map})
        for (LampShadow lamp : {LampShadow::Cone, LampShadow::Map}) {
          if (shadows == ShadowTechnique::None && lamp == LampShadow::Cone) continue;  // in the main sweep
          if (!s.shadows.empty() && !selected(s.shadows, shadows)) continue;
          if (!s.lampShadows.empty() && !selected(s.lampShadows, lamp)) continue;
          configs.push_back({"luxo", mode, n, sizes.front(), shadows, lamp});
        }
    // The map's own trade between time and error: the same rows at other densities.
    for (double density : s.shadowDensities)
      for (ShadingMode mode : modes) {
        Config c{"luxo", mode, n, sizes.front(), ShadowTechnique::Map, LampShadow::Cone};
        c.shadowDensity = density;
        configs.push_back(c);
      }
  }
  // What the course's model costs in error on a model authored for pbr: its Gouraud and Phong frames
  // against the pbr reference, a row each per scene (at the first size, the middle N), wherever pbr
  // is swept.
  for (const std::string& scene : order) {
    const std::vector<ShadingMode> own = modesOf(scene);
    if (!selected(own, ShadingMode::Pbr)) continue;
    const bool surfaces = selected(withSurfaces, scene);
    const int n = surfaces ? tessellations[tessellations.size() / 2] : 0;
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
      Config c{scene, mode, n, sizes.front()};
      c.againstPbr = true;
      configs.push_back(c);
    }
  }
  // The error budget: per-object mode and N for a mean FLIP, on every scene at the first size, with
  // the shadows of the scene's tessellation sweep (LuxoGrandpa's: none but the lamp's cone).
  for (const std::string& scene : order)
    for (double budget : s.budgets) {
      Config c{scene, ShadingMode::Phong, 0, sizes.front()};
      c.maxFlip = budget;
      configs.push_back(c);
    }
  // "Model only what a scene requires": per-object tessellation for a target error, beside uniform N.
  for (const std::string& scene : withSurfaces) {
    if (!s.adaptive) continue;
    for (ShadingMode mode : modes) {
      Config c{scene, mode, 0, sizes.front()};
      c.targetError = s.targetError;
      configs.push_back(c);
    }
  }
  return configs;
}

namespace {

// Configurations that draw the same geometry (they differ in shading mode or size) share one
// scene, tessellated and uploaded once per round.
std::string groupKey(const Config& c) {
  std::ostringstream key;
  key << c.scene << '/' << c.n << '/' << shadowName(c.shadows) << '/' << lampName(c.lamp);
  // The adaptive choice depends on the size and, for Gouraud, on the shading mode; a budget's on both.
  if (c.targetError > 0) key << '/' << c.targetError << '/' << sizeName(c.size) << '/' << modeName(c.mode);
  if (c.maxFlip > 0) key << "/budget " << c.maxFlip << '/' << sizeName(c.size);
  return key.str();
}

// A configuration's ground truth, once per scene, size, shadows and lamp (and toon rule).
struct Reference {
  reference::ReferenceImage exact;
  Image8 image;
  FlipReference flip;
};

// The row's error: its frame at kErrorTime against the reference of the same frame (made on first
// use and written beside the reports); with `images`, its frame and error map are queued for writing.
void measureError(Row& row, Scene& scene, render::Renderer& renderer, std::map<std::string, Reference>& references,
                  const std::filesystem::path& dir, PngQueue* images) {
  const Config& c = row.config;
  scene.animate(0.0, kErrorTime);
  const std::string key = referenceName(c);
  auto ref = references.find(key);
  if (ref == references.end()) {
    if (c.againstPbr) scene.setShading(ShadingMode::Pbr);  // the authored model's exact frame
    reference::ReferenceImage exact = reference::render(scene, c.size.width, c.size.height);
    if (c.againstPbr) scene.setShading(c.mode);
    Image8 image = reference::toImage(exact);
    writePng((dir / key).string(), image);
    FlipReference prepared(image);
    ref = references.emplace(key, Reference{std::move(exact), std::move(image), std::move(prepared)}).first;
  }
  const Reference& truth = ref->second;
  render::RenderOptions errorOptions;
  if (c.shadowDensity > 0) errorOptions.shadowDensity = c.shadowDensity;
  Image8 frame = renderer.render(scene, c.size.width, c.size.height, errorOptions);
  FlipResult flip;
  row.error = bench::measureError(truth.image, truth.flip, frame, &flip);
  if (c.scene == "sphere") {
    std::vector<bool> mask(truth.exact.item.size());
    for (size_t p = 0; p < mask.size(); ++p) mask[p] = truth.exact.item[p] == 0;
    row.peakLoss = bench::peakLoss(truth.image, frame, mask);
    if (c.n > 0) row.predictedLoss = 1.0 - std::pow(std::cos(std::numbers::pi / c.n), kSphereShininess);
  }
  if (images) {  // encoded on the queue's thread while the sweep goes on
    images->push((dir / errorMapName(c)).string(), errorMap(flip, c.size.width, c.size.height));
    images->push((dir / frameName(c)).string(), std::move(frame));
  }
}

}  // namespace

std::vector<Row> runSweep(gpu::Context& ctx, const std::vector<Config>& configs, const SweepTiming& timing,
                          const std::filesystem::path& dir) {
  if (timing.rounds < 1 || timing.frames < timing.rounds) throw std::invalid_argument("need at least one frame per round");
  std::vector<std::vector<size_t>> groups;  // indices into configs, in the plan's order
  std::map<std::string, size_t> groupOf;
  for (size_t i = 0; i < configs.size(); ++i) {
    auto [it, added] = groupOf.emplace(groupKey(configs[i]), groups.size());
    if (added) groups.emplace_back();
    groups[it->second].push_back(i);
  }

  render::Renderer renderer(ctx);
  std::map<std::string, Reference> references;
  std::optional<PngQueue> images;
  if (timing.images) images.emplace(8);
  std::vector<Row> rows(configs.size());
  std::vector<std::vector<double>> gpuMs(configs.size()), cpuMs(configs.size()), wallMs(configs.size());
  std::vector<int> framesDone(configs.size(), 0);  // each configuration's animation runs on across rounds
  const size_t total = configs.size() * size_t(timing.rounds);
  size_t done = 0;
  auto start = Clock::now();
  // Every configuration's frames are spread over the rounds, so that a slow spell of the machine
  // (a shared one has them) touches a part of each configuration's frames instead of all of a few.
  std::map<size_t, Scene> budgetScenes;  // a budget row's scene is planned once and kept for every round
  for (int round = 0; round < timing.rounds; ++round) {
    const int measured = timing.frames / timing.rounds + (round < timing.frames % timing.rounds ? 1 : 0);
    for (size_t g = 0; g < groups.size(); ++g) {
      const std::vector<size_t>& group = groups[g];
      const bool budgeted = configs[group.front()].maxFlip > 0;
      std::string choice;
      Scene built;
      if (!budgeted || round == 0) built = buildScene(configs[group.front()], &choice);
      Scene& scene = !budgeted ? built : round == 0 ? budgetScenes.emplace(g, std::move(built)).first->second : budgetScenes.at(g);
      for (size_t i : group) {
        const Config& c = configs[i];
        std::string what = sceneLabel(c.scene) + " " + rowShading(c) + " " +
                           (c.maxFlip > 0 ? "E=" + densityName(c.maxFlip)
                                          : "N=" + (c.targetError > 0 ? "adaptive" : c.n > 0 ? std::to_string(c.n) : "file's")) +
                           " " + sizeName(c.size) + (timing.rounds > 1 ? " round " + std::to_string(round + 1) : "");
        progress(done, total, what, std::chrono::duration<double>(Clock::now() - start).count());
        if (!budgeted) scene.setShading(c.mode);
        scene.camera.setAspect(float(c.size.width) / float(c.size.height));
        Row& row = rows[i];
        if (round == 0) {
          row.config = c;
          row.choice = choice;
          if (budgeted) planBudgetRow(row, scene, kErrorTime, renderer, dir, images ? &*images : nullptr);
          else measureError(row, scene, renderer, references, dir, images ? &*images : nullptr);
        }

        // Timing: warm-up (the full count in the first round; one frame after each switch later),
        // then frames on a fixed time step, no readback.
        render::RenderOptions options;
        options.measureGpuTime = true;
        options.readBack = false;
        if (c.shadowDensity > 0) options.shadowDensity = c.shadowDensity;
        if (row.budgetDensity > 0) options.shadowDensity = row.budgetDensity;
        const int warmUp = round == 0 ? timing.warmUp : std::min(timing.warmUp, 1);
        for (int f = -warmUp; f < measured; ++f) {
          // The error frame's images are encoded during the warm-up, never beside a measured frame.
          if (f == 0 && images) images->finish();
          scene.animate(0.0, framesDone[i]++ * kTimeStep);
          auto f0 = Clock::now();
          renderer.render(scene, c.size.width, c.size.height, options);
          double wall = std::chrono::duration<double, std::milli>(Clock::now() - f0).count();
          if (f < 0) continue;
          wallMs[i].push_back(wall);
          cpuMs[i].push_back(renderer.lastFrame().cpuMilliseconds);
          if (renderer.lastFrame().gpuMilliseconds >= 0) gpuMs[i].push_back(renderer.lastFrame().gpuMilliseconds);
        }
        row.triangles = renderer.lastFrame().triangles;
        ++done;
      }
      renderer.releaseUnused();
    }
  }
  if (images) images->finish();
  for (size_t i = 0; i < configs.size(); ++i) {
    rows[i].gpuSamples = gpuMs[i];
    rows[i].wallSamples = wallMs[i];
    rows[i].gpu = bench::summarize(gpuMs[i]);
    rows[i].cpu = bench::summarize(cpuMs[i]);
    rows[i].wall = bench::summarize(wallMs[i]);
  }
  progress(total, total, "engine costs", std::chrono::duration<double>(Clock::now() - start).count());
  return rows;
}

}  // namespace motorka::app
