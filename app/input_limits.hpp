#pragma once
// What files from strangers may make motorka do (docs/reliability.md, "Files from strangers"):
// --allow-path DIR (also MOTORKA_ALLOW_PATHS, colon-separated), --max-triangles N, --max-memory SIZE.
// The same options on render, demo and bench.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace motorka::app {

struct InputLimitOptions {
  std::vector<std::string> allowPaths;
  std::string maxTriangles;  // empty: the default
  std::string maxMemory;     // empty: the default
};

void addInputLimitOptions(CLI::App& command, InputLimitOptions& options);
// Sets the process-wide folders and budget (image/input_paths.hpp, scene/work_budget.hpp).
// Throws std::invalid_argument for a folder that does not exist or a figure that is not one.
void applyInputLimits(const InputLimitOptions& options);

}  // namespace motorka::app
