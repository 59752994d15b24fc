#pragma once
// Which object a frame's error belongs to. The reference frame says which draw each pixel's centre
// ray sees (reference::ReferenceImage::item): that is the object-id pass, on the exact geometry.
// FLIP spreads a difference over its neighbours (its filters are some pixels wide) and a coarse
// silhouette errs just outside the exact one, so a background pixel's error goes to the nearest
// object within `reach` pixels (4-connected steps); only what lies farther stays the background's.
// A shadow's error is its caster's: its tessellation in the depth pass moves the shadow's edge on
// the receiver. Where the reference says a caster's shadow falls (ReferenceImage::shadowedBy), and
// on the same receiver within `shadowReach` pixels of it (the lit side of a moved edge), the error
// goes to the caster.
// The shares add up to the frame's mean FLIP: every pixel's error is counted once.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace motorka::budget {

struct Attribution {
  std::vector<double> error;     // per draw: its pixels' FLIP summed, over the frame's pixel count
  std::vector<size_t> pixels;    // per draw: pixels whose centre sees it (not the ones it was given)
  double background = 0;         // the error of pixels no object is within reach of
  double total() const;          // sum of error and background: the frame's mean FLIP
};

constexpr int kAttributionReach = 8, kShadowReach = 4;

// Per pixel, which draw it sees and whose shadow falls there (empty: no shadows), -1 for none.
struct FrameIds {
  const std::vector<int>& item;
  const std::vector<int>& shadowedBy;
  uint32_t width, height;
};

// `draws`: how many draws the frame has. Throws std::invalid_argument when the sizes disagree or
// an id is out of range.
Attribution attributeFlip(const std::vector<float>& perPixel, const FrameIds& ids, size_t draws, int reach = kAttributionReach,
                          int shadowReach = kShadowReach);

// Per pixel, the draw its error goes to (-1: the background's), as attributeFlip assigns it.
std::vector<int> attributionOwners(const FrameIds& ids, int reach = kAttributionReach, int shadowReach = kShadowReach);

}  // namespace motorka::budget
