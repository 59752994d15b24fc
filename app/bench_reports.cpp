#include "bench_reports.hpp"

#include "bench/plot.hpp"
#include "bench_html.hpp"
#include "bench_plots.hpp"
#include "image/image.hpp"
#include "image/input_file.hpp"
#include "scene_file/json_depth.hpp"
#include "image/output_file.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace motorka::app {

std::string configKey(const Config& c) {
  std::ostringstream key;
  key << sceneLabel(c.scene) << ',' << modeName(c.mode) << ',' << c.n << ',' << sizeName(c.size) << ',' << shadowName(c.shadows) << ','
      << lampName(c.lamp) << ',' << c.targetError;
  if (c.shadowDensity > 0) key << ",density " << densityName(c.shadowDensity);
  if (c.maxFlip > 0) key << ",budget " << c.maxFlip;
  return key.str();
}

namespace {

ShadowTechnique shadowFromName(const std::string& s) {
  if (s == "none") return ShadowTechnique::None;
  if (s == "planar") return ShadowTechnique::Planar;
  if (s == "map") return ShadowTechnique::Map;
  throw std::runtime_error("unknown shadow technique '" + s + "'");
}

bench::Summary summaryFromJson(const nlohmann::json& j, size_t count) {
  bench::Summary s;
  s.median = j.at("median").get<double>();
  s.p95 = j.at("p95").get<double>();
  s.p99 = j.at("p99").get<double>();
  s.count = count;
  return s;
}

// The per-frame times, absent from reports written before they were kept.
std::vector<double> samplesFromJson(const nlohmann::json& j) {
  return j.contains("samples") ? j.at("samples").get<std::vector<double>>() : std::vector<double>{};
}

// The maps' density of a row that has shadow maps (its own, or the renderer's rule); empty otherwise.
std::string densityColumn(const Config& c) {
  if (c.shadows != ShadowTechnique::Map && c.lamp != LampShadow::Map) return "";
  return densityName(c.shadowDensity > 0 ? c.shadowDensity : render::RenderOptions{}.shadowDensity);
}

double numberOr(const nlohmann::json& j, const char* key, double otherwise) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : otherwise;
}

CaptureCost captureFromJson(const nlohmann::json& j) {
  return {j.at("render_only_fps").get<double>(), j.at("capture_fps_overlapped").get<double>(),
          j.at("capture_fps_inline").get<double>(), j.at("capture_share_of_render_only").get<double>(),
          j.at("at").get<std::string>()};
}

}  // namespace

nlohmann::json readReportJson(const std::filesystem::path& file) {
  constexpr size_t kMaxReportBytes = size_t(64) << 20;
  const std::string text = readInput(file.string(), kMaxReportBytes, "report file");
  if (const auto deep = scenefile::findDepthExcess(text)) {
    throw std::runtime_error(file.string() + ":" + std::to_string(deep->line) + ":" + std::to_string(deep->column) +
                             ": nested deeper than " + std::to_string(scenefile::kMaxJsonDepth) + " levels (not a file motorka wrote)");
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON (" + std::string(e.what()) + ")");
  }
}

