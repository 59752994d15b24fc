#pragma once
// PNG files as motorka writes them (frames, error maps, references): 8-bit RGB or RGBA, each row
// Sub-filtered, compressed by motorka's run-only deflate (run_deflate.hpp), or by libdeflate at
// level 2 where that packs smaller (what is not a rendered frame: noise, photographs, plots). On a
// 640x480 LuxoGrandpa frame: 0.8 ms with the filter, against 2.6 with libdeflate, at 64 KB against
// 50 (zlib's run-length strategy: 65). That is what lets a captured sequence keep up with
// rendering on a machine whose cores the renderer already fills (docs/performance.md, "Many
// objects", Capture).
#include "image/image.hpp"

#include <cstdint>
#include <vector>

namespace motorka {

// The whole file's bytes; `opaque`: written as RGB, the alpha bytes (all 255) left out.
std::vector<uint8_t> encodePng(const Image8& image, bool opaque);
// The same, RGB where every alpha is 255 (found while the rows are filtered), else RGBA.
std::vector<uint8_t> encodePng(const Image8& image);

}  // namespace motorka
