#include "budget/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace motorka::budget {

double CostModel::cost(ShadingMode mode, double triangles, double pixels) const {
  const size_t m = costIndex(mode);
  return perTriangle[m] * triangles + perPixel[m] * pixels;
}

std::string CostModel::describe() const {
  static const char* names[3] = {"gouraud", "phong", "npr"};
  std::string text;
  char part[96];
  for (size_t m = 0; m < 3; ++m) {
    std::snprintf(part, sizeof part, "%s%s %.1f ns a triangle", text.empty() ? "" : ", ", names[m], 1e6 * perTriangle[m]);
    text += part;
  }
  for (size_t m = 1; m < 3; ++m) {
    std::snprintf(part, sizeof part, ", %s %+.2f ns a pixel", names[m], 1e6 * perPixel[m]);
    text += part;
  }
  std::snprintf(part, sizeof part, " (Gouraud's pixels taken as 0), %.2f ms a frame besides", fixed);
  return text + part;
}

namespace {

// Solves (A^T A + ridge) x = A^T b for the columns in use, each scaled to unit length first.
std::vector<double> leastSquares(const std::vector<std::vector<double>>& rows, const std::vector<double>& b) {
  const size_t n = rows.empty() ? 0 : rows.front().size();
  std::vector<double> scale(n, 0.0);
  for (const auto& r : rows)
    for (size_t j = 0; j < n; ++j) scale[j] += r[j] * r[j];
  for (double& s : scale) s = s > 0 ? std::sqrt(s) : 0;
  std::vector<std::vector<double>> m(n, std::vector<double>(n + 1, 0.0));
  for (size_t k = 0; k < rows.size(); ++k)
    for (size_t i = 0; i < n; ++i) {
      if (scale[i] == 0) continue;
      const double ai = rows[k][i] / scale[i];
      for (size_t j = 0; j < n; ++j)
        if (scale[j] > 0) m[i][j] += ai * rows[k][j] / scale[j];
      m[i][n] += ai * b[k];
    }
  for (size_t i = 0; i < n; ++i) m[i][i] += scale[i] > 0 ? 1e-9 : 1.0;  // unused columns solve to 0
  for (size_t c = 0; c < n; ++c) {  // Gaussian elimination with partial pivoting
    size_t pivot = c;
    for (size_t r = c + 1; r < n; ++r)
      if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
    std::swap(m[c], m[pivot]);
    for (size_t r = 0; r < n; ++r) {
      if (r == c || m[c][c] == 0) continue;
      const double f = m[r][c] / m[c][c];
      for (size_t j = c; j <= n; ++j) m[r][j] -= f * m[c][j];
    }
  }
  std::vector<double> x(n, 0.0);
  for (size_t i = 0; i < n; ++i)
    if (scale[i] > 0 && m[i][i] != 0) x[i] = m[i][n] / m[i][i] / scale[i];
  return x;
}

}  // namespace

CostModel fitCostModel(const std::vector<CostSample>& samples) {
  // Columns: fixed, triangles per mode, pixels of Phong and NPR. A column that never changes
  // across the samples cannot be told from the fixed cost and is left out.
  std::vector<std::vector<double>> rows;
  std::vector<double> b;
  for (const CostSample& s : samples) {
    rows.push_back({1.0, s.triangles[0], s.triangles[1], s.triangles[2], s.pixels[1], s.pixels[2]});
    b.push_back(s.milliseconds);
  }
  CostModel model;
  if (rows.empty()) return model;
  for (size_t j = 1; j < 6; ++j) {
    const bool constant = std::all_of(rows.begin(), rows.end(), [&](const auto& r) { return r[j] == rows.front()[j]; });
    if (constant && rows.size() > 1) {
      for (auto& r : rows) r[j] = 0;
    } else if (rows.size() == 1) {
      for (auto& r : rows) r[j] = 0;  // one sample: only a fixed cost can be seen
    }
  }
  const std::vector<double> x = leastSquares(rows, b);
  constexpr double kLeast = 1e-9;  // ms: a picosecond per triangle
  model.fixed = x[0];
  for (size_t m = 0; m < 3; ++m) model.perTriangle[m] = std::max(x[1 + m], kLeast);
  model.perPixel = {0.0, std::max(x[4], 0.0), std::max(x[5], 0.0)};
  // A mode whose triangles were never drawn costs what the others cost.
  for (size_t m = 0; m < 3; ++m) {
    const bool seen = std::any_of(samples.begin(), samples.end(), [&](const CostSample& s) { return s.triangles[m] > 0; });
    if (!seen) model.perTriangle[m] = std::max({x[1], x[2], x[3], kLeast});
  }
  return model;
}

}  // namespace motorka::budget
