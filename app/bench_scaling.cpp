#include "bench_scaling.hpp"

#include "bench/plot.hpp"
#include "bench/statistics.hpp"
#include "bench_sweep.hpp"
#include "context_options.hpp"
#include "geometry/geometry.hpp"
#include "gpu/context.hpp"
#include "process_memory.hpp"
#include "render/renderer.hpp"
#include "scene/view_culling.hpp"
#include "scene_file/scene_builder.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <cerrno>
#include <cstring>
#include <sys/wait.h>
#include <unistd.h>

namespace motorka::app {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// A square grid of `count` unit-spaced spheres (radius 0.4, N = M = n) on a ground, one light,
// seen from above and in front; `only` (if given) keeps just the spheres it names by index.
std::string gridScene(size_t count, int n, const std::string& camera, const std::vector<size_t>* only = nullptr) {
  const size_t side = size_t(std::ceil(std::sqrt(double(count))));
  std::ostringstream s;
  s << "{\"tessellation\": 8, \"camera\": " << camera << ",\n"
    << " \"materials\": {\"m\": {\"ka\": 0.1, \"kd\": 0.7, \"ks\": 0.3, \"shininess\": 20}},\n"
    << " \"lights\": [{\"ambient\": 0.2, \"emission\": 0.8, \"position\": [3, " << 2 * side + 10 << ", 4, 1]}],\n"
    << " \"objects\": [\n  {\"name\": \"ground\", \"geometry\": {\"surface\": \"plane\", \"n\": 1}, \"material\": \"m\", "
    << "\"transform\": {\"scale\": " << side << ", \"axis\": [1, 0, 0], \"angle\": -90}}";
  auto sphere = [&](size_t i) {
    const double x = double(i % side) - double(side) / 2 + 0.5, z = double(i / side) - double(side) / 2 + 0.5;
    s << ",\n  {\"name\": \"s" << i << "\", \"geometry\": {\"surface\": \"sphere\", \"n\": " << n << "}, \"material\": \"m\", "
      << "\"transform\": {\"scale\": 0.4, \"translation\": [" << x << ", 0.5, " << z << "]}}";
  };
  if (only) {
    for (size_t i : *only) sphere(i);
  } else {
    for (size_t i = 0; i < count; ++i) sphere(i);
  }
  s << "\n]}\n";
  return s.str();
}

std::string overview(size_t count) {
  const double side = std::ceil(std::sqrt(double(count)));
  std::ostringstream c;
  c << "{\"fov\": 50, \"near\": 0.1, \"far\": " << 4 * side + 10 << ", \"eye\": [0, " << 0.8 * side + 1 << ", " << 1.1 * side + 1
    << "], \"lookat\": [0, 0, 0]}";
  return c.str();
}

// Looking straight down at a corner of the grid, narrow enough to see about 1% of it.
std::string cornerView(size_t count) {
  const double side = std::ceil(std::sqrt(double(count)));
  const double corner = -side / 2 + side * 0.05;
  std::ostringstream c;
  c << "{\"fov\": 30, \"near\": 0.1, \"far\": " << 4 * side + 10 << ", \"eye\": [" << corner << ", " << side * 0.18 + 1 << ", "
    << corner + 0.01 << "], \"lookat\": [" << corner << ", 0, " << corner << "]}";
  return c.str();
}

struct Point {
  std::string sweep;  // "objects", "triangles", "view"
  std::string label;
  size_t objects = 0, triangles = 0, drawn = 0;
  double fileMb = 0, loadMs = 0, firstFrameMs = 0, frameMs = 0, gpuMs = 0;
  double residentMb = 0;  // the measuring process's, once its heap has returned free pages
  double memoryMb = 0;    // that less the warm-up point's (a scene of ten small spheres)
};

// Each point runs in a child process of its own, with a device of its own: its resident memory
// is then what that scene costs, not what earlier points left in the heap or the driver.
class Runner {
 public:
  Runner(const GlobalOptions& global, std::filesystem::path dir, uint32_t width, uint32_t height, bool quick)
      : global_(global), dir_(std::move(dir)), width_(width), height_(height), quick_(quick) {}

