#include "bench/plot.hpp"

#include <algorithm>
#include <cairo-svg.h>
#include <cairo.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <tuple>
#include <limits>
#include <memory>
#include <stdexcept>

namespace motorka::bench {
namespace {

constexpr double kMarginLeft = 96, kMarginRight = 24, kMarginTop = 48, kMarginBottom = 64;
constexpr const char* kFont = "DejaVu Sans";  // fonts-dejavu-core (tools/setup.sh); fontconfig falls back to any sans

bool plottable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// The range of the values padded by 8% of its span (of its logarithm on a log axis); a single
// value gets a decade (or one unit) around it.
std::pair<double, double> paddedRange(const std::vector<double>& values, bool log) {
  if (values.empty()) return log ? std::pair(1.0, 10.0) : std::pair(0.0, 1.0);
  auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  double a = log ? std::log10(*lo) : *lo, b = log ? std::log10(*hi) : *hi;
  const double pad = b > a ? 0.08 * (b - a) : 0.5;
  a -= pad, b += pad;
  return log ? std::pair(std::pow(10.0, a), std::pow(10.0, b)) : std::pair(a, b);
}

std::string tickLabel(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void setColour(cairo_t* cr, const std::array<uint8_t, 3>& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, alpha);
}

void showText(cairo_t* cr, const std::string& text, double x, double y, double size, double alignX, double alignY,
              bool vertical = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (vertical) cairo_rotate(cr, -M_PI / 2);
  cairo_move_to(cr, -e.x_bearing - alignX * e.width, -e.y_bearing - alignY * e.height);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

// A curve's point is a disc, a loose one a square.
void marker(cairo_t* cr, double x, double y, bool disc) {
  if (disc) cairo_arc(cr, x, y, 4.5, 0, 2 * M_PI);
  else cairo_rectangle(cr, x - 4, y - 4, 8, 8);
  cairo_fill(cr);
}

void drawAxes(cairo_t* cr, const PlotLayout& l, const PlotSpec& spec) {
  cairo_set_line_width(cr, 1.0);
  for (double t : l.xTicks) {
    const double x = std::round(l.toX(t)) + 0.5;
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, x, l.top), cairo_line_to(cr, x, l.bottom), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    showText(cr, tickLabel(t), x, l.bottom + 6, 12, 0.5, 0.0);
  }
  for (double t : l.yTicks) {
    const double y = std::round(l.toY(t)) + 0.5;
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, l.left, y), cairo_line_to(cr, l.right, y), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    showText(cr, tickLabel(t), l.left - 6, y, 12, 1.0, 0.5);
  }
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_rectangle(cr, l.left + 0.5, l.top + 0.5, l.right - l.left, l.bottom - l.top);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  showText(cr, spec.title, spec.width / 2.0, 14, 16, 0.5, 0.0);
  showText(cr, spec.xLabel + (spec.logX ? " (log)" : ""), (l.left + l.right) / 2, spec.height - 12.0, 13, 0.5, 1.0);
  showText(cr, spec.yLabel + (spec.logY ? " (log)" : ""), 14, (l.top + l.bottom) / 2, 13, 0.5, 0.0, true);
}

void drawSeries(cairo_t* cr, const PlotLayout& l, const std::vector<Series>& series, bool withFront) {
  // The Pareto front over every point: no configuration is both faster and more accurate.
  std::vector<std::pair<double, double>> all;
  for (const PlotLayout::Point& p : l.points) all.push_back(series[p.series].points[p.index]);
  const auto front = withFront ? paretoFront(all) : std::vector<std::pair<double, double>>{};
  if (front.size() > 1) {
    cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.6);
    cairo_set_line_width(cr, 1.5);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    for (size_t i = 0; i < front.size(); ++i) {
      const double x = l.toX(front[i].first), y = l.toY(front[i].second);
      if (i == 0) cairo_move_to(cr, x, y);
      else cairo_line_to(cr, x, l.toY(front[i - 1].second)), cairo_line_to(cr, x, y);  // a step: the best error so far
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (size_t s = 0; s < series.size(); ++s) {
    setColour(cr, series[s].colour);
    cairo_set_line_width(cr, 2.0);
    bool first = true;
    for (const PlotLayout::Point& p : l.points) {
      if (p.series != s || !series[s].connected) continue;
      if (first) cairo_move_to(cr, p.x, p.y);
      else cairo_line_to(cr, p.x, p.y);
      first = false;
    }
    cairo_stroke(cr);
    for (const PlotLayout::Point& p : l.points) {
      if (p.series != s) continue;
      marker(cr, p.x, p.y, series[s].connected);
    }
  }
}

// The legend's box: a row per series and one for the front, wide enough for the longest name.
std::pair<double, double> legendSize(const std::vector<Series>& series, bool withFront) {
  size_t longest = withFront ? std::string("Pareto front").size() : 0;
  for (const Series& s : series) longest = std::max(longest, s.name.size());
  return {44 + 7.5 * double(longest), 12 + 20.0 * double(series.size() + (withFront ? 1 : 0))};
}

void drawLegend(cairo_t* cr, const PlotLayout& l, const std::vector<Series>& series, bool withFront) {
  const auto [w, h] = legendSize(series, withFront);
  const bool rightSide = l.legend == PlotLayout::Corner::TopRight || l.legend == PlotLayout::Corner::BottomRight;
  const bool topSide = l.legend == PlotLayout::Corner::TopLeft || l.legend == PlotLayout::Corner::TopRight;
  const double x = rightSide ? l.right - w - 10 : l.left + 10, y = topSide ? l.top + 10 : l.bottom - h - 10;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (size_t s = 0; s < series.size() + (withFront ? 1 : 0); ++s) {
    const double row = y + 16 + 20.0 * double(s);
    if (s < series.size()) {
      setColour(cr, series[s].colour);
      marker(cr, x + 16, row, series[s].connected);
    } else {
      cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.6);
      const double dash[] = {6.0, 4.0};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_move_to(cr, x + 6, row), cairo_line_to(cr, x + 26, row), cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    showText(cr, s < series.size() ? series[s].name : "Pareto front", x + 32, row, 12, 0.0, 0.5);
  }
}

void draw(cairo_t* cr, const std::vector<Series>& series, const PlotSpec& spec) {
  const PlotLayout l = layoutPlot(series, spec);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  drawAxes(cr, l, spec);
  cairo_save(cr);
  cairo_rectangle(cr, l.left, l.top, l.right - l.left, l.bottom - l.top);
  cairo_clip(cr);
  drawSeries(cr, l, series, spec.paretoFront);
  cairo_restore(cr);
  drawLegend(cr, l, series, spec.paretoFront);
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string(what) + ": " + cairo_status_to_string(status));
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

double PlotLayout::toX(double v) const {
  const double t = logX ? (std::log10(v) - std::log10(x0)) / (std::log10(x1) - std::log10(x0)) : (v - x0) / (x1 - x0);
  return left + (right - left) * t;
}

double PlotLayout::toY(double v) const {
  const double t = logY ? (std::log10(v) - std::log10(y0)) / (std::log10(y1) - std::log10(y0)) : (v - y0) / (y1 - y0);
  return bottom - (bottom - top) * t;
}

std::vector<double> axisTicks(double lo, double hi, bool log) {
  std::vector<double> ticks;
  if (!(hi > lo)) return ticks;
  if (log) {
    // The densest of these mantissa sets that gives at most 10 ticks, the sparsest that gives 3.
    const std::vector<std::vector<double>> sets{{1, 2, 3, 4, 5, 6, 7, 8, 9}, {1, 2, 5}, {1}};
    for (const std::vector<double>& mantissas : sets) {
      std::vector<double> candidate;
      for (int e = int(std::floor(std::log10(lo))); e <= int(std::ceil(std::log10(hi))); ++e) {
        for (double m : mantissas) {
          const double v = m * std::pow(10.0, e);
          if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12)) candidate.push_back(v);
        }
      }
      ticks = candidate;
      if (ticks.size() <= 10) break;
    }
    // Still too many: every k-th decade.
    for (size_t k = 2; ticks.size() > 10; ++k) {
      std::vector<double> every;
      for (size_t i = 0; i < ticks.size(); i += k) every.push_back(ticks[i]);
      ticks = every;
    }
    if (ticks.size() >= 2) return ticks;
    // A range within one step of the mantissas: linear ticks inside it.
  }
  const double span = hi - lo, raw = span / 5, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  ticks.clear();
  for (double v = std::ceil(lo / step) * step; v <= hi * (1 + 1e-12) + 1e-300; v += step) ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

PlotLayout layoutPlot(const std::vector<Series>& series, const PlotSpec& spec) {
  PlotLayout l;
  l.logX = spec.logX;
  l.logY = spec.logY;
  l.left = kMarginLeft;
  l.top = kMarginTop;
  l.right = double(spec.width) - kMarginRight;
  l.bottom = double(spec.height) - kMarginBottom;
  std::vector<double> xs, ys;
  for (const Series& s : series) {
    for (const auto& [x, y] : s.points) {
      if (plottable(x, spec.logX) && plottable(y, spec.logY)) xs.push_back(x), ys.push_back(y);
    }
  }
  std::tie(l.x0, l.x1) = paddedRange(xs, spec.logX);
  std::tie(l.y0, l.y1) = paddedRange(ys, spec.logY);
  l.xTicks = axisTicks(l.x0, l.x1, spec.logX);
  l.yTicks = axisTicks(l.y0, l.y1, spec.logY);
  for (size_t s = 0; s < series.size(); ++s) {
    for (size_t i = 0; i < series[s].points.size(); ++i) {
      const auto [x, y] = series[s].points[i];
      if (plottable(x, spec.logX) && plottable(y, spec.logY)) l.points.push_back({s, i, l.toX(x), l.toY(y)});
    }
  }
  // The legend in the corner with the fewest points under it (or near it).
  const auto [legendW, legendH] = legendSize(series, spec.paretoFront);
  const double w = legendW + 20, h = legendH + 20;
  size_t fewest = SIZE_MAX;
  for (PlotLayout::Corner c : {PlotLayout::Corner::TopRight, PlotLayout::Corner::TopLeft, PlotLayout::Corner::BottomRight,
                               PlotLayout::Corner::BottomLeft}) {
    const bool rightSide = c == PlotLayout::Corner::TopRight || c == PlotLayout::Corner::BottomRight;
    const bool topSide = c == PlotLayout::Corner::TopLeft || c == PlotLayout::Corner::TopRight;
    const double x0 = rightSide ? l.right - w : l.left, y0 = topSide ? l.top : l.bottom - h;
    const size_t under = size_t(std::count_if(l.points.begin(), l.points.end(), [&](const PlotLayout::Point& p) {
      return p.x >= x0 && p.x <= x0 + w && p.y >= y0 && p.y <= y0 + h;
    }));
    if (under < fewest) fewest = under, l.legend = c;
  }
  return l;
}

Image8 plotImage(const std::vector<Series>& series, const PlotSpec& spec) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(spec.width), int(spec.height)), cairo_surface_destroy);
  check(cairo_surface_status(surface.get()), "cairo image surface");
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  draw(cr.get(), series, spec);
  check(cairo_status(cr.get()), "cairo drawing");
  cairo_surface_flush(surface.get());
  Image8 image(spec.width, spec.height);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (uint32_t y = 0; y < spec.height; ++y) {
    for (uint32_t x = 0; x < spec.width; ++x) {
      uint32_t pixel;  // RGB24: 0x00RRGGBB in native byte order
      std::memcpy(&pixel, data + size_t(y) * size_t(stride) + 4 * size_t(x), 4);
      image.set(x, y, {uint8_t(pixel >> 16), uint8_t(pixel >> 8), uint8_t(pixel), 255});
    }
  }
  return image;
}

std::string plotSvg(const std::vector<Series>& series, const PlotSpec& spec) {
  std::string svg;
  auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  {
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        cairo_svg_surface_create_for_stream(append, &svg, spec.width, spec.height), cairo_surface_destroy);
    check(cairo_surface_status(surface.get()), "cairo SVG surface");
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
    draw(cr.get(), series, spec);
    check(cairo_status(cr.get()), "cairo drawing");
  }  // the surface writes its last bytes when it is destroyed
  return svg;
}

}  // namespace motorka::bench
