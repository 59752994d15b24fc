#pragma once
// Is a configuration faster or slower in one run than in another, beyond the noise? From the
// per-frame times of both: the Mann-Whitney U test (two-sided, normal approximation with the tie
// and continuity corrections, as scipy.stats.mannwhitneyu(method="asymptotic") and Google
// Benchmark's compare.py use it) and a 95% confidence interval for the ratio of the two runs'
// times (Hodges-Lehmann: the pairwise differences of the logarithms, cut where the U test's
// normal approximation puts the interval's ends).
#include <string>
#include <vector>

namespace motorka::bench {

struct UTest {
  double u = 0;       // U of the first sample: pairs (a, b) with a > b, ties counted one half
  double p = 1;       // two-sided p-value
};

// Throws std::invalid_argument when either sample is empty.
UTest mannWhitney(const std::vector<double>& a, const std::vector<double>& b);

struct RatioInterval {
  double ratio = 1;          // median(after) / median(before)
  double low = 1, high = 1;  // the 95% interval for the ratio of after's times to before's
};

// Needs positive samples (frame times); throws std::invalid_argument otherwise.
RatioInterval ratioInterval(const std::vector<double>& before, const std::vector<double>& after);

enum class Verdict { Same, Faster, Slower };

struct Change {
  UTest test;
  RatioInterval interval;
  Verdict verdict = Verdict::Same;
};

// Faster or slower where the U test's p is below `alpha` and the interval lies wholly below or
// above 1; the same otherwise (a difference within the noise).
Change compareTimes(const std::vector<double>& before, const std::vector<double>& after, double alpha = 0.05);

const char* verdictName(Verdict v);  // "same", "faster", "slower"

}  // namespace motorka::bench
