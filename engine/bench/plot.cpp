#include "bench/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

// stb_easy_font is header-only with static functions.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace motorka::bench {
namespace {

using Colour = std::array<uint8_t, 3>;

struct Canvas {
  Image8& image;
  void pixel(int x, int y, Colour c) {
    if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) return;
    image.set(uint32_t(x), uint32_t(y), {c[0], c[1], c[2], 255});
  }
  void rect(int x0, int y0, int x1, int y1, Colour c) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) pixel(x, y, c);
  }
  void line(double x0, double y0, double x1, double y1, Colour c, int thickness = 2, bool dashed = false) {
    int steps = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= steps; ++i) {
      if (dashed && (i / 6) % 2) continue;
      double t = double(i) / steps;
      int x = int(std::lround(x0 + t * (x1 - x0))), y = int(std::lround(y0 + t * (y1 - y0)));
      rect(x - thickness / 2, y - thickness / 2, x - thickness / 2 + thickness, y - thickness / 2 + thickness, c);
    }
  }
  // Text with its top-left corner at (x, y), `scale` pixels per font unit.
  void text(int x, int y, const std::string& s, Colour c, int scale = 2) {
    static char buffer[99999];
    std::string copy = s;
    int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer, sizeof buffer);
    for (int q = 0; q < quads; ++q) {
      const float* v = reinterpret_cast<const float*>(buffer + q * 64);  // 4 vertices of 16 bytes
      float qx0 = v[0], qy0 = v[1], qx1 = v[8], qy1 = v[9];
      const float k = float(scale);
      rect(x + int(qx0 * k), y + int(qy0 * k), x + int(qx1 * k), y + int(qy1 * k), c);
    }
  }
  static int textWidth(const std::string& s, int scale = 2) {
    std::string copy = s;
    return stb_easy_font_width(copy.data()) * scale;
  }
};

std::string number(double v) {
  char text[32];
  if (v != 0 && (std::abs(v) < 0.01 || std::abs(v) >= 10000)) std::snprintf(text, sizeof text, "%.0e", v);
  else std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

std::vector<std::pair<double, double>> paretoFront(std::vector<std::pair<double, double>> points) {
  std::sort(points.begin(), points.end());
  std::vector<std::pair<double, double>> front;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points) {
    if (p.second < best) {
      front.push_back(p);
      best = p.second;
    }
  }
  return front;
}

Image8 plot(const std::vector<Series>& series, const PlotSpec& spec) {
  Image8 image(spec.width, spec.height);
  std::fill(image.rgba.begin(), image.rgba.end(), uint8_t(255));
  Canvas canvas{image};
  const int left = 110, right = int(spec.width) - 220, top = 80, bottom = int(spec.height) - 80;

  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  std::vector<std::pair<double, double>> all;
  for (const Series& s : series)
    for (auto [x, y] : s.points) {
      if ((spec.logX && x <= 0) || (spec.logY && y <= 0) || !std::isfinite(x) || !std::isfinite(y)) continue;
      xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
      all.push_back({x, y});
    }
  if (all.empty()) {
    canvas.text(left, top, "no data", {0, 0, 0});
    return image;
  }
  auto axis = [](double v, bool log) { return log ? std::log10(v) : v; };
  double ax0 = axis(xmin, spec.logX), ax1 = axis(xmax, spec.logX), ay0 = axis(ymin, spec.logY), ay1 = axis(ymax, spec.logY);
  if (spec.logX) ax0 = std::floor(ax0), ax1 = std::max(std::ceil(ax1), ax0 + 1);
  if (spec.logY) ay0 = std::floor(ay0), ay1 = std::max(std::ceil(ay1), ay0 + 1);
  if (ax1 == ax0) ax1 = ax0 + 1;
  if (ay1 == ay0) ay1 = ay0 + 1;
  auto px = [&](double x) { return left + (axis(x, spec.logX) - ax0) / (ax1 - ax0) * (right - left); };
  auto py = [&](double y) { return bottom - (axis(y, spec.logY) - ay0) / (ay1 - ay0) * (bottom - top); };

  const Colour black{0, 0, 0}, grey{200, 200, 200};
  // Ticks at each decade (log) or at five even steps.
  auto ticks = [](double a0, double a1, bool log) {
    std::vector<double> t;
    if (log) {
      for (double e = a0; e <= a1 + 1e-9; e += 1) t.push_back(std::pow(10.0, e));
    } else {
      for (int i = 0; i <= 5; ++i) t.push_back(a0 + (a1 - a0) * i / 5);
    }
    return t;
  };
  for (double t : ticks(ax0, ax1, spec.logX)) {
    double x = px(t);
    canvas.line(x, top, x, bottom, grey, 1);
    std::string label = number(t);
    canvas.text(int(x) - Canvas::textWidth(label) / 2, bottom + 10, label, black);
  }
  for (double t : ticks(ay0, ay1, spec.logY)) {
    double y = py(t);
    canvas.line(left, y, right, y, grey, 1);
    std::string label = number(t);
    canvas.text(left - 10 - Canvas::textWidth(label), int(y) - 6, label, black);
  }
  canvas.line(left, bottom, right, bottom, black);
  canvas.line(left, top, left, bottom, black);
  canvas.text(10, 12, spec.title, black, 2);
  canvas.text((left + right) / 2 - Canvas::textWidth(spec.xLabel) / 2, bottom + 40, spec.xLabel, black);
  canvas.text(10, top - 34, spec.yLabel, black);

  for (const Series& s : series) {
    std::vector<std::pair<double, double>> pts;
    for (auto p : s.points)
      if ((!spec.logX || p.first > 0) && (!spec.logY || p.second > 0)) pts.push_back(p);
    for (size_t i = 1; i < pts.size(); ++i) canvas.line(px(pts[i - 1].first), py(pts[i - 1].second), px(pts[i].first), py(pts[i].second), s.colour);
    for (auto [x, y] : pts) canvas.rect(int(px(x)) - 4, int(py(y)) - 4, int(px(x)) + 5, int(py(y)) + 5, s.colour);
  }
  // The Pareto front over every series: nothing is both faster and more accurate.
  std::vector<std::pair<double, double>> front = paretoFront(all);
  for (size_t i = 1; i < front.size(); ++i) canvas.line(px(front[i - 1].first), py(front[i - 1].second), px(front[i].first), py(front[i].second), black, 2, true);
  for (auto [x, y] : front) {
    for (int a = 0; a < 48; ++a) canvas.pixel(int(px(x) + 8 * std::cos(a * 0.1309)), int(py(y) + 8 * std::sin(a * 0.1309)), black);
  }
  int ly = top;
  for (const Series& s : series) {
    canvas.rect(right + 20, ly + 2, right + 34, ly + 16, s.colour);
    canvas.text(right + 42, ly, s.name, black);
    ly += 26;
  }
  canvas.line(right + 20, ly + 9, right + 34, ly + 9, black, 2, true);
  canvas.text(right + 42, ly, "Pareto front", black);
  return image;
}

}  // namespace motorka::bench
