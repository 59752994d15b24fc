#include "bench_command.hpp"

#include "bench/plot.hpp"
#include "bench/statistics.hpp"
#include "context_options.hpp"
#include "geometry/polygon_mesh.hpp"
#include "gpu/context.hpp"
#include "image/png_queue.hpp"
#include "reference/ray_caster.hpp"
#include "render/renderer.hpp"
#include "scene/adaptive_tessellation.hpp"
#include "scene/luxo_scene.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

namespace motorka::app {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kErrorTime = 2.5;  // the frame whose error is measured
constexpr double kSphereShininess = 60.0;

struct Config {
  std::string scene;  // "luxo" or "sphere"
  ShadingMode mode;
  int n;
  Size size;
  // The main sweep draws LuxoGrandpa without the second light's shadows (a shadow map would
  // multiply the geometry work by its seven views at every N); the shadow sweep compares them.
  ShadowTechnique shadows = ShadowTechnique::None;
  LampShadow lamp = LampShadow::Cone;
  double targetError = 0.0;  // > 0: tessellated per object for this error (n is then 0)
};

struct Row {
  Config config;
  size_t triangles = 0;
  bench::Summary gpu, cpu, wall;
  bench::ImageError error;
  double peakLoss = -1, predictedLoss = -1;  // the sphere scene only
  std::string choice;                         // the adaptive tessellation's N per object
};

const char* modeName(ShadingMode m) { return m == ShadingMode::Gouraud ? "gouraud" : m == ShadingMode::Npr ? "npr" : "phong"; }
const char* shadowName(ShadowTechnique t) {
  return t == ShadowTechnique::None ? "none" : t == ShadowTechnique::Planar ? "planar" : "map";
}
const char* lampName(LampShadow l) { return l == LampShadow::Map ? "map" : "cone"; }
std::string sizeName(Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

Scene buildScene(const Config& c, std::string* choice) {
  Scene scene;
  const int n = c.targetError > 0 ? 16 : c.n;
  if (c.scene == "sphere") {
    scene = makeHighlightSphereScene(n);
  } else {
    LuxoOptions luxo;
    luxo.tessellation = n;
    luxo.shadows = c.shadows;
    luxo.lampShadow = c.lamp;
    scene = makeLuxoScene(luxo);
  }
  scene.setShading(c.mode);
  scene.camera.aspect = float(c.size.width) / float(c.size.height);
  if (c.targetError > 0) {
    // Chosen for the frame whose error is measured; the choice is kept for the timed frames.
    scene.animate(0.0, 2.5);
    for (const AdaptiveChoice& a : tessellateForError(scene, c.size.width, c.size.height, c.targetError)) {
      *choice += (choice->empty() ? "" : " ") + a.object + "=" + std::to_string(a.n);
    }
  }
  return scene;
}

std::vector<Config> plan(bool quick, double targetError) {
  const std::vector<ShadingMode> modes{ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr};
  const std::vector<int> tessellations = quick ? std::vector<int>{4, 16, 64} : std::vector<int>{4, 8, 16, 32, 64, 128, 256, 512};
  const std::vector<Size> sizes = quick ? std::vector<Size>{{320, 240}} : std::vector<Size>{{640, 480}, {1280, 720}};
  std::vector<Config> configs;
  for (const char* scene : {"sphere", "luxo"})
    for (Size size : sizes)
      for (ShadingMode mode : modes)
        for (int n : tessellations) configs.push_back({scene, mode, n, size});
  // The shadow techniques and the lamp's cone against its map, at one tessellation and size.
  for (ShadingMode mode : modes)
    for (ShadowTechnique shadows : {ShadowTechnique::None, ShadowTechnique::Planar, ShadowTechnique::Map})
      for (LampShadow lamp : {LampShadow::Cone, LampShadow::Map}) {
        if (shadows == ShadowTechnique::None && lamp == LampShadow::Cone) continue;  // in the main sweep
        configs.push_back({"luxo", mode, quick ? 16 : 32, sizes.front(), shadows, lamp});
      }
  // "Model only what a scene requires": per-object tessellation for a target error, beside uniform N.
  for (const char* scene : {"sphere", "luxo"})
    for (ShadingMode mode : modes) {
      Config c{scene, mode, 0, sizes.front()};
      c.targetError = targetError;
      configs.push_back(c);
    }
  return configs;
}

std::string duration(double seconds) {
  char text[32];
  int s = int(std::lround(seconds));
  std::snprintf(text, sizeof text, s >= 60 ? "%dm%02ds" : "%ds", s >= 60 ? s / 60 : s, s % 60);
  return text;
}

void progress(size_t done, size_t total, const std::string& what, double elapsed) {
  const int width = 30;
  int filled = int(double(done) / double(total) * width);
  double eta = done > 0 ? elapsed / double(done) * double(total - done) : 0.0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu  %-40s elapsed %s  ETA %s ", std::string(size_t(filled), '#').c_str(),
               std::string(size_t(width - filled), '.').c_str(), done, total, what.c_str(), duration(elapsed).c_str(),
               done > 0 ? duration(eta).c_str() : "?");
  std::fflush(stderr);
}

std::string defaultOut() {
  std::time_t now = std::time(nullptr);
  char name[64];
  std::strftime(name, sizeof name, "motorka-bench-%Y%m%d-%H%M%S", std::localtime(&now));
  return name;
}

Image8 toImage(const reference::ReferenceImage& ref) {
  Image8 image(ref.width, ref.height);
  for (size_t i = 0; i < ref.radiance.size(); ++i) {
    for (int k = 0; k < 3; ++k) image.rgba[i * 4 + size_t(k)] = uint8_t(std::lround(std::clamp(ref.radiance[i][k], 0.0, 1.0) * 255.0));
    image.rgba[i * 4 + 3] = 255;
  }
  return image;
}

// What motorka itself costs, measured in the same run.
struct EngineCosts {
  double cpuShare = -1;          // motorka's CPU time per frame as a share of the frame (LuxoGrandpa, Phong)
  std::string cpuShareAt;
  double coldFirstFrameMs = 0, warmFirstFrameMs = 0;  // a new renderer's first frame, without and with the cache file
  uintmax_t cacheBytes = 0;
  double renderOnlyFps = 0, captureFps = 0, inlineCaptureFps = 0;  // headless sequence throughput
  std::string captureAt;
};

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

