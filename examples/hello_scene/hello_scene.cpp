// The course's object tree, three levels deep: a base, an arm turning on it, a ball at the arm's
// tip. Each level is a joint (a transform that its children inherit) holding a visible part, whose
// own scale its children do not inherit. Lit by one point light, rendered headless into a PNG.
// Usage: hello_scene [OUT.png] [ARM_DEGREES] [MAX_FLIP]: with MAX_FLIP, each part's shading and
// tessellation are chosen by the error budget for that mean FLIP against the exact frame.
#include <motorka.hpp>

#include <cstdio>
#include <numbers>
#include <string>

using namespace motorka;

static std::unique_ptr<Object> joint(const std::string& name, glm::dvec3 translation, float degrees = 0.0f) {
  auto object = std::make_unique<Object>();
  object->name = name;
  object->transform.translation = translation;
  object->transform.angle = degrees * std::numbers::pi_v<float> / 180.0f;  // about z
  return object;
}

static std::unique_ptr<Object> part(const std::string& name, glm::vec3 scale, glm::dvec3 translation, glm::vec3 colour) {
  auto object = joint(name, translation);
  object->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 48, 48, /*closed=*/true);
  object->material = {0.2f * colour, colour, glm::vec3(0.4f), 40.0f};  // ka, kd, ks, shininess
  object->transform.scale = scale;
  return object;
}

int main(int argc, char** argv) try {
  const std::string out = argc > 1 ? argv[1] : "hello_scene.png";
  const float degrees = argc > 2 ? std::stof(argv[2]) : 30.0f;

  Scene scene;
  scene.camera.eye = {0.0, 2.0, 6.0};
  scene.camera.lookat = {0.0, 1.2, 0.0};
  scene.lights.push_back({glm::vec3(0.3f), glm::vec3(0.9f), glm::vec4(3.0f, 5.0f, 4.0f, 1.0f)});  // La, Le, position

  auto base = joint("base", {0.0, 0.2, 0.0});
  base->add(part("plate", {1.5f, 0.2f, 1.5f}, {0.0, 0.0, 0.0}, {0.2f, 0.3f, 0.7f}));
  auto arm = joint("arm", {0.0, 0.1, 0.0}, degrees);
  arm->add(part("rod", {0.12f, 1.0f, 0.12f}, {0.0, 1.0, 0.0}, {0.8f, 0.7f, 0.2f}));
  auto tip = joint("tip", {0.0, 2.0, 0.0});
  tip->add(part("ball", glm::vec3(0.35f), {0.0, 0.0, 0.0}, {0.8f, 0.15f, 0.1f}));
  arm->add(std::move(tip));
  base->add(std::move(arm));
  scene.add(std::move(base));

  render::OffscreenRenderer renderer;  // MOTORKA_DEVICE and MOTORKA_VALIDATION=1 are honoured
  if (argc > 3) {
    scene.camera.aspect = 640.0f / 480.0f;
    budget::BudgetRenderer planner(renderer.renderer(), budget::BudgetSettings{std::stod(argv[3])});
    budget::BudgetFrame frame = planner.render(scene, 640, 480);
    writePng(out, frame.image);
    std::printf("hello_scene: wrote %s with mean FLIP %.5f measured, at most %g asked\n%s", out.c_str(), frame.measuredFlip,
                frame.maxFlip, budget::describeChoices(frame).c_str());
    return frame.met && renderer.validationMessages() == 0 ? 0 : 1;
  }
  Image8 image = renderer.render(scene, 640, 480);
  writePng(out, image);
  const render::FrameStats& frame = renderer.lastFrame();
  std::printf("hello_scene: wrote %s (%ux%u, %zu draws, %zu triangles, %s)\n", out.c_str(), image.width, image.height,
              frame.drawCalls, frame.triangles, renderer.deviceName().c_str());
  return renderer.validationMessages() == 0 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "hello_scene: error: %s\n", e.what());
  return 1;
}
