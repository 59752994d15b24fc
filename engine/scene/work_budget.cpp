#include "scene/work_budget.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace motorka {
namespace {

std::string withCommas(uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

namespace {
std::atomic<uint64_t> processMaxTriangles{kDefaultMaxTriangles}, processMaxBytes{0};
}  // namespace

WorkBudget processWorkBudget() { return {processMaxTriangles.load(), processMaxBytes.load()}; }

void setProcessWorkBudget(const WorkBudget& budget) {
  processMaxTriangles = budget.maxTriangles;
  processMaxBytes = budget.maxBytes;
}

uint64_t defaultMaxMemory() {
  static const uint64_t half = [] {  // asked once: a meter is made for every frame with target errors
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || pageSize <= 0) return uint64_t(4) << 30;
    return uint64_t(pages) * uint64_t(pageSize) / 2;
  }();
  return half;
}

uint64_t parseMemorySize(const std::string& text) {
  const auto bad = [&] { return std::invalid_argument("'" + text + "' is not a size (bytes, or a number with K, M, G or T: 512M, 2G)"); };
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    throw bad();
  }
  std::string unit = text.substr(used);
  while (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
  for (const char* suffix : {"iB", "B"}) {
    const std::string s(suffix);
    if (unit.size() > s.size() && unit.compare(unit.size() - s.size(), s.size(), s) == 0) {
      unit.resize(unit.size() - s.size());
      break;
    }
  }
  double scale = 1;
  if (unit.size() == 1) {
    switch (unit[0] | 0x20) {
      case 'k': scale = 0x1p10; break;
      case 'm': scale = 0x1p20; break;
      case 'g': scale = 0x1p30; break;
      case 't': scale = 0x1p40; break;
      default: throw bad();
    }
  } else if (!unit.empty() && unit != "B") {
    throw bad();
  }
  const double bytes = value * scale;
  if (!std::isfinite(bytes) || bytes < 0 || bytes >= 0x1p63) throw bad();
  return uint64_t(bytes);
}

std::string formatBytes(uint64_t bytes) {
  char out[32];
  if (bytes >= (uint64_t(1) << 30)) std::snprintf(out, sizeof out, "%.1f GiB", double(bytes) / 0x1p30);
  else if (bytes >= (uint64_t(1) << 20)) std::snprintf(out, sizeof out, "%.1f MiB", double(bytes) / 0x1p20);
  else std::snprintf(out, sizeof out, "%.0f KiB", std::ceil(double(bytes) / 0x1p10));
  return out;
}

WorkMeter::WorkMeter(WorkBudget budget) : budget_(budget) {
  if (budget_.maxBytes == 0) budget_.maxBytes = defaultMaxMemory();
}

void WorkMeter::claimBytes(uint64_t bytes, const std::string& what) {
  const uint64_t total = bytes_ + bytes;
  if (bytes > budget_.maxBytes || total > budget_.maxBytes) {
    throw BudgetError(what + " needs " + formatBytes(bytes) + (bytes_ ? ", " + formatBytes(total) + " with what is loaded" : "") +
                      ": over --max-memory " + formatBytes(budget_.maxBytes));
  }
  bytes_ = total;
}

void WorkMeter::claimTriangles(uint64_t triangles, const std::string& what) {
  const uint64_t total = triangles_ + triangles;
  if (budget_.maxTriangles != 0 && (triangles > budget_.maxTriangles || total > budget_.maxTriangles)) {
    throw BudgetError(what + " draws " + withCommas(triangles) + " triangles" +
                      (triangles_ ? ", " + withCommas(total) + " with the scene's others" : "") + ": over --max-triangles " +
                      withCommas(budget_.maxTriangles));
  }
  triangles_ = total;
}

}  // namespace motorka
