// imgdiff A.png B.png [--per-channel N] [--max-off F] [--max-mean M] [--diff OUT.png]
// Compares two images with motorka's image tolerance; exit 0 when they agree, 1 when they do not,
// 2 on bad input. Prints one line with the figures.
#include "image/compare.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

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
