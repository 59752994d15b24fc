#pragma once
// The benchmark's files: results.csv, results.json, results.md (engine costs and the sweep table),
// engine_costs.json, a trade plot per scene and size (bench_plots.hpp) and index.html (bench_html.hpp);
// and reading results.json and engine_costs.json back, for merging shards (bench_merge.hpp).
#include "bench_engine_costs.hpp"
#include "bench_sweep.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace motorka::app {

struct ReportDevice {
  std::string name, driver, threads;  // threads: LP_NUM_THREADS, or "default"
  std::string command;                 // the command line that made the report
};

void writeReports(const std::filesystem::path& dir, const std::vector<Row>& rows, const ReportDevice& device,
                  const EngineCosts& costs);

// A configuration as one line of text (the CSV's first columns): what shards and merges compare.
std::string configKey(const Config& c);

// A report file's JSON (bench's results and shard files, check's; at most 64 MiB); throws std::runtime_error naming the file.
nlohmann::json readReportJson(const std::filesystem::path& file);

// The inverses of what writeReports writes; throw std::runtime_error on a value they cannot read.
Row rowFromJson(const nlohmann::json& j);
EngineCosts engineCostsFromJson(const nlohmann::json& j);

}  // namespace motorka::app
