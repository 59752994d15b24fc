#pragma once
// A small plot drawn into an image: one curve per series (error against frame time, say) with the
// Pareto front marked, axes with ticks and labels (stb_easy_font).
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
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  bool logX = true, logY = true;
  uint32_t width = 960, height = 600;
};

// The points no other point beats in both x and y (smaller is better in both), sorted by x.
std::vector<std::pair<double, double>> paretoFront(std::vector<std::pair<double, double>> points);

Image8 plot(const std::vector<Series>& series, const PlotSpec& spec);

}  // namespace motorka::bench
