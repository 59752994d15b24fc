// The error budget's parts that need no device: the allocation against brute force, the FLIP
// attribution's sums, the error and cost models' fits, and the scene file's "budget".
#include "budget/allocation.hpp"
#include "budget/cost_model.hpp"
#include "budget/error_model.hpp"
#include "budget/flip_attribution.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"
#include "scene_file/scene_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

namespace motorka::budget {
namespace {

using Problem = std::vector<std::vector<Option>>;

// The cheapest assignment with total error <= budget, by trying them all (infinity: none).
double bruteForce(const Problem& p, double budget) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<size_t> at(p.size(), 0);
  for (;;) {
    double cost = 0, error = 0;
    for (size_t i = 0; i < p.size(); ++i) cost += p[i][at[i]].cost, error += p[i][at[i]].error;
    if (error <= budget) best = std::min(best, cost);
    size_t i = 0;
    while (i < p.size() && ++at[i] == p[i].size()) at[i++] = 0;
    if (i == p.size()) return best;
  }
}

Problem randomProblem(std::mt19937& rng) {
  std::uniform_int_distribution<int> objects(1, 6), options(1, 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Problem p(size_t(objects(rng)));
  for (auto& list : p) {
    list.resize(size_t(options(rng)));
    for (Option& o : list) o = {unit(rng) * 10, unit(rng) * 0.01};
  }
  return p;
}

TEST(BudgetAllocation, MeetsTheBudgetAndMatchesBruteForceOnSmallProblems) {
  std::mt19937 rng(20261224);
  int exact = 0, trials = 2000;
  for (int t = 0; t < trials; ++t) {
    Problem p = randomProblem(rng);
    double least = 0, most = 0;
    for (const auto& list : p) {
      least += std::min_element(list.begin(), list.end(), [](auto& a, auto& b) { return a.error < b.error; })->error;
      most += std::max_element(list.begin(), list.end(), [](auto& a, auto& b) { return a.error < b.error; })->error;
    }
    const double budget = least + std::uniform_real_distribution<double>(-0.1, 1.0)(rng) * (most - least);
    const double optimum = bruteForce(p, budget);
    Allocation a = allocate(p, budget);
    SCOPED_TRACE("trial " + std::to_string(t));
    ASSERT_EQ(a.feasible, optimum < std::numeric_limits<double>::infinity());
    if (!a.feasible) continue;
    EXPECT_LE(a.error, budget + 1e-15);
    EXPECT_GE(a.cost, optimum - 1e-9);
    // The relaxation's known bound: within one object's span of costs of the optimum.
    double span = 0;
    for (const auto& list : p) {
      auto [lo, hi] = std::minmax_element(list.begin(), list.end(), [](auto& x, auto& y) { return x.cost < y.cost; });
      span = std::max(span, hi->cost - lo->cost);
    }
    EXPECT_LE(a.cost, optimum + span + 1e-9);
    exact += std::abs(a.cost - optimum) < 1e-9;
  }
  // Measured on this seed: 1764 of 2000 are the optimum itself (the rest within the bound above).
  EXPECT_GE(exact, trials * 85 / 100);
}

TEST(BudgetAllocation, EachPricesChoiceIsOptimalForTheErrorItSpends) {
  std::mt19937 rng(7);
  for (int t = 0; t < 500; ++t) {
    Problem p = randomProblem(rng);
    const double lambda = std::pow(10.0, std::uniform_real_distribution<double>(0, 5)(rng));
    Allocation a = atPrice(p, lambda);
    EXPECT_NEAR(a.cost, bruteForce(p, a.error + 1e-15), 1e-9) << "trial " << t;
  }
}

TEST(BudgetAllocation, ABudgetBelowEveryObjectsLeastErrorIsNotFeasible) {
  Problem p{{{1, 0.5}, {3, 0.2}}, {{2, 0.4}, {5, 0.1}}};
  Allocation a = allocate(p, 0.25);
  EXPECT_FALSE(a.feasible);
  EXPECT_EQ(a.chosen, (std::vector<size_t>{1, 1}));  // the least error there is
  EXPECT_DOUBLE_EQ(a.error, 0.3);
  Allocation b = allocate(p, 0.61);  // 0.2 + 0.4 or 0.5 + 0.1: the first is cheaper (5 against 6)
  EXPECT_TRUE(b.feasible);
  EXPECT_EQ(b.chosen, (std::vector<size_t>{1, 0}));
  EXPECT_DOUBLE_EQ(b.cost, 5.0);
}

TEST(BudgetAttribution, ObjectsSharesAddUpToTheFramesMean) {
  const uint32_t w = 64, h = 48;
  std::mt19937 rng(3);
  std::vector<int> item(w * h, -1);
  std::vector<float> flip(w * h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      if (x >= 5 && x < 20 && y >= 5 && y < 20) item[y * w + x] = 0;
      if (x >= 30 && x < 60 && y >= 10 && y < 40) item[y * w + x] = 2;  // draw 1 is out of view
      flip[y * w + x] = std::uniform_real_distribution<float>(0, 1)(rng);
    }
  const std::vector<int> none;
  Attribution a = attributeFlip(flip, {item, none, w, h}, 3);
  const double mean = std::accumulate(flip.begin(), flip.end(), 0.0) / double(flip.size());
  EXPECT_NEAR(a.total(), mean, 1e-12);
  EXPECT_EQ(a.pixels, (std::vector<size_t>{15 * 15, 0, 30 * 30}));
  EXPECT_EQ(a.error[1], 0.0);
  EXPECT_GT(a.background, 0.0);  // the corners lie farther than the reach from both
  // The owners: an object's pixels are its own; a background pixel within reach goes to the nearest.
  std::vector<int> owner = attributionOwners({item, none, w, h});
  EXPECT_EQ(owner[10 * w + 10], 0);
  EXPECT_EQ(owner[10 * w + 24], 0);  // 5 steps from draw 0, 6 from draw 2
  EXPECT_EQ(owner[10 * w + 26], 2);  // 7 from draw 0, 4 from draw 2
  EXPECT_EQ(owner[47 * w + 0], -1);  // 28 steps from the nearest
  double byOwner = 0;
  for (size_t p = 0; p < owner.size(); ++p)
    if (owner[p] == 0) byOwner += flip[p];
  EXPECT_NEAR(a.error[0], byOwner / double(w * h), 1e-12);
}

TEST(BudgetAttribution, AShadowsErrorIsItsCastersOnTheReceiverNearIt) {
  // A ground (draw 0) over the whole frame, a caster (draw 1) at x 2..5, its shadow at x 20..29.
  const uint32_t w = 40, h = 10;
  std::vector<int> item(w * h, 0), shadowedBy(w * h, -1);
  std::vector<float> flip(w * h, 0.0f);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 2; x < 6; ++x) item[y * w + x] = 1;
    for (uint32_t x = 20; x < 30; ++x) shadowedBy[y * w + x] = 1;
    for (uint32_t x = 16; x < 36; ++x) flip[y * w + x] = 0.5f;  // a moved edge errs on both sides
  }
  std::vector<int> owner = attributionOwners({item, shadowedBy, w, h});
  EXPECT_EQ(owner[5 * w + 25], 1);  // in the shadow
  EXPECT_EQ(owner[5 * w + 17], 1);  // 3 lit pixels from it, on the same receiver
  EXPECT_EQ(owner[5 * w + 33], 1);  // 4 from it
  EXPECT_EQ(owner[5 * w + 34], 0);  // 5: the ground's own
  EXPECT_EQ(owner[5 * w + 10], 0);
  Attribution a = attributeFlip(flip, {item, shadowedBy, w, h}, 2);
  EXPECT_NEAR(a.error[1], 0.5 * (18 * h) / double(w * h), 1e-12);  // x 16..33 of the 20 pixels in error
  EXPECT_NEAR(a.total(), 0.5 * 20 * h / double(w * h), 1e-12);
  EXPECT_EQ(a.pixels[1], 4u * h);  // what it covers is still what the reference sees
  // A shadow on the caster itself (self-shadowing) stays its own.
  std::vector<int> self(w * h, -1);
  for (uint32_t y = 0; y < h; ++y) self[y * w + 3] = 1;
  EXPECT_EQ(attributionOwners({item, self, w, h})[5 * w + 3], 1);
  EXPECT_EQ(attributionOwners({item, self, w, h})[5 * w + 8], 0);
}

