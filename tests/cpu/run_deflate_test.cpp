// The run-only deflate stream (image/run_deflate.hpp) inflates with zlib to exactly its input,
// Adler-32 included, for every shape of input: empty, one byte, runs at deflate's length bounds
// (3, 258, 259), runs between single bytes, noise that gives only literals, skew that overruns
// 15-bit codes before the lengths are limited, and more symbols than one block holds.
#include "image/png_encode.hpp"
#include "image/run_deflate.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <random>

namespace motorka {
namespace {

std::vector<uint8_t> inflated(const std::vector<uint8_t>& stream, size_t expected) {
  std::vector<uint8_t> out(expected + 16);
  uLongf size = out.size();
  const int rc = uncompress(out.data(), &size, stream.data(), uLong(stream.size()));
  EXPECT_EQ(rc, Z_OK);
  out.resize(rc == Z_OK ? size : 0);
  return out;
}

std::vector<std::pair<std::string, std::vector<uint8_t>>> inputs() {
  std::mt19937 random(11);
  std::vector<std::pair<std::string, std::vector<uint8_t>>> cases = {{"empty", {}}, {"one byte", {42}}};
  for (size_t n : {2u, 3u, 4u, 5u, 258u, 259u, 260u, 261u, 517u, 1000u}) cases.push_back({"run of " + std::to_string(n), std::vector<uint8_t>(n, 7)});
  std::vector<uint8_t> noise(70000);
  for (uint8_t& b : noise) b = uint8_t(random());
  cases.push_back({"noise", noise});
  std::vector<uint8_t> sparse(200000, 0);  // more than one block's symbols: zeros between literals
  for (size_t i = 0; i < sparse.size(); i += 1 + random() % 5) sparse[i] = uint8_t(random());
  cases.push_back({"sparse", sparse});
  std::vector<uint8_t> pixels;  // a repeating three-byte pixel with odd bytes between
  for (int i = 0; i < 30000; ++i) {
    const uint8_t pixel[3] = {1, 0, 255};
    pixels.insert(pixels.end(), pixel, pixel + 3);
    if (i % 97 == 0) pixels.push_back(uint8_t(random()));
  }
  cases.push_back({"pixels", pixels});
  std::vector<uint8_t> skewed;  // frequencies 1, 2, 4, ... 2^19: an unlimited code would be 20 bits deep
  for (int s = 0; s < 20; ++s) skewed.insert(skewed.end(), size_t(1) << s, uint8_t(s * 13));
  std::shuffle(skewed.begin(), skewed.end(), random);
  cases.push_back({"skewed", skewed});
  return cases;
}

TEST(RunDeflate, InflatesToItsInput) {
  for (const auto& [name, data] : inputs()) {
    const std::vector<uint8_t> stream = zlibCompressRuns(data.data(), data.size());
    EXPECT_EQ(inflated(stream, data.size()), data) << name;
    EXPECT_LE(stream.size(), data.size() + data.size() / 8 + 64) << name;  // literals cost about their 8 bits
  }
}

TEST(RunDeflate, PacksRunsToAFewBits) {
  const std::vector<uint8_t> zeros(1 << 20, 0);
  const std::vector<uint8_t> stream = zlibCompressRuns(zeros.data(), zeros.size());
  EXPECT_LT(stream.size(), zeros.size() / 500);  // 258 bytes to one symbol of a few bits
  EXPECT_EQ(inflated(stream, zeros.size()), zeros);
}

// A frame like a rendered one (flat background, smooth ramps, a hard edge) packs to a small file
// that reads back pixel for pixel.
TEST(RunDeflate, RenderedFramePngIsSmallAndExact) {
  Image8 frame(600, 400);
  for (uint32_t y = 0; y < frame.height; ++y) {
    for (uint32_t x = 0; x < frame.width; ++x) {
      const bool disc = (x - 300.0) * (x - 300.0) + (y - 200.0) * (y - 200.0) < 150.0 * 150.0;
      frame.set(x, y, disc ? std::array<uint8_t, 4>{uint8_t(x / 3), uint8_t(y / 2), 90, 255} : std::array<uint8_t, 4>{30, 30, 40, 255});
    }
  }
  const std::vector<uint8_t> file = encodePng(frame, true);
  EXPECT_LT(file.size(), frame.rgba.size() / 30);
  EXPECT_EQ(decodeImage(std::string(file.begin(), file.end()), "frame.png").rgba, frame.rgba);
}

}  // namespace
}  // namespace motorka

namespace motorka {
namespace {

// encodePng(image) writes RGB while every alpha is 255 and starts again as RGBA at the first that
// is not, wherever it is (the last pixel of the last row, of an odd width, included).
TEST(RunDeflate, PngFindsOpacityWhileFiltering) {
  for (uint32_t width : {1u, 2u, 7u, 64u}) {
    Image8 image(width, 5);
    for (uint32_t y = 0; y < 5; ++y) {
      for (uint32_t x = 0; x < width; ++x) image.set(x, y, {uint8_t(x * 9), uint8_t(y * 40), 77, 255});
    }
    std::vector<uint8_t> file = encodePng(image);
    EXPECT_EQ(file[25], 2) << "opaque: RGB, width " << width;
    EXPECT_EQ(decodeImage(std::string(file.begin(), file.end()), "opaque.png").rgba, image.rgba);
    image.set(width - 1, 4, {1, 2, 3, 254});
    file = encodePng(image);
    EXPECT_EQ(file[25], 6) << "one pixel not opaque: RGBA, width " << width;
    EXPECT_EQ(decodeImage(std::string(file.begin(), file.end()), "alpha.png").rgba, image.rgba);
  }
}

}  // namespace
}  // namespace motorka
