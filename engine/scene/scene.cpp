#include "scene/scene.hpp"

#include "scene/skin.hpp"

#include <string>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <glm/geometric.hpp>
#include <stdexcept>
#include <unordered_map>

namespace motorka {
namespace {

// The world matrix of `target` if it is in the subtree, composed as Object::draw composes it.
bool worldMatrix(const Object& node, const Object* target, const glm::dmat4& parent, glm::dmat4& out) {
  glm::dmat4 M = parent * node.transform.matrix();
  if (&node == target) {
    out = M;
    return true;
  }
  for (const auto& child : node.children) {
    if (worldMatrix(*child, target, M, out)) return true;
  }
  return false;
}

Object* findIn(Object& node, const std::string& name) {
  if (node.name == name) return &node;
  for (auto& child : node.children) {
    if (Object* found = findIn(*child, name)) return found;
  }
  return nullptr;
}

// Every object's world matrix, for the joints of skins.
void worldMatrices(const Object& node, const glm::dmat4& parent, std::unordered_map<const Object*, glm::dmat4>& out) {
  const glm::dmat4 M = parent * node.transform.matrix();
  out[&node] = M;
  for (const auto& child : node.children) worldMatrices(*child, M, out);
}

}  // namespace

void Scene::poseSkins(std::vector<DrawItem>& draws) const {
  std::unordered_map<const Object*, glm::dmat4> world;
  for (DrawItem& d : draws) {
    if (!d.object || !d.object->skin) continue;
    if (world.empty()) {
      for (const auto& object : objects) worldMatrices(*object, glm::dmat4(1.0), world);
    }
    const Skin& skin = *d.object->skin;
    d.jointMatrices.resize(skin.joints.size());
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      auto it = world.find(skin.joints[j]);
      const glm::dmat4 joint = it == world.end() ? d.M : it->second;  // a joint outside the scene stays put
      d.jointMatrices[j] = glm::mat4(d.Minv * joint * skin.inverseBind[j]);
    }
  }
}

std::vector<DrawItem> Scene::collectDraws() const {
  if (lights.size() > kMaxLights) throw std::invalid_argument("a scene has at most " + std::to_string(kMaxLights) + " lights");
  RenderState state;
  std::vector<DrawItem> draws;
  for (const auto& object : objects) object->collectDraws(state, draws);
  poseSkins(draws);
  return draws;
}

std::vector<Light> Scene::resolveLights() const {
  std::vector<Light> world = lights;
  for (Light& light : world) {
    if (!light.mount.object) continue;
    glm::dmat4 M(1.0);
    bool found = false;
    for (const auto& object : objects) {
      if ((found = worldMatrix(*object, light.mount.object, glm::dmat4(1.0), M))) break;
    }
    if (!found) throw std::invalid_argument("a light is mounted on an object that is not in the scene");
    glm::dvec4 position = M * glm::dvec4(light.mount.localPosition);
    light.position = glm::vec4(position);
    if (!light.hasCone() || position.w == 0.0) continue;  // no cone to carry along
    glm::dvec3 focus = glm::dvec3(position) / position.w;
    glm::dvec3 axis = glm::normalize(glm::dvec3(M * glm::dvec4(glm::dvec3(light.mount.localAxis), 0.0)));
    glm::dvec3 rim(M * glm::dvec4(glm::dvec3(light.mount.localRim), 1.0));
    light.coneAxis = glm::vec3(axis);
    light.coneCos = float(glm::dot(glm::normalize(rim - focus), axis));
  }
  return world;
}

unsigned Scene::coneExemptMask(const Object* object) const {
  unsigned mask = 0;
  for (size_t i = 0; i < lights.size(); ++i) {
    if (lights[i].mount.housing && lights[i].mount.housing == object) mask |= 1u << i;
  }
  return mask;
}

void Scene::animate(double t0, double t1) {
  for (auto& object : objects) object->animateTree(t0, t1);
  if (orbit) {
    double a = double(orbit->phase) + double(orbit->speed) * t1;
    camera.eye = orbit->centre + glm::vec3(float(double(orbit->radius) * std::cos(a)), orbit->height,
                                           float(double(orbit->radius) * std::sin(a)));
    camera.lookat = orbit->centre;
  }
}

double Scene::animationSpan() const {
  double s = orbit && orbit->speed != 0.0f ? 2.0 * std::numbers::pi / std::abs(double(orbit->speed)) : 0.0;
  auto visit = [&s](const Object& o, auto&& self) -> void {
    s = std::max(s, o.animationSpan());
    for (const auto& child : o.children) self(*child, self);
  };
  for (const auto& object : objects) visit(*object, visit);
  return s;
}

void Scene::setShading(ShadingMode mode) {
  for (auto& object : objects) object->forEach([mode](Object& o) { o.shading = mode; });
}

Object& Scene::add(std::unique_ptr<Object> object) {
  objects.push_back(std::move(object));
  return *objects.back();
}

size_t Scene::objectCount() const {
  size_t n = 0;
  auto visit = [&n](const Object& o, auto&& self) -> void {
    ++n;
    for (const auto& child : o.children) self(*child, self);
  };
  for (const auto& object : objects) visit(*object, visit);
  return n;
}

Object* Scene::find(const std::string& name) {
  for (auto& object : objects) {
    if (Object* found = findIn(*object, name)) return found;
  }
  return nullptr;
}

}  // namespace motorka
