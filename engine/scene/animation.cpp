#include "scene/animation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

namespace motorka {

template <class T>
T Track<T>::at(double t) const {
  if (!keys.empty()) {
    const double first = keys.front().time, last = keys.back().time;
    if (loop && last > first) t = first + std::fmod(std::fmod(t - first, last - first) + (last - first), last - first);
    if (t <= first) return keys.front().value;
    if (t >= last) return keys.back().value;
    auto next = std::upper_bound(keys.begin(), keys.end(), t, [](double x, const Keyframe<T>& k) { return x < k.time; });
    auto prev = next - 1;
    const double s = (t - prev->time) / (next->time - prev->time);
    return prev->value + (next->value - prev->value) * s;
  }
  T v = value + rate * t;
  if (period > 0) v += amplitude * std::sin(2.0 * std::numbers::pi * t / period + phase);
  return v;
}

template <class T>
double Track<T>::span(bool angle) const {
  if (!keys.empty()) return keys.back().time;
  double s = period > 0 && amplitude != T{} ? period : 0.0;
  if constexpr (std::is_same_v<T, double>) {
    if (angle && rate != 0.0) s = std::max(s, 2.0 * std::numbers::pi / std::abs(rate));
  }
  return s;
}

template struct Track<double>;
template struct Track<glm::dvec3>;

}  // namespace motorka
