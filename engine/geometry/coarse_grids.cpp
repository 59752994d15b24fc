#include "geometry/coarse_grids.hpp"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <glm/vec3.hpp>

namespace motorka {
namespace {

// The grid lines a stride keeps: 0, s, 2s, ... and the last one, n.
std::vector<int> kept(int n, int stride) {
  std::vector<int> lines;
  for (int i = 0; i < n; i += stride) lines.push_back(i);
  lines.push_back(n);
  return lines;
}

int largestStride(int n) {
  int s = 1;
  while (s < n) s *= 2;
  return s;
}

struct PartGrid {
  const std::vector<glm::vec3>* positions;
  const GridPart* part;
  glm::dvec3 at(int i, int j) const {
    return glm::dvec3((*positions)[part->firstVertex + size_t(i) * size_t(part->columns + 1) + size_t(j)]);
  }
};

// The point of triangle abc nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 nearestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = va + vb + vc;
  if (!(denom > 0)) return a;  // a degenerate triangle (a pole's): its vertex a stands for it
  return a + ab * (vb / denom) + ac * (vc / denom);
}

// Per axis, the farthest a vertex of the full grid lies from the level's surface: from the nearer
// of the two triangles of the level's quad that holds it in the grid. Both meshes interpolate the
// same surface linearly, so away from the vertices they differ by about as much.
struct Departure {
  glm::dvec3 perAxis{0.0};
  double distance = 0.0;
};

Departure departure(const PartGrid& g, int rowStride, int columnStride) {
  const std::vector<int> rows = kept(g.part->rows, rowStride), columns = kept(g.part->columns, columnStride);
  Departure worst;
  for (size_t r = 0; r + 1 < rows.size(); ++r) {
    for (size_t c = 0; c + 1 < columns.size(); ++c) {
      const int i0 = rows[r], i1 = rows[r + 1], j0 = columns[c], j1 = columns[c + 1];
      const glm::dvec3 a = g.at(i0, j0), b = g.at(i1, j0), cc = g.at(i0, j1), d = g.at(i1, j1);
      for (int i = i0; i <= i1; ++i) {
        for (int j = j0; j <= j1; ++j) {
          if ((i == i0 || i == i1) && (j == j0 || j == j1)) continue;  // the level's own vertices
          const glm::dvec3 p = g.at(i, j);
          // tessellate's diagonal: a-d when the upper row leads the strip, b-c otherwise.
          const glm::dvec3 n1 = g.part->upperFirst ? nearestOnTriangle(p, a, b, d) : nearestOnTriangle(p, a, b, cc);
          const glm::dvec3 n2 = g.part->upperFirst ? nearestOnTriangle(p, a, cc, d) : nearestOnTriangle(p, b, cc, d);
          const glm::dvec3 e1 = p - n1, e2 = p - n2;
          const glm::dvec3 e = glm::dot(e1, e1) <= glm::dot(e2, e2) ? e1 : e2;
          worst.perAxis = glm::max(worst.perAxis, glm::abs(e));
          worst.distance = std::max(worst.distance, glm::length(e));
        }
      }
    }
  }
  return worst;
}

}  // namespace

