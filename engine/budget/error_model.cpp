#include "budget/error_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motorka::budget {

double errorShape(ShadingMode mode, int n, double shininess) {
  if (n <= 0) return 0.0;  // a mesh: its error does not depend on N
  const double c = std::cos(std::numbers::pi / std::max(n, 2));
  if (mode == ShadingMode::Gouraud) return 1.0 - std::pow(c, std::max(shininess, 1.0));
  return 1.0 - c;
}

void ObjectErrorModel::add(const ErrorPoint& point, size_t window) {
  if (!(point.area > 0)) throw std::invalid_argument("an error point needs a positive area");
  points_.push_back(point);
  size_t same = 0;
  for (const ErrorPoint& p : points_) same += p.mode == point.mode;
  if (same <= window) return;
  auto oldest = std::find_if(points_.begin(), points_.end(), [&](const ErrorPoint& p) { return p.mode == point.mode; });
  points_.erase(oldest);
}

bool ObjectErrorModel::knows(ShadingMode mode) const {
  return std::any_of(points_.begin(), points_.end(), [&](const ErrorPoint& p) { return p.mode == mode; });
}

std::array<double, 2> ObjectErrorModel::fit(ShadingMode mode) const {
  // Weighted least squares of e/area = floor + k * shape over the mode's points, each point
  // weighing half as much as the next newer one: an object's share also moves with the others'
  // choices (a coarse caster's shadow errs on the receiver's pixels), so the latest frames,
  // planned as the frame will be, say most.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, w = 1;
  for (auto p = points_.rbegin(); p != points_.rend(); ++p) {
    if (p->mode != mode) continue;
    const double x = errorShape(mode, p->n, shininess_), y = p->error / p->area;
    n += w, sx += w * x, sy += w * y, sxx += w * x * x, sxy += w * x * y;
    w *= 0.5;
  }
  if (n == 0) return {0.0, 0.0};
  const double det = n * sxx - sx * sx;
  double floor = sy / n, k = 0;
  if (det > 1e-12 * std::max(1e-300, n * sxx)) {
    k = (n * sxy - sx * sy) / det;
    floor = (sy - k * sx) / n;
  }
  if (k < 0) k = 0, floor = sy / n;  // error that does not fall with N: its mean
  if (floor < 0) floor = 0, k = sxx > 0 ? std::max(0.0, sxy / sxx) : 0.0;
  return {floor, k};
}

double ObjectErrorModel::predict(ShadingMode mode, int n, double area) const {
  if (!knows(mode)) throw std::logic_error("no error measured for this mode");
  const auto [floor, k] = fit(mode);
  return area * (floor + k * errorShape(mode, n, shininess_));
}

}  // namespace motorka::budget
