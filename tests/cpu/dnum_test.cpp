// Every Dnum rule against central finite differences.
#include "geometry/dnum.hpp"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <random>
#include <string>

namespace motorka {
namespace {

using F = std::function<Dnum2(Dnum2, Dnum2)>;

// Checks d f / du and d f / dv at (u, v) against (f(x + h) - f(x - h)) / 2h.
void expectDerivatives(const std::string& name, const F& f, double u, double v) {
  Dnum2 r = f(Dnum2(u, {1, 0}), Dnum2(v, {0, 1}));
  const double h = 1e-6;
  double du = (f(Dnum2(u + h), Dnum2(v)).f - f(Dnum2(u - h), Dnum2(v)).f) / (2 * h);
  double dv = (f(Dnum2(u), Dnum2(v + h)).f - f(Dnum2(u), Dnum2(v - h)).f) / (2 * h);
  double scale = 1.0 + std::abs(du) + std::abs(dv);
  EXPECT_NEAR(r.d.x, du, 1e-6 * scale) << name << " d/du at " << u << "," << v;
  EXPECT_NEAR(r.d.y, dv, 1e-6 * scale) << name << " d/dv at " << u << "," << v;
}

TEST(Dnum, EveryRuleMatchesFiniteDifferences) {
  const std::vector<std::pair<std::string, F>> rules = {
      {"+", [](Dnum2 u, Dnum2 v) { return u + v * v; }},
      {"-", [](Dnum2 u, Dnum2 v) { return u * u - v; }},
      {"unary -", [](Dnum2 u, Dnum2 v) { return -(u * v); }},
      {"*", [](Dnum2 u, Dnum2 v) { return u * v * u; }},
      {"/", [](Dnum2 u, Dnum2 v) { return (u + Dnum2(2)) / (v * v + Dnum2(1)); }},
      {"Sin", [](Dnum2 u, Dnum2 v) { return Sin(u * v); }},
      {"Cos", [](Dnum2 u, Dnum2 v) { return Cos(u + v); }},
      {"Tan", [](Dnum2 u, Dnum2 v) { return Tan(u * Dnum2(0.5) + v * Dnum2(0.2)); }},
      {"Exp", [](Dnum2 u, Dnum2 v) { return Exp(u - v); }},
      {"Log", [](Dnum2 u, Dnum2 v) { return Log(u * u + v + Dnum2(3)); }},
      {"Pow", [](Dnum2 u, Dnum2 v) { return Pow(u * u + v * v + Dnum2(0.5), 2.5); }},
      {"Sqrt", [](Dnum2 u, Dnum2 v) { return Sqrt(u * u + v * v + Dnum2(0.1)); }},
      {"Sinh", [](Dnum2 u, Dnum2 v) { return Sinh(u * v); }},
      {"Cosh", [](Dnum2 u, Dnum2 v) { return Cosh(u - v); }},
      {"Tanh", [](Dnum2 u, Dnum2 v) { return Tanh(u * Dnum2(2) + v); }},
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (const auto& [name, f] : rules) {
    for (int i = 0; i < 25; ++i) expectDerivatives(name, f, coord(rng), coord(rng));
  }
}

TEST(Dnum, ValuesAreThePlainFunctions) {
  Dnum2 x(0.7, {1, 0});
  EXPECT_DOUBLE_EQ(Sin(x).f, std::sin(0.7));
  EXPECT_DOUBLE_EQ(Pow(x, 3.0).f, std::pow(0.7, 3.0));
  EXPECT_DOUBLE_EQ((x / Dnum2(2)).f, 0.35);
  EXPECT_DOUBLE_EQ(Sqrt(x).d.x, 0.5 / std::sqrt(0.7));
}

}  // namespace
}  // namespace motorka
