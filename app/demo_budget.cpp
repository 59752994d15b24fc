#include "demo_budget.hpp"

#include "image/error_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace motorka::app {

glm::vec3 choiceColour(ShadingMode mode, int n) {
  const glm::vec3 hue = mode == ShadingMode::Gouraud ? glm::vec3(1.0f, 0.45f, 0.1f)
                        : mode == ShadingMode::Phong ? glm::vec3(0.2f, 0.45f, 1.0f)
                                                     : glm::vec3(0.2f, 0.8f, 0.3f);
  if (n <= 0) return 0.4f * hue + glm::vec3(0.3f);  // a mesh: no N to show
  const float fine = float(std::clamp(std::log2(double(n) / 4.0) / 7.0, 0.0, 1.0));  // N 4: 0, N 512: 1
  return hue * (0.2f + 0.8f * fine);
}

void DemoBudget::update(render::Renderer& headless, Scene& scene, uint32_t width, uint32_t height, double maxFlip, bool measure,
                        double time) {
  if (!planner_) {
    planner_ = std::make_unique<budget::BudgetRenderer>(headless, budget::BudgetSettings{maxFlip});
    measure = true;
  }
  planner_->setMaxFlip(maxFlip);
  frame_ = measure ? planner_->render(scene, width, height, {}, true) : planner_->plan(scene, width, height);
  if (frame_.measuredFlip >= 0) {
    measuredFlip_ = frame_.measuredFlip;
    predictedAtMeasure_ = frame_.predictedFlip;
    measuredAt_ = time;
    std::printf("error budget: %g, mean FLIP %.5f measured (%.5f predicted) at t = %.17g s, %dx%u\n", maxFlip, measuredFlip_,
                predictedAtMeasure_, time, int(width), height);
    std::fflush(stdout);
  }
}

std::optional<ErrorMapResult> DemoBudget::measuredMap() const {
  if (frame_.measuredFlip < 0 || frame_.flip.perPixel.empty()) return std::nullopt;
  return ErrorMapResult{errorMap(frame_.flip, frame_.reference.width, frame_.reference.height), frame_.flip.mean};
}

void DemoBudget::reset() {
  planner_.reset();
  frame_ = {};
  measuredFlip_ = -1;
}

std::vector<std::string> DemoBudget::status() const {
  std::vector<std::string> lines;
  if (!planner_) return lines;
  char line[200];
  std::snprintf(line, sizeof line, "predicted %.5f now", frame_.predictedFlip);
  lines.push_back(line);
  if (measuredFlip_ >= 0) {
    std::snprintf(line, sizeof line, "measured %.5f at t = %.2f s (%.5f predicted)", measuredFlip_, measuredAt_, predictedAtMeasure_);
    lines.push_back(line);
  }
  for (const budget::ObjectChoice& c : frame_.objects) {
    const char* mode = shadingModeName(c.mode);
    std::snprintf(line, sizeof line, "%s: %s %s", c.name.c_str(), mode, c.n > 0 ? ("N " + std::to_string(c.n)).c_str() : "mesh");
    lines.push_back(line);
  }
  return lines;
}

std::string DemoBudget::summary() const {
  if (!planner_) return "";
  char line[160];
  std::snprintf(line, sizeof line, "error budget %g: mean FLIP %.5f measured at t = %.17g s", frame_.maxFlip, measuredFlip_, measuredAt_);
  return line;
}

void DemoBudget::paint(Scene& scene) {
  const std::vector<DrawItem> draws = scene.collectDraws();
  if (draws.size() != frame_.objects.size()) return;  // the plan is of another frame's draws
  // Lit as the scene lights it, the colours would be as dark as its ambient light: the ambient
  // term alone brings each to 60% of its colour, the lights' diffuse shading adds the shapes.
  float ambient = 0;
  for (const Light& l : scene.lights) ambient += (l.La.r + l.La.g + l.La.b) / 3.0f;
  const float lift = 0.6f / std::max(ambient, 0.05f);
  for (size_t i = 0; i < draws.size(); ++i) {
    auto* object = const_cast<Object*>(draws[i].object);  // the demo's own scene
    saved_.push_back({object, object->material, object->texture});
    const glm::vec3 colour = choiceColour(frame_.objects[i].mode, frame_.objects[i].n);
    object->material.ka = glm::min(colour * lift, glm::vec3(1.0f));
    object->material.kd = 0.5f * colour;
    object->material.ks = glm::vec3(0.0f);
    object->texture = nullptr;
  }
}

void DemoBudget::restore() {
  for (const Saved& s : saved_) {
    s.object->material = s.material;
    s.object->texture = s.texture;
  }
  saved_.clear();
}

}  // namespace motorka::app