  // Time to first frame with a cold pipeline cache (no file) and a warm one (the file the first left).
  const Config first{"luxo", ShadingMode::Phong, quick ? 16 : 32, quick ? Size{320, 240} : Size{640, 480}};
  std::filesystem::path cacheFile = dir / "pipeline_cache.bin";
  std::filesystem::remove(cacheFile);
  for (double* ms : {&costs.coldFirstFrameMs, &costs.warmFirstFrameMs}) {
    std::string unused;
    Scene scene = buildScene(first, &unused);
    auto t0 = Clock::now();
    {
      render::Renderer fresh(ctx, cacheFile.string());
      fresh.render(scene, first.size.width, first.size.height);
      *ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }  // saves the cache
  }
  std::error_code ec;
  costs.cacheBytes = std::filesystem::file_size(cacheFile, ec);

  // A headless sequence: rendering alone, then captured with readback and PNG encoding overlapped
  // (the worker encodes frame k while frame k + 1 renders), then with encoding inline.
  const int frames = quick ? 10 : 60;
  std::string unused;
  Scene scene = buildScene(first, &unused);
  render::Renderer renderer(ctx);
  render::RenderOptions renderOnly;
  renderOnly.readBack = false;
  renderer.render(scene, first.size.width, first.size.height);  // warm up
  auto throughput = [&](auto&& frame) {
    auto t0 = Clock::now();
    for (int f = 0; f < frames; ++f) {
      scene.animate(0.0, f / 30.0);
      frame(f);
    }
    return frames / std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::filesystem::create_directories(dir / "capture");
  auto path = [&](int f) { return (dir / "capture" / ("frame_" + std::to_string(f) + ".png")).string(); };
  costs.renderOnlyFps = throughput([&](int) { renderer.render(scene, first.size.width, first.size.height, renderOnly); });
  {
    PngQueue files;
    costs.captureFps = throughput([&](int f) { files.push(path(f), renderer.render(scene, first.size.width, first.size.height)); });
    files.finish();
  }
  costs.inlineCaptureFps = throughput([&](int f) { writePng(path(f), renderer.render(scene, first.size.width, first.size.height)); });
  costs.captureAt = "LuxoGrandpa, Phong, N = " + std::to_string(first.n) + ", " + sizeName(first.size) + ", " +
                    std::to_string(frames) + " frames";
  std::filesystem::remove_all(dir / "capture");
  return costs;
}

void writeReports(const std::filesystem::path& dir, const std::vector<Row>& rows, const gpu::Context& ctx,
                  const std::string& threads, const EngineCosts& costs) {
  const std::string device = ctx.deviceName(), driver = ctx.driverDescription();
  std::ofstream csv(dir / "results.csv");
  // The device and driver (which hold commas) come last, quoted.
  csv << "scene,shading,n,size,shadows,lamp,triangles,gpu_ms_median,gpu_ms_p95,gpu_ms_p99,"
         "cpu_ms_median,cpu_ms_p95,cpu_ms_p99,wall_ms_median,wall_ms_p95,wall_ms_p99,frames,flip,psnr_db,mae,off_5,"
         "peak_loss,predicted_peak_loss,target_error,lp_num_threads,device,driver,adaptive_choice\n";
  nlohmann::json json = nlohmann::json::array();
  for (const Row& r : rows) {
    const Config& c = r.config;
    csv << c.scene << ',' << modeName(c.mode) << ','
        << c.n << ',' << sizeName(c.size) << ',' << shadowName(c.shadows) << ',' << lampName(c.lamp) << ',' << r.triangles
        << ',' << r.gpu.median << ',' << r.gpu.p95 << ',' << r.gpu.p99 << ',' << r.cpu.median << ',' << r.cpu.p95 << ','
        << r.cpu.p99 << ',' << r.wall.median << ',' << r.wall.p95 << ',' << r.wall.p99 << ',' << r.wall.count << ','
        << r.error.flip << ',' << r.error.psnr << ',' << r.error.mae << ',' << r.error.offFraction << ',' << r.peakLoss << ','
        << r.predictedLoss << ',' << c.targetError << ',' << threads << ",\"" << device << "\",\"" << driver << "\",\""
        << r.choice << "\"\n";
    json.push_back({{"device", device}, {"driver", driver}, {"lp_num_threads", threads}, {"scene", c.scene},
                    {"shading", modeName(c.mode)}, {"n", c.n}, {"size", sizeName(c.size)}, {"shadows", shadowName(c.shadows)},
                    {"lamp", lampName(c.lamp)}, {"triangles", r.triangles}, {"target_error", c.targetError},
                    {"adaptive_choice", r.choice},
                    {"gpu_ms", {{"median", r.gpu.median}, {"p95", r.gpu.p95}, {"p99", r.gpu.p99}}},
                    {"cpu_ms", {{"median", r.cpu.median}, {"p95", r.cpu.p95}, {"p99", r.cpu.p99}}},
                    {"wall_ms", {{"median", r.wall.median}, {"p95", r.wall.p95}, {"p99", r.wall.p99}}},
                    {"frames", r.wall.count}, {"flip", r.error.flip},
                    {"psnr_db", std::isfinite(r.error.psnr) ? nlohmann::json(r.error.psnr) : nlohmann::json(nullptr)},
                    {"mae", r.error.mae}, {"off_5", r.error.offFraction},
                    {"peak_loss", r.peakLoss >= 0 ? nlohmann::json(r.peakLoss) : nlohmann::json(nullptr)},
                    {"predicted_peak_loss", r.predictedLoss >= 0 ? nlohmann::json(r.predictedLoss) : nlohmann::json(nullptr)}});
  }
  std::ofstream(dir / "results.json") << json.dump(2) << '\n';

  std::ofstream(dir / "engine_costs.json")
      << nlohmann::json{{"device", device}, {"driver", driver}, {"lp_num_threads", threads},
                        {"cpu_share_of_frame", costs.cpuShare}, {"cpu_share_at", costs.cpuShareAt},
                        {"first_frame_ms_cold_pipeline_cache", costs.coldFirstFrameMs},
                        {"first_frame_ms_warm_pipeline_cache", costs.warmFirstFrameMs},
                        {"pipeline_cache_bytes", costs.cacheBytes}, {"render_only_fps", costs.renderOnlyFps},
                        {"capture_fps_overlapped", costs.captureFps}, {"capture_fps_inline", costs.inlineCaptureFps},
                        {"capture_at", costs.captureAt}}
             .dump(2)
      << '\n';
  std::ofstream md(dir / "results.md");
  char costLine[1024];
  std::snprintf(costLine, sizeof costLine,
                "## Engine costs\n\n"
                "- motorka's own CPU time per frame (preparing and recording it): %.3f%% of the frame (%s; target 2%%)\n"
                "- headless sequence capture (%s): %.1f frames/s rendering only, %.1f frames/s captured with readback and "
                "PNG encoding overlapped (%.0f%% of render-only; target 90%%), %.1f frames/s with encoding inline\n"
                "- time to first frame of a new renderer: %.0f ms with a cold pipeline cache, %.0f ms with a warm one "
                "(the cache file holds %ju bytes)\n\n",
                100 * costs.cpuShare, costs.cpuShareAt.c_str(), costs.captureAt.c_str(), costs.renderOnlyFps, costs.captureFps,
                100 * costs.captureFps / costs.renderOnlyFps, costs.inlineCaptureFps, costs.coldFirstFrameMs,
                costs.warmFirstFrameMs, costs.cacheBytes);
  md << "Device: " << device << " (" << driver << "), LP_NUM_THREADS=" << threads << ".\n\n" << costLine << "## Sweep\n\n"
     << "N = 'E=0.5' is the adaptive tessellation for a target error E (chord error in pixels and, for Gouraud, "
        "highlight loss), chosen per object.\n\n"
     << "| scene | shading | N | size | shadows | lamp | triangles | GPU ms (median / p95 / p99) | CPU ms (median) | "
        "wall ms (median) | FLIP | PSNR dB | off > 5/255 | peak loss (predicted) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  char line[512];
  for (const Row& r : rows) {
    const Config& c = r.config;
    std::string loss = r.peakLoss >= 0 ? (std::to_string(r.peakLoss).substr(0, 5) + " (" + std::to_string(r.predictedLoss).substr(0, 5) + ")") : "";
    std::string n = c.targetError > 0 ? "E=" + std::to_string(c.targetError).substr(0, 4) : std::to_string(c.n);
    std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %s | %s | %zu | %.2f / %.2f / %.2f | %.3f | %.2f | %.4f | %.1f | %.2f%% | %s |\n",
                  c.scene.c_str(), modeName(c.mode), n.c_str(), sizeName(c.size).c_str(), shadowName(c.shadows), lampName(c.lamp),
                  r.triangles, r.gpu.median, r.gpu.p95, r.gpu.p99, r.cpu.median, r.wall.median, r.error.flip,
                  std::isfinite(r.error.psnr) ? r.error.psnr : 99.0, 100 * r.error.offFraction, loss.c_str());
    md << line;
  }

