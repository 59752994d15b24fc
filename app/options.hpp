#pragma once
// Options shared by every subcommand, and the small value parsers the CLI needs.
#include "scene/shading_model.hpp"

#include <cstdint>
#include <string>

namespace motorka::app {

struct GlobalOptions {
  bool verbose = false;
  bool validation = false;  // also MOTORKA_VALIDATION=1
  std::string device;       // also MOTORKA_DEVICE
  std::string commandLine;  // as the shell would take it back, for the reports
};

struct Size {
  uint32_t width = 0, height = 0;
};

constexpr uint32_t kMaxImageSide = 16384;

// "WxH" with 1 <= W, H <= kMaxImageSide; throws std::invalid_argument with a readable reason.
Size parseSize(const std::string& text);

// "A:B" with 0 <= A < B: frames A to B-1.
struct FrameRange {
  int64_t first = 0, end = 0;
};
FrameRange parseFrameRange(const std::string& text);

// --shard K/N: this run is part K (1-based) of N of a job split over machines. The split is a
// function of K, N and the job alone, so N runs with K = 1..N together do every piece once.
struct Shard {
  int64_t index = 1, count = 1;
  bool whole() const { return count == 1; }
};
Shard parseShard(const std::string& text);  // throws std::invalid_argument with one line
// Frames: N consecutive blocks, their lengths within one of each other (empty when N > frames).
FrameRange shardFrames(FrameRange frames, Shard shard);
// Configurations of a sweep: every N-th, from the K-th (spreads the slow large-N rows evenly).
bool inShard(size_t configuration, Shard shard);

// --time finite, --fps in (0, kMaxFps]; throws std::invalid_argument otherwise.
constexpr double kMaxFps = 10000.0;
void checkTimeAndFps(double time, double fps);

// "gouraud", "phong", "npr" or "pbr".
ShadingMode parseShading(const std::string& text);

// A printf-style pattern with exactly one integer conversion (%d, %04d, ...) and no other
// conversion; throws std::invalid_argument otherwise. formatFrame fills it in.
void checkFramePattern(const std::string& pattern);
std::string formatFrame(const std::string& pattern, int64_t frame);

}  // namespace motorka::app
