#include "compare_command.hpp"

#include "image/error_map.hpp"
#include "image/flip_stats.hpp"
#include "image/image.hpp"
#include "image/output_file.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace motorka::app {

void addCompareCommand(CLI::App& app, CompareOptions& options) {
  CLI::App* compare = app.add_subcommand("compare",
                                         "Compare two images by FLIP (B against A: A the golden or the reference); exit 1 when "
                                         "a threshold is exceeded or the sizes differ");
  compare->add_option("A", options.reference, "The golden (reference) image, PNG or JPEG")->required();
  compare->add_option("B", options.test, "The image tested against it")->required();
  compare->add_option("--map", options.map, "Write the per-pixel FLIP here, in the magma colour map (black: none, pale yellow: the largest)");
  compare->add_option("--max-mean", options.maxMean, "Fail when the mean FLIP is over this")->check(CLI::Range(0.0, 1.0));
  compare->add_option("--max-p99", options.maxP99, "Fail when the 99th percentile of the pixels' FLIP is over this")->check(CLI::Range(0.0, 1.0));
  compare->add_option("--max-pixels", options.maxPixels, "Fail when more than this many pixels have a FLIP over --pixel-flip");
  compare->add_option("--pixel-flip", options.pixelFlip, "The FLIP over which a pixel counts for --max-pixels and the count printed")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  compare->add_flag("--json", options.json, "Print the figures as one JSON object instead of a line");
}

int runCompare(const CompareOptions& options) {
  const Image8 a = readImage(options.reference);
  const Image8 b = readImage(options.test);
  if (a.width != b.width || a.height != b.height) {
    std::fprintf(stderr, "motorka: compare: the sizes differ: %s is %ux%u, %s is %ux%u\n", options.reference.c_str(), a.width, a.height,
                 options.test.c_str(), b.width, b.height);
    return 1;
  }
  const FlipResult error = flip(a, b);
  FlipThresholds t;
  t.maxMean = options.maxMean;
  t.maxP99 = options.maxP99;
  t.maxPixels = options.maxPixels;
  t.pixelFlip = options.pixelFlip;
  const FlipStats stats = flipStats(error, t.pixelFlip);
  const std::vector<std::string> over = thresholdsExceeded(stats, t);
  if (!options.map.empty()) writePng(options.map, errorMap(error, a.width, a.height));
  std::FILE* out = isStandardOutput(options.map) ? stderr : stdout;  // the map may be on stdout
  if (options.json) {
    nlohmann::json j = {{"mean", stats.mean},       {"p95", stats.p95},
                        {"p99", stats.p99},         {"max", stats.max},
                        {"pixels", stats.pixels},   {"pixels_over", stats.pixelsOver},
                        {"pixel_flip", t.pixelFlip}, {"exceeded", over},
                        {"passed", over.empty()}};
    std::fprintf(out, "%s\n", j.dump().c_str());
  } else {
    std::fprintf(out, "FLIP of %s against %s (%ux%u): %s\n", options.test.c_str(), options.reference.c_str(), a.width, a.height,
                 describeFlipStats(stats).c_str());
    if (!options.map.empty()) {
      std::fprintf(out, "wrote %s\n", isStandardOutput(options.map) ? "standard output" : std::filesystem::absolute(options.map).c_str());
    }
  }
  for (const std::string& o : over) std::fprintf(stderr, "motorka: compare: over the threshold: %s\n", o.c_str());
  return over.empty() ? 0 : 1;
}

}  // namespace motorka::app
