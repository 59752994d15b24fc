#pragma once
// The benchmark's plots, drawn with cairo: one curve per series (error against frame time, say),
// the Pareto front over every point, log axes whose ticks fit the data, and a legend in the corner
// that covers the fewest points. The same drawing goes to a PNG (an Image8) and to SVG text; the
// layout says where each point landed, so that a report can put a tooltip on it.
#include "image/image.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace motorka::bench {

struct Series {
  std::string name;
  std::array<uint8_t, 3> colour;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in this order
  bool connected = true;  // a curve through the points; else squares, unconnected
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  bool logX = true, logY = true;
  uint32_t width = 960, height = 600;
  bool paretoFront = true;  // the dashed front over every point (for a trade plot; not for costs against work)
};

// The points no other point beats in both x and y (smaller is better in both), sorted by x.
std::vector<std::pair<double, double>> paretoFront(std::vector<std::pair<double, double>> points);

struct PlotLayout {
  double x0 = 1, x1 = 10, y0 = 1, y1 = 10;            // the axes' data ranges
  bool logX = true, logY = true;
  double left = 0, top = 0, right = 0, bottom = 0;     // the plot area, pixels
  std::vector<double> xTicks, yTicks;                  // in data units, within the ranges
  struct Point {
    size_t series, index;  // series[series].points[index]
    double x, y;           // pixels from the image's top left
  };
  std::vector<Point> points;  // every finite, plottable point
  enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight } legend = Corner::TopRight;

  double toX(double value) const;  // data to pixels
  double toY(double value) const;
};

// Where everything goes; points that a log axis cannot show (<= 0) or that are not finite are left out.
PlotLayout layoutPlot(const std::vector<Series>& series, const PlotSpec& spec);

// Ticks for [lo, hi]: on a log axis 1-2-5 (or 1-9) per decade, at most 10; on a linear one 1-2-5
// steps. Always at least the two ends' round neighbours inside the range.
std::vector<double> axisTicks(double lo, double hi, bool log);

Image8 plotImage(const std::vector<Series>& series, const PlotSpec& spec);
std::string plotSvg(const std::vector<Series>& series, const PlotSpec& spec);

}  // namespace motorka::bench
