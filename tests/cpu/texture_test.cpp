// The course's checkerboard texture.
#include "scene/texture.hpp"

#include <fstream>
#include <gtest/gtest.h>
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

// Found by fuzz_texture: a JPEG whose Huffman table claims more than 256 codes makes Debian's
// stb_image 2.27 write past its arrays; it is refused before stb sees it.
TEST(DecodeImage, AJpegHuffmanTableOfTooManyCodesIsRefused) {
  // In a scan's tables, in a truncated table, in the header that stb reads for the size alone, and
  // after fill bytes before the start-of-image marker.
  for (const char* name : {"dht_too_many_codes.jpg", "dht_truncated_table.jpg", "dht_in_header.jpg", "dht_after_fill_bytes.jpg"}) {
    std::string bytes = fileBytes(std::string(MOTORKA_SOURCE_DIR) + "/tests/fuzz/corpus/texture/" + name);
    ASSERT_GT(bytes.size(), 100u) << name;
    try {
      decodeImage(bytes, "bad.jpg");
      FAIL() << "accepted " << name;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.jpg: a JPEG Huffman table of"), std::string::npos) << e.what();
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
