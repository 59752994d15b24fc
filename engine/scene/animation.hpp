#pragma once
// Closed-form animation of one value over time, as scene files describe it: a constant rate, a sine
// swing, or keyframes (linear, as scene files give them; step or cubic Hermite splines too, as
// glTF animations have them; quaternions interpolated on the sphere). Every frame is a function of its own time alone, so any
// frame can be rendered on its own (see Scene::animate). Angles here are in radians; scene files
// write degrees and convert once, when the scene is built.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace motorka {

// Between two keys: straight (quaternions: spherical), held until the next key, or glTF's cubic
// Hermite spline through the keys with each key's tangents (quaternions: normalized after).
enum class Interpolation { Linear, Step, CubicSpline };

template <class T>
struct Keyframe {
  double time = 0.0;  // seconds, strictly increasing along a track
  T value{};
  T inTangent{}, outTangent{};  // per second; CubicSpline only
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
  Interpolation interpolation = Interpolation::Linear;
  bool loop = false;              // keys repeat with their span as period
  double loopSpan = 0;            // > 0 (with loop): the period instead, from t = 0 (a glTF
                                  // animation's length, the same for all its tracks)

  T at(double t) const;
  // How long the track takes to show all it does: its keys' last time, or its swing's period (0:
  // it never repeats, or does nothing). `angle`: a rate turns a full circle in 2 pi / rate.
  double span(bool angle = false) const;
  bool animated() const { return !keys.empty() || rate != T{} || (period > 0 && amplitude != T{}); }
  bool operator==(const Track&) const = default;
};

extern template struct Track<double>;
extern template struct Track<glm::dvec3>;
extern template struct Track<glm::dquat>;

}  // namespace motorka
