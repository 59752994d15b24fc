#include "demo_scenario.hpp"

#include "gpu/unique.hpp"
#include "process_memory.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <sys/resource.h>
#include <unistd.h>

namespace motorka::app {
namespace {

constexpr double kMinimizedSeconds = 2.0;
constexpr int kStormResizes = 50;
constexpr double kStormSeconds = 2.0;
constexpr int64_t kSoakFrames = 10000, kSoakEvery = 500;

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) + double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

}  // namespace

DemoScenario::DemoScenario(std::string name) : name_(std::move(name)) {
  if (!name_.empty() && name_ != "minimize" && name_ != "resize-storm" && name_ != "soak") {
    throw std::invalid_argument("unknown scenario '" + name_ + "' (minimize, resize-storm or soak)");
  }
}

bool DemoScenario::beforeFrame(GLFWwindow* window, int64_t drawn, uint32_t recreations) {
  if (name_ == "minimize") {
    if (drawn == 5 && iconifiedAt_ < 0) {
      iconifiedAt_ = drawn;
      glfwIconifyWindow(window);
      minimizedSince_ = Clock::now();  // until the window manager has iconified it
      minimizing_ = true;
    }
    if (minimizing_ && !measuring_ && std::chrono::duration<double>(Clock::now() - minimizedSince_).count() > 5.0) {
      std::printf("scenario: the window was never minimized (is a window manager running?)\n");
      return false;
    }
    if (restoreRequested_ && restoredAt_ < 0) restoredAt_ = drawn;  // the first frame after the restore
    if (restoredAt_ >= 0 && drawn >= restoredAt_ + 5) {
      std::printf("scenario: drew %lld frames after the restore\n", static_cast<long long>(drawn - restoredAt_));
      return false;
    }
    return true;
  }
  if (name_ == "resize-storm") {
    auto now = Clock::now();
    if (resizes_ == 0 && drawn == 2) stormStart_ = lastResize_ = now;
    if (drawn >= 2 && resizes_ < kStormResizes) {
      // On a fixed schedule from the storm's start (one every 40 ms), whatever the frame time: a
      // slow frame (a sanitizer build) is followed by the resizes it held up, each one processed.
      const double interval = kStormSeconds / kStormResizes;
      const double elapsed = std::chrono::duration<double>(now - stormStart_).count();
      while (resizes_ < kStormResizes && elapsed >= resizes_ * interval) {
        // Sizes that change every time, odd ones among them.
        glfwSetWindowSize(window, 160 + (resizes_ * 37) % 241, 120 + (resizes_ * 53) % 181);
        glfwPollEvents();
        lastResize_ = now;
        ++resizes_;
      }
    }
    if (resizes_ == kStormResizes && std::chrono::duration<double>(now - lastResize_).count() > 0.3) {
      std::printf("scenario: %d resizes in %.2f s, %lld frames, %u swapchain recreations\n", resizes_,
                  std::chrono::duration<double>(lastResize_ - stormStart_).count(), static_cast<long long>(drawn), recreations);
      return false;
    }
    return true;
  }
  if (name_ == "soak") {
    if (drawn % kSoakEvery == 0) {
      std::printf("scenario: frame %lld: resident %ld KiB, live Vulkan objects %lld, %u swapchain recreations\n",
                  static_cast<long long>(drawn), residentKiB(), static_cast<long long>(gpu::liveObjects()), recreations);
      std::fflush(stdout);
      if (drawn > 0) glfwSetWindowSize(window, 200 + int(drawn / kSoakEvery % 2) * 41, 150 + int(drawn / kSoakEvery % 3) * 23);
    }
    return drawn < kSoakFrames;
  }
  return true;
}

void DemoScenario::whileMinimized(GLFWwindow* window) {
  if (name_ != "minimize" || !minimizing_) return;
  if (!measuring_) {
    // From the moment the demo finds itself minimized: the CPU it uses while it waits.
    measuring_ = true;
    minimizedSince_ = Clock::now();
    cpuAtMinimize_ = cpuSeconds();
    return;
  }
  const double waited = std::chrono::duration<double>(Clock::now() - minimizedSince_).count();
  if (waited < kMinimizedSeconds) return;
  const double cpu = cpuSeconds() - cpuAtMinimize_;
  std::printf("scenario: minimized %.2f s, CPU %.3f s (%.1f%% of a core)\n", waited, cpu, 100.0 * cpu / waited);
  minimizing_ = measuring_ = false;
  restoreRequested_ = true;
  glfwRestoreWindow(window);
}

}  // namespace motorka::app
