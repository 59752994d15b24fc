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