TEST(BudgetAttribution, SizesThatDisagreeAreRefused) {
  const std::vector<int> none, twelve(12, -1), five(12, 5);
  EXPECT_THROW(attributeFlip(std::vector<float>(10), {twelve, none, 4, 3}, 1), std::invalid_argument);
  EXPECT_THROW(attributeFlip(std::vector<float>(12), {five, none, 4, 3}, 1), std::invalid_argument);
  EXPECT_THROW(attributeFlip(std::vector<float>(12), {twelve, five, 4, 3}, 1), std::invalid_argument);
}

TEST(BudgetErrorModel, FitsFloorAndSlopeAndScalesWithArea) {
  ObjectErrorModel model(60.0);
  const double floor = 2e-8, k = 3e-7, extraFloor = 1e-8, extraK = 5e-7;  // per pixel^2 of area
  auto phong = [&](int n) { return floor + k * errorShape(ShadingMode::Phong, n, 60.0); };
  for (int n : {8, 64}) {
    model.add({ShadingMode::Phong, n, 400.0 * phong(n), 400.0});
    // Gouraud: Phong's geometry and what per-vertex shading loses besides.
    model.add({ShadingMode::Gouraud, n, 400.0 * (phong(n) + extraFloor + extraK * errorShape(ShadingMode::Gouraud, n, 60.0)), 400.0});
  }
  auto fit = model.fit(ShadingMode::Phong);
  EXPECT_NEAR(fit[0], floor, 1e-15);
  EXPECT_NEAR(fit[1], k, 1e-13);
  fit = model.fit(ShadingMode::Gouraud);
  EXPECT_NEAR(fit[0], extraFloor, 1e-15);
  EXPECT_NEAR(fit[1], extraK, 1e-13);
  // At N = 23 and four times the area.
  EXPECT_NEAR(model.predict(ShadingMode::Phong, 23, 1600.0), 1600.0 * phong(23), 1e-12);
  EXPECT_NEAR(model.predict(ShadingMode::Gouraud, 23, 1600.0),
              1600.0 * (phong(23) + extraFloor + extraK * errorShape(ShadingMode::Gouraud, 23, 60.0)), 1e-12);
  // Gouraud's shape is its highlight loss (1 - cos^s(pi/N))^0.85; Phong's the chord's (1 - cos(pi/N))^0.7.
  EXPECT_NEAR(errorShape(ShadingMode::Gouraud, 16, 60.0), std::pow(1 - std::pow(std::cos(M_PI / 16), 60.0), 0.85), 1e-15);
  EXPECT_NEAR(errorShape(ShadingMode::Phong, 16, 60.0), std::pow(1 - std::cos(M_PI / 16), 0.7), 1e-15);
  EXPECT_EQ(errorShape(ShadingMode::Phong, 0, 60.0), 0.0);  // a mesh
}

