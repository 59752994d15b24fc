#include "demo_input.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cmath>

namespace motorka::app {

void setBudget(DemoState& s, std::optional<double> maxFlip) {
  s.maxFlip = maxFlip;
  if (maxFlip) {
    s.maxFlipSlider = float(*maxFlip);
    s.budgetMeasure = true;  // a new budget is proved on the next frame
    if (s.targetError) s.targetError.reset(), s.rebuild = true;  // the budget chooses N itself
  }
}

namespace {

void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    case GLFW_KEY_1: s.shading = ShadingMode::Gouraud, s.shadingChosen = true; break;
    case GLFW_KEY_2: s.shading = ShadingMode::Phong, s.shadingChosen = true; break;
    case GLFW_KEY_3: s.shading = ShadingMode::Npr, s.shadingChosen = true; break;
    case GLFW_KEY_4: s.shading = ShadingMode::Pbr, s.shadingChosen = true; break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      s.tessellation = std::min(512, s.tessellation * 2);
      s.tessellationChosen = s.rebuild = true;
      break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      s.tessellation = std::max(2, s.tessellation / 2);
      s.tessellationChosen = s.rebuild = true;
      break;
    case GLFW_KEY_S: {
      ShadowTechnique now = s.shadows.value_or(ShadowTechnique::Map);
      s.shadows = now == ShadowTechnique::None     ? ShadowTechnique::Planar
                  : now == ShadowTechnique::Planar ? ShadowTechnique::Map
                                                   : ShadowTechnique::None;
      s.rebuild = true;
      break;
    }
    case GLFW_KEY_P: s.paused = !s.paused; break;
    case GLFW_KEY_H: s.hud = !s.hud; break;
    case GLFW_KEY_E: s.errorMapWanted = true; break;
    case GLFW_KEY_B: setBudget(s, s.maxFlip ? std::nullopt : std::optional<double>(kDefaultBudget)); break;
    case GLFW_KEY_LEFT_BRACKET: setBudget(s, std::max(kLeastBudget, s.maxFlip.value_or(2 * kDefaultBudget) / 2)); break;
    case GLFW_KEY_RIGHT_BRACKET: setBudget(s, std::min(kMostBudget, s.maxFlip.value_or(kDefaultBudget / 2) * 2)); break;
    case GLFW_KEY_V: s.budgetView = !s.budgetView; break;
    case GLFW_KEY_F12: s.screenshot = true; break;
    default: break;
  }
}

void onMouseButton(GLFWwindow* window, int button, int action, int) {
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  s.dragging = action == GLFW_PRESS && !s.overlayHasMouse;  // a click on the overlay is not a drag
  glfwGetCursorPos(window, &s.lastX, &s.lastY);
}

void onCursor(GLFWwindow* window, double x, double y) {
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  if (!s.dragging) return;
  s.yaw += (x - s.lastX) * 0.01;
  s.pitch = std::clamp(s.pitch - (y - s.lastY) * 0.01, -1.2, 1.2);
  s.lastX = x;
  s.lastY = y;
}

void onScroll(GLFWwindow* window, double, double dy) {
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  if (s.overlayHasMouse) return;
  s.zoom = std::clamp(s.zoom * std::pow(0.9, dy), 0.2, 5.0);
}

}  // namespace

void attachInput(GLFWwindow* window, DemoState& state) {
  glfwSetWindowUserPointer(window, &state);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onMouseButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
}

void budgetScriptStep(DemoState& s, int64_t frame) {
  if (frame == 2) setBudget(s, 0.01);
  if (frame == 5) setBudget(s, std::min(kMostBudget, *s.maxFlip * 2));
  if (frame == 8) setBudget(s, std::max(kLeastBudget, *s.maxFlip / 2));
  if (frame == 9) s.budgetView = true;
}

void scriptStep(GLFWwindow* window, DemoState& s, int64_t frame) {
  switch (frame) {
    case 6: glfwSetWindowSize(window, 333, 211); break;
    case 12: glfwSetWindowSize(window, 500, 376); break;
    case 18: glfwIconifyWindow(window); break;
    case 19: glfwRestoreWindow(window); break;
    case 22: s.vsync = !s.vsync; break;  // as the overlay's checkbox does: the swapchain's present mode changes
    case 24: s.shading = ShadingMode::Gouraud, s.shadingChosen = true; break;
    case 26: s.vsync = !s.vsync; break;
    case 28: glfwSetWindowSize(window, 401, 299); break;
    default: break;
  }
}

}  // namespace motorka::app
