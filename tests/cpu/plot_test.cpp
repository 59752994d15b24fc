// The benchmark's plots (cairo): ticks that fit the data, every point drawn where the layout says
// in its series' colour, the legend away from the points, and the same drawing as SVG.
#include "bench/plot.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace motorka::bench {
namespace {

TEST(Plot, LogTicksFitTheDataRange) {
  const std::vector<double> wide = axisTicks(0.3, 15.0, true);
  ASSERT_GE(wide.size(), 3u);
  EXPECT_LE(wide.size(), 10u);
  for (double t : wide) {
    EXPECT_GE(t, 0.3);
    EXPECT_LE(t, 15.0);
  }
  EXPECT_NE(std::find(wide.begin(), wide.end(), 1.0), wide.end());
  EXPECT_NE(std::find(wide.begin(), wide.end(), 10.0), wide.end());
  // Eight decades: fewer ticks, never more than ten.
  const std::vector<double> decades = axisTicks(1e-4, 1e4, true);
  EXPECT_LE(decades.size(), 10u);
  EXPECT_GE(decades.size(), 3u);
  // Within one mantissa step: linear ticks inside the range, not a single one.
  const std::vector<double> narrow = axisTicks(2.1, 2.9, true);
  ASSERT_GE(narrow.size(), 2u);
  for (double t : narrow) {
    EXPECT_GE(t, 2.1);
    EXPECT_LE(t, 2.9);
  }
  const std::vector<double> linear = axisTicks(0.0, 1.0, false);
  EXPECT_EQ(linear, (std::vector<double>{0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
}

std::vector<Series> twoSeries() {
  return {{"red", {220, 40, 40}, {{1.0, 0.1}, {2.0, 0.05}, {4.0, 0.02}}},
          {"blue", {40, 60, 220}, {{1.5, 0.004}, {8.0, 0.001}, {0.0, 0.5}}}};  // (0, 0.5): no place on a log axis
}

TEST(Plot, EveryPointIsDrawnWhereTheLayoutSaysInItsColour) {
  PlotSpec spec;
  spec.width = 640;
  spec.height = 400;
  const std::vector<Series> series = twoSeries();
  const PlotLayout layout = layoutPlot(series, spec);
  ASSERT_EQ(layout.points.size(), 5u);  // the point at x = 0 is left out
  EXPECT_LT(layout.x0, 1.0);
  EXPECT_GT(layout.x1, 8.0);
  // x grows to the right, y (error) upwards.
  EXPECT_LT(layout.points[0].x, layout.points[1].x);
  EXPECT_LT(layout.points[0].y, layout.points[1].y);  // 0.1 is above 0.05
  EXPECT_LT(layout.toY(0.1), layout.toY(0.05));
  const Image8 image = plotImage(series, spec);
  ASSERT_EQ(image.width, 640u);
  ASSERT_EQ(image.height, 400u);
  for (const PlotLayout::Point& p : layout.points) {
    const auto c = series[p.series].colour;
    const auto px = image.at(uint32_t(std::lround(p.x)), uint32_t(std::lround(p.y)));
    EXPECT_NEAR(px[0], c[0], 2) << series[p.series].name << " point " << p.index;
    EXPECT_NEAR(px[1], c[1], 2);
    EXPECT_NEAR(px[2], c[2], 2);
  }
  // Away from the points, the background.
  const auto corner = image.at(2, 2);
  EXPECT_EQ(corner[0], 255);
}

TEST(Plot, TheLegendTakesTheCornerWithTheFewestPoints) {
  PlotSpec spec;
  // Points crowding the top right (slow and inaccurate) and the top left.
  std::vector<Series> series{{"a", {0, 0, 0}, {{10.0, 1.0}, {9.0, 0.9}, {8.0, 0.8}, {1.0, 1.0}, {1.1, 0.9}, {2.0, 0.01}}}};
  const PlotLayout layout = layoutPlot(series, spec);
  EXPECT_TRUE(layout.legend == PlotLayout::Corner::BottomRight || layout.legend == PlotLayout::Corner::BottomLeft);
}

TEST(Plot, TheSameDrawingAsSvg) {
  const std::string svg = plotSvg(twoSeries(), PlotSpec{});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"960\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(Plot, TheParetoFrontKeepsThePointsNoneBeats) {
  const auto front = paretoFront({{1, 5}, {2, 3}, {3, 4}, {4, 1}, {0.5, 9}});
  EXPECT_EQ(front, (std::vector<std::pair<double, double>>{{0.5, 9}, {1, 5}, {2, 3}, {4, 1}}));
}

}  // namespace
}  // namespace motorka::bench
