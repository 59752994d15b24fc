#include "scene/animated_object.hpp"

#include <algorithm>

namespace motorka {

void AnimatedObject::animate(double, double t1) {
  if (tracks.scale) transform.scale = glm::vec3(tracks.scale->at(t1));
  if (tracks.translation) transform.translation = tracks.translation->at(t1);
  if (tracks.angle) transform.angle = float(tracks.angle->at(t1));
  if (tracks.rotation) transform.setRotation(tracks.rotation->at(t1));
  if (wavePhase && wave) wave->phase = wavePhase->at(t1);
  if (morphWeights) {
    // A spline through float keys may overshoot what a float holds: kept within +-1e6.
    for (size_t k = 0; k < weightTracks.size() && k < morphWeights->size(); ++k) {
      (*morphWeights)[k] = float(std::clamp(weightTracks[k].at(t1), -1e6, 1e6));
    }
  }
}

double AnimatedObject::animationSpan() const {
  double s = 0.0;
  if (tracks.scale) s = std::max(s, tracks.scale->span());
  if (tracks.translation) s = std::max(s, tracks.translation->span());
  if (tracks.angle) s = std::max(s, tracks.angle->span(true));
  if (tracks.rotation) s = std::max(s, tracks.rotation->span());
  if (wavePhase) s = std::max(s, wavePhase->span(true));
  for (const Track<double>& w : weightTracks) s = std::max(s, w.span());
  return s;
}

}  // namespace motorka
