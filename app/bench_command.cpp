#include "bench_command.hpp"

#include "bench_budget.hpp"

#include "bench_compare.hpp"
#include "bench_engine_costs.hpp"
#include "bench_merge.hpp"
#include "bench_peer.hpp"
#include "bench_scaling.hpp"
#include "bench_reports.hpp"
#include "bench_sweep.hpp"
#include "context_options.hpp"
#include "progress_line.hpp"
#include "gpu/context.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace motorka::app {
namespace {

std::string defaultOut() {
  std::time_t now = std::time(nullptr);
  char name[64];
  std::strftime(name, sizeof name, "motorka-bench-%Y%m%d-%H%M%S", std::localtime(&now));
  return name;
}

// What the sweep runs, every option checked.
SweepSelection sweepSelection(const BenchOptions& options) {
  if (!(options.targetError > 0 && options.targetError < 100)) throw std::invalid_argument("--target-error must be in (0, 100)");
  SweepSelection selection;
  selection.quick = options.quick;
  selection.targetError = options.targetError;
  selection.scenes = options.scenes;
  std::map<std::string, std::string> byLabel;  // the reports name each scene by its label: no two may share one
  for (const std::string& scene : options.scenes) {
    checkBenchScene(scene);
    auto [it, added] = byLabel.emplace(sceneLabel(scene), scene);
    if (!added && it->second != scene) {
      throw std::invalid_argument("--scenes: " + it->second + " and " + scene + " would share the name '" + it->first +
                                  "' in the reports; rename one");
    }
  }
  for (const std::string& m : options.modes) selection.modes.push_back(parseShading(m));
  selection.tessellations = options.tessellations;
  for (const std::string& s : options.sizes) selection.sizes.push_back(parseSize(s));
  selection.adaptive = !options.noAdaptive;
  for (const std::string& s : options.shadows) {
    selection.shadows.push_back(s == "none" ? ShadowTechnique::None : s == "planar" ? ShadowTechnique::Planar : ShadowTechnique::Map);
  }
  for (const std::string& s : options.lampShadows) selection.lampShadows.push_back(s == "map" ? LampShadow::Map : LampShadow::Cone);
  selection.shadowDensities = options.shadowDensities;
  selection.budgets = options.budgets;
  return selection;
}

}  // namespace

