#include "bench_engine_costs.hpp"

#include "process_memory.hpp"

#include "gpu/context.hpp"
#include "image/flip.hpp"
#include "image/png_queue.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"

#include <chrono>
#include <cmath>

namespace motorka::app {
namespace {

using Clock = std::chrono::steady_clock;

// A headless sequence: rendering alone, then captured with readback and PNG encoding overlapped
// (the worker encodes frame k while frame k + 1 renders), then with encoding inline. The three
// alternate in rounds and each is the median over rounds, so that a slow spell of a shared
// machine does not land on one of them only; the capture share is the median of the rounds' ratios.
CaptureCost measureCapture(gpu::Context& ctx, const std::filesystem::path& dir, const Config& config, bool quick) {
  const int rounds = quick ? 2 : 7, frames = quick ? 10 : 30;
  std::string unused;
  Scene scene = buildScene(config, &unused);
  const uint32_t w = config.size.width, h = config.size.height;
  render::Renderer renderer(ctx);
  render::RenderOptions renderOnly;
  renderOnly.readBack = false;
  renderer.render(scene, w, h);  // warm up
  auto throughput = [&](auto&& frame) {
    auto t0 = Clock::now();
    for (int f = 0; f < frames; ++f) {
      scene.animate(0.0, f / 30.0);
      frame(f);
    }
    return frames / std::chrono::duration<double>(Clock::now() - t0).count();
  };
  keepFramesInHeap();  // as `render --frames` does
  std::filesystem::create_directories(dir / "capture");
  auto path = [&](int f) { return (dir / "capture" / ("frame_" + std::to_string(f) + ".png")).string(); };
  std::vector<double> renderOnlyFps, captureFps, inlineFps, shares;
  for (int round = 0; round < rounds; ++round) {
    renderOnlyFps.push_back(throughput([&](int) { renderer.render(scene, w, h, renderOnly); }));
    {
      PngQueue files;
      captureFps.push_back(throughput([&](int f) { files.push(path(f), renderer.render(scene, w, h)); }));
      files.finish();
    }
    inlineFps.push_back(throughput([&](int f) { writePng(path(f), renderer.render(scene, w, h)); }));
    shares.push_back(captureFps.back() / renderOnlyFps.back());
  }
  std::filesystem::remove_all(dir / "capture");
  CaptureCost c;
  c.renderOnlyFps = bench::summarize(renderOnlyFps).median;
  c.captureFps = bench::summarize(captureFps).median;
  c.inlineFps = bench::summarize(inlineFps).median;
  c.share = bench::summarize(shares).median;
  c.at = "LuxoGrandpa, Phong, N = " + std::to_string(config.n) + ", " + sizeName(config.size) + ", second light's shadows " +
         shadowName(config.shadows) + ", " + std::to_string(rounds) + " rounds of " + std::to_string(frames) + " frames";
  return c;
}

// LuxoGrandpa's ground truth as `render --error-map` makes it: the reference frame and the FLIP of
// a GPU frame against it, the median of a few runs.
GroundTruthCost measureGroundTruth(gpu::Context& ctx, const Config& config, bool quick) {
  std::string unused;
  Scene scene = buildScene(config, &unused);
  const uint32_t w = config.size.width, h = config.size.height;
  render::Renderer renderer(ctx);
  const Image8 frame = renderer.render(scene, w, h);
  std::vector<double> build, trace, flipMs;
  GroundTruthCost g;
  for (int run = 0; run < (quick ? 1 : 5); ++run) {
    reference::ReferenceStats stats;
    const Image8 truth = reference::toImage(reference::render(scene, w, h, nullptr, &stats));
    auto t0 = Clock::now();
    (void)flip(truth, frame);
    flipMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    build.push_back(1e3 * stats.buildSeconds);
    trace.push_back(1e3 * stats.traceSeconds);
    g.triangles = stats.triangles;
  }
  g.buildMs = bench::summarize(build).median;
  g.traceMs = bench::summarize(trace).median;
  g.flipMs = bench::summarize(flipMs).median;
  g.at = "LuxoGrandpa, Phong, N = " + std::to_string(config.n) + ", " + sizeName(config.size) + ", second light's shadows " +
         shadowName(config.shadows);
  return g;
}

}  // namespace

EngineCosts measureEngineCosts(gpu::Context& ctx, const std::filesystem::path& dir, bool quick, const std::vector<Row>& rows) {
  EngineCosts costs;
  // The CPU share, from the sweep: LuxoGrandpa with Phong at the largest size and N = 64 (or the largest N there).
  const Row* chosen = nullptr;
  for (const Row& r : rows) {
    const Config& c = r.config;
    if (c.scene != "luxo" || c.mode != ShadingMode::Phong || c.targetError > 0 || c.shadows != ShadowTechnique::None) continue;
    if (!chosen || c.size.width > chosen->config.size.width ||
        (c.size.width == chosen->config.size.width && std::abs(c.n - 64) < std::abs(chosen->config.n - 64))) {
      chosen = &r;
    }
  }
  if (chosen) {
    costs.cpuShare = chosen->cpu.median / chosen->wall.median;
    costs.cpuShareAt = "LuxoGrandpa, Phong, N = " + std::to_string(chosen->config.n) + ", " + sizeName(chosen->config.size);
  }

  // Time to first frame with a cold pipeline cache (no file) and a warm one (the file the last
  // renderer left), alternating, each the median of three; a throwaway renderer first, so that
  // neither pays for the process's own first allocations.
  const Config first{"luxo", ShadingMode::Phong, quick ? 16 : 32, quick ? Size{320, 240} : Size{640, 480}};
  std::filesystem::path cacheFile = dir / "pipeline_cache.bin";
  std::vector<double> coldMs, warmMs, coldPipelineMs, warmPipelineMs;
  for (int run = -1; run < 6; ++run) {
    const bool warm = run >= 0 && run % 2 == 1;
    if (!warm) std::filesystem::remove(cacheFile);
    std::string unused;
    Scene scene = buildScene(first, &unused);
    auto t0 = Clock::now();
    render::Renderer fresh(ctx, cacheFile.string());
    fresh.render(scene, first.size.width, first.size.height);
    if (run < 0) continue;
    (warm ? warmMs : coldMs).push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    (warm ? warmPipelineMs : coldPipelineMs).push_back(fresh.lastFrame().pipelineMilliseconds);
  }  // each renderer saves the cache as it goes
  costs.coldFirstFrameMs = bench::summarize(coldMs).median;
  costs.warmFirstFrameMs = bench::summarize(warmMs).median;
  costs.coldPipelineMs = bench::summarize(coldPipelineMs).median;
  costs.warmPipelineMs = bench::summarize(warmPipelineMs).median;
  std::error_code ec;
  costs.cacheBytes = std::filesystem::file_size(cacheFile, ec);

  // The sequence `motorka render --frames` captures by default (LuxoGrandpa with both lights'
  // shadows, 600x600), and a light frame (no second-light shadows, 640x480) where the encoder's
  // fixed cost weighs most.
  Config defaults{"luxo", ShadingMode::Phong, quick ? 16 : 32, quick ? Size{320, 320} : Size{600, 600},
                  ShadowTechnique::Map, LampShadow::Cone};
  costs.capture = measureCapture(ctx, dir, defaults, quick);
  costs.lightCapture = measureCapture(ctx, dir, first, quick);
  // `render --error-map` of LuxoGrandpa as it comes (both lights' shadows) at 640x480.
  const Config truth{"luxo", ShadingMode::Phong, quick ? 16 : 32, quick ? Size{320, 240} : Size{640, 480}, ShadowTechnique::Map,
                     LampShadow::Cone};
  costs.groundTruth = measureGroundTruth(ctx, truth, quick);
  return costs;
}



}  // namespace motorka::app
