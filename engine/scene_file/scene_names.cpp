// The words a scene file uses for the engine's enumerations, and the did-you-mean for the ones it
// gets wrong.
#include "scene_file/scene_description.hpp"
#include "scene_file/scene_reader.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

namespace motorka::scenefile {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Longer words are no typos worth a suggestion, and would cost their length times every name's.
constexpr size_t kMaxSuggestedWord = 256;

}  // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  if (word.size() > kMaxSuggestedWord) return "";
  const std::string w = lower(word);
  std::string best;
  size_t bestDistance = std::numeric_limits<size_t>::max();
  for (const auto& c : candidates) {
    // The distance is at least the difference in length: a candidate that differs by more than any
    // suggestion allows is not compared.
    const size_t allowed = std::max<size_t>(1, std::min(word.size(), c.size()) / 3);
    if (std::max(word.size(), c.size()) - std::min(word.size(), c.size()) > allowed) continue;
    size_t d = editDistance(w, lower(c));
    if (d < bestDistance) best = c, bestDistance = d;
  }
  const size_t allowed = std::max<size_t>(1, std::min(word.size(), best.size()) / 3);
  return bestDistance <= allowed ? best : "";
}

const char* surfaceName(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::Sphere: return "sphere";
    case SurfaceKind::Plane: return "plane";
    case SurfaceKind::Disc: return "disc";
    case SurfaceKind::Cylinder: return "cylinder";
    case SurfaceKind::ClosedCylinder: return "closedCylinder";
    case SurfaceKind::Paraboloid: return "paraboloid";
    case SurfaceKind::Torus: return "torus";
    case SurfaceKind::Flag: return "flag";
    case SurfaceKind::Mesh: return "mesh";
  }
  return "?";
}

const char* shadingName(ShadingMode mode) { return shadingModeName(mode); }

const char* shadowName(ShadowTechnique technique) {
  switch (technique) {
    case ShadowTechnique::None: return "none";
    case ShadowTechnique::Map: return "map";
    case ShadowTechnique::Planar: return "planar";
  }
  return "?";
}

const char* filterName(FilterKind filter) {
  switch (filter) {
    case FilterKind::Nearest: return "nearest";
    case FilterKind::Linear: return "linear";
    case FilterKind::Trilinear: return "trilinear";
  }
  return "?";
}

}  // namespace motorka::scenefile
