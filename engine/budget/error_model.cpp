#include "budget/error_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motorka::budget {

double errorShape(ShadingMode mode, int n, double shininess) {
  if (n <= 0) return 0.0;  // a mesh: its error does not depend on N
  const double c = std::cos(std::numbers::pi / std::max(n, 2));
  if (mode == ShadingMode::Gouraud) return std::pow(1.0 - std::pow(c, std::max(shininess, 1.0)), kHighlightExponent);
  return std::pow(1.0 - c, kFlipExponent);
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

std::array<double, 2> ObjectErrorModel::fitOf(ShadingMode mode, bool overPhong) const {
  // Weighted least squares of y = floor + k * shape over the mode's points, each point weighing
  // half as much as the next newer one: an object's share also moves with the others' choices
  // (a coarse caster's shadow errs on the receiver's pixels), so the latest frames, planned as
  // the frame will be, say most. Over Phong, y is what the point has beyond Phong's prediction.
  const std::array<double, 2> phong = overPhong ? fitOf(ShadingMode::Phong, false) : std::array<double, 2>{0.0, 0.0};
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, w = 1;
  for (auto p = points_.rbegin(); p != points_.rend(); ++p) {
    if (p->mode != mode) continue;
    const double x = errorShape(mode, p->n, shininess_);
    const double y = p->error / p->area - (overPhong ? phong[0] + phong[1] * errorShape(ShadingMode::Phong, p->n, shininess_) : 0.0);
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
  // Over Phong the floor may be below 0 (a mesh can come out closer per vertex); the prediction is held at 0.
  if (floor < 0 && !overPhong) floor = 0, k = sxx > 0 ? std::max(0.0, sxy / sxx) : 0.0;
  return {floor, k};
}

bool ObjectErrorModel::gouraudOverPhong() const { return knows(ShadingMode::Gouraud) && knows(ShadingMode::Phong); }

std::array<double, 2> ObjectErrorModel::fit(ShadingMode mode) const {
  return fitOf(mode, mode == ShadingMode::Gouraud && gouraudOverPhong());
}

double ObjectErrorModel::predict(ShadingMode mode, int n, double area) const {
  if (!knows(mode)) throw std::logic_error("no error measured for this mode");
  const auto [floor, k] = fit(mode);
  double perArea = floor + k * errorShape(mode, n, shininess_);
  if (mode == ShadingMode::Gouraud && gouraudOverPhong()) {
    const auto [pf, pk] = fit(ShadingMode::Phong);
    perArea += pf + pk * errorShape(ShadingMode::Phong, n, shininess_);
  }
  return area * std::max(perArea, 0.0);
}

}  // namespace motorka::budget
