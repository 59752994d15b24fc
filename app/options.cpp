#include <cmath>
#include "options.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <stdexcept>

namespace motorka::app {
namespace {

uint64_t parseUnsigned(std::string_view digits, bool& ok) {
  uint64_t value = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  ok = !digits.empty() && ec == std::errc() && end == digits.data() + digits.size();
  return value;
}

uint32_t parseSide(std::string_view digits, const std::string& whole) {
  bool ok = false;
  uint64_t value = parseUnsigned(digits, ok);
  if (!ok) throw std::invalid_argument("size '" + whole + "' is not WxH (for example 640x480)");
  if (value < 1 || value > kMaxImageSide) {
    throw std::invalid_argument("size '" + whole + "': each side must be 1 to " + std::to_string(kMaxImageSide));
  }
  return uint32_t(value);
}

}  // namespace

Size parseSize(const std::string& text) {
  size_t x = text.find_first_of("xX");
  if (x == std::string::npos) throw std::invalid_argument("size '" + text + "' is not WxH (for example 640x480)");
  std::string_view all(text);
  return {parseSide(all.substr(0, x), text), parseSide(all.substr(x + 1), text)};
}

FrameRange parseFrameRange(const std::string& text) {
  size_t colon = text.find(':');
  bool okA = false, okB = false;
  std::string_view all(text);
  uint64_t a = colon == std::string::npos ? 0 : parseUnsigned(all.substr(0, colon), okA);
  uint64_t b = colon == std::string::npos ? 0 : parseUnsigned(all.substr(colon + 1), okB);
  if (!okA || !okB) throw std::invalid_argument("frames '" + text + "' is not A:B (for example 0:48)");
  constexpr uint64_t kMaxFrame = 100'000'000;
  if (a >= b || b > kMaxFrame) {
    throw std::invalid_argument("frames '" + text + "': need A < B <= " + std::to_string(kMaxFrame));
  }
  return {int64_t(a), int64_t(b)};
}

Shard parseShard(const std::string& text) {
  size_t slash = text.find('/');
  bool okK = false, okN = false;
  std::string_view all(text);
  uint64_t k = slash == std::string::npos ? 0 : parseUnsigned(all.substr(0, slash), okK);
  uint64_t n = slash == std::string::npos ? 0 : parseUnsigned(all.substr(slash + 1), okN);
  if (!okK || !okN) throw std::invalid_argument("shard '" + text + "' is not K/N (for example 2/3: the second of three parts)");
  constexpr uint64_t kMaxShards = 100'000;
  if (n < 1 || n > kMaxShards || k < 1 || k > n) {
    throw std::invalid_argument("shard '" + text + "': need 1 <= K <= N <= " + std::to_string(kMaxShards));
  }
  return {int64_t(k), int64_t(n)};
}

FrameRange shardFrames(FrameRange frames, Shard shard) {
  const int64_t length = frames.end - frames.first;  // <= 1e8 frames, N <= 1e5: no overflow
  return {frames.first + length * (shard.index - 1) / shard.count, frames.first + length * shard.index / shard.count};
}

bool inShard(size_t configuration, Shard shard) { return int64_t(configuration % size_t(shard.count)) == shard.index - 1; }

void checkTimeAndFps(double time, double fps) {
  if (!std::isfinite(time)) throw std::invalid_argument("--time must be a finite number");
  if (!std::isfinite(fps) || fps <= 0 || fps > kMaxFps) throw std::invalid_argument("--fps must be a number in (0, 10000]");
}

ShadingMode parseShading(const std::string& text) {
  if (text == "gouraud") return ShadingMode::Gouraud;
  if (text == "phong") return ShadingMode::Phong;
  if (text == "npr") return ShadingMode::Npr;
  if (text == "pbr") return ShadingMode::Pbr;
  throw std::invalid_argument("shading '" + text + "' is not gouraud, phong or npr");
}

void checkFramePattern(const std::string& pattern) {
  if (pattern.find('\0') != std::string::npos) throw std::invalid_argument("output pattern holds a NUL character");
  int conversions = 0;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < pattern.size() && (pattern[j] == '0' || pattern[j] == '-')) ++j;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j >= pattern.size() || pattern[j] != 'd' || j - i > 4) {
      throw std::invalid_argument("output pattern '" + pattern + "' may hold only %d-style conversions (like %04d)");
    }
    ++conversions;
    i = j;
  }
  if (conversions != 1) {
    throw std::invalid_argument("output pattern '" + pattern + "' needs exactly one frame number, like frame_%04d.png");
  }
}

std::string formatFrame(const std::string& pattern, int64_t frame) {
  checkFramePattern(pattern);
  // Turn the single %..d into %..lld so the 64-bit frame number is printed as it is.
  std::string wide;
  for (size_t i = 0; i < pattern.size(); ++i) {
    wide += pattern[i];
    if (pattern[i] == '%' && i + 1 < pattern.size() && pattern[i + 1] == '%') {
      wide += pattern[++i];
      continue;
    }
    if (pattern[i] == '%') {
      size_t j = i + 1;
      while (pattern[j] != 'd') wide += pattern[j++];
      wide += "lld";
      i = j;
    }
  }
  int n = std::snprintf(nullptr, 0, wide.c_str(), static_cast<long long>(frame));
  std::string out(size_t(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), wide.c_str(), static_cast<long long>(frame));
  out.resize(size_t(n));
  return out;
}

}  // namespace motorka::app
