// The course's checkerboard texture.
#include "scene/texture.hpp"

#include <gtest/gtest.h>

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