  // One plot per scene at the first size: error against GPU time, a curve per shading mode.
  const std::map<ShadingMode, std::array<uint8_t, 3>> colours{{ShadingMode::Gouraud, {220, 60, 40}},
                                                               {ShadingMode::Phong, {40, 90, 220}},
                                                               {ShadingMode::Npr, {40, 160, 70}}};
  for (const char* scene : {"sphere", "luxo"}) {
    std::vector<bench::Series> series;
    Size first = rows.front().config.size;
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr}) {
      bench::Series s{modeName(mode), colours.at(mode), {}};
      for (const Row& r : rows) {
        const Config& c = r.config;
        if (c.scene == scene && c.mode == mode && c.size.width == first.width && c.shadows == ShadowTechnique::None &&
            c.lamp == LampShadow::Cone && c.targetError == 0) {
          s.points.push_back({r.gpu.median > 0 ? r.gpu.median : r.wall.median, r.error.flip});
        }
      }
      series.push_back(s);
    }
    bench::PlotSpec spec;
    spec.title = std::string(scene == std::string("luxo") ? "LuxoGrandpa" : "Highlight sphere") + ", " + sizeName(first) +
                 ": error against GPU time per frame, N = 4 (left) and up";
    spec.xLabel = "GPU time per frame, ms (" + device + ")";
    spec.yLabel = "mean FLIP against the ray-cast reference";
    writePng((dir / (std::string("pareto_") + scene + ".png")).string(), bench::plot(series, spec));
  }
}

