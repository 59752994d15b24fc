#include "budget/flip_attribution.hpp"

#include <array>
#include <stdexcept>

namespace motorka::budget {

double Attribution::total() const {
  double sum = background;
  for (double e : error) sum += e;
  return sum;
}

namespace {

// The 4-neighbours of pixel p (itself where the frame ends).
std::array<uint32_t, 4> neighbours(uint32_t p, uint32_t width, uint32_t height) {
  const uint32_t x = p % width, y = p / width;
  return {x > 0 ? p - 1 : p, x + 1 < width ? p + 1 : p, y > 0 ? p - width : p, y + 1 < height ? p + width : p};
}

// A breadth-first flood from `ring` one step at a time, `steps` times: each pixel that `may`
// take takes the owner of the first pixel to reach it (ties: the ring's order, fixed for a frame).
template <class May>
void flood(std::vector<int>& owner, std::vector<uint32_t> ring, int steps, uint32_t width, uint32_t height, May may) {
  std::vector<uint32_t> next;
  for (int step = 0; step < steps && !ring.empty(); ++step) {
    next.clear();
    for (uint32_t p : ring)
      for (uint32_t q : neighbours(p, width, height)) {
        if (!may(q, p)) continue;
        owner[q] = owner[p];
        next.push_back(q);
      }
    ring.swap(next);
  }
}

}  // namespace

std::vector<int> attributionOwners(const FrameIds& ids, int reach, int shadowReach) {
  const uint32_t width = ids.width, height = ids.height;
  const size_t count = size_t(width) * height;
  if (ids.item.size() != count) throw std::invalid_argument("the object ids do not cover the frame");
  if (!ids.shadowedBy.empty() && ids.shadowedBy.size() != count) throw std::invalid_argument("the shadow ids do not cover the frame");
  std::vector<int> owner = ids.item;
  // Shadows first: the caster owns its shadow on another object and that receiver's pixels near it.
  if (!ids.shadowedBy.empty()) {
    std::vector<uint32_t> ring;
    std::vector<char> shadowed(count, 0);
    for (size_t p = 0; p < count; ++p) {
      const int c = ids.shadowedBy[p];
      if (c < 0 || ids.item[p] < 0 || c == ids.item[p]) continue;
      owner[p] = c;
      shadowed[p] = 1;
      ring.push_back(uint32_t(p));
    }
    flood(owner, std::move(ring), shadowReach, width, height, [&](uint32_t q, uint32_t p) {
      return !shadowed[q] && ids.item[q] == ids.item[p] && owner[q] == ids.item[q];
    });
  }
  // Then the background: each of its pixels to the nearest object seen.
  std::vector<uint32_t> ring;
  for (size_t p = 0; p < count; ++p)
    if (ids.item[p] >= 0) ring.push_back(uint32_t(p));
  std::vector<int> seen = ids.item;
  flood(seen, std::move(ring), reach, width, height, [&](uint32_t q, uint32_t) { return seen[q] < 0; });
  for (size_t p = 0; p < count; ++p)
    if (ids.item[p] < 0) owner[p] = seen[p];
  return owner;
}

Attribution attributeFlip(const std::vector<float>& perPixel, const FrameIds& ids, size_t draws, int reach, int shadowReach) {
  const size_t count = size_t(ids.width) * ids.height;
  if (perPixel.size() != count) throw std::invalid_argument("the FLIP map and the frame differ in size");
  for (const std::vector<int>* list : {&ids.item, &ids.shadowedBy})
    for (int i : *list)
      if (i >= int(draws)) throw std::invalid_argument("an object id past the frame's draws");
  const std::vector<int> owner = attributionOwners(ids, reach, shadowReach);
  Attribution a;
  a.error.assign(draws, 0.0);
  a.pixels.assign(draws, 0);
  std::vector<double> sums(draws, 0.0);
  double background = 0;
  for (size_t p = 0; p < count; ++p) {
    if (ids.item[p] >= 0) ++a.pixels[size_t(ids.item[p])];
    (owner[p] >= 0 ? sums[size_t(owner[p])] : background) += double(perPixel[p]);
  }
  for (size_t i = 0; i < draws; ++i) a.error[i] = sums[i] / double(count);
  a.background = background / double(count);
  return a;
}

}  // namespace motorka::budget
