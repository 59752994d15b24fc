#pragma once
// `motorka bench`: what accuracy costs. A sweep of shading mode x tessellation x resolution (and
// shadow technique) timing every configuration and measuring its image error against the CPU
// ray-cast reference; and the peer workload (--mesh) of the vkmark and glmark2 shading scenes.
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace motorka::app {

struct BenchOptions {
  std::string out;       // default: a new folder motorka-bench-YYYYmmdd-HHMMSS
  bool quick = false;    // a one-minute smoke run
  int frames = 100;      // measured frames per configuration
  int warmUp = 5;
  int rounds = 4;
  bool noImages = false;   // leave out each configuration's frame and FLIP map
  bool errorMaps = false;  // --error-maps: the default, accepted for scripts
  // The sweep's selection (empty: the default set).
  std::vector<std::string> scenes, modes, sizes;
  std::vector<int> tessellations;
  double targetError = 0.5;  // the adaptive rows' target
  bool noAdaptive = false;     // leave the adaptive rows out
  std::vector<std::string> shadows, lampShadows;  // LuxoGrandpa's shadow rows (empty: all)
  std::vector<double> shadowDensities;            // more map rows at these densities
  std::vector<double> budgets;                    // budget rows at these mean FLIPs (--budgets)
  bool noEngineCosts = false;  // skip engine_costs.json's measurements (about 20 s)
  // Peer workload.
  bool scaling = false;  // the scaling sweeps (bench_scaling.hpp)
  std::string mesh;
  std::string size = "800x600";
  std::string shading = "phong";
  double seconds = 10.0;
  // Spreading a sweep over machines (bench_merge.hpp).
  std::string shard;               // "K/N"
  std::vector<std::string> merge;  // folders of shards to combine into --out
  // Comparing two runs (bench_compare.hpp).
  std::vector<std::string> compare;  // BASE NEW
  double failIfSlower = -1;          // >= 0: --fail-if-slower PCT
};

void addBenchCommand(CLI::App& app, BenchOptions& options);
int runBench(const GlobalOptions& global, const BenchOptions& options);

}  // namespace motorka::app
