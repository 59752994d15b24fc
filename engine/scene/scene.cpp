#include "scene/scene.hpp"

#include <stdexcept>

namespace motorka {

std::vector<DrawItem> Scene::collectDraws() const {
  if (lights.size() > 8) throw std::invalid_argument("a scene has at most 8 lights");
  RenderState state;
  state.V = camera.view();
  state.P = camera.projection();
  state.eye = camera.eye;
  std::vector<DrawItem> draws;
  for (const auto& object : objects) object->draw(state, draws);
  return draws;
}

void Scene::animate(double t0, double t1) {
  for (auto& object : objects) object->animateTree(t0, t1);
}

Object& Scene::add(std::unique_ptr<Object> object) {
  objects.push_back(std::move(object));
  return *objects.back();
}

}  // namespace motorka
