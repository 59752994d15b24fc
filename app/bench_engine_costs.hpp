#pragma once
// What motorka itself costs, measured in the same run as the sweep: its CPU time per frame as a
// share of the frame, headless sequence capture against rendering alone, and time to first frame
// with a cold and a warm pipeline cache.
#include "bench_sweep.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace motorka::app {

// Headless sequence throughput: rendering alone, captured (readback and PNG encoding overlapped on
// a worker) and with encoding inline.
struct CaptureCost {
  double renderOnlyFps = 0, captureFps = 0, inlineFps = 0;
  double share = 0;  // overlapped capture's throughput over rendering alone's
  std::string at;
};

// What one frame's ground truth costs: the reference renderer and the FLIP against it.
struct GroundTruthCost {
  double buildMs = 0, traceMs = 0, flipMs = 0;  // medians
  size_t triangles = 0;                         // in the traced tessellation
  std::string at;
};

struct EngineCosts {
  bool measured = true;  // false: a shard other than the first (which measures them for the whole run)
  double cpuShare = -1;  // motorka's CPU time per frame as a share of the frame (LuxoGrandpa, Phong)
  std::string cpuShareAt;
  double coldFirstFrameMs = 0, warmFirstFrameMs = 0;  // a new renderer's first frame, without and with the cache file
  double coldPipelineMs = 0, warmPipelineMs = 0;      // of which creating its pipelines
  uintmax_t cacheBytes = 0;
  CaptureCost capture;       // the sequence `motorka render --frames` captures by default
  CaptureCost lightCapture;  // a light frame, where encoding weighs most
  GroundTruthCost groundTruth;  // LuxoGrandpa's error map
};

EngineCosts measureEngineCosts(gpu::Context& ctx, const std::filesystem::path& dir, bool quick, const std::vector<Row>& rows);

}  // namespace motorka::app
