#pragma once
// A linear scan of JSON text for its nesting depth, run before any parser sees the text: the
// parsers and what walks their trees (nlohmann's dump, tinygltf's values for extras and
// extensions, the scene reader's paths) recurse or keep a path per level, so a small file of
// 200,000 nested arrays would exhaust the stack or take memory in the square of its depth.
#include <cstddef>
#include <optional>
#include <string_view>

namespace motorka::scenefile {

// Every JSON motorka reads (scene files, .gltf text and a GLB's JSON chunk, bench files) nests at
// most this many arrays and objects; real files nest a handful (glTF's deepest, an extension's
// extras, well under 16).
inline constexpr size_t kMaxJsonDepth = 128;

struct DepthExcess {
  size_t offset;  // the bracket that opened level limit + 1
  int line, column;
};

// Where `text` first nests deeper than `limit`, or nothing. Brackets inside strings (escapes
// included) do not count; malformed text is left to the parser.
std::optional<DepthExcess> findDepthExcess(std::string_view text, size_t limit = kMaxJsonDepth);

}  // namespace motorka::scenefile
