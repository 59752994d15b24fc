#include "budget/flip_attribution.hpp"

#include <stdexcept>

namespace motorka::budget {

double Attribution::total() const {
  double sum = background;
  for (double e : error) sum += e;
  return sum;
}

std::vector<int> attributionOwners(const std::vector<int>& item, uint32_t width, uint32_t height, int reach) {
  const size_t count = size_t(width) * height;
  if (item.size() != count) throw std::invalid_argument("the object ids do not cover the frame");
  // A breadth-first flood from every object's pixels at once, one ring a step: each background
  // pixel takes the first object to reach it (ties: the ring's order, fixed for a frame).
  std::vector<int> owner = item;
  std::vector<uint32_t> ring, next;
  for (size_t p = 0; p < count; ++p)
    if (item[p] >= 0) ring.push_back(uint32_t(p));
  for (int step = 0; step < reach && !ring.empty(); ++step) {
    next.clear();
    for (uint32_t p : ring) {
      const uint32_t x = p % width, y = p / width;
      const uint32_t neighbours[4] = {x > 0 ? p - 1 : p, x + 1 < width ? p + 1 : p, y > 0 ? p - width : p,
                                      y + 1 < height ? p + width : p};
      for (uint32_t q : neighbours) {
        if (owner[q] >= 0) continue;
        owner[q] = owner[p];
        next.push_back(q);
      }
    }
    ring.swap(next);
  }
  return owner;
}

Attribution attributeFlip(const std::vector<float>& perPixel, const std::vector<int>& item, uint32_t width, uint32_t height,
                          size_t draws, int reach) {
  const size_t count = size_t(width) * height;
  if (perPixel.size() != count) throw std::invalid_argument("the FLIP map and the frame differ in size");
  for (int i : item)
    if (i >= int(draws)) throw std::invalid_argument("an object id past the frame's draws");
  const std::vector<int> owner = attributionOwners(item, width, height, reach);
  Attribution a;
  a.error.assign(draws, 0.0);
  a.pixels.assign(draws, 0);
  std::vector<double> sums(draws, 0.0);
  double background = 0;
  for (size_t p = 0; p < count; ++p) {
    if (item[p] >= 0) ++a.pixels[size_t(item[p])];
    (owner[p] >= 0 ? sums[size_t(owner[p])] : background) += double(perPixel[p]);
  }
  for (size_t i = 0; i < draws; ++i) a.error[i] = sums[i] / double(count);
  a.background = background / double(count);
  return a;
}

}  // namespace motorka::budget
