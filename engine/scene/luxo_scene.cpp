#include "scene/luxo_scene.hpp"

#include "geometry/surfaces.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace motorka {

Joint::Joint(Motion motion, glm::vec3 axis, float base, float speed, float amplitude, float phase)
    : motion_(motion), base_(base), speed_(speed), amplitude_(amplitude), phase_(phase) {
  transform.axis = glm::normalize(axis);
  transform.angle = angleAt(0.0);
}

float Joint::angleAt(double t) const {
  if (motion_ == Motion::Turn) return float(double(base_) + double(speed_) * t);
  return float(double(base_) + double(amplitude_) * std::sin(double(speed_) * t + double(phase_)));
}

void Joint::animate(double, double t1) { transform.angle = angleAt(t1); }

namespace {

std::unique_ptr<Object> part(const char* name, std::shared_ptr<const Geometry> geometry, const Material& material,
                             glm::vec3 scale, glm::vec3 translation) {
  auto object = std::make_unique<Object>();
  object->name = name;
  object->geometry = std::move(geometry);
  object->material = material;
  object->transform.scale = scale;
  object->transform.translation = translation;
  return object;
}

}  // namespace

Scene makeLuxoScene(const LuxoOptions& options) {
  const int N = options.tessellation;
  Scene scene;
  scene.clearColor = {0.02f, 0.02f, 0.05f, 1.0f};
  scene.camera.fov = 45.0f * std::numbers::pi_v<float> / 180.0f;
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 60.0f;
  scene.orbit = CameraOrbit{{0.0f, 1.1f, 0.0f}, 6.5f, 2.6f, 0.25f, 1.2f};

  auto sphere = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), N, N, true);
  auto rod = makeClosedCylinder(N, std::max(1, N / 4));
  auto shadeSurface = std::make_shared<Paraboloid>(1.5);
  auto shadeGeometry = std::make_shared<SurfaceGeometry>(shadeSurface, N, N, false);

  const Material metal{glm::vec3(0.12f), glm::vec3(0.45f, 0.45f, 0.5f), glm::vec3(0.7f), 60.0f};
  const Material enamel{glm::vec3(0.1f, 0.08f, 0.03f), glm::vec3(0.75f, 0.6f, 0.2f), glm::vec3(0.4f), 30.0f};
  const Material baseMaterial{glm::vec3(0.05f, 0.06f, 0.1f), glm::vec3(0.2f, 0.25f, 0.4f), glm::vec3(0.5f), 40.0f};
  const Material shadeMaterial{glm::vec3(0.12f, 0.04f, 0.03f), glm::vec3(0.8f, 0.3f, 0.2f), glm::vec3(0.5f), 25.0f};

  // The ground: a 12 x 12 plane turned to face +y, with the course's checkerboard.
  auto ground = part(luxo::kGround, std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), N, N, false),
                     Material{glm::vec3(0.35f), glm::vec3(0.7f), glm::vec3(0.15f), 20.0f}, glm::vec3(6.0f), {});
  ground->transform.axis = {1, 0, 0};
  ground->transform.angle = -std::numbers::pi_v<float> / 2;
  ground->texture = makeCheckerboard(12, 12);
  ground->castsShadow = false;
  ground->planarShadowReceiver = true;  // planar shadows fall on it
  scene.add(std::move(ground));

  // The lamp. Heights: base 0.3, joint 1 at 0.3, rod 1 of 1.6, rod 2 of 1.4.
  auto lamp = std::make_unique<Object>();
  lamp->name = "lamp";
  lamp->add(part(luxo::kBase, rod, baseMaterial, {1.0f, 0.15f, 1.0f}, {0, 0.15f, 0}));

  auto joint1 = std::make_unique<Joint>(Joint::Motion::Turn, glm::vec3(0.15f, 1.0f, 0.1f), 0.0f, 0.45f);
  joint1->name = luxo::kJoint1;
  joint1->transform.translation = {0, 0.3f, 0};
  joint1->add(part("joint1.sphere", sphere, metal, glm::vec3(0.18f), {}));
  joint1->add(part("rod1", rod, enamel, {0.07f, 0.8f, 0.07f}, {0, 0.8f, 0}));

  auto joint2 = std::make_unique<Joint>(Joint::Motion::Swing, glm::vec3(1.0f, 0.25f, 0.35f), 0.55f, 0.8f, 0.35f);
  joint2->name = luxo::kJoint2;
  joint2->transform.translation = {0, 1.6f, 0};
  joint2->add(part("joint2.sphere", sphere, metal, glm::vec3(0.15f), {}));
  joint2->add(part("rod2", rod, enamel, {0.06f, 0.7f, 0.06f}, {0, 0.7f, 0}));

  auto joint3 = std::make_unique<Joint>(Joint::Motion::Swing, glm::vec3(0.3f, 0.2f, 1.0f), 2.0f, 1.3f, 0.3f, 1.0f);
  joint3->name = luxo::kJoint3;
  joint3->transform.translation = {0, 1.4f, 0};
  joint3->add(part("joint3.sphere", sphere, metal, glm::vec3(0.13f), {}));
  Object& shade = joint3->add(part(luxo::kShade, shadeGeometry, shadeMaterial, glm::vec3(0.4f), {0, 0.05f, 0}));

  // The lamp's light sits at the paraboloid's focus and shines along its axis, through the cone
  // that the rim subtends from the focus; the shade itself is its housing.
  Light lamplight;
  lamplight.La = glm::vec3(0.05f);
  lamplight.Le = glm::vec3(1.0f, 0.92f, 0.75f);
  lamplight.mount.object = &shade;
  lamplight.mount.localPosition = {0.0f, float(Paraboloid::focusHeight()), 0.0f, 1.0f};
  lamplight.mount.localAxis = {0, 1, 0};
  lamplight.mount.localRim = {float(shadeSurface->rimRadius()), float(shadeSurface->rimRadius() * shadeSurface->rimRadius()), 0};
  lamplight.coneCos = 0.0f;  // replaced from the hierarchy each frame
  if (options.lampShadow == LampShadow::Map) {
    lamplight.coneTest = false;  // the cone only frames the map
    lamplight.shadow = ShadowTechnique::Map;
  } else {
    lamplight.mount.housing = &shade;
  }
  scene.lights.push_back(lamplight);
  // The second point light and the ambient light.
  Light second{glm::vec3(0.12f), glm::vec3(0.45f, 0.45f, 0.55f), glm::vec4(-4.0f, 7.0f, 3.0f, 1.0f)};
  second.shadow = options.shadows;
  scene.lights.push_back(second);
  scene.shadowPlane = {0.0f, 1.0f, 0.0f, 0.0f};  // the ground, y = 0

  joint2->add(std::move(joint3));
  joint1->add(std::move(joint2));
  lamp->add(std::move(joint1));
  scene.add(std::move(lamp));

  if (options.glass) {
    // A pane of glass standing on the ground in front of the lamp: drawn in the blended pass.
    auto glass = part(luxo::kGlass, std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false),
                      Material{glm::vec3(0.1f, 0.15f, 0.2f), glm::vec3(0.5f, 0.75f, 0.95f), glm::vec3(0.8f), 80.0f, 0.4f},
                      {1.2f, 0.9f, 1.0f}, {1.6f, 0.9f, 1.2f});
    glass->transform.axis = {0, 1, 0};
    glass->transform.angle = 0.9f;
    glass->castsShadow = false;
    scene.add(std::move(glass));
  }
  scene.animate(0.0, options.time);
  return scene;
}

}  // namespace motorka
