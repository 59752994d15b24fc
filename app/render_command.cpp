#include "render_command.hpp"

#include "image/error_map.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/obj_scene.hpp"
#include "reference/reference_renderer.hpp"

#include "context_options.hpp"
#include "process_memory.hpp"
#include "progress_line.hpp"
#include "gpu/context.hpp"
#include "gpu/error.hpp"
#include "image/output_file.hpp"
#include "image/png_queue.hpp"
#include "render/renderer.hpp"
#include "scene_file/gallery_scene.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene/adaptive_tessellation.hpp"
#include "scene/scene.hpp"
#include "scene_source.hpp"
#include "render_budget.hpp"
#include "render_setup.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace motorka::app {
namespace {

// The error map's ground truth, the camera set up as for the frame: made before the frame so that
// a failure here leaves no file written.
Image8 groundTruth(Scene& scene, Size size, double time, bool verbose) {
  scene.animate(0.0, time);
  reference::ReferenceStats cost;
  Image8 truth;
  try {
    truth = reference::toImage(reference::render(scene, size.width, size.height, nullptr, &cost));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--error-map: the reference cannot draw this scene: ") + e.what());
  }
  if (verbose) {
    std::fprintf(stderr, "motorka: reference: %zu triangles traced, built in %.0f ms, traced and shaded in %.0f ms on %u threads\n",
                 cost.triangles, 1e3 * cost.buildSeconds, 1e3 * cost.traceSeconds, cost.threads);
  }
  return truth;
}

void writeFlipMap(const FlipResult& error, const Image8& image, const std::string& path, std::FILE* report) {
  writePng(path, errorMap(error, image.width, image.height));
  std::fprintf(report, "error map: mean FLIP %.5f against the ray-cast reference, largest %.3f; wrote %s\n", error.mean,
               double(*std::max_element(error.perPixel.begin(), error.perPixel.end())),
               isStandardOutput(path) ? "standard output" : std::filesystem::absolute(path).c_str());
}

void writeErrorMap(const Image8& truth, const Image8& image, const std::string& path, bool verbose, std::FILE* report) {
  const auto flipStart = std::chrono::steady_clock::now();
  const FlipResult error = flip(truth, image);
  if (verbose) {
    std::fprintf(stderr, "motorka: FLIP in %.0f ms\n",
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - flipStart).count());
  }
  writeFlipMap(error, image, path, report);
}

// "wrote 30 frames A .. B (2.10 s, 14.3 frames/s)"; `out` a frame pattern or standard output.
void printSequence(std::FILE* report, const std::string& out, FrameRange range, double seconds) {
  endProgressLine();
  const bool toStdout = isStandardOutput(out);
  const std::string first = toStdout ? "standard output" : std::filesystem::absolute(formatFrame(out, range.first)).string();
  const std::string last = toStdout ? "standard output" : std::filesystem::absolute(formatFrame(out, range.end - 1)).string();
  std::fprintf(report, "wrote %lld frames %s .. %s (%.2f s, %.1f frames/s)\n", static_cast<long long>(range.end - range.first),
               first.c_str(), last.c_str(), seconds, double(range.end - range.first) / seconds);
}

void printFrameStats(int64_t frame, const render::FrameStats& f) {
  std::fprintf(stderr,
               "motorka: frame %lld: %zu draws (%zu objects drawn as instances, %zu culled), %zu triangles; shadow views %zu drawn (%ux%u texels, %zu casters, %zu triangles), "
               "%zu skipped; %zu pipelines so far (%.0f ms creating them)\n",
               static_cast<long long>(frame), f.drawCalls, f.instancedObjects, f.culledDraws, f.triangles, f.shadowViews, f.shadowMapSize, f.shadowMapSize,
               f.shadowDraws, f.shadowTriangles, f.shadowViewsSkipped, f.pipelines, f.pipelineMilliseconds);
}

}  // namespace

