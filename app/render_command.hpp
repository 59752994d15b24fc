#pragma once
// `motorka render`: a headless frame to a PNG.
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <string>

namespace motorka::app {

struct RenderOptions {
  std::string out = "motorka.png";
  std::string size = "600x600";  // the course's default window
  int tessellation = 64;
};

void addRenderCommand(CLI::App& app, RenderOptions& options);
int runRender(const GlobalOptions& global, const RenderOptions& options);

}  // namespace motorka::app
