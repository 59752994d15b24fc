#include "options.hpp"

#include <charconv>
#include <stdexcept>

namespace motorka::app {
namespace {

uint32_t parseSide(std::string_view digits, const std::string& whole) {
  uint64_t value = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    throw std::invalid_argument("size '" + whole + "' is not WxH (for example 640x480)");
  }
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

}  // namespace motorka::app
