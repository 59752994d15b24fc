#pragma once
// `motorka compare A.png B.png`: the FLIP of B against A (the golden, or the reference), its mean,
// 95th and 99th percentiles and the pixels over a threshold, a map, and an exit status by thresholds.
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace motorka::app {

struct CompareOptions {
  std::string reference, test, map;
  std::optional<double> maxMean, maxP99;
  std::optional<size_t> maxPixels;
  double pixelFlip = 0.1;
  bool json = false;
};

void addCompareCommand(CLI::App& app, CompareOptions& options);
int runCompare(const CompareOptions& options);

}  // namespace motorka::app
