#pragma once
// The course's object tree (docs/course.md, "The classes"). Drawing passes a RenderState by value down the
// tree; each object composes its own transform into its copy, so a child cannot disturb a sibling.
#include "geometry/geometry.hpp"
#include "geometry/surfaces.hpp"
#include "scene/light.hpp"
#include "scene/material.hpp"
#include "scene/shading_model.hpp"
#include "scene/texture.hpp"
#include "scene/transform.hpp"

#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace motorka {

// The flag's wave, evaluated by the vertex stage from each vertex's (u, v) (see surface.vert):
// the mesh is tessellated once and animating the phase costs nothing per frame.
struct FlagWave {
  FlagShape shape;
  double phase = 0.0;
};

// What the walk down the tree carries (the course's RenderState less what the renderer takes from
// the scene itself: the camera's V, P and eye, the lights).
struct RenderState {
  glm::dmat4 M{1.0}, Minv{1.0};  // double: see Transform
  Material material;
  std::shared_ptr<const Texture> texture;
};

// One object ready to draw, in the order the tree was walked.
struct Skin;

struct DrawItem {
  std::shared_ptr<const Geometry> geometry;
  glm::dmat4 M, Minv;
  Material material;
  std::shared_ptr<const Texture> texture;  // null: untextured
  ShadingMode shading;
  std::optional<FlagWave> wave;
  bool castsShadow;
  bool planarShadowReceiver;
  const class Object* object;
  std::string name;
  std::vector<glm::mat4> jointMatrices;  // a skinned mesh's joints this frame (scene/skin.hpp); else empty
  std::vector<float> morphWeights;       // a morphed mesh's target weights this frame (scene/morph.hpp); else empty
  bool inView = true;  // false: outside the camera's view, kept to cast shadows (scene/view_culling.hpp)
};

class Object {
 public:
  std::string name;
  std::shared_ptr<const Geometry> geometry;  // null for a pure transform node (a joint)
  std::shared_ptr<const Skin> skin;          // set: the geometry's joints follow these objects
  // Set: the geometry's morph target weights (glTF's: the node's, shared by its primitives' parts,
  // which an animation's weights channel sets each frame).
  std::shared_ptr<std::vector<float>> morphWeights;
  Material material;
  std::shared_ptr<const Texture> texture;
  ShadingMode shading = ShadingMode::Phong;
  bool visible = true;  // a hidden object still places its children and mounted lights
  bool castsShadow = true;    // opaque objects cast shadows in shadow maps and planar shadows
  bool planarShadowReceiver = false;  // the surface that planar shadows fall on (the ground)
  std::optional<FlagWave> wave;  // set: the geometry is the flag's (u, v) grid, waved on the GPU
  // Set: the surface is tessellated for this error in pixels at the frame's size (applyTargetErrors).
  std::optional<double> targetError;
  // The scene's own choices that an error budget keeps (budget/budget_renderer.hpp): an explicit
  // n or m, an explicit shading mode.
  bool keepsTessellation = false, keepsShading = false;
  Transform transform;
  std::vector<std::unique_ptr<Object>> children;

  virtual ~Object() = default;
  // Advance the object's own animation from time t0 to t1 (seconds); children animate themselves.
  virtual void animate(double /*t0*/, double /*t1*/) {}
  // The longest time its own animation takes to repeat or finish (animation.hpp, Track::span); 0: none.
  virtual double animationSpan() const { return 0.0; }

  // Composes this object's transform into `state` and appends itself and its children to `out`
  // (the course's Draw(RenderState), which draws as it goes; the renderer draws the list later).
  void collectDraws(RenderState state, std::vector<DrawItem>& out) const;
  void animateTree(double t0, double t1);
  template <class F>
  void forEach(F&& f) {
    f(*this);
    for (auto& child : children) child->forEach(f);
  }

  Object& add(std::unique_ptr<Object> child);
};

}  // namespace motorka
