#include "bench_merge.hpp"

#include "bench_budget.hpp"
#include "bench_reports.hpp"
#include "image/input_file.hpp"
#include "image/output_file.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

namespace motorka::app {
namespace {

struct ShardFolder {
  std::filesystem::path dir;
  int64_t index = 0, count = 0;
  std::vector<std::string> plan;
  std::vector<size_t> indices;
  std::vector<Row> rows;
  std::string device, driver, threads;
};

ShardFolder readFolder(const std::string& name) {
  ShardFolder f;
  f.dir = name;
  const std::filesystem::path shardFile = f.dir / "shard.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(shardFile, ec)) throw std::runtime_error(name + ": no shard.json (not a motorka bench folder?)");
  try {
    nlohmann::json s = readReportJson(shardFile);
    f.index = s.at("shard").get<int64_t>();
    f.count = s.at("of").get<int64_t>();
    f.plan = s.at("plan").get<std::vector<std::string>>();
    f.indices = s.at("configurations").get<std::vector<size_t>>();
    nlohmann::json rows = readReportJson(f.dir / "results.json");
    if (!rows.is_array() || rows.size() != f.indices.size()) {
      throw std::runtime_error("results.json has " + std::to_string(rows.is_array() ? rows.size() : 0) + " rows, shard.json names " +
                               std::to_string(f.indices.size()));
    }
    for (size_t i = 0; i < rows.size(); ++i) {
      f.rows.push_back(rowFromJson(rows[i]));
      if (f.indices[i] >= f.plan.size() || configKey(f.rows.back().config) != f.plan[f.indices[i]]) {
        throw std::runtime_error("row " + std::to_string(i + 1) + " of results.json is not the configuration shard.json says");
      }
      if (i == 0) {
        f.device = rows[i].at("device").get<std::string>();
        f.driver = rows[i].at("driver").get<std::string>();
        f.threads = rows[i].at("lp_num_threads").get<std::string>();
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(name + ": " + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(name, 0) == 0 ? what : name + ": " + what);
  }
  if (f.count < 1 || f.index < 1 || f.index > f.count) throw std::runtime_error(name + ": shard.json says shard " + std::to_string(f.index) + " of " + std::to_string(f.count));
  return f;
}

}  // namespace

void writeShardFile(const std::filesystem::path& dir, Shard shard, const std::vector<Config>& plan, const std::vector<size_t>& indices) {
  nlohmann::json j;
  j["shard"] = shard.index;
  j["of"] = shard.count;
  j["plan"] = nlohmann::json::array();
  for (const Config& c : plan) j["plan"].push_back(configKey(c));
  j["configurations"] = indices;  // this shard's, as indices into the plan
  writeTextOutput((dir / "shard.json").string(), j.dump(1) + "\n");
}

size_t mergeShards(const std::vector<std::string>& dirs, const std::filesystem::path& out, const std::string& command) {
  std::vector<ShardFolder> folders;
  for (const std::string& d : dirs) folders.push_back(readFolder(d));
  std::sort(folders.begin(), folders.end(), [](const ShardFolder& a, const ShardFolder& b) { return a.index < b.index; });
  const ShardFolder& first = folders.front();
  std::map<int64_t, std::string> seen;
  for (const ShardFolder& f : folders) {
    if (f.count != first.count) {
      throw std::runtime_error(f.dir.string() + " is a shard of " + std::to_string(f.count) + ", " + first.dir.string() + " of " +
                               std::to_string(first.count));
    }
    if (f.plan != first.plan) {
      throw std::runtime_error(f.dir.string() + " ran another plan than " + first.dir.string() + " (bench options differ)");
    }
    if (auto [it, fresh] = seen.emplace(f.index, f.dir.string()); !fresh) {
      throw std::runtime_error(f.dir.string() + " and " + it->second + " are both shard " + std::to_string(f.index) + " of " +
                               std::to_string(f.count));
    }
  }
  for (int64_t k = 1; k <= first.count; ++k) {
    if (!seen.count(k)) throw std::runtime_error("shard " + std::to_string(k) + " of " + std::to_string(first.count) + " is missing");
  }
  // Every configuration of the plan exactly once, in the plan's order.
  std::vector<const Row*> byIndex(first.plan.size(), nullptr);
  for (const ShardFolder& f : folders) {
    for (size_t i = 0; i < f.rows.size(); ++i) {
      if (byIndex[f.indices[i]]) throw std::runtime_error("configuration " + first.plan[f.indices[i]] + " is in two shards");
      byIndex[f.indices[i]] = &f.rows[i];
    }
  }
  std::vector<Row> rows;
  for (size_t i = 0; i < byIndex.size(); ++i) {
    if (!byIndex[i]) throw std::runtime_error("configuration " + first.plan[i] + " is in no shard");
    rows.push_back(*byIndex[i]);
  }
  if (rows.empty()) throw std::runtime_error("the shards hold no configurations");

  std::filesystem::create_directories(out);
  ReportDevice device{first.device, first.driver, first.threads, command};
  std::set<std::string> devices;
  for (const ShardFolder& f : folders) devices.insert(f.device + " (" + f.driver + ")");
  if (devices.size() > 1) {  // timings from different machines: say so where the device is named
    device.name.clear();
    for (const std::string& d : devices) device.name += (device.name.empty() ? "" : "; ") + d;
    device.driver = "several devices";
  }
  EngineCosts costs;
  std::error_code ec;
  const std::filesystem::path costFile = first.dir / "engine_costs.json";
  if (std::filesystem::is_regular_file(costFile, ec)) {
    try {
      costs = engineCostsFromJson(readReportJson(costFile));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(costFile.string() + ": " + e.what());
    }
  } else {
    costs.measured = false;
  }
  // Reference images (the same configuration's reference is the same picture in every shard) and
  // each configuration's error map.
  for (const ShardFolder& f : folders) {
    for (const auto& entry : std::filesystem::directory_iterator(f.dir)) {
      const std::string name = entry.path().filename().string();
      const bool picture = name.rfind("reference_", 0) == 0 || name.rfind("error_", 0) == 0 || name.rfind("frame_", 0) == 0;
      if (picture && entry.path().extension() == ".png") {
        std::filesystem::copy_file(entry.path(), out / name, std::filesystem::copy_options::overwrite_existing);
      }
    }
  }
  budgetAgainstUniform(rows);  // across the shards: the cheapest uniform row may lie in another
  writeReports(out, rows, device, costs);
  std::vector<size_t> all(rows.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  nlohmann::json whole;  // the merged folder is the whole plan: it can be merged again, with others of the same plan
  whole["shard"] = 1;
  whole["of"] = 1;
  whole["plan"] = first.plan;
  whole["configurations"] = all;
  whole["merged_from"] = dirs;
  writeTextOutput((out / "shard.json").string(), whole.dump(1) + "\n");
  return rows.size();
}

}  // namespace motorka::app
