#pragma once
// The benchmark's budget rows (bench --budgets): each scene planned for a mean FLIP by the error
// budget (budget/budget_renderer.hpp) at the error frame's time, and then timed as the plan drew
// it; compared with the cheapest uniform row of the same run within the same budget.
#include "bench_sweep.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace motorka {
class PngQueue;
namespace render {
class Renderer;
}
}  // namespace motorka

namespace motorka::app {

// Plans `scene` (posed at `time`) for the row's budget, leaves the plan in it and fills the row's
// error, choices, prediction and planning time; with `images`, queues its frame, error map and reference.
void planBudgetRow(Row& row, Scene& scene, double time, render::Renderer& renderer, const std::filesystem::path& dir,
                   PngQueue* images);

// For each budget row, the cheapest uniform row (Gouraud or Phong, any N, the same scene, size and
// shadows, the rule's density) whose FLIP is within its budget: fills uniformMs and uniformRow,
// and returns a line per budget row for the command to print.
std::vector<std::string> budgetAgainstUniform(std::vector<Row>& rows);

}  // namespace motorka::app