void addRenderCommand(CLI::App& app, RenderCommandOptions& options) {
  CLI::App* render = app.add_subcommand("render", "Render frames headless and write them as PNG files");
  render->add_option("--scene", options.scene,
                     "Scene: luxo (LuxoGrandpa), gallery (every surface, --mesh adds an OBJ), slice (a sphere over a plane) "
                     "a scene file (docs/scenes.md), a glTF 2.0 file (.gltf, .glb) or a Wavefront OBJ (.obj, its MTL materials "
                     "read; framed and lit as a glTF without camera or lights)")
      ->capture_default_str();
  render->add_option("--out,-o", options.out,
                     "Output PNG (default <scene>.png, a file's name without .json; '-': standard output); with --frames a pattern like "
                     "'frame_%04d.png' (or '-': the frames' PNGs one after another)");
  render->add_option("--size", options.size, "Image size WxH")->capture_default_str();
  CLI::Option* shadingOption = render->add_option("--shading", options.shading, "gouraud (per vertex), phong (per pixel), npr (toon) or pbr (glTF's metallic-roughness BRDF, per pixel) for every object "
                                                  "(default: phong; a scene file: its own; a glTF: pbr)")
      ->check(CLI::IsMember({"gouraud", "phong", "npr", "pbr"}))
      ->each([&options](const std::string&) { options.shadingGiven = true; })
      ->capture_default_str();
  CLI::Option* tessOption = render->add_option("--tess", options.tessellation, "Tessellation N (= M) of every surface (a file: of those that do not set their own; default 32 or the file's)")
      ->check(CLI::Range(1, 4096))
      ->each([&options](const std::string&) { options.tessellationGiven = true; })
      ->capture_default_str();
  render->add_option("--time", options.time, "Animation time in seconds")->capture_default_str();
  render->add_option("--mesh", options.mesh, "An OBJ file to show in the gallery scene");
  render->add_option("--animation", options.animation, "Which of a glTF file's animations plays: its index or name (default: the first)");
  render->add_option("--texture", options.texture, "A PNG or JPEG image for the gallery's sphere");
  render->add_option("--shadows", options.shadows, "luxo: how the lamp shadows the second light; a file: the technique of every light that has one (none, planar or map)")
      ->check(CLI::IsMember({"none", "planar", "map"}))
      ->each([&options](const std::string&) { options.shadowsGiven = true; })
      ->capture_default_str();
  render->add_option("--lamp-shadow", options.lampShadow,
                     "luxo: the lamp's own light, by the angle test (cone) or a shadow map of its shade (map)")
      ->check(CLI::IsMember({"cone", "map"}))
      ->capture_default_str();
  render->add_flag("--glass", options.glass, "luxo: add a translucent glass pane (blended pass)");
  render->add_flag("--strict", options.strict,
                   "Make every warning about the scene's files an error (a texture that is missing or cannot be read, "
                   "a part of a glTF that is not drawn): for CI");
  render->add_option("--shadow-density", options.shadowDensity,
                     "Shadow map texels per screen pixel, along a line, where the casters' shadows fall (more: closer to the "
                     "exact shadow, slower; the rule of docs/shadows.md, floor 384 and cap 1024 texels)")
      ->check(CLI::Range(0.0625, 16.0))
      ->capture_default_str();
  render->add_option("--shadow-map-size", options.shadowMapSize,
                     "Fix every shadow view at SxS texels instead of the rule's size (0: the rule)")
      ->check(CLI::Range(0, 8192))
      ->capture_default_str();
  render->add_flag("--full-casters", options.fullCasters,
                   "Draw every shadow caster with its whole tessellation in the depth pass (by default each is drawn as "
                   "coarse as its shadow view allows, within a quarter texel: fewer triangles; to compare)");
  render->add_option("--depth", options.depth, "Depth: reversed (reversed-Z float) or standard")
      ->check(CLI::IsMember({"reversed", "standard"}))
      ->capture_default_str();
  render->add_option("--frames", options.frames, "Render frames A to B-1 of the animation (A:B)");
  render->add_option("--fps", options.fps, "Frames per second for --frames")->capture_default_str();
  render->add_option("--error-map", options.errorMap,
                     "Also ray-cast the exact frame on the CPU and write the per-pixel FLIP between the two here, in the "
                     "magma colour map (black: no visible difference, pale yellow: the largest); prints the mean FLIP");
  addBudgetOptions(render, options, {tessOption, shadingOption});
  render->add_option("--shard", options.shard,
                     "With --frames: render only part K of N (K/N; N consecutive blocks of the range), to spread a "
                     "sequence over machines (docs/many-machines.md: GNU parallel, Slurm)");
}

namespace {
// What loading a file cost, per object and per MB (docs/performance.md, "Scaling").
void printLoad(const std::string& file, const Scene& scene, std::chrono::steady_clock::duration took) {
  std::error_code ec;
  const double mb = double(std::filesystem::file_size(file, ec)) / 1e6;
  const double ms = std::chrono::duration<double, std::milli>(took).count();
  std::fprintf(stderr, "motorka: loaded %s: %zu objects, %.2f MB in %.0f ms\n", file.c_str(), scene.objectCount(), ec ? 0.0 : mb, ms);
}
}  // namespace

