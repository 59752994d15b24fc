#pragma once
// An 8-bit RGBA image in memory (rows top to bottom, tightly packed) and its PNG files.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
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

// The largest image motorka reads: its file, its sides and its pixels (a texture of 16384 x 4096
// is 256 MiB as RGBA).
inline constexpr size_t kMaxImageFileBytes = size_t(256) << 20;
inline constexpr uint32_t kMaxTextureSide = 16384;
inline constexpr uint64_t kMaxTexturePixels = uint64_t(64) << 20;

// Called with a picture's width and height from its header, before its pixels are allocated; it
// throws to refuse them (a budget: scene/work_budget.hpp).
using ImageAdmission = std::function<void(uint32_t width, uint32_t height)>;

// Reads a PNG or JPEG as RGBA (libpng, libjpeg-turbo); throws std::runtime_error naming the path.
Image8 readImage(const std::string& path, const ImageAdmission& admit = {});
// The same from the file's bytes (`name` names them in errors); refuses a picture larger than
// the limits above from its header, before decoding it.
Image8 decodeImage(const std::string& bytes, const std::string& name, const ImageAdmission& admit = {});
// A PNG's or JPEG's width and height as its header gives them, without decoding.
std::optional<std::pair<uint32_t, uint32_t>> imageHeaderSize(const std::string& bytes);

}  // namespace motorka
