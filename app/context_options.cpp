#include "context_options.hpp"

namespace motorka::app {

gpu::ContextOptions contextOptions(const GlobalOptions& global) {
  gpu::ContextOptions options = gpu::optionsFromEnvironment();
  options.verbose = global.verbose;
  options.validation = options.validation || global.validation;
  if (!global.device.empty()) options.device = global.device;
  return options;
}

}  // namespace motorka::app
