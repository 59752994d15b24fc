#include "scene/shadow_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <array>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>
#include <glm/vector_relational.hpp>

namespace motorka {
namespace {

template <class F>
void forCorners(const glm::dmat4& m, const Box& b, F&& f) {
  for (int i = 0; i < 8; ++i) {
    glm::dvec4 p((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z, 1.0);
    f(m * p);
  }
}

}  // namespace

void NdcRect::add(const NdcRect& r) {
  if (r.empty()) return;
  if (empty()) {
    *this = r;
    return;
  }
  x0 = std::min(x0, r.x0), y0 = std::min(y0, r.y0), x1 = std::max(x1, r.x1), y1 = std::max(y1, r.y1);
}

bool outsideView(const glm::dmat4& clipFromObject, const Box& box) {
  // Six planes in homogeneous clip space: -w <= x <= w, -w <= y <= w, 0 <= z <= w. A plane test is
  // linear in the point, so its largest value over the box is its value at the centre plus the
  // half extents weighted by the plane's coefficients' sizes: the box fails the plane when even
  // that is below zero (the same as all eight corners failing it, at a fifth of the arithmetic:
  // the walk tests every object of every frame). An empty box fails no plane, as its corners did.
  if (box.empty()) return false;
  const glm::dmat4& m = clipFromObject;
  const glm::dvec3 centre = (box.lo + box.hi) * 0.5, half = (box.hi - box.lo) * 0.5;
  const glm::dvec4 c = m * glm::dvec4(centre, 1.0);
  // Row r of the linear part: m[0][r], m[1][r], m[2][r]; a plane combines w's row with another's.
  auto reach = [&](int r, double sign) {
    return std::abs(m[0][3] + sign * m[0][r]) * half.x + std::abs(m[1][3] + sign * m[1][r]) * half.y +
           std::abs(m[2][3] + sign * m[2][r]) * half.z;
  };
  auto fails = [](double atCentre, double extent) { return atCentre + extent < -1e-12 * (std::abs(atCentre) + extent); };
  const double zReach = std::abs(m[0][2]) * half.x + std::abs(m[1][2]) * half.y + std::abs(m[2][2]) * half.z;
  return fails(c.w + c.x, reach(0, 1.0)) || fails(c.w - c.x, reach(0, -1.0)) || fails(c.w + c.y, reach(1, 1.0)) ||
         fails(c.w - c.y, reach(1, -1.0)) || fails(c.z, zReach) || fails(c.w - c.z, reach(2, -1.0));
}

NdcRect footprint(const glm::dmat4& clipFromObject, const Box& box) {
  if (outsideView(clipFromObject, box)) return {};
  NdcRect r{1e300, 1e300, -1e300, -1e300};
  bool behind = false;
  forCorners(clipFromObject, box, [&](const glm::dvec4& c) {
    if (!(c.w > 0.0)) {
      behind = true;
      return;
    }
    r.x0 = std::min(r.x0, c.x / c.w), r.x1 = std::max(r.x1, c.x / c.w);
    r.y0 = std::min(r.y0, c.y / c.w), r.y1 = std::max(r.y1, c.y / c.w);
  });
  if (behind) return {-1, -1, 1, 1};  // it reaches behind the eye: it can cover any part of the view
  r.x0 = std::max(r.x0, -1.0), r.y0 = std::max(r.y0, -1.0), r.x1 = std::min(r.x1, 1.0), r.y1 = std::min(r.y1, 1.0);
  return r;
}

std::vector<glm::dvec4> viewVolume(const glm::dmat4& m) {
  // w + x, w - x, w + y, w - y, z, w - z >= 0, each a linear function of (x, y, z, 1).
  auto row = [&](int i) { return glm::dvec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
  return {row(3) + row(0), row(3) - row(0), row(3) + row(1), row(3) - row(1), row(2), row(3) - row(2)};
}

namespace {

using Polygon = std::vector<glm::dvec3>;

double side(const glm::dvec4& plane, const glm::dvec3& p) { return glm::dot(plane, glm::dvec4(p, 1.0)); }

// Sutherland-Hodgman: the part of a convex polygon on the inner side of a plane; the points where
// its edges cross the plane are appended to `cut`.
Polygon clipPolygon(const Polygon& polygon, const glm::dvec4& plane, std::vector<glm::dvec3>& cut) {
  Polygon out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    double da = side(plane, a), db = side(plane, b);
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) {
      out.push_back(a + (b - a) * (da / (da - db)));
      cut.push_back(out.back());
    }
  }
  return out;
}

// The cap a plane cuts into a convex solid: its crossing points, ordered around their centre.
Polygon capPolygon(std::vector<glm::dvec3> points, const glm::dvec4& plane) {
  if (points.size() < 3) return {};
  glm::dvec3 n = glm::normalize(glm::dvec3(plane)), centre(0.0);
  for (const glm::dvec3& p : points) centre += p / double(points.size());
  glm::dvec3 u = glm::normalize(std::abs(n.x) < 0.9 ? glm::cross(n, glm::dvec3(1, 0, 0)) : glm::cross(n, glm::dvec3(0, 1, 0)));
  glm::dvec3 w = glm::cross(n, u);
  std::sort(points.begin(), points.end(), [&](const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::dot(a - centre, w), glm::dot(a - centre, u)) < std::atan2(glm::dot(b - centre, w), glm::dot(b - centre, u));
  });
  return points;
}

}  // namespace