  // `change`, if given, is applied to the scene once loaded (its time counted as loading).
  Point measure(const std::string& sweep, const std::string& label, const std::string& text,
                const std::function<void(Scene&)>& change = {}) {
    const std::filesystem::path file = dir_ / ("scaling_" + label + ".json");
    std::ofstream(file) << text;
    Point p{sweep, label};
    p.fileMb = double(std::filesystem::file_size(file)) / 1e6;
    nlohmann::json result = inChild([&] { return measureHere(file, change); });
    std::filesystem::remove(file);
    if (result.contains("error")) throw std::runtime_error("scaling point " + label + ": " + result["error"].get<std::string>());
    p.objects = result["objects"];
    p.triangles = result["triangles"];
    p.drawn = result["drawn"];
    p.loadMs = result["load_ms"];
    p.firstFrameMs = result["first_frame_ms"];
    p.frameMs = result["frame_ms"];
    p.gpuMs = result["gpu_ms"];
    p.residentMb = result["resident_mb"];
    p.memoryMb = baselineMb_ < 0 ? 0.0 : p.residentMb - baselineMb_;
    if (baselineMb_ < 0) baselineMb_ = p.residentMb;  // the first point (the warm-up) is the baseline
    validation_ += result["validation"].get<size_t>();
    std::fprintf(stderr, "motorka: scaling %-9s %-16s %7zu objects %9zu triangles: load %7.1f ms, first frame %7.1f ms, frame %7.2f ms "
                 "(GPU %7.2f), %7.1f MB\n", sweep.c_str(), label.c_str(), p.objects, p.triangles, p.loadMs, p.firstFrameMs,
                 p.frameMs, p.gpuMs, p.memoryMb);
    return p;
  }

  size_t validationMessages() const { return validation_; }

  // Which spheres a frame of the scene in `text` draws (by index), through the renderer's culling.
  std::vector<size_t> seen(const std::string& text) {
    const std::filesystem::path file = dir_ / "scaling_seen.json";
    std::ofstream(file) << text;
    Scene scene = scenefile::loadSceneFile(file.string());
    std::filesystem::remove(file);
    scene.camera.setAspect(float(width_) / float(height_));
    ViewCulling culling;
    culling.cameraClip = scene.camera.clipFromWorld();
    std::vector<DrawItem> draws;
    collectVisibleDraws(scene, culling, draws);
    std::vector<size_t> out;
    for (const DrawItem& d : draws) {
      if (d.name.size() > 1 && d.name[0] == 's') out.push_back(std::stoul(d.name.substr(1)));
    }
    return out;
  }

 private:
  nlohmann::json measureHere(const std::filesystem::path& file, const std::function<void(Scene&)>& change) {
    nlohmann::json r;
    auto t0 = Clock::now();
    Scene scene = scenefile::loadSceneFile(file.string());
    if (change) change(scene);
    r["load_ms"] = msSince(t0);
    r["objects"] = scene.objectCount();
    scene.camera.setAspect(float(width_) / float(height_));
    gpu::Context ctx(contextOptions(global_));
    render::Renderer renderer(ctx);
    render::RenderOptions options;
    options.readBack = false;
    options.measureGpuTime = true;
    t0 = Clock::now();
    renderer.render(scene, width_, height_, options);
    r["first_frame_ms"] = msSince(t0);
    const size_t triangles = renderer.lastFrame().triangles;
    r["triangles"] = triangles;
    r["drawn"] = scene.objectCount() - renderer.lastFrame().culledDraws;
    const int frames = int(std::clamp(20e6 / double(std::max<size_t>(triangles, 1)), 3.0, quick_ ? 5.0 : 20.0));
    std::vector<double> wall, gpu;
    for (int f = 0; f < frames; ++f) {
      t0 = Clock::now();
      renderer.render(scene, width_, height_, options);
      wall.push_back(msSince(t0));
      if (renderer.lastFrame().gpuMilliseconds >= 0) gpu.push_back(renderer.lastFrame().gpuMilliseconds);
    }
    r["frame_ms"] = bench::summarize(wall).median;
    r["gpu_ms"] = gpu.empty() ? -1.0 : bench::summarize(gpu).median;
    r["resident_mb"] = double(trimmedResidentKiB()) / 1024.0;
    r["validation"] = ctx.validationMessageCount();
    return r;
  }