TEST(BudgetErrorModel, AMeshDrawnCloserPerVertexIsPredictedSo) {
  ObjectErrorModel model;
  model.add({ShadingMode::Phong, 0, 3e-4, 1.0});
  model.add({ShadingMode::Gouraud, 0, 2e-4, 1.0});
  EXPECT_NEAR(model.predict(ShadingMode::Gouraud, 0, 1.0), 2e-4, 1e-15);
  EXPECT_NEAR(model.predict(ShadingMode::Phong, 0, 1.0), 3e-4, 1e-15);
}

TEST(BudgetErrorModel, ErrorThatRisesWithNIsTakenAsItsMeanAndNeverBelowZero) {
  ObjectErrorModel model;
  model.add({ShadingMode::Phong, 8, 1e-4, 1.0});
  model.add({ShadingMode::Phong, 64, 3e-4, 1.0});  // noise: more error at the finer N
  auto fit = model.fit(ShadingMode::Phong);
  EXPECT_DOUBLE_EQ(fit[1], 0.0);
  EXPECT_DOUBLE_EQ(fit[0], (0.5 * 1e-4 + 3e-4) / 1.5);  // the newer point weighs twice the older
  EXPECT_FALSE(model.knows(ShadingMode::Gouraud));
  ObjectErrorModel steep;
  steep.add({ShadingMode::Phong, 4, 1e-2, 1.0});
  steep.add({ShadingMode::Phong, 512, 0.0, 1.0});  // a line through 0 at a shape above 0: floor held at 0
  EXPECT_GE(steep.fit(ShadingMode::Phong)[0], 0.0);
  EXPECT_GE(steep.predict(ShadingMode::Phong, 362, 1.0), 0.0);
}

