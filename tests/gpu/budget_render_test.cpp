// The error budget on the device: a glossy and a matte sphere side by side (the same diffuse
// colour, the same size on screen), where the matte one
// can be drawn more cheaply for the same error, and a sequence planned from the calibrated model.
#include "budget/budget_renderer.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"
#include "support/gpu_fixture.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace motorka::test {
namespace {

class BudgetRender : public GpuTest {};

Scene glossyAndMatte() {
  return scenefile::buildScene(scenefile::readSceneText(R"({
    "camera": {"eye": [0, 0.6, 4.5], "lookat": [0, 0, 0], "fov": 40},
    "lights": [{"position": [2, 3, 4, 1], "ambient": [0.1, 0.1, 0.1], "emission": [1, 1, 1]}],
    "objects": [
      {"name": "glossy", "material": {"kd": [0.4, 0.3, 0.2], "ks": [1, 1, 1], "shininess": 80},
       "transform": {"translation": [-1.1, 0, 0]}, "geometry": {"surface": "sphere"}},
      {"name": "matte", "material": {"kd": [0.4, 0.3, 0.2], "ks": [0, 0, 0], "shininess": 1},
       "transform": {"translation": [1.1, 0, 0]}, "geometry": {"surface": "sphere"}}]})",
                                                        "two.json"),
                               "");
}

budget::CostModel lavapipeCosts() {
  budget::CostModel costs;
  costs.fixed = 0.5;
  costs.perTriangle = {120e-6, 120e-6, 120e-6};
  costs.perPixel = {0.0, 12e-6, 12e-6};
  return costs;
}

const budget::ObjectChoice& choiceOf(const budget::BudgetFrame& f, const std::string& name) {
  for (const auto& c : f.objects)
    if (c.name == name) return c;
  throw std::runtime_error("no object " + name);
}

TEST_F(BudgetRender, TheMatteSphereIsDrawnMoreCheaplyAndTheFrameMeetsItsBudget) {
  // At 640x480 a pixel's Phong shading costs the device about what 0.1 of a triangle does (lavapipe:
  // 10-13 ns against 90-140 ns): big enough for the matte sphere's mode to matter.
  Scene scene = glossyAndMatte();
  scene.camera.aspect = 640.0f / 480.0f;
  const double E = 0.006;
  budget::BudgetSettings settings{E};
  settings.costs = lavapipeCosts();  // the device's own vary from run to run; its errors do not
  budget::BudgetRenderer planner(renderer(), settings);
  std::vector<std::string> stages;
  budget::BudgetFrame f = planner.render(scene, 640, 480, {}, true, [&](const std::string& s) { stages.push_back(s); });
  ASSERT_GE(f.measuredFlip, 0.0);
  EXPECT_LE(f.measuredFlip, E);
  EXPECT_TRUE(f.met);
  EXPECT_EQ(f.image.width, 640u);
  // The frame's measured error is its objects' shares and the background's.
  double shares = f.background;
  for (const auto& c : f.objects) shares += c.measured;
  EXPECT_NEAR(shares, f.measuredFlip, 1e-9);
  const budget::ObjectChoice& glossy = choiceOf(f, "glossy");
  const budget::ObjectChoice& matte = choiceOf(f, "matte");
  // No highlight to lose: the matte sphere takes the cheaper mode or fewer triangles.
  EXPECT_TRUE((matte.mode == ShadingMode::Gouraud && glossy.mode == ShadingMode::Phong) || matte.triangles < glossy.triangles)
      << budget::describeChoices(f);
  EXPECT_LT(matte.predictedMs, glossy.predictedMs) << budget::describeChoices(f);
  EXPECT_GT(matte.pixels, 50000u);
  // Calibration, then at least one plan, each said on the progress callback.
  ASSERT_GE(stages.size(), 6u);
  EXPECT_EQ(stages.front(), "casting the reference");
  // The scene keeps the plan: what the frame drew, the scene now draws.
  for (const DrawItem& d : scene.collectDraws()) EXPECT_EQ(d.shading, choiceOf(f, d.name).mode);
}

TEST_F(BudgetRender, ATighterBudgetCostsMoreAndStillMeetsIt) {
  Scene scene = glossyAndMatte();
  scene.camera.aspect = 320.0f / 240.0f;
  budget::BudgetRenderer planner(renderer(), budget::BudgetSettings{0.01});
  budget::BudgetFrame loose = planner.render(scene, 320, 240, {});
  planner.setMaxFlip(0.002);
  budget::BudgetFrame tight = planner.render(scene, 320, 240, {});
  EXPECT_LE(loose.measuredFlip, 0.01);
  EXPECT_LE(tight.measuredFlip, 0.002);
  EXPECT_GT(tight.predictedMs, loose.predictedMs);
  size_t looseTriangles = 0, tightTriangles = 0;
  for (const auto& c : loose.objects) looseTriangles += c.triangles;
  for (const auto& c : tight.objects) tightTriangles += c.triangles;
  EXPECT_GE(tightTriangles, looseTriangles);
}

TEST_F(BudgetRender, UnmeasuredFramesArePlannedFromTheModelAndAnImpossibleBudgetIsSaid) {
  Scene scene = glossyAndMatte();
  scene.camera.aspect = 320.0f / 240.0f;
  budget::BudgetRenderer planner(renderer(), budget::BudgetSettings{0.004});
  budget::BudgetFrame first = planner.render(scene, 320, 240, {}, false);
  EXPECT_GE(first.measuredFlip, 0.0) << "the first frame is measured: the model needs it";
  EXPECT_TRUE(planner.calibrated());
  scene.find("matte")->transform.translation.x = 1.3;
  budget::BudgetFrame next = planner.render(scene, 320, 240, {}, false);
  EXPECT_LT(next.measuredFlip, 0.0);
  EXPECT_EQ(next.renders, 1);
  EXPECT_GT(next.predictedFlip, 0.0);
  EXPECT_LE(next.predictedFlip, 0.004);
  planner.setMaxFlip(1e-6);  // below what any frame reaches
  budget::BudgetFrame impossible = planner.render(scene, 320, 240, {});
  EXPECT_FALSE(impossible.met);
  EXPECT_GT(impossible.finestFlip, 1e-6);
  EXPECT_THROW(planner.setMaxFlip(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace motorka::test
