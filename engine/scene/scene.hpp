#pragma once
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/object.hpp"

#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <vector>

namespace motorka {

// The camera circling a centre: eye = centre + (r cos(a), height, r sin(a)), a = phase + speed * t.
struct CameraOrbit {
  glm::vec3 centre{0.0f};
  float radius = 5.0f;
  float height = 1.0f;
  float speed = 0.3f;  // radians per second
  float phase = 0.0f;
};

struct Scene {
  Camera camera;
  std::optional<CameraOrbit> orbit;
  std::vector<Light> lights;  // at most 8
  std::vector<std::unique_ptr<Object>> objects;
  glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
  // The plane (n, d: n.x + d = 0) that planar shadows fall on, and how dark they are.
  glm::vec4 shadowPlane{0.0f, 1.0f, 0.0f, 0.0f};
  float planarShadowOpacity = 0.5f;
  // Set: the scene file's error budget, the mean FLIP its frames may have (budget/budget_renderer.hpp);
  // what the command line says (--max-flip, --tess, --shading) comes first.
  std::optional<double> maxFlip;

  // Every visible object to draw this frame, with its composed M and Minv.
  std::vector<DrawItem> collectDraws() const;
  // Fills each skinned draw's joint matrices from where its joints are this frame (scene/skin.hpp).
  void poseSkins(std::vector<DrawItem>& draws) const;
  // The lights in world space this frame: mounted lights placed by their object's M.
  std::vector<Light> resolveLights() const;
  // Bit i set: light i skips its angle test on this object (its housing).
  unsigned coneExemptMask(const Object* object) const;

  // Advances every object's animation and the camera's orbit from t0 to t1 (seconds).
  void animate(double t0, double t1);
  // The longest span of any object's animation or of the camera's orbit (one turn): what a time
  // slider should cover. 0: nothing in the scene repeats or ends (static, or rates that never return).
  double animationSpan() const;
  void setShading(ShadingMode mode);
  Object& add(std::unique_ptr<Object> object);
  Object* find(const std::string& name);
  size_t objectCount() const;  // every object of the tree, joints and hidden ones too
};

// The foundation slice: a unit sphere resting on a square ground plane, one point light plus
// ambient light, seen from above and in front.
Scene makeSliceScene(int tessellation = 64);

// One glossy sphere (shininess 60) under one point light: the benchmark's highlight scene.
Scene makeHighlightSphereScene(int tessellation = 64);

}  // namespace motorka
