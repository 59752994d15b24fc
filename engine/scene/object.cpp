#include "scene/object.hpp"

namespace motorka {

void Object::collectDraws(RenderState state, std::vector<DrawItem>& out) const {
  // Column vectors: world = M_parent * M_own * v; the inverse composes the other way round.
  state.M = state.M * transform.matrix();
  state.Minv = transform.inverse() * state.Minv;
  state.material = material;
  state.texture = texture;
  if (geometry && visible) {
    out.push_back({geometry, state.M, state.Minv, state.material, state.texture, shading, wave,
                   castsShadow && !material.transparent(), planarShadowReceiver, this, name});
    if (morphWeights) out.back().morphWeights = *morphWeights;
  }
  for (const auto& child : children) child->collectDraws(state, out);
}

void Object::animateTree(double t0, double t1) {
  animate(t0, t1);
  for (auto& child : children) child->animateTree(t0, t1);
}

Object& Object::add(std::unique_ptr<Object> child) {
  children.push_back(std::move(child));
  return *children.back();
}

}  // namespace motorka
