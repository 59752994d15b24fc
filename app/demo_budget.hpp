#pragma once
// The demo's error budget (B, [ and ], the overlay's slider): each frame planned from the model
// (budget/budget_renderer.hpp) on the demo's headless renderer, measured against the reference
// when the budget is set or changed, its predicted and measured FLIP for the overlay, and the
// false-colour view (V): each object drawn in its mode's hue (Gouraud orange, Phong blue, NPR
// green, grey for a mesh), brighter for a finer N.
#include "budget/budget_renderer.hpp"
#include "demo_views.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace motorka::app {

glm::vec3 choiceColour(ShadingMode mode, int n);

class DemoBudget {
 public:
  // Plans `scene` (posed for this frame) for `maxFlip`; `measure`: prove it against the reference
  // first (a second or so on lavapipe at 800x600), else plan from the model alone.
  void update(render::Renderer& headless, Scene& scene, uint32_t width, uint32_t height, double maxFlip, bool measure, double time);
  void reset();  // the scene was rebuilt or the budget ended: its objects are not the ones planned
  bool active() const { return planner_ != nullptr; }

  // "budget 0.003: predicted 0.00271, measured 0.00265 (t = 2.50 s)", then a line per object.
  std::vector<std::string> status() const;
  // For the last line the demo prints: the budget, its last measured FLIP and when.
  std::string summary() const;

  // The error map of the frame the last update measured; empty if it planned from the model.
  std::optional<ErrorMapResult> measuredMap() const;

  // Paints each object in its choice's colour for the frame being drawn; restore() puts back
  // their materials and textures (the frame's commands have them by then).
  void paint(Scene& scene);
  void restore();

 private:
  std::unique_ptr<budget::BudgetRenderer> planner_;
  budget::BudgetFrame frame_;
  double measuredFlip_ = -1, predictedAtMeasure_ = -1, measuredAt_ = 0;
  struct Saved {
    Object* object;
    Material material;
    std::shared_ptr<const Texture> texture;
  };
  std::vector<Saved> saved_;
};

}  // namespace motorka::app
