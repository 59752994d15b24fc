#pragma once
// The error budget's allocation: each object has a few ways to be drawn (a shading mode and a
// tessellation), each with a cost and an error; pick one per object so that the errors add up to
// no more than the budget at the least total cost (the multiple-choice knapsack).
//
// Lagrangian relaxation: for a price lambda of error, each object alone takes the option that
// minimizes cost + lambda * error; the total error falls as lambda rises, so bisection on lambda
// finds the cheapest price that fits. Such a choice is exactly optimal for the error it spends
// (no assignment with that much error or less costs less), and objects stay independent, so it
// costs O(objects x options x log(1/precision)) however many objects there are; brute force and
// dynamic programming do not scale to scenes of thousands. What the relaxation leaves unspent
// (its optimum lies on the lower convex hull of each object's options) a greedy pass takes back:
// the cheaper options, largest saving per unit of error first, while the budget holds.
#include <cstddef>
#include <vector>

namespace motorka::budget {

struct Option {
  double cost = 0;   // any unit (milliseconds of the device, predicted)
  double error = 0;  // in the budget's unit (the frame's mean FLIP)
};

struct Allocation {
  std::vector<size_t> chosen;  // per object, an index into its options
  double cost = 0, error = 0;
  bool feasible = false;  // false: even each object's least error exceeds the budget (chosen is that)
};

// `options[i]`: object i's options (at least one each). The result spends at most `budget`.
Allocation allocate(const std::vector<std::vector<Option>>& options, double budget);

// From `start` (an index per object), only cheaper options, the largest saving per unit of added
// error first, while the total error stays within `budget`: a plan near one that was measured.
// A start already over the budget is returned as it is.
Allocation cheapen(const std::vector<std::vector<Option>>& options, std::vector<size_t> start, double budget);

// The Lagrangian choice alone at price `lambda` (ties to the cheaper option); for tests.
Allocation atPrice(const std::vector<std::vector<Option>>& options, double lambda);

}  // namespace motorka::budget
