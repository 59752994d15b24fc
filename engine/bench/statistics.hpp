#pragma once
// Summaries of per-frame times, and image error metrics against a reference.
#include "image/flip.hpp"
#include "image/image.hpp"

#include <vector>

namespace motorka::bench {

struct Summary {
  double median = 0, p95 = 0, p99 = 0, mean = 0;
  size_t count = 0;
};

// Nearest-rank percentiles of `samples` (which it sorts).
Summary summarize(std::vector<double> samples);

struct ImageError {
  double flip = 0;        // mean LDR-FLIP (Andersson et al. 2020), 67 pixels per degree
  double psnr = 0;        // dB over RGB; infinity for identical images
  double mae = 0;         // mean absolute channel error, 0..1
  double offFraction = 0; // share of pixels with a channel off by more than 5/255
};

ImageError measureError(const Image8& reference, const Image8& test);
// The same, with the reference prepared for FLIP once (`flipReference` must be of `reference`);
// `flip`, when given, receives the per-pixel FLIP (for an error map) that the mean came from.
ImageError measureError(const Image8& reference, const FlipReference& flipReference, const Image8& test,
                        FlipResult* flip = nullptr);

// The peak luminance that `test` loses against `reference` where `mask` is set (the pixels of the
// highlighted object): 1 - peak(test) / peak(reference), 0 when nothing is lost.
double peakLoss(const Image8& reference, const Image8& test, const std::vector<bool>& mask);

}  // namespace motorka::bench
