#include "budget/allocation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace motorka::budget {
namespace {

// Is a better than b at price lambda? Ties go to the cheaper option, then to the smaller error.
bool better(const Option& a, const Option& b, double lambda) {
  const double va = a.cost + lambda * a.error, vb = b.cost + lambda * b.error;
  if (va != vb) return va < vb;
  if (a.cost != b.cost) return a.cost < b.cost;
  return a.error < b.error;
}

void total(const std::vector<std::vector<Option>>& options, Allocation& a) {
  a.cost = a.error = 0;
  for (size_t i = 0; i < options.size(); ++i) {
    a.cost += options[i][a.chosen[i]].cost;
    a.error += options[i][a.chosen[i]].error;
  }
}

// Each object's least error, ties to the cheaper option: the best any price can do.
Allocation leastError(const std::vector<std::vector<Option>>& options) {
  Allocation a;
  for (const auto& list : options) {
    size_t best = 0;
    for (size_t j = 1; j < list.size(); ++j) {
      if (list[j].error < list[best].error || (list[j].error == list[best].error && list[j].cost < list[best].cost)) best = j;
    }
    a.chosen.push_back(best);
  }
  total(options, a);
  return a;
}

// Takes back what the Lagrangian choice leaves unspent: moves to cheaper options, the largest
// saving per unit of added error first, while the total error stays within the budget.
void spendSlack(const std::vector<std::vector<Option>>& options, double budget, Allocation& a) {
  for (;;) {
    size_t bestObject = 0, bestOption = 0;
    double bestRate = -1;
    for (size_t i = 0; i < options.size(); ++i) {
      const Option& now = options[i][a.chosen[i]];
      for (size_t j = 0; j < options[i].size(); ++j) {
        const Option& o = options[i][j];
        const double saving = now.cost - o.cost, added = o.error - now.error;
        if (!(saving > 0) || a.error + added > budget) continue;
        const double rate = added > 0 ? saving / added : std::numeric_limits<double>::infinity();
        if (rate > bestRate) bestRate = rate, bestObject = i, bestOption = j;
      }
    }
    if (bestRate < 0) return;
    a.chosen[bestObject] = bestOption;
    total(options, a);
  }
}

}  // namespace

Allocation atPrice(const std::vector<std::vector<Option>>& options, double lambda) {
  Allocation a;
  for (const auto& list : options) {
    if (list.empty()) throw std::invalid_argument("every object needs at least one option");
    size_t best = 0;
    for (size_t j = 1; j < list.size(); ++j)
      if (better(list[j], list[best], lambda)) best = j;
    a.chosen.push_back(best);
  }
  total(options, a);
  return a;
}

Allocation cheapen(const std::vector<std::vector<Option>>& options, std::vector<size_t> start, double budget) {
  if (start.size() != options.size()) throw std::invalid_argument("a start needs one choice per object");
  Allocation a;
  a.chosen = std::move(start);
  for (size_t i = 0; i < options.size(); ++i)
    if (a.chosen[i] >= options[i].size()) throw std::invalid_argument("a start's choice past its object's options");
  total(options, a);
  a.feasible = a.error <= budget;
  if (a.feasible) spendSlack(options, budget, a);
  return a;
}

Allocation allocate(const std::vector<std::vector<Option>>& options, double budget) {
  Allocation floor = leastError(options);
  if (floor.error > budget) return floor;  // not feasible: the least error there is
  Allocation result = atPrice(options, 0.0);
  if (result.error > budget) {
    // The smallest price whose choice fits: double until it fits, then bisect (geometrically: prices
    // span the ratio of cost to error units, many orders of magnitude).
    double low = 0, high = 1e-12;
    Allocation fit = atPrice(options, high);
    for (int k = 0; fit.error > budget && k < 2000; ++k) low = high, high *= 2, fit = atPrice(options, high);
    if (fit.error > budget) fit = floor;  // prices past double's range: the least error fits
    for (int k = 0; k < 200 && high > low * (1 + 1e-12); ++k) {
      const double middle = low > 0 ? std::sqrt(low * high) : high / 2;
      Allocation trial = atPrice(options, middle);
      if (trial.error <= budget) high = middle, fit = std::move(trial);
      else low = middle;
    }
    result = std::move(fit);
  }
  spendSlack(options, budget, result);
  result.feasible = true;
  return result;
}

}  // namespace motorka::budget