TEST(BudgetErrorModel, KeepsTheNewestPointsOfEachMode) {
  ObjectErrorModel model;
  for (int i = 0; i < 20; ++i) model.add({ShadingMode::Phong, 16, i < 12 ? 1.0 : 2.0, 1.0}, 8);
  EXPECT_DOUBLE_EQ(model.predict(ShadingMode::Phong, 16, 1.0), 2.0);  // the 8 newest all say 2
}

TEST(BudgetCostModel, RecoversTheCostsItWasMadeFrom) {
  // ms = 1.5 + 80 ns a Gouraud triangle + 120 ns a Phong one + 12 ns more a Phong pixel.
  std::vector<CostSample> samples;
  for (double t : {1e4, 2e5})
    for (int phong : {0, 1}) {
      CostSample s;
      s.triangles[phong] = t;
      s.pixels[phong] = 3e5;
      s.milliseconds = 1.5 + (phong ? 120e-6 : 80e-6) * t + (phong ? 12e-6 * 3e5 : 0.0);
      samples.push_back(s);
    }
  CostModel m = fitCostModel(samples);
  EXPECT_NEAR(m.fixed, 1.5, 1e-6);
  EXPECT_NEAR(m.perTriangle[0], 80e-6, 1e-10);
  EXPECT_NEAR(m.perTriangle[1], 120e-6, 1e-10);
  EXPECT_NEAR(m.perPixel[1], 12e-6, 1e-10);
  EXPECT_NEAR(m.cost(ShadingMode::Phong, 1000, 100), 120e-6 * 1000 + 12e-6 * 100, 1e-9);
  EXPECT_NE(m.describe().find("phong 120.0 ns a triangle"), std::string::npos) << m.describe();
}

TEST(BudgetCostModel, NoiseNeverMakesTrianglesFree) {
  std::vector<CostSample> samples(2);
  samples[0].triangles[0] = 1000, samples[0].milliseconds = 5.0;
  samples[1].triangles[0] = 9000, samples[1].milliseconds = 4.0;  // more triangles, less time: noise
  CostModel m = fitCostModel(samples);
  EXPECT_GT(m.perTriangle[0], 0.0);
}

TEST(BudgetSceneFile, MaxFlipIsReadWrittenAndBuilt) {
  const std::string text = R"({"budget": {"maxFlip": 0.002}, "objects": [{"name": "s", "geometry": {"surface": "sphere", "n": 12}},
                              {"name": "t", "shading": "gouraud", "geometry": {"surface": "torus"}}]})";
  scenefile::SceneDescription d = scenefile::readSceneText(text, "b.json");
  ASSERT_TRUE(d.maxFlip.has_value());
  EXPECT_DOUBLE_EQ(*d.maxFlip, 0.002);
  EXPECT_EQ(scenefile::readSceneText(scenefile::writeSceneText(d), "again.json"), d);
  Scene scene = scenefile::buildScene(d, "");
  ASSERT_TRUE(scene.maxFlip.has_value());
  EXPECT_DOUBLE_EQ(*scene.maxFlip, 0.002);
  // The file's own choices are the budget's to keep: s's n, t's shading.
  EXPECT_TRUE(scene.find("s")->keepsTessellation);
  EXPECT_FALSE(scene.find("s")->keepsShading);
  EXPECT_FALSE(scene.find("t")->keepsTessellation);
  EXPECT_TRUE(scene.find("t")->keepsShading);
  EXPECT_FALSE(scenefile::buildScene(scenefile::readSceneText(R"({"objects": []})", "c.json"), "").maxFlip.has_value());
}

}  // namespace
}  // namespace motorka::budget