int runRender(const GlobalOptions& global, const RenderCommandOptions& options) {
  // Check every input before touching the device.
  const bool sequence = !options.frames.empty();
  FrameRange range = sequence ? parseFrameRange(options.frames) : FrameRange{0, 1};
  if (!options.shard.empty() && !sequence) throw std::invalid_argument("--shard splits a sequence: give --frames A:B too");
  if (!options.errorMap.empty() && sequence) throw std::invalid_argument("--error-map is for one frame: leave out --frames");
  const Shard shard = options.shard.empty() ? Shard{} : parseShard(options.shard);
  const FrameRange whole = range;
  range = shardFrames(range, shard);
  // Read the file before touching the device: a bad one fails fast and writes nothing.
  const auto loadStart = std::chrono::steady_clock::now();
  RenderSetup setup = prepareRender(options);
  Scene& scene = setup.scene;
  const Size size = setup.size;
  const bool file = setup.file;
  if (global.verbose && file) printLoad(options.scene, scene, std::chrono::steady_clock::now() - loadStart);
  std::string out = options.out.empty() ? sceneStem(options.scene) + (sequence ? "_%04d.png" : ".png") : options.out;
  const bool toStdout = isStandardOutput(out);  // every frame's PNG, one after another, on stdout
  if (sequence && !toStdout) checkFramePattern(out);
  if (range.first == range.end) {  // more shards than frames: this one has none
    std::fprintf(stderr, "motorka: shard %s of frames %lld:%lld has no frames\n", options.shard.c_str(),
                 static_cast<long long>(whole.first), static_cast<long long>(whole.end));
    return 0;
  }
  // What the command says goes to stderr when the pictures go to stdout.
  std::FILE* report = toStdout ? stderr : stdout;

  auto start = std::chrono::steady_clock::now();
  gpu::Context ctx(contextOptions(global));
  render::Renderer renderer(ctx, pipelineCachePath(ctx));
  const render::RenderOptions shadowOptions = setup.renderOptions;
  if (sequence) keepFramesInHeap();
  PngQueue files;  // encodes frame k while frame k + 1 renders
  // One scene for the whole sequence (its meshes are uploaded once); every animation in it is a
  // closed-form function of time, so each frame is posed from its own time alone: frames are
  // independent and deterministic.
  const double maxFlip = setup.maxFlip;
  // The error map's ground truth first (the camera set up as for the frame), so that a failure
  // there leaves no file written.
  // (With a budget the frame is measured against the reference anyway.)
  const Image8 truth = options.errorMap.empty() || maxFlip > 0 ? Image8() : groundTruth(scene, size, options.time, global.verbose);
  std::optional<budget::BudgetRenderer> planner;
  if (maxFlip > 0) planner.emplace(renderer, budgetSettings(options, maxFlip));
  std::string budgetLine;
  for (int64_t frame = range.first; frame < range.end; ++frame) {
    double time = sequence ? double(frame) / options.fps : options.time;
    scene.animate(0.0, time);
    if (!planner) applyTargetErrors(scene, size.height);
    Image8 image;
    try {
      if (planner) {
        const bool measure = (frame - range.first) % options.measureEvery == 0;
        budget::BudgetFrame planned = renderWithinBudget(*planner, scene, size, shadowOptions, measure, frame, sequence, global.verbose);
        budgetLine = budgetSummary(planned);
        if (!options.errorMap.empty()) writeFlipMap(planned.flip, planned.image, options.errorMap, report);
        image = std::move(planned.image);
      } else {
        image = renderer.render(scene, size.width, size.height, shadowOptions);
      }
    } catch (const gpu::VulkanError& e) {
      if (!sequence) throw;
      // The frames before this one are written (the queue finishes them as it goes); say which was lost.
      throw gpu::VulkanError(e.result(), "frame " + std::to_string(frame) + " of " + options.frames + ": " + e.what(), e.site());
    }
    if (global.verbose) printFrameStats(frame, renderer.lastFrame());
    std::string path = sequence && !toStdout ? formatFrame(out, frame) : out;
    if (!options.errorMap.empty() && !planner) writeErrorMap(truth, image, options.errorMap, global.verbose, report);
    files.push(path, std::move(image));
    if (!sequence) {
      files.finish();  // written (or failed) before it is announced
      double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      const std::string what = planner ? budgetLine : frameChoices(options, setup, renderer.lastFrame().triangles);
      std::fprintf(report, "wrote %s (%s, t = %g s, %ux%u, %s, %s, %.0f ms)\n",
                   toStdout ? "standard output" : std::filesystem::absolute(path).c_str(), options.scene.c_str(), time, size.width,
                   size.height, what.c_str(), ctx.deviceName().c_str(), ms);
    } else {
      std::fprintf(stderr, "\rmotorka: frame %lld of %lld-%lld", static_cast<long long>(frame),
                   static_cast<long long>(range.first), static_cast<long long>(range.end - 1));
      progressLineOpened();
    }
  }
  files.finish();
  if (sequence) printSequence(report, out, range, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (ctx.validationMessageCount() > 0) {
    std::fprintf(stderr, "motorka: error: %zu validation message(s)\n", ctx.validationMessageCount());
    return 3;
  }
  return 0;
}

}  // namespace motorka::app