void addBenchCommand(CLI::App& app, BenchOptions& options) {
  CLI::App* bench = app.add_subcommand("bench", "Measure what accuracy costs: time against error, per shading mode and tessellation");
  bench->add_option("--out", options.out, "Folder for every file (default: a new motorka-bench-* folder here)");
  bench->add_flag("--quick", options.quick, "A short smoke run: three tessellations, one small size, few frames");
  bench->add_option("--frames", options.frames, "Measured frames per configuration")->check(CLI::Range(1, 100000))->capture_default_str();
  bench->add_option("--warm-up", options.warmUp, "Frames before measuring (after the error frame, which compiles and uploads)")->check(CLI::Range(0, 10000))->capture_default_str();
  bench->add_option("--rounds", options.rounds,
                    "Run the sweep this many times, each measuring a share of every configuration's frames (robust to "
                    "slow spells of a shared machine)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  bench->add_flag("--no-images", options.noImages,
                  "Leave out each configuration's frame and FLIP map (frame_*.png, error_*.png; the report's click "
                  "on a point then shows none)");
  bench->add_flag("--error-maps", options.errorMaps, "The default now (frames and maps are written unless --no-images); kept for scripts")
      ->excludes("--no-images");
  bench->add_option("--target-error", options.targetError,
                    "Adaptive rows: per-object tessellation for this chord error (pixels) and Gouraud highlight loss")
      ->capture_default_str();
  bench->add_option("--budgets", options.budgets,
                    "Budget rows: every scene of the sweep planned by the error budget for each of these mean FLIPs "
                    "(e.g. 0.01,0.003,0.001; render --max-flip), compared with the cheapest uniform row within each")
      ->delimiter(',')
      ->check(CLI::Range(1e-6, 0.999999));
  bench->add_flag("--no-adaptive", options.noAdaptive, "Leave out the adaptive rows (per-object tessellation for --target-error)");
  bench->add_option("--shadows", options.shadows,
                    "LuxoGrandpa's shadow rows: only these techniques of the second light (default none,planar,map; "
                    "the rows with no shadow at all are the tessellation sweep's)")
      ->delimiter(',')
      ->check(CLI::IsMember({"none", "planar", "map"}));
  bench->add_option("--lamp-shadows", options.lampShadows,
                    "LuxoGrandpa's shadow rows: only these for the lamp's own light (default cone,map)")
      ->delimiter(',')
      ->check(CLI::IsMember({"cone", "map"}));
  bench->add_option("--shadow-densities", options.shadowDensities,
                    "LuxoGrandpa: more rows of the second light's map at these densities (shadow texels per screen "
                    "pixel along a line; the rule's is 1), e.g. 0.5,2,4: the map's time against its error")
      ->delimiter(',')
      ->check(CLI::Range(0.0625, 16.0));
  bench->add_flag("--no-engine-costs", options.noEngineCosts,
                  "Skip engine_costs.json (pipeline creation, first frame, capture rates: about 20 s), e.g. under a profiler");
  bench->add_option("--scenes", options.scenes,
                    "Sweep these scenes (default sphere,luxo): sphere (the highlight sphere), luxo, gallery, slice, scene "
                    "files (.json) and glTF files (.gltf, .glb); a scene of meshes only is swept at its own geometry")
      ->delimiter(',');
  bench->add_option("--modes", options.modes, "Sweep only these shading modes (default gouraud, phong and npr, and pbr for a glTF)")
      ->delimiter(',')
      ->check(CLI::IsMember({"gouraud", "phong", "npr", "pbr"}));
  bench->add_option("--tessellations", options.tessellations, "Sweep these N (default 4,8,...,512; --quick 4,16,64)")
      ->delimiter(',')
      ->check(CLI::Range(1, 4096));
  bench->add_option("--sizes", options.sizes, "Sweep these sizes WxH (default 640x480,1280x720; --quick 320x240)")
      ->delimiter(',')
      ->each([](const std::string& s) { parseSize(s); });
  bench->add_flag("--scaling", options.scaling,
                  "What the costs grow with: object count (1 to 100,000 at a fixed total of triangles), triangles in one mesh "
                  "(10k to 10M) and a view of 1% of 10,000 objects; load, first frame, frame time and memory per point "
                  "(scaling.json, scaling.md, plots)");
  bench->add_option("--mesh", options.mesh, "Peer workload: spin this OBJ at 36 degrees/s and print ms per frame");
  bench->add_option("--size", options.size, "Peer workload: size WxH")->capture_default_str();
  bench->add_option("--shading", options.shading, "Peer workload: gouraud or phong")
      ->check(CLI::IsMember({"gouraud", "phong"}))
      ->capture_default_str();
  bench->add_option("--seconds", options.seconds, "Peer workload: how long to run")->capture_default_str();
  bench->add_option("--shard", options.shard,
                    "Run only part K of N of the sweep (K/N: every N-th configuration from the K-th); the folder's "
                    "shard.json says which, for --merge");
  bench->add_option("--merge", options.merge,
                    "Combine these shard folders (of one plan, each shard once) into one report in --out, plots included")
      ->expected(1, -1);
  bench->add_option("--compare", options.compare,
                    "Compare two bench folders BASE NEW: per configuration in both, the GPU-time ratio with its 95% "
                    "interval, a Mann-Whitney U test and the change in FLIP; rows beyond the noise marked faster or "
                    "slower; writes compare.md and compare.html into --out (default: NEW)")
      ->expected(2);
  bench->add_option("--fail-if-slower", options.failIfSlower,
                    "With --compare: exit 1 when a configuration is slower beyond the noise by more than PCT percent")
      ->check(CLI::Range(0.0, 1e6));
}

