#include "scene_file/json_depth.hpp"

namespace motorka::scenefile {

std::optional<DepthExcess> findDepthExcess(std::string_view text, size_t limit) {
  size_t depth = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i;  // the escaped character, whatever it is, cannot end the string
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) {
        DepthExcess at{i, 1, 1};
        for (size_t k = 0; k < i; ++k) {  // counted once, only on the way out
          if (text[k] == '\n') ++at.line, at.column = 1;
          else if ((static_cast<unsigned char>(text[k]) & 0xC0) != 0x80) ++at.column;  // characters, not UTF-8 bytes
        }
        return at;
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace motorka::scenefile
