#pragma once
// A window surface from a GLFW window, for ContextOptions::surface. The window is passed as an
// opaque pointer (a GLFWwindow*) so callers need no Vulkan header.
#include "gpu/context.hpp"

namespace motorka::gpu {

SurfaceSource glfwSurfaceSource(void* glfwWindow);

}  // namespace motorka::gpu
