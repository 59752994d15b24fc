// libFuzzer target: every text parser of the command line (sizes, frame ranges, shading modes,
// output patterns, and the numbers --time and --fps as CLI11 converts and motorka checks them)
// accepts its input or refuses it with std::invalid_argument, and nothing else.
#include "options.hpp"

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
    switch (data[0] % 5) {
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
