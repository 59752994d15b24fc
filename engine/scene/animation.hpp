#pragma once
// Closed-form animation of one value over time, as scene files describe it: a constant rate, a sine
// swing, or piecewise-linear keyframes. Every frame is a function of its own time alone, so any
// frame can be rendered on its own (see Scene::animate). Angles here are in radians; scene files
// write degrees and convert once, when the scene is built.
#include <glm/vec3.hpp>
#include <vector>

namespace motorka {

template <class T>
struct Keyframe {
  double time = 0.0;  // seconds, strictly increasing along a track
  T value{};
  bool operator==(const Keyframe&) const = default;
};

template <class T>
struct Track {
  T value{};          // the value at t = 0 without a swing (the centre of a swing)
  T rate{};           // added per second
  T amplitude{};      // of the swing value + amplitude * sin(2 pi t / period + phase)
  double period = 0;  // seconds; 0: no swing
  double phase = 0;   // radians
  std::vector<Keyframe<T>> keys;  // when given, the track is these keys alone (clamped, or looped)
  bool loop = false;              // keys repeat with their span as period

  T at(double t) const;
  // How long the track takes to show all it does: its keys' last time, or its swing's period (0:
  // it never repeats, or does nothing). `angle`: a rate turns a full circle in 2 pi / rate.
  double span(bool angle = false) const;
  bool animated() const { return !keys.empty() || rate != T{} || (period > 0 && amplitude != T{}); }
  bool operator==(const Track&) const = default;
};

extern template struct Track<double>;
extern template struct Track<glm::dvec3>;

}  // namespace motorka
