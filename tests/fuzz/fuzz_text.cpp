// libFuzzer target: every text parser of the command line (sizes, frame ranges, shading modes,
// output patterns) accepts its input or refuses it with std::invalid_argument, and nothing else.
#include "options.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  using namespace motorka::app;
  try {
    switch (data[0] % 4) {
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
