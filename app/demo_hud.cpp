#include "demo_hud.hpp"

#include "demo_input.hpp"
#include "render/renderer.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <iterator>
#include <cstdio>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <vector>

namespace motorka::app {
namespace {

constexpr size_t kSamples = 240;  // about 4 s at 60 frames per second

struct Percentiles {
  float p50 = 0, p95 = 0;
};

Percentiles percentiles(const std::deque<float>& samples) {
  if (samples.empty()) return {};
  std::vector<float> sorted(samples.begin(), samples.end());
  std::sort(sorted.begin(), sorted.end());
  auto at = [&](double q) { return sorted[std::min(sorted.size() - 1, size_t(q * double(sorted.size())))]; };
  return {at(0.5), at(0.95)};
}

void push(std::deque<float>& samples, double value) {
  samples.push_back(float(value));
  if (samples.size() > kSamples) samples.pop_front();
}

void graph(const char* label, const std::deque<float>& samples) {
  std::vector<float> values(samples.begin(), samples.end());
  const Percentiles p = percentiles(samples);
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "p50 %.2f ms  p95 %.2f ms", double(p.p50), double(p.p95));
  const float top = values.empty() ? 1.0f : std::max(1.0f, 1.25f * *std::max_element(values.begin(), values.end()));
  ImGui::PlotLines(label, values.data(), int(values.size()), 0, overlay, 0.0f, top, ImVec2(240, 48));
}

constexpr ImGuiWindowFlags kLabelFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                         ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;

// The shading mode and the split view's modes.
void shadingControls(DemoState& s) {
  int mode = int(s.shading);
  const char* names[] = {"Gouraud", "Phong", "NPR", "PBR"};
  const ShadingMode modes[] = {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr, ShadingMode::Pbr};
  constexpr int kModes = int(std::size(modes));
  for (int i = 0; i < kModes; ++i) {
    if (i) ImGui::SameLine();
    if (ImGui::RadioButton(names[i], int(modes[i]) == mode)) s.shading = modes[i], s.shadingChosen = true;
  }
  ImGui::TextUnformatted("split view:");
  for (int i = 0; i < kModes; ++i) {
    ImGui::SameLine();
    bool on = std::find(s.split.begin(), s.split.end(), modes[i]) != s.split.end();
    const std::string id = std::string(names[i]) + "##split";
    if (ImGui::Checkbox(id.c_str(), &on)) {
      std::vector<ShadingMode> next;
      for (ShadingMode m : modes)
        if ((m == modes[i]) ? on : std::find(s.split.begin(), s.split.end(), m) != s.split.end()) next.push_back(m);
      if (next.size() <= render::kMaxSplitParts) s.split = next;  // a fourth is not taken
    }
  }
}

// N, or a target error in pixels.
void tessellationControls(DemoState& s) {
  bool adaptive = s.targetError.has_value();
  if (ImGui::Checkbox("target error", &adaptive)) {
    s.targetError = adaptive ? std::optional<double>(0.5) : std::nullopt;
    s.rebuild = true;
  }
  if (adaptive) {
    float e = float(*s.targetError);
    if (ImGui::SliderFloat("pixels", &e, 0.05f, 4.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) s.targetError = e, s.rebuild = true;
  } else if (ImGui::SliderInt("N", &s.tessellation, 2, 512, "%d", ImGuiSliderFlags_Logarithmic)) {
    s.tessellationChosen = s.rebuild = true;
  }
}

// The error budget: on or off, its mean FLIP (applied when the slider is let go: each new budget
// is measured against the reference), what it predicts and measured, and the false-colour view.
void budgetControls(DemoState& s, const std::vector<std::string>& status) {
  bool on = s.maxFlip.has_value();
  if (ImGui::Checkbox("error budget", &on)) setBudget(s, on ? std::optional<double>(kDefaultBudget) : std::nullopt);
  if (!on) return;
  ImGui::SameLine();
  ImGui::SliderFloat("mean FLIP", &s.maxFlipSlider, float(kLeastBudget), float(kMostBudget), "%.4f", ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit()) setBudget(s, double(s.maxFlipSlider));
  ImGui::Checkbox("what each object got (V)", &s.budgetView);
  for (size_t i = 0; i < status.size(); ++i) {
    if (i > 0 && !s.budgetView) break;  // the objects' lines with the view
    ImGui::TextUnformatted(status[i].c_str());
  }
}

// The tessellation (N or a target error), the shadows and, for LuxoGrandpa, its lamp and glass.
void sceneControls(DemoState& s, bool luxo) {
  if (s.maxFlip) {
    ImGui::TextDisabled("N: the budget's, per object");
  } else {
    tessellationControls(s);
  }
  const char* shadowNames[] = {"the scene's", "none", "planar", "map"};
  const ShadowTechnique techniques[] = {ShadowTechnique::None, ShadowTechnique::None, ShadowTechnique::Planar, ShadowTechnique::Map};
  int shadow = 0;
  for (int i = 1; i < 4; ++i)
    if (s.shadows && *s.shadows == techniques[i]) shadow = i;
  if (ImGui::Combo("shadows", &shadow, shadowNames, 4)) {
    s.shadows = shadow == 0 ? std::nullopt : std::optional(techniques[shadow]);
    s.rebuild = true;
  }
  if (luxo) {
    bool lampMap = s.lampShadow == LampShadow::Map;
    if (ImGui::Checkbox("lamp's shadow map", &lampMap)) s.lampShadow = lampMap ? LampShadow::Map : LampShadow::Cone, s.rebuild = true;
    ImGui::SameLine();
    if (ImGui::Checkbox("glass", &s.glass)) s.rebuild = true;
  }
}

}  // namespace

DemoHud::DemoHud(GLFWwindow* window, gpu::Context& ctx) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
  ImGui::StyleColorsDark();
  // Installs ImGui's GLFW callbacks, which call the demo's own (set before) after ImGui's.
  ImGui_ImplGlfw_InitForVulkan(window, true);
  overlay_ = std::make_unique<render::Overlay>(ctx);
}

