// The run-against-run statistics of `bench --compare`: the U test against scipy's values, the
// ratio's interval against hand-worked cases, and the verdicts they give.
#include "bench/comparison.hpp"

#include <gtest/gtest.h>
#include <stdexcept>

namespace motorka::bench {
namespace {

const std::vector<double> kA{10.1, 10.4, 9.8, 10.0, 10.2, 10.3, 9.9, 10.6};
const std::vector<double> kB{11.0, 10.9, 11.4, 10.7, 11.2, 10.5, 11.1};

TEST(Comparison, TheUTestAgreesWithScipy) {
  // scipy.stats.mannwhitneyu(a, b, alternative="two-sided", method="asymptotic") (scipy 1.10.1).
  const UTest r = mannWhitney(kA, kB);
  EXPECT_DOUBLE_EQ(r.u, 1.0);
  EXPECT_NEAR(r.p, 0.0021637871288703063, 1e-12);
  // With ties: their mean ranks, and the tie correction of the variance.
  const UTest t = mannWhitney({1, 2, 2, 3, 3, 3, 4, 5}, {2, 3, 3, 4, 4, 5, 6, 6, 7});
  EXPECT_DOUBLE_EQ(t.u, 16.5);
  EXPECT_NEAR(t.p, 0.062484795672341206, 1e-12);
  // A sample against itself: no difference at all.
  const UTest same = mannWhitney(kA, kA);
  EXPECT_DOUBLE_EQ(same.u, 32.0);
  EXPECT_DOUBLE_EQ(same.p, 1.0);
  // Every value equal: no variance, no evidence.
  EXPECT_DOUBLE_EQ(mannWhitney({3, 3}, {3, 3, 3}).p, 1.0);
  EXPECT_THROW(mannWhitney({}, kB), std::invalid_argument);
}

TEST(Comparison, TheRatiosIntervalIsCutFromThePairwiseLogDifferences) {
  // Three against three: C = floor(9/2 - 1.96 sqrt(9 * 7 / 12)) = 0, so the interval spans every
  // pairwise ratio after / before, from 2/4 to 8/1; the medians' ratio is 4/2.
  const RatioInterval small = ratioInterval({1, 2, 4}, {2, 4, 8});
  EXPECT_DOUBLE_EQ(small.ratio, 2.0);
  EXPECT_NEAR(small.low, 0.5, 1e-12);
  EXPECT_NEAR(small.high, 8.0, 1e-12);
  // Ten against ten: C = floor(50 - 1.96 sqrt(100 * 21 / 12)) = 24: the 24th smallest and the 24th
  // largest of the 100 ratios (worked out with Python's math module).
  std::vector<double> before, after;
  for (int i = 0; i < 10; ++i) {
    before.push_back(5.0 + 0.1 * i);
    after.push_back(5.5 + 0.13 * ((i * 7) % 10));
  }
  const RatioInterval r = ratioInterval(before, after);
  EXPECT_NEAR(r.ratio, 1.11651376146789, 1e-12);
  EXPECT_NEAR(r.low, 1.0472727272727274, 1e-12);
  EXPECT_NEAR(r.high, 1.187037037037037, 1e-12);
  EXPECT_THROW(ratioInterval({1, 0}, {1, 2}), std::invalid_argument);
}

TEST(Comparison, VerdictsNeedTheTestAndTheIntervalToAgree) {
  EXPECT_EQ(compareTimes(kA, kB).verdict, Verdict::Slower);
  EXPECT_EQ(compareTimes(kB, kA).verdict, Verdict::Faster);
  EXPECT_EQ(compareTimes(kA, kA).verdict, Verdict::Same);
  // Overlapping runs of one distribution: the same.
  EXPECT_EQ(compareTimes({10.0, 10.2, 9.9, 10.1, 10.3}, {10.1, 9.8, 10.2, 10.0, 10.4}).verdict, Verdict::Same);
  EXPECT_STREQ(verdictName(Verdict::Slower), "slower");
}

}  // namespace
}  // namespace motorka::bench
