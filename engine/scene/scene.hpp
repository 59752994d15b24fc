#pragma once
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/object.hpp"

#include <glm/vec4.hpp>
#include <memory>
#include <vector>

namespace motorka {

struct Scene {
  Camera camera;
  std::vector<Light> lights;  // at most 8
  std::vector<std::unique_ptr<Object>> objects;
  glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};

  // Every object to draw this frame, with its composed M and Minv.
  std::vector<DrawItem> collectDraws() const;
  void animate(double t0, double t1);
  Object& add(std::unique_ptr<Object> object);
};

// The foundation slice: a unit sphere resting on a square ground plane, one point light plus
// ambient light, seen from above and in front.
Scene makeSliceScene(int tessellation = 64);

}  // namespace motorka
