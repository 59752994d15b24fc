#include "check_run.hpp"

#include "context_options.hpp"
#include "gpu/context.hpp"
#include "gpu/error.hpp"
#include "image/error_map.hpp"
#include "image/input_file.hpp"
#include "image/output_file.hpp"
#include "progress_line.hpp"
#include "render/renderer.hpp"
#include "render_setup.hpp"

#include <chrono>
#include <cstdio>
#include <deque>
#include <future>
#include <new>

namespace motorka::app {

const char* caseStatusName(CaseStatus status) {
  switch (status) {
    case CaseStatus::Passed: return "passed";
    case CaseStatus::Failed: return "failed";
    case CaseStatus::NoGolden: return "no golden";
    case CaseStatus::Error: return "error";
  }
  return "error";
}

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct RenderedCase {
  Image8 image;
  std::string drawnWith, command, error;
  double seconds = 0;
};

bool hasArg(const CheckCase& c, const std::string& option) {
  for (const auto& a : c.renderArgs) {
    if (a.first == option) return true;
  }
  return false;
}

// The case drawn as `render` draws its options; a budget is planned with fixed costs unless the
// case says otherwise, so that the frame is the same every run.
RenderedCase renderOne(render::Renderer& renderer, const CheckCase& c) {
  RenderedCase r;
  const auto start = Clock::now();
  CheckCase drawn = c;
  r.command = caseRenderCommand(drawn, c.name + ".png");
  try {
    RenderCommandOptions options = c.options;
    RenderSetup setup = prepareRender(options);
    if (setup.maxFlip > 0 && !hasArg(c, "--plan-costs")) {
      options.planCosts = "fixed";
      drawn.renderArgs.emplace_back("--plan-costs", "fixed");
      r.command = caseRenderCommand(drawn, c.name + ".png");
    }
    DrawnFrame frame = drawFrame(renderer, options, setup);
    r.image = std::move(frame.image);
    r.drawnWith = std::move(frame.drawnWith);
  } catch (const gpu::VulkanError&) {
    throw;  // the device: every case after this one would fail the same way
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.seconds = secondsSince(start);
  return r;
}

void writeBeside(const std::filesystem::path& path, const Image8& image) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  writePng(path.string(), image);
}

std::string sizeText(uint32_t w, uint32_t h) { return std::to_string(w) + "x" + std::to_string(h); }

// The frame against its golden: figures, images under `out`, the golden written where asked.
CaseResult compareOne(const CheckCase& c, RenderedCase r, const CheckRunOptions& o) {
  const auto start = Clock::now();
  CaseResult res;
  res.name = c.name;
  res.thresholds = c.thresholds;
  res.golden = c.golden.string();
  res.command = r.command;
  res.drawnWith = r.drawnWith;
  res.seconds = r.seconds;
  if (!r.error.empty()) {
    res.status = CaseStatus::Error;
    res.message = r.error;
    return res;
  }
  try {
    res.width = r.image.width;
    res.height = r.image.height;
    const std::string stem = "images/" + c.name;
    writePng((o.out / (stem + ".new.png")).string(), r.image);
    res.newImage = stem + ".new.png";
    std::error_code ec;
    if (!std::filesystem::exists(c.golden, ec)) {
      res.status = CaseStatus::NoGolden;
      res.message = "no golden image " + res.golden;
      std::filesystem::path target = c.golden;
      if (o.update == UpdateGoldens::None) target.replace_extension(".new.png");
      writeBeside(target, r.image);
      res.updated = target.string();
      if (o.update == UpdateGoldens::None) res.message += " (the new frame is written beside it: " + res.updated + ")";
      res.seconds += secondsSince(start);
      return res;
    }
    const std::string goldenBytes = readInput(res.golden, kMaxImageFileBytes, "the golden image");
    const Image8 golden = decodeImage(goldenBytes, res.golden);
    writeTextOutput((o.out / (stem + ".golden.png")).string(), goldenBytes);
    res.goldenImage = stem + ".golden.png";
    res.goldenWidth = golden.width;
    res.goldenHeight = golden.height;
    if (golden.width != r.image.width || golden.height != r.image.height) {
      res.status = CaseStatus::Failed;
      res.message = "the golden is " + sizeText(golden.width, golden.height) + ", the frame " + sizeText(r.image.width, r.image.height);
    } else {
      const FlipResult error = flip(golden, r.image);
      res.compared = true;
      res.stats = flipStats(error, c.thresholds.pixelFlip);
      res.exceeded = thresholdsExceeded(res.stats, c.thresholds);
      writePng((o.out / (stem + ".flip.png")).string(), errorMap(error, golden.width, golden.height));
      res.flipImage = stem + ".flip.png";
      res.status = res.exceeded.empty() ? CaseStatus::Passed : CaseStatus::Failed;
      for (const std::string& e : res.exceeded) res.message += (res.message.empty() ? "" : "; ") + e;
    }
    if (o.update == UpdateGoldens::All || (o.update == UpdateGoldens::Failing && res.status != CaseStatus::Passed)) {
      writeBeside(c.golden, r.image);
      res.updated = res.golden;
    }
  } catch (const std::runtime_error& e) {  // a golden that cannot be read, an image that cannot be written
    res.status = CaseStatus::Error;
    res.message = e.what();
  }
  res.seconds += secondsSince(start);
  return res;
}

}  // namespace

std::vector<CaseResult> runCases(const GlobalOptions& global, const CheckSuite& suite, const std::vector<size_t>& indices,
                                 const CheckRunOptions& options, std::string& deviceName, std::string& driver,
                                 size_t& validationMessages) {
  std::filesystem::create_directories(options.out / "images");
  gpu::Context ctx(contextOptions(global));
  render::Renderer renderer(ctx, pipelineCachePath(ctx));
  deviceName = ctx.deviceName();
  driver = ctx.driverDescription();
  // The device draws case k + 1 while case k is compared and written on the CPU: on lavapipe the
  // FLIP and the PNGs are a third of a small case's time.
  std::deque<std::future<CaseResult>> pending;
  std::vector<CaseResult> results;
  auto collect = [&]() {
    results.push_back(pending.front().get());
    pending.pop_front();
  };
  for (size_t k = 0; k < indices.size(); ++k) {
    const CheckCase& c = suite.cases[indices[k]];
    std::fprintf(stderr, "\rmotorka: check: case %zu of %zu: %-40s", k + 1, indices.size(), c.name.c_str());
    std::fflush(stderr);
    progressLineOpened();
    RenderedCase rendered = renderOne(renderer, c);
    while (pending.size() >= size_t(std::max(1, options.jobs))) collect();
    pending.push_back(std::async(std::launch::async, compareOne, std::cref(c), std::move(rendered), std::cref(options)));
  }
  while (!pending.empty()) collect();
  endProgressLine();
  validationMessages = ctx.validationMessageCount();
  return results;
}

}  // namespace motorka::app
