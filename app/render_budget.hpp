#pragma once
// render --max-flip E: its options, and what the command says of each frame the budget plans
// (budget/budget_renderer.hpp does the planning).
#include "budget/budget_renderer.hpp"
#include "render_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace motorka::app {

// --max-flip and --measure-every; --max-flip excludes the options in `excluded` (--tess, --shading).
void addBudgetOptions(CLI::App* render, RenderCommandOptions& options, const std::vector<CLI::Option*>& excluded);

// The planner's settings for `maxFlip` (--plan-costs fixed: costs that do not vary from run to run).
budget::BudgetSettings budgetSettings(const RenderCommandOptions& options, double maxFlip);

// The budget a frame is held to: --max-flip, else the scene file's "budget" unless --tess or
// --shading choose for it; 0: none.
double frameBudget(const RenderCommandOptions& options, const Scene& scene);

// A progress line on stderr while a frame is planned.
budget::BudgetRenderer::Progress budgetProgress();

// "--max-flip 0.003: mean FLIP 0.00271 measured (0.00255 predicted); 9 gouraud, 5 phong, N 6-45;
// shadow density 0.5; planned in 1.4 s (9 frames drawn, 2 plans)".
std::string budgetSummary(const budget::BudgetFrame& frame);

// -v: every object's choice and errors, and the device's cost model.
void printBudgetDetails(const budget::BudgetFrame& frame, const budget::BudgetRenderer& planner);

// Throws std::runtime_error, saying how close the finest frame came, when a measured frame is over its budget.
void checkBudgetMet(const budget::BudgetFrame& frame, const std::string& which);

// One frame of `render --max-flip`: planned with a progress line, drawn, proved where `measure`
// (checkBudgetMet), -v's details, and in a sequence a line for the frame.
budget::BudgetFrame renderWithinBudget(budget::BudgetRenderer& planner, Scene& scene, Size size, const render::RenderOptions& options,
                                       bool measure, int64_t frame, bool sequence, bool verbose);

}  // namespace motorka::app
