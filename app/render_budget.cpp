#include "render_budget.hpp"

#include "progress_line.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace motorka::app {

void addBudgetOptions(CLI::App* render, RenderCommandOptions& options, const std::vector<CLI::Option*>& excluded) {
  CLI::Option* budget =
      render->add_option("--max-flip", options.maxFlip,
                         "An error budget: the cheapest frame whose mean FLIP against the ray-cast reference is at most E. "
                         "Each object's shading (gouraud or phong; npr stays npr), its tessellation and the shadow density are "
                         "chosen, the frame measured and planned again until it is within E (docs/budget.md)")
          ->check(CLI::Range(1e-6, 0.999999));
  for (CLI::Option* other : excluded) budget->excludes(other);
  render->add_option("--measure-every", options.measureEvery,
                     "With --max-flip and --frames: measure every K-th frame against the reference (the others are planned "
                     "from the model the measured ones calibrate)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  render->add_option("--plan-costs", options.planCosts,
                     "With --max-flip: plan with the device's costs as its frames measure them (measured), or with fixed "
                     "typical costs (fixed: the same plan every run, as check's frame tests need)")
      ->check(CLI::IsMember({"measured", "fixed"}))
      ->capture_default_str();
}

budget::BudgetSettings budgetSettings(const RenderCommandOptions& options, double maxFlip) {
  budget::BudgetSettings settings{maxFlip};
  if (options.planCosts == "fixed") {
    // lavapipe's costs at 640x480 on 2 cores, as fitted in docs/budget.md: a Phong pixel costs about
    // what a tenth of a triangle does. With them every plan depends on the measured errors alone,
    // which lavapipe gives the same every run, and no plan stops early for the time it took.
    budget::CostModel costs;
    costs.fixed = 0.5;
    costs.perTriangle = {120e-6, 120e-6, 120e-6};
    costs.perPixel = {0.0, 12e-6, 12e-6};
    settings.costs = costs;
    settings.refineSeconds = 1e9;
  }
  return settings;
}

double frameBudget(const RenderCommandOptions& options, const Scene& scene) {
  if (options.maxFlip > 0) return options.maxFlip;
  if (scene.maxFlip && !options.tessellationGiven && !options.shadingGiven) return *scene.maxFlip;
  return 0;
}

budget::BudgetRenderer::Progress budgetProgress() {
  return [](const std::string& stage) {
    std::fprintf(stderr, "\rmotorka: error budget: %-60s", stage.c_str());
    std::fflush(stderr);
    progressLineOpened();
  };
}

std::string budgetSummary(const budget::BudgetFrame& f) {
  size_t modes[std::size(kShadingModes)] = {};
  int low = 0, high = 0;
  size_t triangles = 0;
  for (const budget::ObjectChoice& c : f.objects) {
    ++modes[size_t(c.mode)];
    triangles += c.triangles;
    if (c.n > 0) low = low ? std::min(low, c.n) : c.n, high = std::max(high, c.n);
  }
  char measured[64], text[512];
  if (f.measuredFlip >= 0) std::snprintf(measured, sizeof measured, "mean FLIP %.5f measured", f.measuredFlip);
  else std::snprintf(measured, sizeof measured, "not measured");
  std::string mix;
  for (ShadingMode m : kShadingModes)
    if (modes[size_t(m)]) mix += (mix.empty() ? "" : ", ") + std::to_string(modes[size_t(m)]) + " " + shadingModeName(m);
  std::string n = high ? (low == high ? ", N " + std::to_string(low) : ", N " + std::to_string(low) + "-" + std::to_string(high)) : "";
  std::snprintf(text, sizeof text, "--max-flip %g: %s (%.5f predicted); %s%s, %zu triangles; shadow density %g; planned in %.2f s (%d frame%s drawn, %d plan%s)",
                f.maxFlip, measured, f.predictedFlip, mix.c_str(), n.c_str(), triangles, f.shadowDensity, f.planSeconds,
                f.renders, f.renders == 1 ? "" : "s", f.plans, f.plans == 1 ? "" : "s");
  return text;
}

void printBudgetDetails(const budget::BudgetFrame& f, const budget::BudgetRenderer& planner) {
  endProgressLine();
  std::fprintf(stderr, "motorka: error budget: the device's costs: %s\n", planner.costModel().describe().c_str());
  std::fprintf(stderr, "motorka: error budget: reference cast in %.0f ms; predicted %.2f ms on the device, measured %.2f ms\n",
               1e3 * f.referenceSeconds, f.predictedMs, f.gpuMs);
  std::string lines = budget::describeChoices(f);
  size_t start = 0;
  while (start < lines.size()) {
    size_t end = lines.find('\n', start);
    std::fprintf(stderr, "motorka:   %s\n", lines.substr(start, end - start).c_str());
    start = end + 1;
  }
  if (f.measuredFlip >= 0) std::fprintf(stderr, "motorka:   (background, no object within reach): FLIP %.5f\n", f.background);
}

void checkBudgetMet(const budget::BudgetFrame& f, const std::string& which) {
  if (f.measuredFlip < 0 || f.met) return;
  char text[400];
  std::snprintf(text, sizeof text,
                "--max-flip %g: %sthe finest frame tried has a mean FLIP of %.5f against the reference (each object at its least "
                "predicted error, N up to %d): no frame within %g was found, nothing written for it",
                f.maxFlip, which.empty() ? "" : (which + ": ").c_str(), f.measuredFlip, budget::kTessellationLadder.back(), f.maxFlip);
  throw std::runtime_error(text);
}

budget::BudgetFrame renderWithinBudget(budget::BudgetRenderer& planner, Scene& scene, Size size, const render::RenderOptions& options,
                                       bool measure, int64_t frame, bool sequence, bool verbose) {
  budget::BudgetFrame planned = planner.render(scene, size.width, size.height, options, measure, budgetProgress());
  endProgressLine();
  checkBudgetMet(planned, sequence ? "frame " + std::to_string(frame) : "");
  if (verbose) printBudgetDetails(planned, planner);
  if (sequence) std::fprintf(stderr, "motorka: frame %lld: %s\n", static_cast<long long>(frame), budgetSummary(planned).c_str());
  return planned;
}

}  // namespace motorka::app
