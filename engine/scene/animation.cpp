#include "scene/animation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

template struct Track<double>;
template struct Track<glm::dvec3>;

}  // namespace motorka
