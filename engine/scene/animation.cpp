#include "scene/animation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

namespace motorka {

namespace {

template <class T>
T straight(const T& a, const T& b, double s) {
  return a + (b - a) * s;
}

// The shorter way round, as glTF asks (q and -q are one rotation).
glm::dquat straight(const glm::dquat& a, const glm::dquat& b, double s) {
  return glm::slerp(a, glm::dot(a, b) < 0.0 ? -b : b, s);
}

template <class T>
T normalized(const T& v) {
  return v;
}

glm::dquat normalized(const glm::dquat& q) {
  const double length = glm::length(q);
  return length > 0 ? q / length : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

// glTF's cubic Hermite spline between keys a and b, `dt` apart, at s in [0, 1].
template <class T>
T hermite(const Keyframe<T>& a, const Keyframe<T>& b, double dt, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return normalized(a.value * (2 * s3 - 3 * s2 + 1) + a.outTangent * (dt * (s3 - 2 * s2 + s)) + b.value * (-2 * s3 + 3 * s2) +
                    b.inTangent * (dt * (s3 - s2)));
}

}  // namespace

template <class T>
T Track<T>::at(double t) const {
  if (!keys.empty()) {
    const double first = keys.front().time, last = keys.back().time;
    if (loop && loopSpan > 0) {
      t = std::fmod(std::fmod(t, loopSpan) + loopSpan, loopSpan);
    } else if (loop && last > first) {
      t = first + std::fmod(std::fmod(t - first, last - first) + (last - first), last - first);
    }
    if (t <= first) return keys.front().value;
    if (t >= last) return keys.back().value;
    auto next = std::upper_bound(keys.begin(), keys.end(), t, [](double x, const Keyframe<T>& k) { return x < k.time; });
    auto prev = next - 1;
    const double dt = next->time - prev->time, s = (t - prev->time) / dt;
    switch (interpolation) {
      case Interpolation::Step: return prev->value;
      case Interpolation::CubicSpline: return hermite(*prev, *next, dt, s);
      case Interpolation::Linear: break;
    }
    return straight(prev->value, next->value, s);
  }
  T v = value + rate * t;
  if (period > 0) v += amplitude * std::sin(2.0 * std::numbers::pi * t / period + phase);
  return v;
}

template <class T>
double Track<T>::span(bool angle) const {
  if (!keys.empty()) return loop && loopSpan > 0 ? loopSpan : keys.back().time;
  double s = period > 0 && amplitude != T{} ? period : 0.0;
  if constexpr (std::is_same_v<T, double>) {
    if (angle && rate != 0.0) s = std::max(s, 2.0 * std::numbers::pi / std::abs(rate));
  }
  return s;
}

template struct Track<double>;
template struct Track<glm::dvec3>;
template struct Track<glm::dquat>;

}  // namespace motorka
