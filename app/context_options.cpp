#include "context_options.hpp"

#include "gpu/pipeline.hpp"

#include <cstdlib>

namespace motorka::app {

gpu::ContextOptions contextOptions(const GlobalOptions& global) {
  gpu::ContextOptions options = gpu::optionsFromEnvironment();
  options.verbose = global.verbose;
  options.validation = options.validation || global.validation;
  if (!global.device.empty()) options.device = global.device;
  return options;
}

std::string pipelineCachePath(const gpu::Context& ctx) {
  if (const char* env = std::getenv("MOTORKA_PIPELINE_CACHE"); env && *env) {
    return std::string(env) == "off" ? std::string() : std::string(env);
  }
  return gpu::defaultPipelineCachePath(ctx);
}

}  // namespace motorka::app
