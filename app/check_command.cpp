#include "check_command.hpp"

#include "bench_reports.hpp"
#include "check_report.hpp"
#include "check_run.hpp"
#include "check_suite.hpp"
#include "image/input_file.hpp"
#include "image/output_file.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <set>
#include <stdexcept>

namespace motorka::app {
namespace {

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string lpThreads() {
  const char* lp = std::getenv("LP_NUM_THREADS");
  return lp && *lp ? lp : "default";
}

// A line per failing case on stderr, what --update wrote, the summary; the exit status.
int finish(const CheckReport& report, const std::filesystem::path& out, bool updating, bool verbose) {
  size_t passed = 0, failed = 0, missing = 0, errors = 0;
  bool resolved = true;
  for (const CaseResult& c : report.cases) {
    passed += c.status == CaseStatus::Passed;
    failed += c.status == CaseStatus::Failed;
    missing += c.status == CaseStatus::NoGolden;
    errors += c.status == CaseStatus::Error;
    if (c.status != CaseStatus::Passed) {
      std::fprintf(stderr, "motorka: check: %s %s: %s\n", c.status == CaseStatus::Error ? "ERROR" : "FAIL", c.name.c_str(), c.message.c_str());
      resolved = resolved && updating && c.status != CaseStatus::Error && !c.updated.empty();
    }
  }
  for (const CaseResult& c : report.cases) {
    if (verbose && c.status == CaseStatus::Passed) {
      std::printf("passed %s: FLIP %s (%.2f s; %s)\n", c.name.c_str(), describeFlipStats(c.stats).c_str(), c.seconds, c.drawnWith.c_str());
    }
    if (updating && !c.updated.empty()) std::printf("updated %s (%s)\n", c.updated.c_str(), c.name.c_str());
  }
  std::printf("check %s: %zu of %zu cases passed, %zu failed, %zu without a golden, %zu errors (%.1f s); report %s, %s\n",
              report.suite.c_str(), passed, report.cases.size(), failed, missing, errors, report.seconds,
              std::filesystem::absolute(out / "index.html").c_str(), std::filesystem::absolute(out / "junit.xml").c_str());
  return resolved ? 0 : 1;
}

void writeShardFile(const std::filesystem::path& dir, const CheckSuite& suite, const Shard& shard, const std::vector<size_t>& indices) {
  nlohmann::json plan = nlohmann::json::array();
  for (const CheckCase& c : suite.cases) plan.push_back(c.name);
  writeTextOutput((dir / "shard.json").string(),
                  nlohmann::json{{"suite", suite.name}, {"suite_file", suite.file}, {"shard", shard.index}, {"of", shard.count},
                                 {"plan", plan}, {"cases", indices}}
                          .dump(2) +
                      "\n");
}

struct CheckShard {
  std::filesystem::path dir;
  int64_t index = 0, count = 0;
  std::vector<std::string> plan;
  std::vector<size_t> indices;
  nlohmann::json results;
};

CheckShard readCheckShard(const std::string& name) {
  CheckShard s;
  s.dir = name;
  try {
    const nlohmann::json j = readReportJson(s.dir / "shard.json");
    s.index = j.at("shard").get<int64_t>();
    s.count = j.at("of").get<int64_t>();
    s.plan = j.at("plan").get<std::vector<std::string>>();
    s.indices = j.at("cases").get<std::vector<size_t>>();
    s.results = readReportJson(s.dir / "results.json");
    if (s.results.at("cases").size() != s.indices.size()) throw std::runtime_error("results.json and shard.json name different cases");
    for (size_t i = 0; i < s.indices.size(); ++i) {
      if (s.indices[i] >= s.plan.size() || s.results.at("cases")[i].at("name").get<std::string>() != s.plan[s.indices[i]]) {
        throw std::runtime_error("case " + std::to_string(i + 1) + " of results.json is not the one shard.json says");
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(name + ": not a motorka check folder: " + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(name, 0) == 0 ? what : name + ": " + what);
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) throw std::runtime_error(name + ": shard.json says shard " + std::to_string(s.index) + " of " + std::to_string(s.count));
  return s;
}

// The shards' cases in the suite's order, their images copied into `out`; every shard once.
CheckReport mergeCheckShards(const std::vector<std::string>& folders, const std::filesystem::path& out, const std::string& commandLine) {
  std::vector<CheckShard> shards;
  for (const std::string& f : folders) shards.push_back(readCheckShard(f));
  std::set<int64_t> seen;
  std::map<size_t, CaseResult> byIndex;
  CheckReport report;
  std::set<std::string> devices, drivers;
  std::filesystem::create_directories(out / "images");
  for (const CheckShard& s : shards) {
    if (s.plan != shards[0].plan || s.count != shards[0].count) throw std::runtime_error(s.dir.string() + ": a shard of another suite or split than " + shards[0].dir.string());
    if (!seen.insert(s.index).second) throw std::runtime_error(s.dir.string() + ": shard " + std::to_string(s.index) + " is given twice");
    for (size_t i = 0; i < s.indices.size(); ++i) {
      CaseResult c = caseFromJson(s.results.at("cases")[i]);
      for (const std::string* image : {&c.newImage, &c.goldenImage, &c.flipImage}) {
        if (image->empty()) continue;
        if (image->rfind("images/", 0) != 0 || image->find("..") != std::string::npos) throw std::runtime_error(s.dir.string() + ": an image outside images/: " + *image);
        writeTextOutput((out / *image).string(), readInput((s.dir / *image).string(), kMaxImageFileBytes, "the shard's image"));
      }
      byIndex[s.indices[i]] = std::move(c);
    }
    report.seconds += s.results.at("seconds").get<double>();
    report.date = std::max(report.date, s.results.at("date").get<std::string>());
    devices.insert(s.results.at("device").get<std::string>());
    drivers.insert(s.results.at("driver").get<std::string>());
    report.suite = s.results.at("suite").get<std::string>();
    report.suiteFile = s.results.at("suite_file").get<std::string>();
    report.threads = s.results.at("lp_num_threads").get<std::string>();
  }
  if (int64_t(seen.size()) != shards[0].count) {
    throw std::runtime_error(std::to_string(seen.size()) + " of " + std::to_string(shards[0].count) + " shards given: every shard of the split is needed");
  }
  for (const std::string& d : devices) report.device += (report.device.empty() ? "" : " + ") + d;
  for (const std::string& d : drivers) report.driver += (report.driver.empty() ? "" : " + ") + d;
  report.commandLine = commandLine;
  for (auto& [index, c] : byIndex) report.cases.push_back(std::move(c));
  return report;
}

}  // namespace

void addCheckCommand(CLI::App& app, CheckOptions& options) {
  CLI::App* check = app.add_subcommand("check",
                                       "Frame tests: render each case of a suite file, compare it with its golden image by FLIP "
                                       "under the case's thresholds, write index.html and junit.xml (docs/check.md); exit 1 when a case fails");
  check->add_option("SUITE", options.suite, "The suite file (JSON: docs/check.md, docs/check.schema.json)");
  check->add_option("--out,-o", options.out, "The report's folder: index.html, junit.xml, results.json, images/")->capture_default_str();
  check->add_flag("--update{failing}", options.update,
                  "Write the new frames over the goldens of the failing cases and those without one (--update=all: of every "
                  "case), each whole or not at all, and list them")
      ->check(CLI::IsMember({"failing", "all"}));
  check->add_option("--shard", options.shard, "Check only part K of N of the cases (K/N: every N-th from the K-th), for --merge");
  check->add_option("--merge", options.merge, "Join these shard folders (of one suite, each shard once) into one report in --out");
  check->add_option("--jobs", options.jobs, "Cases compared and written on the CPU while the next one renders")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
}

int runCheck(const GlobalOptions& global, const CheckOptions& options) {
  const std::filesystem::path out = options.out;
  if (!options.merge.empty()) {
    if (!options.suite.empty() || !options.shard.empty() || !options.update.empty()) throw std::invalid_argument("--merge takes only folders and --out");
    for (const std::string& d : options.merge) {
      std::error_code ec;
      if (std::filesystem::equivalent(d, out, ec)) throw std::invalid_argument("--out must not be one of the folders merged");
    }
    const CheckReport report = mergeCheckShards(options.merge, out, global.commandLine);
    writeCheckReports(out, report);
    return finish(report, out, false, global.verbose);
  }
  if (options.suite.empty()) throw std::invalid_argument("check needs a SUITE file (or --merge FOLDERS)");
  const auto start = std::chrono::steady_clock::now();
  const CheckSuite suite = readSuite(options.suite);
  const Shard shard = options.shard.empty() ? Shard{} : parseShard(options.shard);
  std::vector<size_t> indices;
  for (size_t i = 0; i < suite.cases.size(); ++i) {
    if (inShard(i, shard)) indices.push_back(i);
  }
  CheckRunOptions run;
  run.out = out;
  run.update = options.update.empty() ? UpdateGoldens::None : options.update == "all" ? UpdateGoldens::All : UpdateGoldens::Failing;
  run.jobs = options.jobs;
  run.verbose = global.verbose;
  CheckReport report;
  size_t validation = 0;
  report.cases = runCases(global, suite, indices, run, report.device, report.driver, validation);
  report.suite = suite.name;
  report.suiteFile = suite.file;
  report.threads = lpThreads();
  report.commandLine = global.commandLine;
  report.date = utcNow();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeCheckReports(out, report);
  writeShardFile(out, suite, shard, indices);
  const int status = finish(report, out, run.update != UpdateGoldens::None, global.verbose);
  if (validation > 0) {
    std::fprintf(stderr, "motorka: error: %zu validation message(s)\n", validation);
    return 3;
  }
  return status;
}

}  // namespace motorka::app
