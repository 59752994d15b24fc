#include "scene/view_culling.hpp"

#include "scene/scene.hpp"
#include "scene/shadow_resolution.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace motorka {
namespace {

Box ownBounds(const Object& o) {
  if (!o.wave) return o.geometry->bounds();
  const FlagShape& f = o.wave->shape;  // the vertex stage waves the (u, v) grid into this
  const glm::dvec3 a(0.0, 0.0, -std::abs(f.D)), b(f.W, f.H, std::abs(f.D));
  return {glm::min(a, b), glm::max(a, b)};
}

size_t measure(const Object& o, std::vector<SubtreeBounds>& out) {
  const size_t index = out.size();
  out.emplace_back();
  SubtreeBounds s;
  if (o.geometry && o.visible) {
    s.draws = 1;
    s.casters = o.castsShadow && !o.material.transparent();
    s.unbounded = o.skin != nullptr || o.morphWeights != nullptr;  // posed each frame: no fixed box
    s.own = ownBounds(o);
    s.box = s.own;
  }
  for (const auto& child : o.children) {
    const SubtreeBounds& c = out[measure(*child, out)];
    s.box.add(c.box.moved(child->transform.matrix()));
    s.unbounded = s.unbounded || c.unbounded;
    s.casters = s.casters || c.casters;
    s.draws += c.draws;
    s.size += c.size;
  }
  out[index] = s;
  return index;
}

class Walk {
 public:
  Walk(const std::vector<SubtreeBounds>& bounds, ViewCulling& culling, std::vector<DrawItem>& out)
      : bounds_(bounds), culling_(culling), out_(out) {}

  // Object::collectDraws, leaving out what cannot show. `root`: state.M is the identity (a
  // top-level object), whose products are skipped: exact, and most of a flat scene's arithmetic.
  void visit(const Object& o, RenderState state, bool root = false) {
    const SubtreeBounds& s = bounds_[next_];
    const glm::dmat4 local = o.transform.matrix();
    state.M = root ? local : state.M * local;
    const glm::dmat4 clip = culling_.cameraClip * state.M;
    const bool subtreeOutside = !s.unbounded && outsideView(clip, s.box);
    if (subtreeOutside && !(s.casters && casts(state.M, s.box))) {
      culling_.culled += s.draws;
      next_ += s.size;
      return;
    }
    ++next_;
    const glm::dmat4 localInverse = o.transform.inverse();  // only for what is drawn
    state.Minv = root ? localInverse : localInverse * state.Minv;
    state.material = o.material;
    state.texture = o.texture;
    if (o.geometry && o.visible) {
      // A leaf's own box is its subtree's: tested already.
      const bool seen = s.unbounded || (s.size == 1 ? !subtreeOutside : !outsideView(clip, s.own));
      const bool castsShadow = o.castsShadow && !o.material.transparent();
      if (seen || (castsShadow && casts(state.M, s.own))) {
        out_.push_back({o.geometry, state.M, state.Minv, state.material, state.texture, o.shading, o.wave, castsShadow,
                        o.planarShadowReceiver, &o, o.name, {}, o.morphWeights ? *o.morphWeights : std::vector<float>{}, seen});
        culling_.castOnly += seen ? 0 : 1;
      } else {
        ++culling_.culled;
      }
    }
    for (const auto& child : o.children) visit(*child, state);
  }

 private:
  bool casts(const glm::dmat4& M, const Box& box) const {
    if (culling_.keepAllCasters) return true;
    for (const glm::dmat4& view : culling_.casterViews) {
      if (!outsideView(view * M, box)) return true;
    }
    return false;
  }

  const std::vector<SubtreeBounds>& bounds_;
  ViewCulling& culling_;
  std::vector<DrawItem>& out_;
  size_t next_ = 0;
};

}  // namespace

void collectVisibleDraws(const Scene& scene, ViewCulling& culling, std::vector<DrawItem>& draws) {
  if (scene.lights.size() > kMaxLights) throw std::invalid_argument("a scene has at most " + std::to_string(kMaxLights) + " lights");
  culling.culled = culling.castOnly = 0;
  culling.bounds.clear();
  for (const auto& object : scene.objects) measure(*object, culling.bounds);
  draws.clear();
  Walk walk(culling.bounds, culling, draws);
  for (const auto& object : scene.objects) walk.visit(*object, RenderState{}, /*root=*/true);
  scene.poseSkins(draws);
}

}  // namespace motorka
