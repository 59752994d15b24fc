// libFuzzer target: every text parser of the command line (sizes, frame ranges, shading modes,
// output patterns, shards of frame ranges, the numbers --time and --fps as CLI11 converts and motorka checks them,
// and --max-memory's sizes)
// accepts its input or refuses it with std::invalid_argument, and nothing else.
#include "options.hpp"
#include "scene/work_budget.hpp"

#include <CLI/CLI.hpp>
#include <cmath>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  using namespace motorka::app;
  try {
    if (data[0] == 0xFF) {  // --max-memory's sizes: a count of bytes below 2^63, or std::invalid_argument
      if (motorka::parseMemorySize(text) >= (uint64_t(1) << 63)) __builtin_trap();
      return 0;
    }
    switch (data[0] % 6) {
      case 0: {
        Size s = parseSize(text);
        if (s.width < 1 || s.height < 1 || s.width > kMaxImageSide || s.height > kMaxImageSide) __builtin_trap();
        break;
      }
      case 1: {
        FrameRange r = parseFrameRange(text);
        if (r.first < 0 || r.first >= r.end) __builtin_trap();
        break;
      }
      case 2: parseShading(text); break;
      case 4: {
        // "TIME\nFPS" as the command line converts them, then checked as runRender checks them.
        size_t cut = text.find('\n');
        double time = 0, fps = 0;
        if (cut == std::string::npos || !CLI::detail::lexical_cast(text.substr(0, cut), time) ||
            !CLI::detail::lexical_cast(text.substr(cut + 1), fps)) {
          break;
        }
        checkTimeAndFps(time, fps);
        if (!std::isfinite(time) || !(fps > 0 && fps <= kMaxFps)) __builtin_trap();
        break;
      }
      case 5: {
        // "A:B\nK/N": shard K's block lies in the range and ends where shard K + 1's begins.
        size_t cut = text.find('\n');
        if (cut == std::string::npos) break;
        FrameRange r = parseFrameRange(text.substr(0, cut));
        Shard s = parseShard(text.substr(cut + 1));
        if (s.index < 1 || s.index > s.count) __builtin_trap();
        FrameRange mine = shardFrames(r, s);
        if (mine.first < r.first || mine.end > r.end || mine.first > mine.end) __builtin_trap();
        if (s.index == 1 && mine.first != r.first) __builtin_trap();
        if (s.index == s.count && mine.end != r.end) __builtin_trap();
        if (s.index < s.count && shardFrames(r, {s.index + 1, s.count}).first != mine.end) __builtin_trap();
        break;
      }
      case 3: {
        checkFramePattern(text);
        std::string name = formatFrame(text, int64_t(size) * 7919);
        if (name.empty()) __builtin_trap();
        break;
      }
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
