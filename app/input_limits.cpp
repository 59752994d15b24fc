#include "input_limits.hpp"

#include "image/input_paths.hpp"
#include "scene/work_budget.hpp"

#include <cstdlib>
#include <stdexcept>

namespace motorka::app {

void addInputLimitOptions(CLI::App& command, InputLimitOptions& options) {
  command.add_option("--allow-path", options.allowPaths,
                     "A folder that files may name files in, besides their own folder and the working directory "
                     "(repeatable; also MOTORKA_ALLOW_PATHS, colon-separated)")
      ->type_name("DIR");
  command.add_option("--max-triangles", options.maxTriangles,
                     "Refuse a scene that draws more triangles per frame (default " + std::to_string(kDefaultMaxTriangles) +
                         "; 0: no bound)")
      ->type_name("N");
  command.add_option("--max-memory", options.maxMemory,
                     "Refuse a scene whose meshes, textures and buffers take more host memory, estimated before they are "
                     "made (512M, 2G; default: half the machine's memory)")
      ->type_name("SIZE");
}

void applyInputLimits(const InputLimitOptions& options) {
  try {
    if (const char* env = std::getenv("MOTORKA_ALLOW_PATHS"); env && *env) allowInputFolders(env);
  } catch (const InputPathError& e) {
    throw std::invalid_argument(std::string("MOTORKA_ALLOW_PATHS: ") + e.what());
  }
  for (const std::string& folder : options.allowPaths) {
    try {
      allowInputFolder(folder);
    } catch (const InputPathError& e) {
      throw std::invalid_argument(std::string("--allow-path: ") + e.what());
    }
  }
  WorkBudget budget = processWorkBudget();
  if (!options.maxTriangles.empty()) {
    const std::string& t = options.maxTriangles;
    if (t.find_first_not_of("0123456789") != std::string::npos || t.size() > 18) {
      throw std::invalid_argument("--max-triangles: '" + t + "' is not a whole number of triangles (0: no bound)");
    }
    budget.maxTriangles = std::stoull(t);
  }
  if (!options.maxMemory.empty()) {
    try {
      budget.maxBytes = parseMemorySize(options.maxMemory);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--max-memory: ") + e.what());
    }
    if (budget.maxBytes == 0) throw std::invalid_argument("--max-memory: must be more than 0 bytes");
  }
  setProcessWorkBudget(budget);
}

}  // namespace motorka::app
