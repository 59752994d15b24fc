#pragma once
// Errors are one line (tools grep them, terminals show them whole): text quoted from a file, a key,
// a name or a path, may hold newlines and other control characters; they are written as escapes.
#include <cstdio>
#include <string>
#include <string_view>

namespace motorka::scenefile {

// Longer lines keep their start and end: a key or a string a file repeats for a megabyte is
// shown by its ends.
inline constexpr size_t kMaxErrorLine = 2000;

inline std::string oneLine(std::string_view text) {
  if (text.size() > kMaxErrorLine) {
    return oneLine(text.substr(0, kMaxErrorLine / 2 - 8)) + " (...) " + oneLine(text.substr(text.size() - kMaxErrorLine / 2 + 8));
  }
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (u < 0x20 || u == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else out += c;
  }
  return out;
}

}  // namespace motorka::scenefile
