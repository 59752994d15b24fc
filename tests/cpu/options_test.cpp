// The CLI's value parsers.
#include "options.hpp"

#include <gtest/gtest.h>

namespace motorka::app {
namespace {

TEST(ParseSize, AcceptsWxH) {
  Size s = parseSize("333x199");
  EXPECT_EQ(s.width, 333u);
  EXPECT_EQ(s.height, 199u);
  EXPECT_EQ(parseSize("1X1").width, 1u);
}

TEST(ParseSize, RejectsBadSizes) {
  for (const char* bad : {"", "640", "x480", "640x", "0x10", "10x0", "-5x10", "100000x10", "12.5x3", "3x4x5", "axb",
                          "99999999999999999999x1"}) {
    EXPECT_THROW(parseSize(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace motorka::app

namespace motorka::app {
namespace {

TEST(ParseFrameRange, AcceptsAColonB) {
  FrameRange r = parseFrameRange("3:10");
  EXPECT_EQ(r.first, 3);
  EXPECT_EQ(r.end, 10);
  for (const char* bad : {"", "3", "3:", ":4", "5:5", "6:2", "-1:3", "a:b", "1:2:3"}) {
    EXPECT_THROW(parseFrameRange(bad), std::invalid_argument) << bad;
  }
}

TEST(FramePattern, FillsInTheFrameNumber) {
  EXPECT_EQ(formatFrame("frame_%04d.png", 7), "frame_0007.png");
  EXPECT_EQ(formatFrame("f%d.png", 123456), "f123456.png");
  EXPECT_EQ(formatFrame("100%%_%03d.png", 5), "100%_005.png");
  for (const char* bad : {"frame.png", "%s.png", "%d_%d.png", "%x.png", "%n.png", "%.png"}) {
    EXPECT_THROW(checkFramePattern(bad), std::invalid_argument) << bad;
  }
  EXPECT_THROW(checkFramePattern(std::string("\0\0me_%04d.png", 14)), std::invalid_argument);  // found by fuzz_text
}

TEST(ParseShading, KnowsTheThreeModes) {
  EXPECT_EQ(parseShading("gouraud"), ShadingMode::Gouraud);
  EXPECT_EQ(parseShading("phong"), ShadingMode::Phong);
  EXPECT_EQ(parseShading("npr"), ShadingMode::Npr);
  EXPECT_THROW(parseShading("flat"), std::invalid_argument);
}

}  // namespace
}  // namespace motorka::app
