#pragma once
// The benchmark's trade plots: per scene and image size, error against GPU time, a curve per
// shading mode through its tessellations, and the adaptive and shadow rows as loose points. The
// reports draw them (PNG for results.md and the README, SVG in index.html, where each point knows
// its row).
#include "bench/plot.hpp"
#include "bench_sweep.hpp"

#include <string>
#include <vector>

namespace motorka::app {

struct ScenePlot {
  std::string scene;  // its label
  Size size;
  std::string file;   // pareto_<scene>.png at the sweep's first size, pareto_<scene>_<W>x<H>.png at the others
  std::vector<bench::Series> series;
  std::vector<std::vector<size_t>> rowOf;  // rowOf[s][i]: the row of series[s].points[i]
  bench::PlotSpec spec;
};

// Every row is a point of one plot.
std::vector<ScenePlot> scenePlots(const std::vector<Row>& rows, const std::string& device);

}  // namespace motorka::app
