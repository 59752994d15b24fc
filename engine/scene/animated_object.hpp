#pragma once
// An object whose transform (and, for the flag, its wave's phase) follows tracks of time: what a
// scene file's animations become. Each frame is posed from its own time (animate's t1) alone.
#include "scene/animation.hpp"
#include "scene/object.hpp"

#include <optional>

namespace motorka {

struct TransformTracks {
  std::optional<Track<glm::dvec3>> scale, translation;
  std::optional<Track<double>> angle;  // radians
  std::optional<Track<glm::dquat>> rotation;  // instead of `angle`: the whole rotation (glTF's)
};

class AnimatedObject final : public Object {
 public:
  TransformTracks tracks;
  std::optional<Track<double>> wavePhase;  // radians; needs `wave`
  // A glTF weights channel: a track per morph target, written into morphWeights (shared with the
  // parts that draw the node's mesh).
  std::vector<Track<double>> weightTracks;

  void animate(double t0, double t1) override;
  double animationSpan() const override;
};

}  // namespace motorka