std::vector<glm::dvec3> clipBox(const Box& box, const std::vector<glm::dvec4>& planes) {
  auto corner = [&](int i) {
    return glm::dvec3((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y, (i & 4) ? box.hi.z : box.lo.z);
  };
  constexpr int kFaces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  std::vector<Polygon> faces;
  for (const auto& f : kFaces) faces.push_back({corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3])});
  // Each plane clips every face and closes the solid with the cap it cuts.
  for (const glm::dvec4& plane : planes) {
    if (!(glm::length(glm::dvec3(plane)) > 0.0)) {
      if (plane.w < 0.0) return {};  // 0 x + w >= 0 fails everywhere
      continue;                      // or holds everywhere
    }
    std::vector<glm::dvec3> cut;
    std::vector<Polygon> clipped;
    for (const Polygon& face : faces) {
      Polygon p = clipPolygon(face, plane, cut);
      if (!p.empty()) clipped.push_back(std::move(p));
    }
    Polygon cap = capPolygon(std::move(cut), plane);
    if (!cap.empty()) clipped.push_back(std::move(cap));
    faces = std::move(clipped);
    if (faces.empty()) return {};
  }
  std::vector<glm::dvec3> points;
  for (const Polygon& face : faces) points.insert(points.end(), face.begin(), face.end());
  return points;
}

std::vector<glm::dvec3> clipToView(const glm::dmat4& clipFromObject, const Box& box) {
  return clipBox(box, viewVolume(clipFromObject));
}

NdcRect footprint(const glm::dmat4& clipFromObject, const std::vector<glm::dvec3>& points) {
  constexpr double kNear = 1e-9;  // w below this counts as behind the eye
  std::vector<glm::dvec4> clip;
  for (const glm::dvec3& p : points) clip.push_back(clipFromObject * glm::dvec4(p, 1.0));
  NdcRect r{1e300, 1e300, -1e300, -1e300};
  auto add = [&](const glm::dvec4& c) {
    r.x0 = std::min(r.x0, c.x / c.w), r.x1 = std::max(r.x1, c.x / c.w);
    r.y0 = std::min(r.y0, c.y / c.w), r.y1 = std::max(r.y1, c.y / c.w);
  };
  for (size_t i = 0; i < clip.size(); ++i) {
    if (clip[i].w > kNear) add(clip[i]);
    // Where the hull crosses the eye plane: every pair's segment holds the hull's edges.
    for (size_t j = i + 1; j < clip.size(); ++j) {
      if ((clip[i].w > kNear) == (clip[j].w > kNear)) continue;
      double t = (kNear - clip[i].w) / (clip[j].w - clip[i].w);
      glm::dvec4 c = clip[i] + (clip[j] - clip[i]) * t;
      c.w = kNear;
      add(c);
    }
  }
  r.x0 = std::max(r.x0, -1.0), r.y0 = std::max(r.y0, -1.0), r.x1 = std::min(r.x1, 1.0), r.y1 = std::min(r.y1, 1.0);
  return r.empty() ? NdcRect{} : r;
}

