// The adaptive tessellation's formulas: the smallest N that keeps the error under the target.
#include "scene/adaptive_tessellation.hpp"
#include "scene_file/luxo_scene.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace motorka {
namespace {

using std::numbers::pi;

TEST(AdaptiveTessellation, ChordErrorIsTheSmallestThatFits) {
  for (double r : {5.0, 40.0, 300.0, 2000.0}) {
    for (double e : {0.1, 0.5, 1.0}) {
      int n = chordTessellation(r, e);
      if (n > kMinAdaptiveN) {
        EXPECT_GT(r * (1 - std::cos(pi / (n - 1))), e) << r << " " << e;
      }
      if (n < kMaxAdaptiveN) {
        EXPECT_LE(r * (1 - std::cos(pi / n)), e + 1e-12) << r << " " << e;
      }
    }
  }
  EXPECT_EQ(chordTessellation(0.5, 1.0), kMinAdaptiveN);  // smaller than the target: anything will do
}

TEST(AdaptiveTessellation, HighlightNeedsGrowLikeTheSquareRootOfShininess) {
  int n16 = highlightTessellation(16, 0.1), n64 = highlightTessellation(64, 0.1), n256 = highlightTessellation(256, 0.1);
  EXPECT_LE(1 - std::pow(std::cos(pi / n64), 64), 0.1);
  EXPECT_GT(1 - std::pow(std::cos(pi / (n64 - 1)), 64), 0.1);
  EXPECT_NEAR(double(n256) / n64, 2.0, 0.3);  // four times the exponent, twice the N
  EXPECT_NEAR(double(n64) / n16, 2.0, 0.3);
}

TEST(AdaptiveTessellation, NearObjectsGetMoreThanFarOnes) {
  Scene scene = makeLuxoScene({16, 0.0});
  std::vector<AdaptiveChoice> choices = tessellateForError(scene, 640, 480, 0.5);
  ASSERT_EQ(choices.size(), 8u);
  int base = 0, joint = 0, ground = 0;
  for (const auto& c : choices) {
    if (c.object == "base") base = c.n;
    if (c.object == "joint3.sphere") joint = c.n;
    if (c.object == "ground") ground = c.n;
  }
  EXPECT_GT(base, joint) << "the 2 m base spans more pixels than a 0.26 m joint";
  EXPECT_EQ(ground, kMinAdaptiveN) << "a flat plane has no chord error under Phong";
  scene.setShading(ShadingMode::Gouraud);
  for (const auto& c : tessellateForError(scene, 640, 480, 0.5)) {
    if (c.object == "ground") {
      EXPECT_GE(c.n, highlightTessellation(20, 0.5)) << "Gouraud needs vertices for its highlights";
    }
  }
  for (const DrawItem& d : scene.collectDraws()) EXPECT_NE(d.geometry, nullptr);
}

}  // namespace
}  // namespace motorka
