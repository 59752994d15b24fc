#pragma once
// The demo's keys and mouse, and the scripted session's steps: what they change in DemoState
// (docs/demo.md lists the controls).
#include "demo_state.hpp"

#include <cstdint>

struct GLFWwindow;

namespace motorka::app {

// Routes the window's keys, buttons, cursor and scroll wheel into `state`, which must outlive it.
void attachInput(GLFWwindow* window, DemoState& state);

// The scripted session (--script): what happens before frame `frame` is drawn (resizes, a
// minimize and restore, vsync off and on again, a shading switch).
void scriptStep(GLFWwindow* window, DemoState& state, int64_t frame);

}  // namespace motorka::app