int runPeer(const GlobalOptions& global, const BenchOptions& options) {
  Size size = parseSize(options.size);
  ShadingMode mode = parseShading(options.shading);
  if (mode == ShadingMode::Npr) throw std::invalid_argument("the peer workload is gouraud or phong");
  if (!(options.seconds > 0 && options.seconds <= 3600)) throw std::invalid_argument("--seconds must be in (0, 3600]");
  auto mesh = PolygonMesh::load(options.mesh);
  gpu::Context ctx(contextOptions(global));
  render::Renderer renderer(ctx);
  // The mesh framed to its bounding sphere, spinning at 36 degrees per second about y.
  Scene scene;
  scene.clearColor = {0.0f, 0.0f, 0.0f, 1.0f};
  scene.camera.aspect = float(size.width) / float(size.height);
  scene.lights.push_back({glm::vec3(0.1f), glm::vec3(0.9f), glm::vec4(1.0f, 1.0f, 1.0f, 0.0f)});
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Vertex& v : mesh->data().vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  const float radius = std::max(glm::length(hi - lo) / 2, 1e-12f);
  auto object = std::make_unique<Object>();
  object->geometry = mesh;
  object->material = {glm::vec3(0.1f), glm::vec3(0.6f, 0.6f, 0.7f), glm::vec3(0.4f), 40.0f};
  object->shading = mode;
  object->transform.axis = {0, 1, 0};
  object->transform.scale = glm::vec3(1.0f / radius);
  Object& spun = scene.add(std::move(object));
  scene.camera.eye = {0.0, 0.0, 1.0 / std::sin(double(scene.camera.fov) / 2) * 1.05};
  scene.camera.nearPlane = 0.05f;
  scene.camera.farPlane = 10.0f;
  const glm::vec3 centre = (lo + hi) / 2.0f;
  render::RenderOptions ro;
  ro.readBack = false;
  std::vector<double> wall;
  auto start = Clock::now();
  for (int frame = 0;; ++frame) {
    double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (t > options.seconds) break;
    spun.transform.angle = float(t * 36.0 * std::numbers::pi / 180.0);
    // Rotate about the mesh's centre: R(p - centre) / radius.
    spun.transform.translation = -glm::dvec3(glm::mat3(spun.transform.matrix()) * centre);
    auto f0 = Clock::now();
    renderer.render(scene, size.width, size.height, ro);
    if (frame >= 5) wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - f0).count());
  }
  bench::Summary s = bench::summarize(wall);
  std::printf("%s, %s, %ux%u, %zu triangles, indexed: %.3f ms per frame median, %.3f ms p95 (%zu frames, %s)\n",
              options.mesh.c_str(), modeName(mode), size.width, size.height, mesh->data().triangleCount(), s.median, s.p95,
              s.count, ctx.deviceName().c_str());
  return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, BenchOptions& options) {
  CLI::App* bench = app.add_subcommand("bench", "Measure what accuracy costs: time against error, per shading mode and tessellation");
  bench->add_option("--out", options.out, "Folder for every file (default: a new motorka-bench-* folder here)");
  bench->add_flag("--quick", options.quick, "A short smoke run: three tessellations, one small size, few frames");
  bench->add_option("--frames", options.frames, "Measured frames per configuration")->check(CLI::Range(1, 100000))->capture_default_str();
  bench->add_option("--warm-up", options.warmUp, "Frames before measuring")->check(CLI::Range(0, 10000))->capture_default_str();
  bench->add_option("--target-error", options.targetError,
                    "Adaptive rows: per-object tessellation for this chord error (pixels) and Gouraud highlight loss")
      ->capture_default_str();
  bench->add_option("--mesh", options.mesh, "Peer workload: spin this OBJ at 36 degrees/s and print ms per frame");
  bench->add_option("--size", options.size, "Peer workload: size WxH")->capture_default_str();
  bench->add_option("--shading", options.shading, "Peer workload: gouraud or phong")
      ->check(CLI::IsMember({"gouraud", "phong"}))
      ->capture_default_str();
  bench->add_option("--seconds", options.seconds, "Peer workload: how long to run")->capture_default_str();
}

