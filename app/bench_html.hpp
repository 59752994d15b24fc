#pragma once
// DIR/index.html: the benchmark's report for a browser, one page that opens from the file system
// with nothing from the network. Per scene and size the trade plot (its SVG beside the page) with
// every configuration a point: hovering shows what it is and what it measured, a click shows its
// frame, the reference frame and the error map side by side. Then the results table, sortable by
// any column and filtered by scene and mode, the engine costs, the device and the command line.
#include "bench_engine_costs.hpp"
#include "bench_plots.hpp"
#include "bench_sweep.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace motorka::app {

struct HtmlReport {
  std::string device, driver, threads, command;
  std::string engineCosts;  // results.md's engine-cost section (Markdown bullets)
};

// Writes index.html and each plot's SVG (pareto_*.svg) into `dir`; the images a row links to are
// those bench wrote beside it (a row without them says so when clicked).
void writeHtmlReport(const std::filesystem::path& dir, const std::vector<Row>& rows, const std::vector<ScenePlot>& plots,
                     const HtmlReport& report);

}  // namespace motorka::app
