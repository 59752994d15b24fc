#include "gpu/unique.hpp"

#include <atomic>

namespace motorka::gpu {
namespace {
std::atomic<int64_t> live{0};
}

int64_t liveObjects() { return live.load(); }

namespace detail {
void countObject(int delta) { live += delta; }
}  // namespace detail

}  // namespace motorka::gpu