std::vector<glm::dvec4> rectPlanes(const glm::dmat4& m, const NdcRect& r) {
  auto row = [&](int i) { return glm::dvec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
  return {row(0) - r.x0 * row(3), r.x1 * row(3) - row(0), row(1) - r.y0 * row(3), r.y1 * row(3) - row(1)};
}

NdcRect squareAround(const NdcRect& r, double margin) {
  const double cx = (r.x0 + r.x1) / 2, cy = (r.y0 + r.y1) / 2;
  const double half = std::max({r.x1 - r.x0, r.y1 - r.y0, 1e-6}) * (1.0 + margin) / 2;
  return {cx - half, cy - half, cx + half, cy + half};
}

glm::dmat4 cropTo(const NdcRect& square) {
  // x' = (x - cx w) / h, y' = (y - cy w) / h; z and w as they were.
  const double h = (square.x1 - square.x0) / 2, cx = (square.x0 + square.x1) / 2, cy = (square.y0 + square.y1) / 2;
  glm::dmat4 k(1.0);
  k[0][0] = k[1][1] = 1.0 / h;
  k[3][0] = -cx / h;
  k[3][1] = -cy / h;
  return k;
}

double shadowViewSize(double screenPixels, double viewFraction, const ShadowResolutionRule& rule) {
  if (!(screenPixels > 0.0) || !(viewFraction > 0.0)) return 0.0;
  return rule.density * std::sqrt(screenPixels / std::min(viewFraction, 1.0));
}

uint32_t shadowMapSize(const std::vector<double>& viewSizes, const ShadowResolutionRule& rule) {
  double largest = 0.0;
  for (double s : viewSizes) largest = std::isnan(s) ? HUGE_VAL : std::max(largest, s);
  const uint32_t cap = std::max(rule.cap, kMinShadowMapSize);
  if (!(largest < double(cap))) return cap;
  uint32_t size = uint32_t(std::ceil(largest / 32.0)) * 32;
  return std::clamp(size, kMinShadowMapSize, cap);
}

double deviationInTexels(const glm::dmat4& worldToClip, const glm::dmat4& M, const Box& box,
                         const glm::dvec3& deviation, double distance, uint32_t size) {
  // In world space, axis r moves by at most sum_k |M_rk| d_k; and a move of length l by at most
  // sigma l, sigma the largest singular value of M's 3x3, whose square is at most the largest row
  // sum of |M^T M| (any induced norm bounds the spectral radius).
  glm::dvec3 world(0.0);
  for (int k = 0; k < 3; ++k) world += glm::abs(glm::dvec3(M[k])) * deviation[k];
  double gramRow = 0.0;
  for (int i = 0; i < 3; ++i) {
    double sum = 0.0;
    for (int j = 0; j < 3; ++j) sum += std::abs(glm::dot(glm::dvec3(M[i]), glm::dvec3(M[j])));
    gramRow = std::max(gramRow, sum);
  }
  const double moved = std::min(glm::length(world), std::sqrt(gramRow) * distance);
  const glm::dmat4 clip = worldToClip * M;
  double nearest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const glm::dvec4 p((c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y, (c & 4) ? box.hi.z : box.lo.z, 1.0);
    nearest = std::min(nearest, (clip * p).w);
  }
  if (!(nearest > 0.0)) return std::numeric_limits<double>::infinity();
  // x_ndc = (r0 . p) / (r3 . p): a move e changes it by at most (|r0| + |x_ndc| |r3|) |e| / w, and
  // |x_ndc| <= 1 in the view; the same for y. Along the depth, |e| is (|r0| / w) |e| NDC units of
  // width. Half the view's side, in NDC, is size / 2 texels.
  auto row = [&](int r) { return glm::dvec3(worldToClip[0][r], worldToClip[1][r], worldToClip[2][r]); };
  const double across = std::max(glm::length(row(0)), glm::length(row(1))), perspective = glm::length(row(3));
  return moved * (across + perspective) / nearest * double(size) / 2.0;
}

}  // namespace motorka
