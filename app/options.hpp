#pragma once
// Options shared by every subcommand, and the small value parsers the CLI needs.
#include <cstdint>
#include <string>

namespace motorka::app {

struct GlobalOptions {
  bool verbose = false;
  bool validation = false;  // also MOTORKA_VALIDATION=1
  std::string device;       // also MOTORKA_DEVICE
};

struct Size {
  uint32_t width = 0, height = 0;
};

constexpr uint32_t kMaxImageSide = 16384;

// "WxH" with 1 <= W, H <= kMaxImageSide; throws std::invalid_argument with a readable reason.
Size parseSize(const std::string& text);

}  // namespace motorka::app
