// The course's checkerboard texture, images read and written.
#include "image/png_encode.hpp"
#include "scene/texture.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

namespace motorka {
namespace {

TEST(Checkerboard, AlternatesYellowAndBlue) {
  auto t = makeCheckerboard(5, 3);
  ASSERT_EQ(t->image.width, 5u);
  ASSERT_EQ(t->image.height, 3u);
  EXPECT_EQ(t->filter, TextureFilter::Nearest);
  for (uint32_t y = 0; y < 3; ++y) {
    for (uint32_t x = 0; x < 5; ++x) {
      auto expected = (x + y) % 2 == 0 ? std::array<uint8_t, 4>{255, 255, 0, 255} : std::array<uint8_t, 4>{0, 0, 255, 255};
      EXPECT_EQ(t->image.at(x, y), expected) << x << "," << y;
    }
  }
  EXPECT_THROW(makeCheckerboard(0, 4), std::invalid_argument);
}

TEST(LoadTexture, MissingFileNamesIt) {
  try {
    loadTexture("/nonexistent/bricks.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/bricks.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace motorka

namespace motorka {
namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Found by fuzz_texture while textures were decoded by stb_image 2.27 (Debian 12's): JPEGs whose
// Huffman tables claim more than 256 codes made it write past its arrays. libjpeg-turbo, which
// decodes them now, refuses each with one error naming the file.
TEST(DecodeImage, JpegsThatBrokeStbAreRefusedCleanly) {
  for (const char* name : {"dht_too_many_codes.jpg", "dht_truncated_table.jpg", "dht_in_header.jpg", "dht_after_fill_bytes.jpg"}) {
    std::string bytes = fileBytes(std::string(MOTORKA_SOURCE_DIR) + "/tests/fuzz/corpus/texture/" + name);
    ASSERT_GT(bytes.size(), 100u) << name;
    try {
      Image8 image = decodeImage(bytes, "bad.jpg");
      // libjpeg-turbo may also decode what it can of a damaged file: then it is a whole image.
      EXPECT_EQ(image.rgba.size(), size_t(image.width) * image.height * 4) << name;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cannot read image bad.jpg: ", 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  // A sound JPEG still decodes.
  Image8 small = decodeImage(fileBytes(std::string(MOTORKA_SOURCE_DIR) + "/tests/fuzz/corpus/texture/small.jpg"), "small.jpg");
  EXPECT_EQ(small.width, 12u);
  EXPECT_EQ(small.height, 9u);
}

TEST(DecodeImage, APictureTooLargeForATextureIsRefusedFromItsHeader) {
  // A PNG header claiming 12000 x 12000 (144 Mpixels): refused before anything is decoded or allocated.
  std::string png = fileBytes(std::string(MOTORKA_SOURCE_DIR) + "/tests/fuzz/corpus/texture/square.png");
  ASSERT_GT(png.size(), 24u);
  auto put32 = [&](size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k) png[at + size_t(k)] = char((v >> (24 - 8 * k)) & 0xFF);
  };
  put32(16, 12000);
  put32(20, 12000);
  // The IHDR chunk's CRC (over its type and data, bytes 12..28), which libpng checks.
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 12; i < 29; ++i) {
    crc ^= uint8_t(png[i]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  put32(29, ~crc);
  try {
    decodeImage(png, "huge.png");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("12000x12000 is larger than a texture may be"), std::string::npos) << e.what();
  }
}

TEST(ReadImage, ReadsNoMoreThanItsLimitFromADevice) {
  try {
    readImage("/dev/zero");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 256 MiB"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace motorka

namespace motorka {
namespace {

// The PNG writer (image/png_encode.hpp) round-trips through libpng's reader, pixel for pixel:
// opaque images as RGB, images with any alpha below 255 as RGBA, every width's last pixel and
// row (1x1 included), noise that does not compress and flat runs that do.
TEST(PngEncode, ReadsBackAsWritten) {
  std::mt19937 random(7);
  for (auto [w, h] : {std::pair{1u, 1u}, {3u, 2u}, {17u, 9u}, {640u, 5u}}) {
    for (bool withAlpha : {false, true}) {
      Image8 image(w, h);
      for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
          const auto noise = uint8_t(random());
          image.set(x, y, {x < w / 2 ? uint8_t(40) : noise, uint8_t(x * 7), uint8_t(y * 13), withAlpha ? uint8_t(255 - x % 200) : uint8_t(255)});
        }
      }
      const std::vector<uint8_t> file = encodePng(image, !withAlpha);
      EXPECT_EQ(file[25], withAlpha ? 6 : 2) << "colour type";
      const Image8 back = decodeImage(std::string(file.begin(), file.end()), "round.png");
      ASSERT_EQ(back.width, w);
      ASSERT_EQ(back.height, h);
      EXPECT_EQ(back.rgba, image.rgba) << w << "x" << h << (withAlpha ? " RGBA" : " RGB");
    }
  }
}

}  // namespace
}  // namespace motorka
