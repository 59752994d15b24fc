#pragma once
// FLIP error maps as the FLIP paper shows them: each pixel's FLIP value (0: no visible
// difference, 1: the largest) through the magma colour map, black-purple for none to pale yellow.
#include "image/flip.hpp"
#include "image/image.hpp"

#include <array>

namespace motorka {

// matplotlib's magma (256 entries, sRGB in [0, 1]), taken from Debian's python3-matplotlib when
// motorka is built (cmake/magma_table.py).
extern const std::array<std::array<float, 3>, 256> kMagma;

// magma at t (clamped to [0, 1]), linear between the table's entries.
std::array<float, 3> magma(double t);

// The per-pixel FLIP of `result` (width x height) as an opaque magma image.
Image8 errorMap(const FlipResult& result, uint32_t width, uint32_t height);

}  // namespace motorka
