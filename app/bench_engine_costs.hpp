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

struct EngineCosts {
  double cpuShare = -1;  // motorka's CPU time per frame as a share of the frame (LuxoGrandpa, Phong)
  std::string cpuShareAt;
  double coldFirstFrameMs = 0, warmFirstFrameMs = 0;  // a new renderer's first frame, without and with the cache file
  double coldPipelineMs = 0, warmPipelineMs = 0;      // of which creating its pipelines
  uintmax_t cacheBytes = 0;
  double renderOnlyFps = 0, captureFps = 0, inlineCaptureFps = 0;  // headless sequence throughput
  double captureShare = 0;  // overlapped capture's throughput over rendering alone's
  std::string captureAt;
};

EngineCosts measureEngineCosts(gpu::Context& ctx, const std::filesystem::path& dir, bool quick, const std::vector<Row>& rows);

}  // namespace motorka::app
