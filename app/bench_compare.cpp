#include "bench_compare.hpp"

#include "bench/comparison.hpp"
#include "bench_reports.hpp"
#include "image/output_file.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace motorka::app {
namespace {

struct Run {
  std::string dir, device;
  std::vector<Row> rows;
};

Run readRun(const std::string& dir) {
  Run run{dir, "", {}};
  const std::filesystem::path file = std::filesystem::path(dir) / "results.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error(dir + ": no results.json (not a motorka bench folder?)");
  try {
    const nlohmann::json rows = readReportJson(file);
    if (!rows.is_array()) throw std::runtime_error("results.json is not a list of rows");
    for (const nlohmann::json& r : rows) {
      run.rows.push_back(rowFromJson(r));
      if (run.device.empty()) run.device = r.at("device").get<std::string>() + " (" + r.at("driver").get<std::string>() + ")";
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  return run;
}

// One configuration of both runs.
struct Pair {
  std::string what;      // the configuration (both's, or "base's -> new's" where they differ)
  const Row* base;
  const Row* next;
  bool gpu = true;       // GPU times (else wall times: a run without timestamps)
  bench::Change change;
};

// The configurations both runs measured, by their key; where none is common and the runs hold as
// many rows, the rows in plan order (a run at other settings: twice the tessellations, say).
std::vector<Pair> pairRows(const Run& base, const Run& next, std::vector<std::string>& onlyOne, bool& byOrder) {
  std::map<std::string, const Row*> nextByKey;
  for (const Row& r : next.rows) nextByKey[configKey(r.config)] = &r;
  std::vector<Pair> pairs;
  std::map<std::string, bool> used;
  for (const Row& r : base.rows) {
    const std::string key = configKey(r.config);
    if (auto it = nextByKey.find(key); it != nextByKey.end()) {
      pairs.push_back({key, &r, it->second});
      used[key] = true;
    }
  }
  byOrder = pairs.empty() && !base.rows.empty() && base.rows.size() == next.rows.size();
  if (byOrder) {
    for (size_t i = 0; i < base.rows.size(); ++i) {
      pairs.push_back({configKey(base.rows[i].config) + " -> " + configKey(next.rows[i].config), &base.rows[i], &next.rows[i]});
    }
    return pairs;
  }
  for (const Row& r : base.rows)
    if (!used.count(configKey(r.config))) onlyOne.push_back(configKey(r.config) + " (only in " + base.dir + ")");
  for (const Row& r : next.rows)
    if (!used.count(configKey(r.config))) onlyOne.push_back(configKey(r.config) + " (only in " + next.dir + ")");
  return pairs;
}

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

struct Cells {
  std::string what, baseMs, nextMs, ratio, p, verdict, flip;
};

Cells cells(const Pair& p) {
  const bench::Summary& b = p.gpu ? p.base->gpu : p.base->wall;
  const bench::Summary& n = p.gpu ? p.next->gpu : p.next->wall;
  const bench::Change& c = p.change;
  return {p.what + (p.gpu ? "" : " (wall)"), format("%.3f", b.median), format("%.3f", n.median),
          format("%.3f [%.3f, %.3f]", c.interval.ratio, c.interval.low, c.interval.high), format("%.2g", c.test.p),
          bench::verdictName(c.verdict),
          format("%.5f -> %.5f (%+.5f)", p.base->error.flip, p.next->error.flip, p.next->error.flip - p.base->error.flip)};
}

void writeMarkdown(const std::filesystem::path& file, const std::vector<Pair>& pairs, const std::string& header) {
  std::ostringstream md;
  md << header << "\n| configuration | base ms | new ms | ratio [95% CI] | p | change | FLIP base -> new |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Pair& p : pairs) {
    const Cells c = cells(p);
    const std::string mark = p.change.verdict == bench::Verdict::Same ? c.verdict : "**" + c.verdict + "**";
    md << "| " << c.what << " | " << c.baseMs << " | " << c.nextMs << " | " << c.ratio << " | " << c.p << " | " << mark
       << " | " << c.flip << " |\n";
  }
  writeTextOutput(file.string(), md.str());
}

void writeHtml(const std::filesystem::path& file, const std::vector<Pair>& pairs, const std::string& header) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>motorka bench --compare</title>\n"
       << "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
          "padding:3px 8px;text-align:right}td:first-child{text-align:left}.faster{background:#d8f5d8}"
          ".slower{background:#f8d4d4}pre{white-space:pre-wrap}</style></head><body>\n"
       << "<h1>motorka bench --compare</h1>\n<pre>" << htmlEscape(header) << "</pre>\n<table>\n"
       << "<tr><th>configuration</th><th>base ms</th><th>new ms</th><th>ratio [95% CI]</th><th>p</th><th>change</th>"
          "<th>FLIP base &rarr; new</th></tr>\n";
  for (const Pair& p : pairs) {
    const Cells c = cells(p);
    html << "<tr class=\"" << c.verdict << "\"><td>" << htmlEscape(c.what) << "</td><td>" << c.baseMs << "</td><td>" << c.nextMs
         << "</td><td>" << c.ratio << "</td><td>" << c.p << "</td><td>" << c.verdict << "</td><td>" << htmlEscape(c.flip)
         << "</td></tr>\n";
  }
  html << "</table>\n</body></html>\n";
  writeTextOutput(file.string(), html.str());
}

// Every figure at full precision, for a program (a user's CI) to read.
void writeJson(const std::filesystem::path& file, const std::vector<Pair>& pairs) {
  nlohmann::json list = nlohmann::json::array();
  for (const Pair& p : pairs) {
    const bench::Change& c = p.change;
    list.push_back({{"configuration", p.what}, {"times", p.gpu ? "gpu" : "wall"}, {"ratio", c.interval.ratio},
                    {"ratio_low", c.interval.low}, {"ratio_high", c.interval.high}, {"u", c.test.u}, {"p", c.test.p},
                    {"change", bench::verdictName(c.verdict)}, {"flip_base", p.base->error.flip}, {"flip_new", p.next->error.flip}});
  }
  writeTextOutput(file.string(), list.dump(1) + "\n");
}

}  // namespace

