#pragma once
// The demo's keys and mouse, and the scripted session's steps: what they change in DemoState
// (docs/demo.md lists the controls).
#include "demo_state.hpp"

#include <cstdint>
#include <optional>

struct GLFWwindow;

namespace motorka::app {

// The error budget's keys and slider: B turns it on at kDefaultBudget and off, [ and ] halve and
// double it within [kLeastBudget, kMostBudget].
constexpr double kDefaultBudget = 0.003, kLeastBudget = 0.0002, kMostBudget = 0.1;
// Sets (or, nullopt, ends) the budget, as keys and slider do: a new budget is measured at once.
void setBudget(DemoState& state, std::optional<double> maxFlip);

// Routes the window's keys, buttons, cursor and scroll wheel into `state`, which must outlive it.
void attachInput(GLFWwindow* window, DemoState& state);

// The scripted session (--script): what happens before frame `frame` is drawn (resizes, a
// minimize and restore, vsync off and on again, a shading switch).
void scriptStep(GLFWwindow* window, DemoState& state, int64_t frame);

// The budget scenario (--scenario budget, 12 frames): before frame 2 a budget of 0.01 as the
// slider sets it, before 5 ']' (0.02), before 8 '[' (0.01 again), before 9 V (the false-colour view).
void budgetScriptStep(DemoState& state, int64_t frame);
constexpr int64_t kBudgetScenarioFrames = 12;

}  // namespace motorka::app
