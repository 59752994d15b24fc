#include "scene/shadow_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <glm/vec4.hpp>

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
  // linear in the point, so a box whose eight corners fail the same plane fails it everywhere.
  unsigned all = 0x3F;
  forCorners(clipFromObject, box, [&](const glm::dvec4& c) {
    unsigned out = 0;
    if (c.x < -c.w) out |= 1;
    if (c.x > c.w) out |= 2;
    if (c.y < -c.w) out |= 4;
    if (c.y > c.w) out |= 8;
    if (c.z < 0.0) out |= 16;
    if (c.z > c.w) out |= 32;
    all &= out;
  });
  return all != 0;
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

}  // namespace motorka