DemoHud::~DemoHud() {
  overlay_.reset();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool DemoHud::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }

void DemoHud::build(DemoState& s, const HudFrame& frame, double& time) {
  if (frame.stats.gpuMilliseconds >= 0) push(gpuMs_, frame.stats.gpuMilliseconds);
  if (frame.frameMs > 0) push(frameMs_, frame.frameMs);
  overlay_->newFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  rectangles_.clear();
  drawLabels(frame);
  if (frame.errorProgress >= 0 || (!frame.errorStatus.empty() && !s.hud)) drawErrorStatus(frame);
  if (s.hud) drawPanel(s, frame, time);
  ImGui::Render();
}

void DemoHud::remember() {
  const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  char rect[64];
  std::snprintf(rect, sizeof rect, "%s%d,%d,%d,%d", rectangles_.empty() ? "" : ";", int(at.x), int(at.y),
                int(size.x + 0.999f), int(size.y + 0.999f));
  rectangles_ += rect;
}

void DemoHud::drawLabels(const HudFrame& frame) {
  for (size_t i = 0; i < frame.labels.size(); ++i) {
    ImGui::SetNextWindowPos(ImVec2(float(frame.labels[i].x + 8), ImGui::GetIO().DisplaySize.y - 40.0f));
    ImGui::SetNextWindowBgAlpha(0.6f);
    const std::string id = "##part" + std::to_string(i);
    ImGui::Begin(id.c_str(), nullptr, kLabelFlags);
    ImGui::TextUnformatted(frame.labels[i].text.c_str());
    remember();
    ImGui::End();
  }
}

void DemoHud::drawErrorStatus(const HudFrame& frame) {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 290.0f, 10.0f));
  ImGui::SetNextWindowBgAlpha(0.7f);
  ImGui::Begin("##error", nullptr, kLabelFlags);
  if (frame.errorProgress >= 0) {
    ImGui::TextUnformatted("ray-casting the reference frame");
    ImGui::ProgressBar(float(frame.errorProgress), ImVec2(260, 0));
  } else {
    ImGui::TextUnformatted(frame.errorStatus.c_str());
  }
  remember();
  ImGui::End();
}

void DemoHud::drawPanel(DemoState& s, const HudFrame& frame, double& time) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("motorka", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove);
  if (!gpuMs_.empty()) graph("GPU", gpuMs_);
  graph("frame", frameMs_);
  const render::FrameStats& f = frame.stats;
  ImGui::Text("%zu triangles, %zu draws, CPU %.2f ms", f.triangles, f.drawCalls, f.cpuMilliseconds);
  if (f.shadowViews + f.shadowViewsSkipped > 0) {
    ImGui::Text("shadow views %zu (%ux%u), %zu skipped", f.shadowViews, f.shadowMapSize, f.shadowMapSize, f.shadowViewsSkipped);
  } else {
    ImGui::TextUnformatted("no shadow maps");
  }
  ImGui::Separator();
  shadingControls(s);
  budgetControls(s, frame.budget);
  sceneControls(s, frame.luxo);
  ImGui::Checkbox("reversed-Z depth", &s.reversedDepth);
  ImGui::SameLine();
  ImGui::Checkbox("vsync", &s.vsync);
  ImGui::Checkbox("pause", &s.paused);
  float t = float(time);
  if (ImGui::SliderFloat("time", &t, 0.0f, float(frame.timeSpan), "%.2f s")) time = t;
  if (ImGui::Button(s.showErrorMap ? "back to the frame (E)" : "error map (E)")) s.errorMapWanted = true;
  if (!frame.errorStatus.empty()) {
    ImGui::SameLine();
    ImGui::TextUnformatted(frame.errorStatus.c_str());
  }
  ImGui::TextDisabled("H: hide, 1/2/3, +/-, B, [/], V, S, P, E, F12, Esc");
  remember();
  ImGui::End();
}

}  // namespace motorka::app
