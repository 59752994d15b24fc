#pragma once
// `motorka bench --compare BASE NEW`: every configuration that both runs measured, its GPU time
// (wall time where a run has no GPU timestamps) tested for a change beyond the noise
// (bench/comparison.hpp) and its FLIP against the reference compared; printed as a table and
// written as compare.md and compare.html.
#include <filesystem>
#include <string>

namespace motorka::app {

struct CompareRequest {
  std::string base, next;         // two bench folders (a run, a shard or a merged folder)
  std::filesystem::path out;      // where compare.md and compare.html go
  double failIfSlower = -1;       // >= 0: exit 1 when a row is slower beyond the noise by more than this percentage
  std::string commandLine;
};

// The exit status: 0, or 1 under failIfSlower.
int compareRuns(const CompareRequest& request);

}  // namespace motorka::app
