#pragma once
// JSON parsed by nlohmann-json, with where each value and each key began in the text, so that
// errors found later (a wrong type, a value out of range) can name their line and column.
// Paths are written as the error lines show them: objects[2].transform.axis.
#include "scene_file/scene_file_error.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace motorka::scenefile {

struct TextPosition {
  int line = 1, column = 1;
};

class LocatedJson {
 public:
  // Throws SceneFileError (named `file`) for malformed JSON, a duplicate key or a number that
  // does not fit a double.
  static LocatedJson parse(const std::string& text, const std::string& file);

  const nlohmann::json& root() const { return root_; }
  const std::string& file() const { return file_; }
  // Where the value at `path` began (for an unknown path, the start of the file).
  TextPosition valueAt(const std::string& path) const;
  // Where the key that names `path` began (a value in an object); else where the value began.
  TextPosition keyAt(const std::string& path) const;
  TextPosition positionOf(size_t offset) const;

 private:
  std::string file_, text_;
  nlohmann::json root_;
  // Positions, not offsets: they are counted once, as the parser reads, so that looking one up
  // never counts the text again (a lookup per object would make loading quadratic). Paths are
  // kept as their hashes, sorted: a file of 100,000 objects has millions of values, and a string
  // and a map node for each cost more than the parse.
  struct Located {
    uint64_t hash;
    TextPosition at;
  };
  static const TextPosition* lookUp(const std::vector<Located>& list, const std::string& path);
  std::vector<Located> values_, keys_;
  friend class LocatingSax;
};

// "objects" + "[2]" / ".axis"; keys that are not identifiers are quoted: materials["my metal"].
std::string childPath(const std::string& parent, const std::string& key);
std::string childPath(const std::string& parent, size_t index);
// The hash that LocatedJson keeps a path by; extendPathHash(pathHash(a), b) == pathHash(a + b).
uint64_t pathHash(std::string_view path);
uint64_t extendPathHash(uint64_t hash, std::string_view more);

}  // namespace motorka::scenefile
