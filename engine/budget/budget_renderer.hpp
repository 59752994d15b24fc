#pragma once
// An error budget for the whole frame (--max-flip E): each object's shading mode (Gouraud or
// Phong), its tessellation and the frame's shadow density are chosen so that the frame's mean
// FLIP against the ray-cast reference is at most E, at the least predicted device time; and the
// frame proves it. docs/budget.md has the model, the planner and the figures.
//
// A measured frame: the reference is cast once; the first time, the scene is drawn whole in each
// mode at two tessellations (the calibration: every object's error at two points, and the device's
// cost per triangle and per pixel from the four frames' GPU times); then plan -> render -> FLIP ->
// attribute the error to objects (budget/flip_attribution.hpp) -> refit each object's model with
// its measured share (budget/error_model.hpp) -> plan again, until the measured mean is within E.
// A frame planned without measuring uses the models as the measured frames left them.
#include "budget/allocation.hpp"
#include "budget/cost_model.hpp"
#include "budget/error_model.hpp"
#include "image/flip.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace motorka::budget {

// The tessellations the planner chooses among, and the benchmark's uniform rows: N stepped by
// about sqrt(2), so that a budget's gain is the per-object choice, not the coarseness of the steps.
inline constexpr std::array<int, 15> kTessellationLadder{4, 6, 8, 11, 16, 23, 32, 45, 64, 91, 128, 181, 256, 362, 512};

struct BudgetSettings {
  double maxFlip = 0.003;  // E: the frame's mean FLIP against the reference, at most
  int maxPlans = 6;        // plans rendered and measured before the finest frame is tried instead
  double refineSeconds = 2.4;  // once a plan has met E, none is tried past this much planning (the reference and
                               // the calibration included): a frame within 3 s at 640x480 on 2 cores
  double aim = 0.85;       // the first plan aims at this share of E: the model is not the measurement
  bool chooseShadowDensity = true;  // with shadow maps sized by the rule: try half and double the density
  // Set: plan with these costs instead of those fitted from the calibration's GPU times (timings
  // vary from run to run; plans from given costs and lavapipe's errors are the same every run).
  std::optional<CostModel> costs;
};

struct ObjectChoice {
  std::string name;
  ShadingMode mode;
  int n = 0;               // its tessellation (the larger of N and M); 0: a mesh
  bool modeKept = false, nKept = false;  // the scene's own choice, not the budget's
  size_t triangles = 0;
  size_t pixels = 0;       // pixels whose centre sees it in the reference (planned frames: estimated)
  double predicted = 0;    // its predicted share of the mean FLIP
  double measured = -1;    // its measured share (attributed); < 0: the frame was not measured
  double predictedMs = 0;  // its predicted share of the device time
};

struct BudgetFrame {
  Image8 image;
  double maxFlip = 0;
  double predictedFlip = 0;
  double measuredFlip = -1;  // < 0: planned from the model, not measured
  bool met = false;          // measured (or, unmeasured, predicted) mean FLIP <= maxFlip
  double shadowDensity = 1;  // the shadow maps' texels per screen pixel it was drawn with
  std::vector<ObjectChoice> objects;  // in draw order
  double background = 0;     // error no object was within reach of (flip_attribution.hpp)
  int renders = 0, plans = 0;
  double referenceSeconds = 0, planSeconds = 0;  // casting the reference; planning in all (reference included)
  double predictedMs = 0, gpuMs = -1;            // the plan's device time, and the frame's as measured
  double finestFlip = -1;    // when not met: the measured error of the finest frame tried
  FlipResult flip;           // the frame against the reference (measured frames)
  Image8 reference;          // the reference (measured frames)
};

class BudgetRenderer {
 public:
  using Progress = std::function<void(const std::string&)>;
  BudgetRenderer(render::Renderer& renderer, BudgetSettings settings);
  ~BudgetRenderer();

  // Plans and draws `scene` as posed (animate it first), changing its objects' modes and
  // geometries to the plan's (they stay so: later renders of the scene draw the same choice).
  // measure false: planned from the models alone, unless some object has not been measured yet.
  BudgetFrame render(Scene& scene, uint32_t width, uint32_t height, const render::RenderOptions& options = {}, bool measure = true,
                     const Progress& progress = {});

  // Plans `scene` from the models alone and leaves the plan in it, drawing nothing (for a window
  // that draws the frame itself); until every object has been measured, render(measure) instead.
  BudgetFrame plan(Scene& scene, uint32_t width, uint32_t height, const render::RenderOptions& options = {});

  void setMaxFlip(double maxFlip);
  double maxFlip() const;
  const CostModel& costModel() const;
  bool calibrated() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// One line per object: "name: phong N = 23 (4,232 triangles): 0.00041 predicted, 0.00037 measured".
std::string describeChoices(const BudgetFrame& frame);

}  // namespace motorka::budget
