#pragma once
// Image comparison with a stated tolerance: reference-image tests, the demo's screenshot against
// the headless frame, and tools/imgdiff.
#include "image/image.hpp"

#include <string>

namespace motorka {

struct Tolerance {
  int perChannel = 2;             // a pixel is "off" when any channel differs by more than this
  double maxOffFraction = 0.002;  // at most this share of pixels may be off
  double maxMeanError = 0.5;      // mean absolute channel difference, in 1/255 steps
};

struct Comparison {
  bool sameSize = false;
  double offFraction = 1.0;
  double meanError = 255.0;
  int worst = 255;
  bool passes(const Tolerance& t) const {
    return sameSize && offFraction <= t.maxOffFraction && meanError <= t.maxMeanError;
  }
  std::string describe() const;
};

Comparison compareImages(const Image8& actual, const Image8& expected, const Tolerance& tolerance);

// |actual - expected| per channel, amplified 8x, on black; red where a pixel is off.
Image8 diffImage(const Image8& actual, const Image8& expected, const Tolerance& tolerance);

}  // namespace motorka
