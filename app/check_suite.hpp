#pragma once
// A frame-test suite (`motorka check SUITE`, docs/check.md, docs/check.schema.json): cases, each a
// `render` command's options without the dashes, a golden image and the FLIP thresholds it is held
// to; "defaults" gives any of these to every case. Paths are relative to the suite's folder.
#include "image/flip_stats.hpp"
#include "render_command.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace motorka::app {

struct CheckCase {
  std::string name;
  // ("--scene", "examples/frame_tests/scenes/shelf.json"), ...: render's options in the suite's
  // order, defaults first, paths resolved against the suite's folder; a flag has an empty value.
  std::vector<std::pair<std::string, std::string>> renderArgs;
  RenderCommandOptions options;  // renderArgs as render's command line reads them (readSuite parses them once)
  std::filesystem::path golden;  // resolved
  FlipThresholds thresholds;     // none given anywhere: maxMean 0 (the frame must equal its golden)
};

struct CheckSuite {
  std::string file;  // as given
  std::string name;  // "name", else the file's stem
  std::vector<CheckCase> cases;
};

// Reads and checks the whole suite before anything is drawn: each case's options are parsed by
// render's own command line. Throws scenefile::SceneFileError ("FILE:LINE:COLUMN: cases[1].tess: ...").
CheckSuite readSuite(const std::string& file);

// ("--tess", "32"), ("--glass", "") ...: parsed and checked by render's own command line (throws
// CLI::ParseError); the options of a sequence or a file (--out, --frames, ...) are refused.
RenderCommandOptions parseRenderArgs(const std::vector<std::pair<std::string, std::string>>& args);

// "motorka render --scene luxo --size 320x240 ... --out OUT": the command that draws the case's frame.
std::string caseRenderCommand(const CheckCase& c, const std::string& out);

}  // namespace motorka::app
