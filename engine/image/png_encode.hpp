#pragma once
// PNG files as motorka writes them (frames, error maps, references): 8-bit RGB or RGBA, each row
// Sub-filtered, the whole compressed by libdeflate at level 2. Rendered frames are flat runs and
// smooth ramps; on them this is faster than libpng with zlib's run-length strategy at level 1
// (2.0 against 2.5 ms of compression for a 600x600 LuxoGrandpa frame) and a fifth smaller, which
// is what lets a captured sequence keep up with rendering on a machine whose cores the renderer
// already fills (docs/performance.md, "Many objects").
#include "image/image.hpp"

#include <cstdint>
#include <vector>

namespace motorka {

// The whole file's bytes; `opaque`: written as RGB, the alpha bytes (all 255) left out.
std::vector<uint8_t> encodePng(const Image8& image, bool opaque);

}  // namespace motorka
