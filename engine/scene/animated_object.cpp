#include "scene/animated_object.hpp"

namespace motorka {

void AnimatedObject::animate(double, double t1) {
  if (tracks.scale) transform.scale = glm::vec3(tracks.scale->at(t1));
  if (tracks.translation) transform.translation = tracks.translation->at(t1);
  if (tracks.angle) transform.angle = float(tracks.angle->at(t1));
  if (wavePhase && wave) wave->phase = wavePhase->at(t1);
}

}  // namespace motorka
