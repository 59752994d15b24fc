#pragma once
// `motorka check SUITE`: frame tests against golden images (docs/check.md).
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace motorka::app {

struct CheckOptions {
  std::string suite;
  std::string out = "check-report";
  std::string update;  // "": none; "failing" (--update) or "all" (--update=all)
  std::string shard;   // "K/N"
  std::vector<std::string> merge;
  int jobs = 2;
};

void addCheckCommand(CLI::App& app, CheckOptions& options);
int runCheck(const GlobalOptions& global, const CheckOptions& options);

}  // namespace motorka::app
