#pragma once
#include <cstddef>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace motorka {

class Object;

// The most lights a scene has (the shaders' MOTORKA_MAX_LIGHTS; the renderer checks they agree).
inline constexpr size_t kMaxLights = 8;

// How a light's shadows are made: not at all, by a shadow map (a perspective map for a cone light,
// six cube faces for a point light), or by the seed's planar projection onto the scene's shadow
// plane (cheap, for shadows that fall only on a plane).
enum class ShadowTechnique { None, Map, Planar };

// A light as the course has it: ambient La, emitted Le and a homogeneous world position
// (w = 1: point light at xyz; w = 0: directional light from direction xyz).
struct Light {
  glm::vec3 La{0.0f};
  glm::vec3 Le{1.0f};
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};

  // An optional cone (the lamp's angle test): Le reaches a point only if the direction from the
  // light to it is within acos(coneCos) of coneAxis. coneCos <= -1 means no cone.
  glm::vec3 coneAxis{0.0f, -1.0f, 0.0f};
  float coneCos = -2.0f;
  // false: the cone only frames the light's shadow map, and the map decides what is lit (the
  // lamp with --lamp-shadow map: its shade's geometry blocks the light instead of the angle test).
  bool coneTest = true;
  ShadowTechnique shadow = ShadowTechnique::None;

  // How --shading pbr takes Le (scene/metal_rough.hpp; the course's Blinn-Phong takes it as it is).
  // Photometric (KHR_lights_punctual): a directional light's Le is lux x colour; a point or spot
  // light's candela x colour, over d^2 inside a window that reaches 0 at `range` (0: no range).
  // Else (the course's lights): Le is what a white diffuse surface facing the light reflects, so
  // the irradiance is pi Le, everywhere the same. A spot's edge is smooth from innerConeCos (full)
  // to coneCos (none); innerConeCos <= coneCos: a hard edge.
  bool photometric = false;
  float range = 0.0f;
  float innerConeCos = -2.0f;

  // A light mounted on an object follows the hierarchy: each frame its position, axis and cone
  // are computed from that object's M, the same matrix the shaders use (see Scene::resolveLights).
  // `housing` (usually the mount itself, the lamp's shade) receives the light without the test:
  // the light lights the inside of its own shade.
  struct Mount {
    const Object* object = nullptr;
    glm::vec4 localPosition{0, 0, 0, 1};
    glm::vec3 localAxis{0, 1, 0};
    glm::vec3 localRim{1, 1, 0};  // a point of the opening's rim: gives the cone's angle
    const Object* housing = nullptr;
  } mount;

  bool hasCone() const { return coneCos > -1.0f; }
  bool testsCone() const { return hasCone() && coneTest; }
};

}  // namespace motorka
