#pragma once
// The benchmark's files: results.csv, results.json, results.md (engine costs and the sweep table),
// engine_costs.json and a Pareto plot per scene (error against GPU time, a curve per shading mode).
#include "bench_engine_costs.hpp"
#include "bench_sweep.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace motorka::app {

void writeReports(const std::filesystem::path& dir, const std::vector<Row>& rows, const gpu::Context& ctx,
                  const std::string& threads, const EngineCosts& costs);

}  // namespace motorka::app