  // Runs `work` in a forked child and returns what it returned (or {"error": ...}).
  static nlohmann::json inChild(const std::function<nlohmann::json()>& work) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      close(fds[0]);
      std::string out;
      try {
        out = work().dump();
      } catch (const std::exception& e) {
        out = nlohmann::json{{"error", e.what()}}.dump();
      }
      for (size_t done = 0; done < out.size();) {
        const ssize_t n = write(fds[1], out.data() + done, out.size() - done);
        if (n <= 0) break;
        done += size_t(n);
      }
      _exit(0);
    }
    close(fds[1]);
    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, size_t(n));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (text.empty()) return {{"error", "the measuring process ended without a result (status " + std::to_string(status) + ")"}};
    return nlohmann::json::parse(text);
  }

  const GlobalOptions& global_;
  std::filesystem::path dir_;
  uint32_t width_, height_;
  bool quick_;
  double baselineMb_ = -1.0;
  size_t validation_ = 0;
};

// The grid's spheres as one mesh (their parts placed in it): the same triangles, vertices and
// pixels in one draw, the frame that many objects should cost about as much as.
void mergeSpheres(Scene& scene) {
  std::vector<CompositeGeometry::Part> parts;
  std::vector<std::unique_ptr<Object>> kept;
  auto merged = std::make_unique<Object>();
  merged->name = "merged";
  for (auto& o : scene.objects) {
    const auto* sphere = dynamic_cast<const SurfaceGeometry*>(o->geometry.get());
    if (!sphere || o->name.rfind('s', 0) != 0) {
      kept.push_back(std::move(o));
      continue;
    }
    parts.push_back({sphere->surfacePtr(), glm::mat4(o->transform.matrix()), sphere->n(), sphere->m()});
    merged->material = o->material;
    merged->shading = o->shading;
  }
  merged->geometry = std::make_shared<CompositeGeometry>(std::move(parts), true);
  kept.push_back(std::move(merged));
  scene.objects = std::move(kept);
}

nlohmann::json toJson(const Point& p) {
  return {{"sweep", p.sweep}, {"label", p.label}, {"objects", p.objects}, {"triangles", p.triangles}, {"drawn", p.drawn},
          {"file_mb", p.fileMb}, {"load_ms", p.loadMs}, {"first_frame_ms", p.firstFrameMs}, {"frame_ms", p.frameMs},
          {"gpu_ms", p.gpuMs}, {"resident_mb", p.residentMb}, {"memory_mb", p.memoryMb}};
}

void plotSweep(const std::filesystem::path& dir, const std::vector<Point>& points, const std::string& sweep, const std::string& xLabel) {
  std::vector<bench::Series> times = {{"load", {31, 119, 180}, {}}, {"first frame", {255, 127, 14}, {}},
                                      {"frame (wall)", {44, 160, 44}, {}}, {"frame (GPU)", {214, 39, 40}, {}}};
  std::vector<bench::Series> memory = {{"resident memory", {148, 103, 189}, {}}};
  for (const Point& p : points) {
    if (p.sweep != sweep) continue;
    if (p.label.rfind("merged", 0) == 0) continue;  // in the table: the one-mesh frame beside its grid
    const double x = sweep == "objects" ? double(p.objects) : double(p.triangles);
    times[0].points.emplace_back(x, p.loadMs);
    times[1].points.emplace_back(x, p.firstFrameMs);
    times[2].points.emplace_back(x, p.frameMs);
    if (p.gpuMs > 0) times[3].points.emplace_back(x, p.gpuMs);
    memory[0].points.emplace_back(x, std::max(p.memoryMb, 0.01));
  }
  writePng((dir / ("scaling_" + sweep + ".png")).string(),
           bench::plotImage(times, {"Time against " + xLabel, xLabel, "milliseconds", true, true, 960, 600, false}));
  writePng((dir / ("scaling_" + sweep + "_memory.png")).string(),
           bench::plotImage(memory, {"Resident memory against " + xLabel, xLabel, "MB held", true, true, 960, 600, false}));
}

std::string table(const std::vector<Point>& points) {
  std::ostringstream md;
  md << "| sweep | point | objects | drawn | triangles | file MB | load ms | first frame ms | frame ms (wall) | frame ms (GPU) | memory MB |\n"
     << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  char line[512];
  for (const Point& p : points) {
    std::snprintf(line, sizeof line, "| %s | %s | %zu | %zu | %zu | %.2f | %.1f | %.1f | %.2f | %.2f | %.1f |\n", p.sweep.c_str(),
                  p.label.c_str(), p.objects, p.drawn, p.triangles, p.fileMb, p.loadMs, p.firstFrameMs, p.frameMs, p.gpuMs, p.memoryMb);
    md << line;
  }
  return md.str();
}

}  // namespace