Row rowFromJson(const nlohmann::json& j) {
  Row r;
  Config& c = r.config;
  c.scene = j.at("scene").get<std::string>();
  const std::string shading = j.at("shading").get<std::string>();
  c.againstPbr = shading.ends_with("_vs_pbr");
  c.mode = shading == "budget" ? ShadingMode::Phong : parseShading(c.againstPbr ? shading.substr(0, shading.size() - 7) : shading);
  if (shading == "budget") c.maxFlip = j.at("max_flip").get<double>();
  c.n = j.at("n").get<int>();
  c.size = parseSize(j.at("size").get<std::string>());
  c.shadows = shadowFromName(j.at("shadows").get<std::string>());
  const std::string lamp = j.at("lamp").get<std::string>();
  if (lamp != "cone" && lamp != "map") throw std::runtime_error("unknown lamp shadow '" + lamp + "'");
  c.lamp = lamp == "map" ? LampShadow::Map : LampShadow::Cone;
  c.targetError = j.at("target_error").get<double>();
  c.shadowDensity = numberOr(j, "shadow_density", 0.0);  // null: the rule's
  r.triangles = j.at("triangles").get<size_t>();
  r.choice = j.at("adaptive_choice").get<std::string>();
  const size_t frames = j.at("frames").get<size_t>();
  r.gpu = summaryFromJson(j.at("gpu_ms"), frames);
  r.cpu = summaryFromJson(j.at("cpu_ms"), frames);
  r.wall = summaryFromJson(j.at("wall_ms"), frames);
  r.gpuSamples = samplesFromJson(j.at("gpu_ms"));
  r.wallSamples = samplesFromJson(j.at("wall_ms"));
  r.error.flip = j.at("flip").get<double>();
  r.error.psnr = numberOr(j, "psnr_db", std::numeric_limits<double>::infinity());  // null: identical images
  r.error.mae = j.at("mae").get<double>();
  r.error.offFraction = j.at("off_5").get<double>();
  r.peakLoss = numberOr(j, "peak_loss", -1);
  r.predictedLoss = numberOr(j, "predicted_peak_loss", -1);
  r.predictedFlip = numberOr(j, "predicted_flip", -1);  // budget rows; absent from older reports
  r.planSeconds = numberOr(j, "plan_s", 0);
  r.budgetDensity = numberOr(j, "budget_shadow_density", 0);
  r.uniformMs = numberOr(j, "uniform_gpu_ms", -1);
  if (j.contains("uniform_row") && j.at("uniform_row").is_string()) r.uniformRow = j.at("uniform_row").get<std::string>();
  return r;
}

EngineCosts engineCostsFromJson(const nlohmann::json& j) {
  EngineCosts c;
  c.cpuShare = j.at("cpu_share_of_frame").get<double>();
  c.cpuShareAt = j.at("cpu_share_at").get<std::string>();
  c.coldFirstFrameMs = j.at("first_frame_ms_cold_pipeline_cache").get<double>();
  c.warmFirstFrameMs = j.at("first_frame_ms_warm_pipeline_cache").get<double>();
  c.coldPipelineMs = j.at("pipeline_creation_ms_cold").get<double>();
  c.warmPipelineMs = j.at("pipeline_creation_ms_warm").get<double>();
  c.cacheBytes = j.at("pipeline_cache_bytes").get<uintmax_t>();
  c.capture = captureFromJson(j.at("capture_default_sequence"));
  c.lightCapture = captureFromJson(j.at("capture_light_frame"));
  if (j.contains("ground_truth")) {  // absent from reports older than the Embree reference
    const nlohmann::json& g = j.at("ground_truth");
    c.groundTruth = {g.at("build_ms").get<double>(), g.at("trace_ms").get<double>(), g.at("flip_ms").get<double>(),
                     g.at("triangles").get<size_t>(), g.at("at").get<std::string>()};
  }
  return c;
}