std::vector<GridLevel> coarseGridLevels(const std::vector<glm::vec3>& positions, const std::vector<GridPart>& parts) {
  size_t vertices = 0;
  int maxRows = 0, maxColumns = 0;
  for (const GridPart& p : parts) {
    if (p.rows < 1 || p.columns < 1) return {};
    const size_t count = size_t(p.rows + 1) * size_t(p.columns + 1);
    if (p.firstVertex + count > positions.size()) return {};
    vertices += count;
    maxRows = std::max(maxRows, p.rows);
    maxColumns = std::max(maxColumns, p.columns);
  }
  if (parts.empty() || vertices > kMaxCoarseGridVertices) return {};
  size_t fullTriangles = 0;
  for (const GridPart& p : parts) fullTriangles += 2 * size_t(p.rows) * size_t(p.columns);

  // Strides grow until a level departs by more than a sixteenth of the grid's extent: such a
  // level keeps within a quarter texel (kCasterDeviationTexels) only where the whole object
  // covers less than four texels, and coarser ones depart further still.
  glm::dvec3 lo(positions[parts[0].firstVertex]), hi = lo;
  for (const GridPart& p : parts) {
    for (size_t v = 0; v < size_t(p.rows + 1) * size_t(p.columns + 1); ++v) {
      lo = glm::min(lo, glm::dvec3(positions[p.firstVertex + v]));
      hi = glm::max(hi, glm::dvec3(positions[p.firstVertex + v]));
    }
  }
  const double useless = glm::length(hi - lo) / 16.0;
  std::vector<GridLevel> levels;
  for (int rowStride = 1; rowStride <= largestStride(maxRows); rowStride *= 2) {
    bool anyUseful = false;
    for (int columnStride = 1; columnStride <= largestStride(maxColumns); columnStride *= 2) {
      if (rowStride == 1 && columnStride == 1) continue;
      GridLevel level;
      level.rowStride = rowStride;
      level.columnStride = columnStride;
      for (size_t k = 0; k < parts.size(); ++k) {
        level.triangles += 2 * (kept(parts[k].rows, rowStride).size() - 1) * (kept(parts[k].columns, columnStride).size() - 1);
        const Departure d = departure(PartGrid{&positions, &parts[k]}, rowStride, columnStride);
        level.deviation = glm::max(level.deviation, d.perAxis);
        level.distance = std::max(level.distance, d.distance);
      }
      if (level.distance > useless) break;
      anyUseful = true;
      if (level.triangles < fullTriangles) levels.push_back(level);
    }
    if (!anyUseful && rowStride > 1) break;
  }
  // Only the levels that no other beats: none has as few triangles and departs as little.
  auto beats = [](const GridLevel& a, const GridLevel& b) {
    return a.triangles <= b.triangles && a.distance <= b.distance && glm::all(glm::lessThanEqual(a.deviation, b.deviation));
  };
  std::vector<GridLevel> kept;
  for (size_t i = 0; i < levels.size(); ++i) {
    bool beaten = false;
    for (size_t j = 0; j < levels.size() && !beaten; ++j) {
      // Of two that beat each other (the same triangles and departures) the first stays.
      beaten = j != i && beats(levels[j], levels[i]) && (j < i || !beats(levels[i], levels[j]));
    }
    if (!beaten) kept.push_back(levels[i]);
  }
  levels = std::move(kept);
  return levels;
}

std::vector<uint32_t> coarseGridTriangles(const std::vector<GridPart>& parts, int rowStride, int columnStride) {
  std::vector<uint32_t> list;
  for (const GridPart& p : parts) {
    const std::vector<int> rows = kept(p.rows, rowStride), columns = kept(p.columns, columnStride);
    const uint32_t width = uint32_t(p.columns) + 1;
    for (size_t r = 0; r + 1 < rows.size(); ++r) {
      // The strip between two kept rows, in tessellate's order, unrolled into triangles: the odd
      // ones swap their first two vertices to keep the strip's orientation.
      std::vector<uint32_t> strip;
      for (int c : columns) {
        const uint32_t lower = p.firstVertex + uint32_t(rows[r]) * width + uint32_t(c);
        const uint32_t upper = p.firstVertex + uint32_t(rows[r + 1]) * width + uint32_t(c);
        strip.push_back(p.upperFirst ? upper : lower);
        strip.push_back(p.upperFirst ? lower : upper);
      }
      for (size_t t = 0; t + 2 < strip.size(); ++t) {
        if (t % 2 == 0) {
          list.insert(list.end(), {strip[t], strip[t + 1], strip[t + 2]});
        } else {
          list.insert(list.end(), {strip[t + 1], strip[t], strip[t + 2]});
        }
      }
    }
  }
  return list;
}

}  // namespace motorka
