#include "image/image.hpp"

#include "image/input_file.hpp"
#include "image/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <png.h>
#include <stdexcept>
#include <zlib.h>

namespace motorka {

namespace {

// Encodes with libpng into an open file; returns an error text, empty on success. libpng reports
// errors by longjmp, so nothing with a destructor lives in this frame.
// libpng's own handlers print to stderr; ours only return to encodePng, which reports once.
void quietError(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void quietWarning(png_structp, png_const_charp) {}

std::string encodePng(std::FILE* file, const Image8& image, bool opaque) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quietError, quietWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return std::strerror(errno ? errno : EIO);
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, image.width, image.height, 8, opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Rendered frames are flat runs and smooth ramps: the Sub filter with zlib's run-length strategy
  // at level 1 makes files as small as stb's default encoder at about a fifth of its time (3 ms
  // against 16 ms for a 640x480 LuxoGrandpa frame), which is what lets capture keep up with rendering.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);  // drop the alpha byte of each RGBA pixel
  const size_t stride = size_t(image.width) * 4;
  for (uint32_t y = 0; y < image.height; ++y) png_write_row(png, image.rgba.data() + y * stride);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return {};
}

}  // namespace

void writePng(const std::string& path, const Image8& image) {
  if (image.width == 0 || image.height == 0) throw std::runtime_error("cannot write an empty image to " + path);
  // A frame with alpha 255 everywhere (every rendered frame) is written as RGB: a quarter fewer
  // bytes to filter, compress and check.
  bool opaque = true;
  for (size_t i = 3; i < image.rgba.size() && opaque; i += 4) opaque = image.rgba[i] == 255;
  writeOutput(path, [&](std::FILE* file) { return encodePng(file, image, opaque); });
}

Image8 readImage(const std::string& path) { return decodeImage(readInput(path, kMaxImageFileBytes, "image"), path); }

}  // namespace motorka
