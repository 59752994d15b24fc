#include "image/image.hpp"

#include "image/input_file.hpp"
#include "image/output_file.hpp"
#include "image/png_encode.hpp"

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace motorka {

void writePng(const std::string& path, const Image8& image) {
  if (image.width == 0 || image.height == 0) throw std::runtime_error("cannot write an empty image to " + path);
  // A frame with alpha 255 everywhere (every rendered frame) is written as RGB: a quarter fewer
  // bytes to filter, compress and check.
  uint32_t all = 0xFFFFFFFFu;  // every pixel's bits and-ed: a loop without an exit vectorizes
  for (size_t i = 0; i + 4 <= image.rgba.size(); i += 4) {
    uint32_t pixel;
    std::memcpy(&pixel, image.rgba.data() + i, 4);
    all &= pixel;
  }
  static_assert(std::endian::native == std::endian::little, "alpha is the high byte of a pixel's word");
  const bool opaque = (all >> 24) == 0xFF;
  const std::vector<uint8_t> bytes = encodePng(image, opaque);
  writeOutput(path, [&](std::FILE* file) -> std::string {
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) return std::strerror(errno ? errno : EIO);
    return {};
  });
}

Image8 readImage(const std::string& path) { return decodeImage(readInput(path, kMaxImageFileBytes, "image"), path); }

}  // namespace motorka
