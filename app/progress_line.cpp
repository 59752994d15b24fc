#include "progress_line.hpp"

#include <atomic>
#include <cstdio>

namespace motorka::app {
namespace {
std::atomic<bool> g_open{false};
}

void progressLineOpened() { g_open = true; }

void endProgressLine() {
  if (g_open.exchange(false)) std::fputc('\n', stderr);
}

}  // namespace motorka::app