int runScaling(const GlobalOptions& global, const BenchOptions& options) {
  const Size size = parseSize(options.sizes.empty() ? "640x480" : options.sizes.front());
  const std::filesystem::path dir = options.out.empty() ? std::filesystem::path("motorka-scaling") : std::filesystem::path(options.out);
  std::filesystem::create_directories(dir);
  Runner run(global, dir, size.width, size.height, options.quick);
  // Ten small spheres: what every point's process holds before its scene (the device, the driver,
  // the compiled pipelines); each point's memory is its resident size less this one's.
  const Point baseline = run.measure("baseline", "baseline", gridScene(10, 8, overview(10)));
  std::vector<Point> points;
  // Objects at a fixed total of triangles (a sphere of N = M = n has 2 n^2): the one-mesh frame
  // against many small ones.
  const double total = options.quick ? 2e4 : 3.2e5;
  const std::vector<size_t> counts = options.quick ? std::vector<size_t>{1, 10, 100, 1000} : std::vector<size_t>{1, 10, 100, 1000, 10000, 100000};
  for (size_t count : counts) {
    const int n = std::max(1, int(std::lround(std::sqrt(total / (2.0 * double(count))))));
    points.push_back(run.measure("objects", std::to_string(count) + "_n" + std::to_string(n), gridScene(count, n, overview(count))));
  }
  // The largest grid of that sweep (10,000 here) again as one mesh: the same work in one draw.
  const size_t merge = counts.size() > 4 ? counts[4] : counts.back();
  const int mergeN = std::max(1, int(std::lround(std::sqrt(total / (2.0 * double(merge))))));
  points.push_back(run.measure("objects", "merged_" + std::to_string(merge) + "_n" + std::to_string(mergeN),
                               gridScene(merge, mergeN, overview(merge)), mergeSpheres));
  const std::vector<double> triangles = options.quick ? std::vector<double>{1e4, 1e5} : std::vector<double>{1e4, 1e5, 1e6, 1e7};
  for (double t : triangles) {
    const int n = int(std::lround(std::sqrt(t / 2.0)));
    points.push_back(run.measure("triangles", "sphere_n" + std::to_string(n), gridScene(1, n, overview(1))));
  }
  // A corner of a grid, seen close up: the whole grid, then a scene of only what the view draws.
  const size_t many = options.quick ? 1000 : 10000;
  const std::string corner = cornerView(many);
  const std::vector<size_t> visible = run.seen(gridScene(many, 4, corner));
  points.push_back(run.measure("view", "corner_of_" + std::to_string(many), gridScene(many, 4, corner)));
  points.push_back(run.measure("view", "only_those_" + std::to_string(visible.size()), gridScene(many, 4, corner, &visible)));

  gpu::Context ctx(contextOptions(global));  // for its name only: each point had its own
  nlohmann::json out = {{"device", ctx.deviceName()}, {"driver", ctx.driverDescription()}, {"size", sizeName(size)},
                        {"command", global.commandLine}, {"baseline_resident_mb", baseline.residentMb},
                        {"points", nlohmann::json::array()}};
  for (const Point& p : points) out["points"].push_back(toJson(p));
  std::ofstream(dir / "scaling.json") << out.dump(2) << "\n";
  std::ofstream(dir / "scaling.md") << "# Scaling (" << ctx.deviceName() << ", " << sizeName(size) << ")\n\nMemory: each point's "
                                    << "resident size less that of a scene of ten small spheres (" << int(baseline.residentMb)
                                    << " MB: the device, the driver, the pipelines).\n\n" << table(points);
  plotSweep(dir, points, "objects", "objects");
  plotSweep(dir, points, "triangles", "triangles");
  std::printf("wrote %zu points to %s: scaling.json, scaling.md, scaling_objects.png, scaling_objects_memory.png, "
              "scaling_triangles.png, scaling_triangles_memory.png\n", points.size(), std::filesystem::absolute(dir).c_str());
  return run.validationMessages() + ctx.validationMessageCount() > 0 ? 3 : 0;
}

}  // namespace motorka::app