namespace {

// A budget row's max_flip, predicted_flip, plan_s, uniform_row, uniform_gpu_ms, vs_uniform; empty for the others.
std::string budgetColumns(const Row& r) {
  if (r.config.maxFlip <= 0) return ",,,,,";
  std::ostringstream s;
  s << r.config.maxFlip << ',' << r.predictedFlip << ',' << r.planSeconds << ",\"" << r.uniformRow << "\",";
  if (r.uniformMs > 0) s << r.uniformMs << ',' << r.gpu.median / r.uniformMs;
  else s << ',';
  return s.str();
}

// results.csv and results.json: a row per configuration.
void writeRowTables(const std::filesystem::path& dir, const std::vector<Row>& rows, const ReportDevice& where) {
  const std::string device = where.name, driver = where.driver, threads = where.threads;
  std::ostringstream csv;  // each report is written whole (image/output_file.hpp)
  // The device and driver (which hold commas) come last, quoted.
  csv << "scene,shading,n,size,shadows,lamp,triangles,gpu_ms_median,gpu_ms_p95,gpu_ms_p99,"
         "cpu_ms_median,cpu_ms_p95,cpu_ms_p99,wall_ms_median,wall_ms_p95,wall_ms_p99,frames,flip,psnr_db,mae,off_5,"
         "peak_loss,predicted_peak_loss,target_error,lp_num_threads,device,driver,adaptive_choice,shadow_density,"
         "max_flip,predicted_flip,plan_s,uniform_row,uniform_gpu_ms,vs_uniform\n";
  nlohmann::json json = nlohmann::json::array();
  for (const Row& r : rows) {
    const Config& c = r.config;
    csv << sceneLabel(c.scene) << ',' << rowShading(c) << ','
        << c.n << ',' << sizeName(c.size) << ',' << shadowName(c.shadows) << ',' << lampName(c.lamp) << ',' << r.triangles
        << ',' << r.gpu.median << ',' << r.gpu.p95 << ',' << r.gpu.p99 << ',' << r.cpu.median << ',' << r.cpu.p95 << ','
        << r.cpu.p99 << ',' << r.wall.median << ',' << r.wall.p95 << ',' << r.wall.p99 << ',' << r.wall.count << ','
        << r.error.flip << ',' << r.error.psnr << ',' << r.error.mae << ',' << r.error.offFraction << ',' << r.peakLoss << ','
        << r.predictedLoss << ',' << c.targetError << ',' << threads << ",\"" << device << "\",\"" << driver << "\",\""
        << r.choice << "\"," << densityColumn(c) << ',' << budgetColumns(r) << "\n";
    json.push_back({{"device", device}, {"driver", driver}, {"lp_num_threads", threads}, {"scene", sceneLabel(c.scene)},
                    {"shading", rowShading(c)}, {"n", c.n}, {"size", sizeName(c.size)}, {"shadows", shadowName(c.shadows)},
                    {"lamp", lampName(c.lamp)}, {"triangles", r.triangles}, {"target_error", c.targetError},
                    {"adaptive_choice", r.choice},
                    {"shadow_density", c.shadowDensity > 0 ? nlohmann::json(c.shadowDensity) : nlohmann::json(nullptr)},
                    {"gpu_ms", {{"median", r.gpu.median}, {"p95", r.gpu.p95}, {"p99", r.gpu.p99}, {"samples", r.gpuSamples}}},
                    {"cpu_ms", {{"median", r.cpu.median}, {"p95", r.cpu.p95}, {"p99", r.cpu.p99}}},
                    {"wall_ms", {{"median", r.wall.median}, {"p95", r.wall.p95}, {"p99", r.wall.p99}, {"samples", r.wallSamples}}},
                    {"frames", r.wall.count}, {"flip", r.error.flip},
                    {"psnr_db", std::isfinite(r.error.psnr) ? nlohmann::json(r.error.psnr) : nlohmann::json(nullptr)},
                    {"mae", r.error.mae}, {"off_5", r.error.offFraction},
                    {"peak_loss", r.peakLoss >= 0 ? nlohmann::json(r.peakLoss) : nlohmann::json(nullptr)},
                    {"predicted_peak_loss", r.predictedLoss >= 0 ? nlohmann::json(r.predictedLoss) : nlohmann::json(nullptr)}});
    nlohmann::json& row = json.back();
    const bool budget = c.maxFlip > 0, matched = budget && r.uniformMs > 0;
    row["max_flip"] = budget ? nlohmann::json(c.maxFlip) : nlohmann::json(nullptr);
    row["predicted_flip"] = budget ? nlohmann::json(r.predictedFlip) : nlohmann::json(nullptr);
    row["plan_s"] = budget ? nlohmann::json(r.planSeconds) : nlohmann::json(nullptr);
    row["budget_shadow_density"] = budget ? nlohmann::json(r.budgetDensity) : nlohmann::json(nullptr);
    row["uniform_row"] = matched ? nlohmann::json(r.uniformRow) : nlohmann::json(nullptr);
    row["uniform_gpu_ms"] = matched ? nlohmann::json(r.uniformMs) : nlohmann::json(nullptr);
    row["vs_uniform"] = matched ? nlohmann::json(r.gpu.median / r.uniformMs) : nlohmann::json(nullptr);
  }
  writeTextOutput((dir / "results.csv").string(), csv.str());
  writeTextOutput((dir / "results.json").string(), json.dump(2) + "\n");

}

void writeEngineCosts(const std::filesystem::path& dir, const ReportDevice& where, const EngineCosts& costs) {
  const std::string device = where.name, driver = where.driver, threads = where.threads;
  auto captureJson = [](const CaptureCost& c) {
    return nlohmann::json{{"render_only_fps", c.renderOnlyFps}, {"capture_fps_overlapped", c.captureFps},
                          {"capture_fps_inline", c.inlineFps}, {"capture_share_of_render_only", c.share}, {"at", c.at}};
  };
  writeTextOutput((dir / "engine_costs.json").string(),
                  nlohmann::json{{"device", device}, {"driver", driver}, {"lp_num_threads", threads},
                        {"cpu_share_of_frame", costs.cpuShare}, {"cpu_share_at", costs.cpuShareAt},
                        {"first_frame_ms_cold_pipeline_cache", costs.coldFirstFrameMs},
                        {"first_frame_ms_warm_pipeline_cache", costs.warmFirstFrameMs},
                        {"pipeline_creation_ms_cold", costs.coldPipelineMs}, {"pipeline_creation_ms_warm", costs.warmPipelineMs},
                        {"pipeline_cache_bytes", costs.cacheBytes}, {"capture_default_sequence", captureJson(costs.capture)},
                        {"capture_light_frame", captureJson(costs.lightCapture)},
                        {"ground_truth", {{"build_ms", costs.groundTruth.buildMs}, {"trace_ms", costs.groundTruth.traceMs},
                                          {"flip_ms", costs.groundTruth.flipMs}, {"triangles", costs.groundTruth.triangles},
                                          {"at", costs.groundTruth.at}}}}
                          .dump(2) +
                      "\n");
}

// results.md's first section.
std::string engineCostsMarkdown(const EngineCosts& costs) {
  if (!costs.measured) {
    return "## Engine costs\n\nNot measured in this shard: shard 1 measures them, and `bench --merge` reports its figures.\n\n";
  }
  auto captureLine = [](const CaptureCost& c, const char* what) {
    char text[512];
    std::snprintf(text, sizeof text,
                  "- headless capture of %s (%s): %.1f frames/s rendering only, %.1f frames/s captured with readback and "
                  "PNG encoding overlapped (%.0f%% of render-only; target 90%%), %.1f frames/s with encoding inline\n",
                  what, c.at.c_str(), c.renderOnlyFps, c.captureFps, 100 * c.share, c.inlineFps);
    return std::string(text);
  };
  char share[256] = "not measured (the sweep has no LuxoGrandpa Phong row)";
  if (costs.cpuShare >= 0) {
    std::snprintf(share, sizeof share, "%.3f%% of the frame (%s; target 2%%)", 100 * costs.cpuShare, costs.cpuShareAt.c_str());
  }
  const std::string cpuShare = share;
  char costLine[2048];
  std::snprintf(costLine, sizeof costLine,
                "## Engine costs\n\n"
                "- motorka's own CPU time per frame (preparing and recording it): %s\n"
                "%s%s"
                "- time to first frame of a new renderer: %.0f ms with a cold pipeline cache (%.0f ms of it creating "
                "pipelines), %.0f ms with a warm one (%.0f ms creating pipelines; the cache file holds %ju bytes)\n"
                "- the ground truth of one frame (%s): %.0f ms tracing and shading the exact geometry on every core, "
                "after %.0f ms tessellating it (%zu triangles) and building its hierarchy, and %.0f ms for the FLIP "
                "against it (target: the error map adds at most 600 ms)\n\n",
                cpuShare.c_str(),
                captureLine(costs.capture, "the default sequence (`motorka render --frames`)").c_str(),
                captureLine(costs.lightCapture, "a light frame").c_str(), costs.coldFirstFrameMs, costs.coldPipelineMs,
                costs.warmFirstFrameMs, costs.warmPipelineMs, costs.cacheBytes, costs.groundTruth.at.c_str(),
                costs.groundTruth.traceMs, costs.groundTruth.buildMs, costs.groundTruth.triangles, costs.groundTruth.flipMs);
  return costLine;
}

// Each budget row against the cheapest uniform row within its budget, and what it chose.
void writeBudgetMarkdown(std::ostringstream& md, const std::vector<Row>& rows) {
  bool any = false;
  for (const Row& r : rows) {
    if (r.config.maxFlip <= 0) continue;
    if (!any) md << "\n## Error budget (--max-flip)\n\nEach budget row against the cheapest uniform row of this run (Gouraud "
                    "or Phong, any N) whose FLIP is within the budget.\n\n";
    any = true;
    char line[512];
    std::snprintf(line, sizeof line, "- %s %s, FLIP <= %g: measured %.5f (predicted %.5f), %.3f ms, planned in %.2f s; ",
                  sceneLabel(r.config.scene).c_str(), sizeName(r.config.size).c_str(), r.config.maxFlip, r.error.flip, r.predictedFlip,
                  r.gpu.median, r.planSeconds);
    md << line;
    if (r.uniformMs > 0) {
      std::snprintf(line, sizeof line, "%.2fx of %s (%.3f ms)\n", r.gpu.median / r.uniformMs, r.uniformRow.c_str(), r.uniformMs);
      md << line;
    } else {
      md << "no uniform row within the budget\n";
    }
    md << "  - " << r.choice << "\n";
  }
}

void writeMarkdown(const std::filesystem::path& dir, const std::vector<Row>& rows, const ReportDevice& where,
                   const EngineCosts& costs) {
  const std::string device = where.name, driver = where.driver, threads = where.threads;
  std::ostringstream md;
  const std::string costText = engineCostsMarkdown(costs);
  md << "Device: " << device << " (" << driver << "), LP_NUM_THREADS=" << threads << ".\n\n" << costText << "## Sweep\n\n"
     << "N = 'E=0.5' is the adaptive tessellation for a target error E (chord error in pixels and, for Gouraud, "
        "highlight loss), chosen per object.\n\n"
     << "| scene | shading | N | size | shadows | lamp | triangles | GPU ms (median / p95 / p99) | CPU ms (median) | "
        "wall ms (median) | FLIP | PSNR dB | off > 5/255 | peak loss (predicted) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  char line[512];
  for (const Row& r : rows) {
    const Config& c = r.config;
    std::string loss = r.peakLoss >= 0 ? (std::to_string(r.peakLoss).substr(0, 5) + " (" + std::to_string(r.predictedLoss).substr(0, 5) + ")") : "";
    std::string n = c.maxFlip > 0       ? "FLIP<=" + densityName(c.maxFlip)
                    : c.targetError > 0 ? "E=" + std::to_string(c.targetError).substr(0, 4)
                    : c.n > 0           ? std::to_string(c.n)
                                        : "file's";
    // A scene other than LuxoGrandpa draws its lights' own shadows.
    std::string shadows = c.scene == "luxo" || c.scene == "sphere" ? shadowName(c.shadows) : "its own";
    if (c.shadowDensity > 0) shadows += " (density " + densityName(c.shadowDensity) + ")";
    std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %s | %s | %zu | %.2f / %.2f / %.2f | %.3f | %.2f | %.4f | %.1f | %.2f%% | %s |\n",
                  sceneLabel(c.scene).c_str(), rowShading(c), n.c_str(), sizeName(c.size).c_str(), shadows.c_str(), lampName(c.lamp),
                  r.triangles, r.gpu.median, r.gpu.p95, r.gpu.p99, r.cpu.median, r.wall.median, r.error.flip,
                  std::isfinite(r.error.psnr) ? r.error.psnr : 99.0, 100 * r.error.offFraction, loss.c_str());
    md << line;
  }
  writeBudgetMarkdown(md, rows);
  writeTextOutput((dir / "results.md").string(), md.str());

}

void writeParetoPlots(const std::filesystem::path& dir, const std::vector<Row>& rows, const std::string& device) {
  if (rows.empty()) return;  // a shard with no configurations
  for (const ScenePlot& p : scenePlots(rows, device)) writePng((dir / p.file).string(), bench::plotImage(p.series, p.spec));
}

}  // namespace

void writeReports(const std::filesystem::path& dir, const std::vector<Row>& rows, const ReportDevice& where,
                  const EngineCosts& costs) {
  writeRowTables(dir, rows, where);
  if (costs.measured) writeEngineCosts(dir, where, costs);
  writeMarkdown(dir, rows, where, costs);
  writeParetoPlots(dir, rows, where.name);
  writeHtmlReport(dir, rows, scenePlots(rows, where.name), {where.name, where.driver, where.threads, where.command, engineCostsMarkdown(costs)});
}

}  // namespace motorka::app
