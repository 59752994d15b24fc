#pragma once
// An 8-bit RGBA image in memory (rows top to bottom, tightly packed) and its PNG files.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace motorka {

struct Image8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes

  Image8() = default;
  Image8(uint32_t w, uint32_t h) : width(w), height(h), rgba(size_t(w) * h * 4, 0) {}

  std::array<uint8_t, 4> at(uint32_t x, uint32_t y) const {
    const uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  void set(uint32_t x, uint32_t y, std::array<uint8_t, 4> c) {
    uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
    for (int i = 0; i < 4; ++i) p[i] = c[size_t(i)];
  }
};

// Writes a PNG as image/output_file.hpp writes any output: a regular file through a temporary file
// renamed into place (a failure leaves no partial file), links followed, pipes, devices and "-"
// (standard output) written straight through.
// Throws std::runtime_error naming the path on failure.
void writePng(const std::string& path, const Image8& image);

// Reads a PNG (or any format stb_image knows) as RGBA; throws std::runtime_error naming the path.
Image8 readImage(const std::string& path);

}  // namespace motorka
