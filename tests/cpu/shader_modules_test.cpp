// The embedded SPIR-V modules, read as words: only the counting twins store to a storage buffer.
// lavapipe (Mesa 22.3) treats a storage buffer as written when the SPIR-V has any store or atomic
// on it, even one a specialization constant compiles out, and then waits for all work in flight
// whenever the buffer is bound again (interface.h, MOTORKA_COUNT_FRAGMENTS).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "gpu/embedded_shaders.hpp"

namespace {

constexpr uint32_t kOpVariable = 59, kOpStore = 62, kOpCopyMemory = 63, kOpAccessChain = 65,
                   kOpInBoundsAccessChain = 66, kOpPtrAccessChain = 67, kOpInBoundsPtrAccessChain = 70,
                   kOpAtomicStore = 228, kOpAtomicFirst = 229, kOpAtomicLast = 242;
constexpr uint32_t kStorageClassStorageBuffer = 12;

// Whether any store, copy or atomic read-modify-write goes through a pointer into a StorageBuffer
// variable (followed through access chains, which SPIR-V defines before their uses).
bool writesStorageBuffer(std::span<const uint32_t> words) {
  std::set<uint32_t> pointers;
  bool writes = false;
  for (size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16, op = words[i] & 0xffffu;
    if (count == 0 || i + count > words.size()) throw std::runtime_error("malformed SPIR-V");
    const uint32_t* w = &words[i];
    if (op == kOpVariable && count >= 4 && w[3] == kStorageClassStorageBuffer) pointers.insert(w[2]);
    if ((op == kOpAccessChain || op == kOpInBoundsAccessChain || op == kOpPtrAccessChain ||
         op == kOpInBoundsPtrAccessChain) && count >= 4 && pointers.contains(w[3])) {
      pointers.insert(w[2]);
    }
    if ((op == kOpStore || op == kOpCopyMemory || op == kOpAtomicStore) && pointers.contains(w[1])) writes = true;
    if (op >= kOpAtomicFirst && op <= kOpAtomicLast && count >= 4 && pointers.contains(w[3])) writes = true;
    i += count;
  }
  return writes;
}

TEST(ShaderModules, OnlyTheCountingFragmentStagesWriteAStorageBuffer) {
  std::set<std::string> names;
  for (const motorka::shaders::Module* m : motorka::shaders::all()) names.insert(m->name);
  size_t counting = 0;
  for (const motorka::shaders::Module* m : motorka::shaders::all()) {
    const std::string name = m->name;
    const bool isCounting = name.ends_with("_counting.frag");
    EXPECT_EQ(writesStorageBuffer(m->words), isCounting) << name;
    if (!isCounting) continue;
    ++counting;
    // Each counting stage is the twin of one that draws the same without counting.
    EXPECT_TRUE(names.contains(name.substr(0, name.size() - std::string("_counting.frag").size()) + ".frag")) << name;
  }
  // gouraud and per_pixel, each plain and textured, and the per-pixel ones with 1..N lights' points.
  EXPECT_GE(counting, 4u);
}

TEST(ShaderModules, TheScanSeesAStoreThroughAnAccessChain) {
  // A hand-made module body: %1 = OpVariable StorageBuffer; %2 = OpAccessChain %1; OpStore %2 %3.
  const uint32_t header[5] = {0x07230203u, 0x00010600u, 0, 10, 0};
  std::vector<uint32_t> words(header, header + 5);
  auto add = [&](std::initializer_list<uint32_t> operands, uint32_t op) {
    words.push_back(uint32_t(operands.size() + 1) << 16 | op);
    words.insert(words.end(), operands);
  };
  add({7, 1, kStorageClassStorageBuffer}, kOpVariable);
  add({8, 2, 1, 4}, kOpAccessChain);
  EXPECT_FALSE(writesStorageBuffer(words));
  add({2, 3}, kOpStore);
  EXPECT_TRUE(writesStorageBuffer(words));
  words.resize(words.size() - 3);
  add({5, 6, 2, 4, 4, 9}, 234);  // OpAtomicIAdd
  EXPECT_TRUE(writesStorageBuffer(words));
}

}  // namespace