int runBench(const GlobalOptions& global, const BenchOptions& options) {
  if (options.failIfSlower >= 0 && options.compare.empty()) throw std::invalid_argument("--fail-if-slower goes with --compare BASE NEW");
  if (!options.compare.empty()) {
    if (!options.merge.empty() || !options.shard.empty() || !options.mesh.empty()) {
      throw std::invalid_argument("--compare takes two folders, --out and --fail-if-slower");
    }
    return compareRuns({options.compare[0], options.compare[1], options.out.empty() ? options.compare[1] : options.out,
                        options.failIfSlower, global.commandLine});
  }
  if (!options.merge.empty()) {
    if (!options.shard.empty() || !options.mesh.empty()) throw std::invalid_argument("--merge takes only folders and --out");
    std::filesystem::path dir = options.out.empty() ? defaultOut() : options.out;
    for (const std::string& d : options.merge) {
      std::error_code ec;
      if (std::filesystem::equivalent(d, dir, ec)) throw std::invalid_argument("--out must not be one of the folders merged");
    }
    const size_t n = mergeShards(options.merge, dir, global.commandLine);
    std::printf("merged %zu shard folders (%zu configurations) into %s: results.csv, results.json, results.md, pareto_*.png, index.html\n",
                options.merge.size(), n, std::filesystem::absolute(dir).c_str());
    return 0;
  }
  if (!options.mesh.empty()) {
    if (!options.shard.empty()) throw std::invalid_argument("--shard splits the sweep, not the peer workload (--mesh)");
    return runPeer(global, options);
  }
  if (options.scaling) {
    if (!options.shard.empty() || !options.scenes.empty()) throw std::invalid_argument("--scaling takes --out, --quick and --sizes (its first)");
    return runScaling(global, options);
  }
  const Shard shard = options.shard.empty() ? Shard{} : parseShard(options.shard);
  const SweepSelection selection = sweepSelection(options);
  const std::vector<Config> whole = plan(selection);
  std::vector<Config> configs;
  std::vector<size_t> indices;
  for (size_t i = 0; i < whole.size(); ++i) {
    if (inShard(i, shard)) {
      configs.push_back(whole[i]);
      indices.push_back(i);
    }
  }
  SweepTiming timing;
  timing.frames = options.quick ? std::min(options.frames, 10) : options.frames;
  timing.warmUp = options.quick ? std::min(options.warmUp, 2) : options.warmUp;
  timing.rounds = std::min(options.quick ? 1 : options.rounds, timing.frames);
  timing.images = !options.noImages;
  std::filesystem::path dir = options.out.empty() ? defaultOut() : options.out;
  std::filesystem::create_directories(dir);
  const char* lp = std::getenv("LP_NUM_THREADS");
  const std::string threads = lp && *lp ? lp : "default";

  gpu::Context ctx(contextOptions(global));
  auto start = std::chrono::steady_clock::now();
  std::vector<Row> rows = configs.empty() ? std::vector<Row>{} : runSweep(ctx, configs, timing, dir);
  // A sharded run's engine costs are shard 1's (they are the machine's, not the configurations').
  EngineCosts costs;
  if (shard.index == 1 && !options.noEngineCosts) costs = measureEngineCosts(ctx, dir, options.quick, rows);
  else costs.measured = false;
  endProgressLine();
  for (const std::string& line : budgetAgainstUniform(rows)) std::printf("%s\n", line.c_str());
  const auto reportStart = std::chrono::steady_clock::now();
  writeReports(dir, rows, {ctx.deviceName(), ctx.driverDescription(), threads, global.commandLine}, costs);
  if (global.verbose) {
    std::fprintf(stderr, "motorka: reports written in %.0f ms\n",
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - reportStart).count());
  }
  writeShardFile(dir, shard, whole, indices);
  const std::string part = shard.whole() ? "" : " (shard " + options.shard + ", of the plan's " + std::to_string(whole.size()) + ")";
  std::string plots;
  for (const Row& r : rows) {
    const std::string name = "pareto_" + sceneLabel(r.config.scene) + ".png, ";
    if (plots.find(name) == std::string::npos) plots += name;
  }
  std::printf("wrote %zu configurations%s (%d measured frames each) to %s: results.csv, results.json, results.md, "
              "%s%sindex.html, shard.json (%s)\n",
              rows.size(), part.c_str(), timing.frames, std::filesystem::absolute(dir).c_str(), costs.measured ? "engine_costs.json, " : "",
              plots.c_str(), duration(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()).c_str());
  return ctx.validationMessageCount() > 0 ? 3 : 0;
}

}  // namespace motorka::app
