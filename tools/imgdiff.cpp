// imgdiff A.png B.png [--per-channel N] [--max-off F] [--max-mean M] [--diff OUT.png]
//                     [--crop X,Y,W,H] [--crop-expected X,Y,W,H] [--ignore 'X,Y,W,H;...']
// Compares two images with motorka's image tolerance; exit 0 when they agree, 1 when they do not,
// 2 on bad input. Prints one line with the figures. Crops compare a region of either image;
// ignored rectangles (in the compared images' coordinates, after cropping) do not count.
#include "image/compare.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace {

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

Rect parseRect(const std::string& text) {
  Rect r;
  char c1 = 0, c2 = 0, c3 = 0;
  std::istringstream in(text);
  if (!(in >> r.x >> c1 >> r.y >> c2 >> r.w >> c3 >> r.h) || c1 != ',' || c2 != ',' || c3 != ',' || r.w < 0 || r.h < 0) {
    throw std::invalid_argument("'" + text + "' is not X,Y,W,H");
  }
  return r;
}

std::vector<Rect> parseRects(const std::string& text) {
  std::vector<Rect> rects;
  std::istringstream in(text);
  for (std::string one; std::getline(in, one, ';');) {
    if (!one.empty()) rects.push_back(parseRect(one));
  }
  return rects;
}

motorka::Image8 crop(const motorka::Image8& image, const Rect& r) {
  if (r.x < 0 || r.y < 0 || uint32_t(r.x + r.w) > image.width || uint32_t(r.y + r.h) > image.height) {
    throw std::invalid_argument("the crop reaches outside the image");
  }
  motorka::Image8 out(uint32_t(r.w), uint32_t(r.h));
  for (uint32_t y = 0; y < out.height; ++y)
    for (uint32_t x = 0; x < out.width; ++x) out.set(x, y, image.at(uint32_t(r.x) + x, uint32_t(r.y) + y));
  return out;
}

// The ignored rectangles of `actual` take `expected`'s pixels (same-sized images only).
void ignore(motorka::Image8& actual, const motorka::Image8& expected, const std::vector<Rect>& rects) {
  if (actual.width != expected.width || actual.height != expected.height) return;
  for (const Rect& r : rects) {
    for (int y = std::max(r.y, 0); y < std::min(r.y + r.h, int(actual.height)); ++y)
      for (int x = std::max(r.x, 0); x < std::min(r.x + r.w, int(actual.width)); ++x)
        actual.set(uint32_t(x), uint32_t(y), expected.at(uint32_t(x), uint32_t(y)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare two images within a tolerance", "imgdiff"};
  std::string a, b, diffPath;
  motorka::Tolerance tolerance;
  app.add_option("actual", a, "The image to check")->required();
  app.add_option("expected", b, "The image it should match")->required();
  app.add_option("--per-channel", tolerance.perChannel, "A pixel is off when a channel differs by more")->capture_default_str();
  app.add_option("--max-off", tolerance.maxOffFraction, "Largest share of pixels that may be off")->capture_default_str();
  app.add_option("--max-mean", tolerance.maxMeanError, "Largest mean channel error, in 1/255 steps")->capture_default_str();
  app.add_option("--diff", diffPath, "Write a diff image here when they differ");
  std::string cropActual, cropExpected, ignored;
  app.add_option("--crop", cropActual, "Compare only this rectangle X,Y,W,H of the actual image");
  app.add_option("--crop-expected", cropExpected, "Compare only this rectangle X,Y,W,H of the expected image");
  app.add_option("--ignore", ignored, "Rectangles X,Y,W,H;... (after cropping) that do not count");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "imgdiff: error: %s\n", e.what());
    return 2;
  }
  try {
    motorka::Image8 actual = motorka::readImage(a), expected = motorka::readImage(b);
    if (!cropActual.empty()) actual = crop(actual, parseRect(cropActual));
    if (!cropExpected.empty()) expected = crop(expected, parseRect(cropExpected));
    ignore(actual, expected, parseRects(ignored));
    motorka::Comparison c = motorka::compareImages(actual, expected, tolerance);
    bool ok = c.passes(tolerance);
    std::printf("%s: %s (%ux%u against %ux%u)\n", ok ? "same" : "different", c.describe().c_str(), actual.width,
                actual.height, expected.width, expected.height);
    if (!ok && !diffPath.empty()) motorka::writePng(diffPath, motorka::diffImage(actual, expected, tolerance));
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imgdiff: error: %s\n", e.what());
    return 2;
  }
}