int runBench(const GlobalOptions& global, const BenchOptions& options) {
  if (!options.mesh.empty()) return runPeer(global, options);
  if (!(options.targetError > 0 && options.targetError < 100)) throw std::invalid_argument("--target-error must be in (0, 100)");
  const std::vector<Config> configs = plan(options.quick, options.targetError);
  const int frames = options.quick ? std::min(options.frames, 10) : options.frames;
  const int warmUp = options.quick ? std::min(options.warmUp, 2) : options.warmUp;
  std::filesystem::path dir = options.out.empty() ? defaultOut() : options.out;
  std::filesystem::create_directories(dir);
  const char* lp = std::getenv("LP_NUM_THREADS");
  const std::string threads = lp && *lp ? lp : "default";

  gpu::Context ctx(contextOptions(global));
  render::Renderer renderer(ctx);
  std::map<std::string, std::pair<reference::ReferenceImage, Image8>> references;
  std::vector<Row> rows;
  auto start = Clock::now();
  for (size_t i = 0; i < configs.size(); ++i) {
    const Config& c = configs[i];
    std::string what = c.scene + " " + modeName(c.mode) + " N=" + (c.targetError > 0 ? "adaptive" : std::to_string(c.n)) +
                       " " + sizeName(c.size);
    progress(i, configs.size(), what, std::chrono::duration<double>(Clock::now() - start).count());
    Row row{c};
    Scene scene = buildScene(c, &row.choice);

    // The error of the frame at kErrorTime against the ray-cast reference of the same frame.
    scene.animate(0.0, kErrorTime);
    std::string key = c.scene + sizeName(c.size) + shadowName(c.shadows) + lampName(c.lamp);
    auto ref = references.find(key);
    if (ref == references.end()) {
      reference::ReferenceImage exact = reference::render(scene, c.size.width, c.size.height);
      Image8 image = toImage(exact);
      writePng((dir / ("reference_" + key + ".png")).string(), image);
      ref = references.emplace(key, std::make_pair(std::move(exact), std::move(image))).first;
    }
    Image8 frame = renderer.render(scene, c.size.width, c.size.height);
    row.error = bench::measureError(ref->second.second, frame);
    if (c.scene == "sphere") {
      std::vector<bool> mask(ref->second.first.item.size());
      for (size_t p = 0; p < mask.size(); ++p) mask[p] = ref->second.first.item[p] == 0;
      row.peakLoss = bench::peakLoss(ref->second.second, frame, mask);
      if (c.n > 0) row.predictedLoss = 1.0 - std::pow(std::cos(std::numbers::pi / c.n), kSphereShininess);
    }

    // Timing: warm-up, then frames on a fixed 1/30 s step, no readback.
    render::RenderOptions timing;
    timing.measureGpuTime = true;
    timing.readBack = false;
    std::vector<double> gpuMs, cpuMs, wallMs;
    for (int f = -warmUp; f < frames; ++f) {
      scene.animate(0.0, (f + warmUp) / 30.0);
      auto f0 = Clock::now();
      renderer.render(scene, c.size.width, c.size.height, timing);
      double wall = std::chrono::duration<double, std::milli>(Clock::now() - f0).count();
      if (f < 0) continue;
      wallMs.push_back(wall);
      cpuMs.push_back(renderer.lastFrame().cpuMilliseconds);
      if (renderer.lastFrame().gpuMilliseconds >= 0) gpuMs.push_back(renderer.lastFrame().gpuMilliseconds);
    }
    row.triangles = renderer.lastFrame().triangles;
    row.gpu = bench::summarize(gpuMs);
    row.cpu = bench::summarize(cpuMs);
    row.wall = bench::summarize(wallMs);
    rows.push_back(row);
    renderer.releaseUnused();
  }
  progress(configs.size(), configs.size(), "engine costs", std::chrono::duration<double>(Clock::now() - start).count());
  EngineCosts costs = measureEngineCosts(ctx, dir, options.quick, rows);
  std::fprintf(stderr, "\n");
  writeReports(dir, rows, ctx, threads, costs);
  std::printf("wrote %zu configurations (%d measured frames each) to %s: results.csv, results.json, results.md, "
              "engine_costs.json, pareto_sphere.png, pareto_luxo.png (%s)\n",
              rows.size(), frames, std::filesystem::absolute(dir).c_str(),
              duration(std::chrono::duration<double>(Clock::now() - start).count()).c_str());
  return ctx.validationMessageCount() > 0 ? 3 : 0;
}

}  // namespace motorka::app
