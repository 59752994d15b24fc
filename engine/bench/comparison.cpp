#include "bench/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motorka::bench {
namespace {

constexpr double kZ975 = 1.959963984540054;  // the standard normal's 97.5% quantile

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The standard normal's upper tail.
double normalSf(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

}  // namespace

UTest mannWhitney(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("the U test needs two non-empty samples");
  const double n1 = double(a.size()), n2 = double(b.size()), n = n1 + n2;
  // Ranks of the pooled sample (ties share their mean rank), and the ties' correction term.
  std::vector<std::pair<double, int>> pooled;
  for (double x : a) pooled.push_back({x, 0});
  for (double x : b) pooled.push_back({x, 1});
  std::sort(pooled.begin(), pooled.end());
  double rankSumA = 0, ties = 0;
  for (size_t i = 0; i < pooled.size();) {
    size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double rank = 0.5 * double(i + 1 + j), t = double(j - i);
    for (size_t k = i; k < j; ++k) rankSumA += pooled[k].second == 0 ? rank : 0.0;
    ties += t * t * t - t;
    i = j;
  }
  UTest r;
  r.u = rankSumA - n1 * (n1 + 1) / 2;
  const double mu = n1 * n2 / 2;
  const double sigma = std::sqrt(n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1))));
  if (!(sigma > 0)) return r;  // every value the same: no evidence of a difference
  const double u = std::max(r.u, n1 * n2 - r.u);
  r.p = std::min(1.0, 2 * normalSf((u - mu - 0.5) / sigma));
  return r;
}

RatioInterval ratioInterval(const std::vector<double>& before, const std::vector<double>& after) {
  if (before.empty() || after.empty()) throw std::invalid_argument("the interval needs two non-empty samples");
  auto positive = [](const std::vector<double>& v) { return std::all_of(v.begin(), v.end(), [](double x) { return x > 0; }); };
  if (!positive(before) || !positive(after)) throw std::invalid_argument("frame times must be positive");
  RatioInterval r;
  r.ratio = median(after) / median(before);
  std::vector<double> d;
  d.reserve(before.size() * after.size());
  for (double y : after)
    for (double x : before) d.push_back(std::log(y) - std::log(x));
  std::sort(d.begin(), d.end());
  const double m = double(before.size()), n = double(after.size()), mn = m * n;
  // The C-th smallest and C-th largest difference bound the interval (Hollander and Wolfe,
  // section 4.3), C from the U statistic's normal approximation, at least 1.
  const double c = std::floor(mn / 2 - kZ975 * std::sqrt(mn * (m + n + 1) / 12));
  const size_t k = size_t(std::max(1.0, c));
  r.low = std::exp(d[k - 1]);
  r.high = std::exp(d[d.size() - k]);
  return r;
}

Change compareTimes(const std::vector<double>& before, const std::vector<double>& after, double alpha) {
  Change c;
  c.test = mannWhitney(before, after);
  c.interval = ratioInterval(before, after);
  if (c.test.p < alpha && c.interval.high < 1) c.verdict = Verdict::Faster;
  if (c.test.p < alpha && c.interval.low > 1) c.verdict = Verdict::Slower;
  return c;
}

const char* verdictName(Verdict v) {
  return v == Verdict::Faster ? "faster" : v == Verdict::Slower ? "slower" : "same";
}

}  // namespace motorka::bench
