#pragma once
// LDR-FLIP, the perceptual difference of Andersson, Nilsson, Akenine-Moller, Oskarsson, Astrom and
// Fairchild, "FLIP: A Difference Evaluator for Alternating Images" (HPG 2020), written from the
// paper: both images filtered by contrast sensitivity functions in the YyCxCz opponent space,
// a Hunt-adjusted HyAB colour difference, compressed, raised by a feature (edge and point)
// difference. 0 means no visible difference, 1 the largest.
#include "image/image.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace motorka {

struct FlipResult {
  double mean = 0.0;
  std::vector<float> perPixel;  // row-major, width * height
};

// The paper's observer: a 0.7 m wide 4K monitor seen from 0.7 m, 3840 pi / 180 = 67.02 pixels
// per degree of visual angle.
constexpr double kFlipDefaultPpd = 3840.0 * 3.14159265358979323846 / 180.0;

// A reference image prepared once (filtered, converted, its features found) for comparing many
// test images against it, as the benchmark does: each comparison then prepares only the test.
class FlipReference {
 public:
  explicit FlipReference(const Image8& reference, double ppd = kFlipDefaultPpd);
  // Throws std::invalid_argument when the test's size differs from the reference's.
  FlipResult compare(const Image8& test) const;

  struct Data {
    std::vector<std::array<double, 3>> lab;  // Hunt-adjusted L*a*b* after the CSF filtering
    std::vector<double> edges, points;      // feature magnitudes of the achromatic channel
  };

 private:
  uint32_t width_, height_;
  double ppd_;
  Data data_;
};

// `ppd`: pixels per degree of visual angle. Images are read as sRGB-encoded 8-bit values, as a
// viewer shows them. Throws std::invalid_argument when the sizes differ.
FlipResult flip(const Image8& reference, const Image8& test, double ppd = kFlipDefaultPpd);

}  // namespace motorka
