#pragma once
// The Vulkan context's options from the command line's global options and the environment.
#include "gpu/context.hpp"
#include "options.hpp"

namespace motorka::app {

// MOTORKA_DEVICE / MOTORKA_VALIDATION first, then --device / --validation / --verbose on top.
gpu::ContextOptions contextOptions(const GlobalOptions& global);

// The pipeline cache file: MOTORKA_PIPELINE_CACHE (a path, or "off"), else the per-user default.
std::string pipelineCachePath(const gpu::Context& ctx);

}  // namespace motorka::app