int compareRuns(const CompareRequest& request) {
  const Run base = readRun(request.base), next = readRun(request.next);
  std::vector<std::string> onlyOne;
  bool byOrder = false;
  std::vector<Pair> pairs = pairRows(base, next, onlyOne, byOrder);
  if (pairs.empty()) throw std::runtime_error(request.base + " and " + request.next + " share no configuration");
  for (Pair& p : pairs) {
    p.gpu = !p.base->gpuSamples.empty() && !p.next->gpuSamples.empty();
    const std::vector<double>& b = p.gpu ? p.base->gpuSamples : p.base->wallSamples;
    const std::vector<double>& n = p.gpu ? p.next->gpuSamples : p.next->wallSamples;
    if (b.empty() || n.empty()) throw std::runtime_error(p.what + ": a run kept no per-frame times (a report older than --compare)");
    p.change = bench::compareTimes(b, n);
  }
  std::ostringstream header;
  header << "base: " << base.dir << ", " << base.device << "\nnew: " << next.dir << ", " << next.device << "\n";
  if (base.device != next.device) {
    std::fprintf(stderr, "motorka: warning: the runs are from different devices: %s and %s\n", base.device.c_str(), next.device.c_str());
    header << "warning: the runs are from different devices; their times compare the machines too\n";
  }
  if (byOrder) header << "no configuration is in both: the rows are paired in plan order\n";
  for (const std::string& o : onlyOne) header << "not compared: " << o << "\n";
  header << "command: " << request.commandLine << "\n";
  std::filesystem::create_directories(request.out);
  writeMarkdown(request.out / "compare.md", pairs, header.str());
  writeHtml(request.out / "compare.html", pairs, header.str());
  writeJson(request.out / "compare.json", pairs);

  std::printf("%s%-58s %10s %10s  %-24s %8s  %s\n", header.str().c_str(), "configuration", "base ms", "new ms", "ratio [95% CI]", "p", "change");
  size_t slower = 0, faster = 0, tooSlow = 0;
  for (const Pair& p : pairs) {
    const Cells c = cells(p);
    std::printf("%-58s %10s %10s  %-24s %8s  %s\n", c.what.c_str(), c.baseMs.c_str(), c.nextMs.c_str(), c.ratio.c_str(), c.p.c_str(),
                c.verdict.c_str());
    slower += p.change.verdict == bench::Verdict::Slower;
    faster += p.change.verdict == bench::Verdict::Faster;
    if (p.change.verdict == bench::Verdict::Slower && request.failIfSlower >= 0 &&
        100 * (p.change.interval.ratio - 1) > request.failIfSlower) {
      ++tooSlow;
    }
  }
  std::printf("compared %zu configurations: %zu faster, %zu slower, %zu within the noise; wrote %s, %s and compare.json\n", pairs.size(), faster,
              slower, pairs.size() - faster - slower, std::filesystem::absolute(request.out / "compare.md").c_str(),
              std::filesystem::absolute(request.out / "compare.html").c_str());
  if (tooSlow > 0) {
    std::fprintf(stderr, "motorka: error: %zu configuration(s) slower beyond the noise by more than %g%%\n", tooSlow, request.failIfSlower);
    return 1;
  }
  return 0;
}

}  // namespace motorka::app
