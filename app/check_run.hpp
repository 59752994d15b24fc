#pragma once
// `motorka check`'s work: each case rendered as `render` would draw it, compared with its golden
// by FLIP, its images written under the report's folder, the golden written where asked.
#include "check_suite.hpp"
#include "image/flip_stats.hpp"
#include "options.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace motorka::app {

enum class CaseStatus { Passed, Failed, NoGolden, Error };
const char* caseStatusName(CaseStatus status);  // "passed", "failed", "no golden", "error"

struct CaseResult {
  std::string name;
  CaseStatus status = CaseStatus::Error;
  std::string message;               // why it failed ("mean FLIP 0.0021 > 0.001; ..."), the error, or empty
  std::vector<std::string> exceeded;  // each threshold it is over
  bool compared = false;             // stats hold a comparison with the golden
  FlipStats stats;
  FlipThresholds thresholds;
  uint32_t width = 0, height = 0, goldenWidth = 0, goldenHeight = 0;
  std::string golden;                // the golden's path, as the report names it
  std::string command;               // the render command line that draws the new frame
  std::string drawnWith;             // "phong, N = 32, 17984 triangles" or the budget's line
  double seconds = 0;                // rendering, comparing and writing it
  std::string updated;               // the golden written over (--update), or the new frame beside a missing one
  // Under the report's folder (empty: not written): images/NAME.new.png, .golden.png, .flip.png
  std::string newImage, goldenImage, flipImage;
};

enum class UpdateGoldens { None, Failing, All };

struct CheckRunOptions {
  std::filesystem::path out;  // the report's folder
  UpdateGoldens update = UpdateGoldens::None;
  int jobs = 2;               // cases compared and written while the next renders
  bool verbose = false;
};

// Renders the cases at `indices` of the suite, on one device. Throws only for what stops every
// case (the device); a case's own error is its result.
std::vector<CaseResult> runCases(const GlobalOptions& global, const CheckSuite& suite, const std::vector<size_t>& indices,
                                 const CheckRunOptions& options, std::string& deviceName, std::string& driver,
                                 size_t& validationMessages);

}  // namespace motorka::app
