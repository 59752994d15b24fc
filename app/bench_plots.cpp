#include "bench_plots.hpp"

#include <algorithm>
#include <array>
#include <map>

namespace motorka::app {
namespace {

// The tessellation sweep: no shadows but the lamp's cone, N fixed, the rule's density.
bool sweepRow(const Config& c) {
  return c.shadows == ShadowTechnique::None && c.lamp == LampShadow::Cone && c.targetError == 0 && c.shadowDensity == 0 && c.maxFlip == 0;
}

}  // namespace

std::vector<ScenePlot> scenePlots(const std::vector<Row>& rows, const std::string& device) {
  const std::map<ShadingMode, std::array<uint8_t, 3>> colours{{ShadingMode::Gouraud, {220, 60, 40}},
                                                               {ShadingMode::Phong, {40, 90, 220}},
                                                               {ShadingMode::Npr, {40, 160, 70}}};
  std::vector<ScenePlot> plots;
  for (size_t i = 0; i < rows.size(); ++i) {
    const Config& c = rows[i].config;
    auto plot = std::find_if(plots.begin(), plots.end(), [&](const ScenePlot& p) {
      return p.scene == sceneLabel(c.scene) && p.size.width == c.size.width && p.size.height == c.size.height;
    });
    if (plot == plots.end()) {
      ScenePlot p;
      p.scene = sceneLabel(c.scene);
      p.size = c.size;
      const bool first = c.size.width == rows.front().config.size.width && c.size.height == rows.front().config.size.height;
      p.file = "pareto_" + p.scene + (first ? "" : "_" + sizeName(c.size)) + ".png";
      for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr}) {
        p.series.push_back({modeName(mode), colours.at(mode), {}, true});
      }
      p.series.push_back({"adaptive (target error)", {150, 60, 190}, {}, false});
      p.series.push_back({"shadow rows", {235, 150, 30}, {}, false});
      p.series.push_back({"error budget (--max-flip), measured", {20, 20, 20}, {}, true});
      p.series.push_back({"error budget, predicted", {150, 150, 150}, {}, false});
      p.series.push_back({modeName(ShadingMode::Pbr), {200, 120, 20}, {}, true});
      p.series.push_back({"gouraud, phong against the pbr reference", {120, 60, 20}, {}, false});
      p.rowOf.assign(p.series.size(), {});
      const std::string title = p.scene == "luxo" ? "LuxoGrandpa" : p.scene == "sphere" ? "Highlight sphere" : p.scene;
      p.spec.title = title + ", " + sizeName(c.size) + ": error against GPU time per frame, coarsest N left";
      p.spec.xLabel = "GPU time per frame, ms (" + device + ")";
      p.spec.yLabel = "mean FLIP against the ray-cast reference";
      plots.push_back(p);
      plot = plots.end() - 1;
    }
    const size_t s = c.againstPbr        ? 8
                     : c.maxFlip > 0       ? 5
                     : c.targetError > 0 ? 3
                     : !sweepRow(c)      ? 4
                     : c.mode == ShadingMode::Gouraud ? 0
                     : c.mode == ShadingMode::Phong   ? 1
                     : c.mode == ShadingMode::Pbr     ? 7
                                                      : 2;
    const Row& r = rows[i];
    const double ms = r.gpu.median > 0 ? r.gpu.median : r.wall.median;
    plot->series[s].points.push_back({ms, r.error.flip});
    plot->rowOf[s].push_back(i);
    if (c.maxFlip > 0 && r.predictedFlip > 0) {  // beside it, what the plan predicted
      plot->series[6].points.push_back({ms, r.predictedFlip});
      plot->rowOf[6].push_back(i);
    }
  }
  return plots;
}

}  // namespace motorka::app
