#include "image/image.hpp"

#include "image/input_file.hpp"
#include "image/output_file.hpp"
#include "image/png_encode.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace motorka {

void writePng(const std::string& path, const Image8& image) {
  if (image.width == 0 || image.height == 0) throw std::runtime_error("cannot write an empty image to " + path);
  // A frame with alpha 255 everywhere (every rendered frame) is written as RGB: a quarter fewer
  // bytes to filter, compress and check.
  const std::vector<uint8_t> bytes = encodePng(image);
  writeOutput(path, [&](std::FILE* file) -> std::string {
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) return std::strerror(errno ? errno : EIO);
    return {};
  });
}

Image8 readImage(const std::string& path, const ImageAdmission& admit) {
  return decodeImage(readInput(path, kMaxImageFileBytes, "image"), path, admit);
}

}  // namespace motorka
