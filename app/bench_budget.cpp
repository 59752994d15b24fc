#include "bench_budget.hpp"

#include "budget/budget_renderer.hpp"
#include "image/error_map.hpp"
#include "image/png_queue.hpp"
#include "render/renderer.hpp"

#include <cstdio>

namespace motorka::app {
namespace {

const char* shortMode(ShadingMode m) { return shadingModeName(m); }

// "ground=phong/23:0.00115; base=gouraud/16:0.00049": each object's mode, N ("mesh": its own
// triangles) and measured share of the mean FLIP.
std::string choices(const budget::BudgetFrame& f) {
  std::string text;
  char share[32];
  for (const budget::ObjectChoice& c : f.objects) {
    std::snprintf(share, sizeof share, ":%.5f", c.measured);
    text += (text.empty() ? "" : "; ") + c.name + "=" + shortMode(c.mode) + "/" + (c.n > 0 ? std::to_string(c.n) : "mesh") + share;
  }
  return text;
}

bool sameFrame(const Config& a, const Config& b) {
  return a.scene == b.scene && a.size.width == b.size.width && a.size.height == b.size.height && a.shadows == b.shadows &&
         a.lamp == b.lamp;
}

}  // namespace

void planBudgetRow(Row& row, Scene& scene, double time, render::Renderer& renderer, const std::filesystem::path& dir,
                   PngQueue* images) {
  const Config& c = row.config;
  scene.animate(0.0, time);
  budget::BudgetRenderer planner(renderer, budget::BudgetSettings{c.maxFlip});
  budget::BudgetFrame f = planner.render(scene, c.size.width, c.size.height, {});
  row.choice = choices(f);
  row.predictedFlip = f.predictedFlip;
  row.planSeconds = f.planSeconds;
  row.budgetDensity = f.shadowDensity;
  const FlipReference truth(f.reference);
  FlipResult flip;
  row.error = bench::measureError(f.reference, truth, f.image, &flip);  // the mean is the planner's measured one
  if (images) {
    images->push((dir / referenceName(c)).string(), f.reference);
    images->push((dir / errorMapName(c)).string(), errorMap(flip, c.size.width, c.size.height));
    images->push((dir / frameName(c)).string(), std::move(f.image));
  }
}

std::vector<std::string> budgetAgainstUniform(std::vector<Row>& rows) {
  std::vector<std::string> lines;
  for (Row& b : rows) {
    if (b.config.maxFlip <= 0) continue;
    const Row* best = nullptr;
    for (const Row& u : rows) {
      const Config& c = u.config;
      const bool uniform = c.maxFlip == 0 && c.targetError == 0 && c.shadowDensity == 0 && c.mode != ShadingMode::Npr;
      if (!uniform || !sameFrame(c, b.config) || u.error.flip > b.config.maxFlip) continue;
      if (!best || u.gpu.median < best->gpu.median) best = &u;
    }
    char line[512];
    const std::string over = b.error.flip > b.config.maxFlip ? " NOT MET: no plan came within the budget (the finest frame tried)" : "";
    if (best) {
      b.uniformMs = best->gpu.median;
      b.uniformRow = std::string(modeName(best->config.mode)) + " N=" + (best->config.n > 0 ? std::to_string(best->config.n) : "file's");
      std::snprintf(line, sizeof line,
                    "budget %s %s E=%g: mean FLIP %.5f (%.5f predicted), %.3f ms against %.3f ms of %s (FLIP %.5f): %.2fx; planned in %.2f s",
                    sceneLabel(b.config.scene).c_str(), sizeName(b.config.size).c_str(), b.config.maxFlip, b.error.flip, b.predictedFlip,
                    b.gpu.median, best->gpu.median, b.uniformRow.c_str(), best->error.flip, b.gpu.median / best->gpu.median, b.planSeconds);
      lines.push_back(line + over);
      continue;
    } else {
      std::snprintf(line, sizeof line, "budget %s %s E=%g: mean FLIP %.5f (%.5f predicted), %.3f ms; no uniform row of this run is within %g",
                    sceneLabel(b.config.scene).c_str(), sizeName(b.config.size).c_str(), b.config.maxFlip, b.error.flip, b.predictedFlip,
                    b.gpu.median, b.config.maxFlip);
    }
    lines.push_back(line + over);
  }
  return lines;
}

}  // namespace motorka::app
