#include "image/run_deflate.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <bit>
#include <array>
#include <cstring>
#include <memory>

namespace motorka {
namespace {

static_assert(std::endian::native == std::endian::little, "words are stored and compared as little-endian bytes");

constexpr size_t kMinRun = 3, kMaxRun = 258;  // deflate's shortest and longest match
constexpr int kEndOfBlock = 256, kLiteralCodes = 286, kMaxBits = 15, kMaxCodeLengthBits = 7;
constexpr size_t kBlockSymbols = 16384;  // a block's code follows the part of the image it covers

// Each match length's symbol (257 .. 285) and extra bits (RFC 1951, 3.2.5).
struct LengthCode {
  uint16_t symbol = 0;
  uint8_t extraBits = 0;
  uint16_t extra = 0;
};

const std::array<LengthCode, kMaxRun + 1>& matchLengthCodes() {
  static const std::array<LengthCode, kMaxRun + 1> table = [] {
    std::array<LengthCode, kMaxRun + 1> t{};
    const uint16_t base[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    const uint8_t bits[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int code = 0; code < 29; ++code) {
      const int last = code == 27 ? 257 : code == 28 ? 258 : base[code] + (1 << bits[code]) - 1;  // 258 has a code of its own
      for (int length = base[code]; length <= last; ++length) {
        t[size_t(length)] = {uint16_t(257 + code), bits[code], uint16_t(length - base[code])};
      }
    }
    return t;
  }();
  return table;
}

// Huffman code lengths for `freq`, none longer than `limit` (frequencies are halved until the tree
// fits). At least two symbols get a code, so that the code is complete as decoders expect.
std::vector<uint8_t> codeLengths(std::vector<uint32_t> freq, int limit) {
  size_t used = size_t(std::count_if(freq.begin(), freq.end(), [](uint32_t f) { return f > 0; }));
  for (size_t i = 0; used < 2 && i < freq.size(); ++i) {
    if (freq[i] == 0) freq[i] = 1, ++used;
  }
  std::vector<uint8_t> lengths(freq.size(), 0);
  // At most 286 symbols: the tree's arrays on the stack (this runs three times a block).
  constexpr size_t kMost = 2 * kLiteralCodes;
  std::array<uint64_t, kMost> leaves{}, weight{};  // leaves: frequency << 16 | symbol, least first
  std::array<uint16_t, kMost> parent{};
  std::array<uint8_t, kMost> depth{};
  for (;;) {
    size_t m = 0;
    for (uint32_t s = 0; s < freq.size(); ++s) {
      if (freq[s] > 0) leaves[m++] = uint64_t(freq[s]) << 16 | s;
    }
    std::sort(leaves.begin(), leaves.begin() + long(m));
    if (m < 2) return lengths;  // cannot happen: two symbols at least were given a frequency
    const size_t nodes = 2 * m - 1;
    for (size_t k = 0; k < m; ++k) weight[k] = leaves[k] >> 16;
    // Two queues, the leaves and the merged nodes (made in order of weight): the two lightest merge.
    size_t leaf = 0, merged = m;
    auto lightest = [&](size_t made) { return leaf < m && (merged >= made || weight[leaf] <= weight[merged]) ? leaf++ : merged++; };
    for (size_t made = m; made < nodes; ++made) {
      const size_t a = lightest(made), b = lightest(made);
      weight[made] = weight[a] + weight[b];
      parent[a] = parent[b] = uint16_t(made);
    }
    depth[nodes - 1] = 0;  // the root (the last node); a parent comes after its children
    int deepest = 0;
    for (size_t k = nodes - 1; k-- > 0;) {
      depth[k] = uint8_t(std::min(255, depth[parent[k]] + 1));
      if (k < m) deepest = std::max(deepest, int(depth[k]));
    }
    if (deepest <= limit) {
      for (size_t k = 0; k < m; ++k) lengths[leaves[k] & 0xFFFF] = depth[k];
      return lengths;
    }
    for (uint32_t& f : freq) f = f > 0 ? std::max(1u, f >> 1) : 0u;
  }
}

// Canonical codes for `lengths` (RFC 1951, 3.2.2), bit-reversed: deflate writes them from their
// first bit while the stream fills bytes from their lowest.
std::vector<uint16_t> canonicalCodes(const std::vector<uint8_t>& lengths) {
  std::array<uint16_t, kMaxBits + 2> count{}, next{};
  for (uint8_t l : lengths) ++count[l];
  count[0] = 0;
  for (int bits = 1, code = 0; bits <= kMaxBits; ++bits) next[bits] = uint16_t(code = (code + count[bits - 1]) << 1);
  std::vector<uint16_t> codes(lengths.size(), 0);
  for (size_t s = 0; s < lengths.size(); ++s) {
    if (lengths[s] == 0) continue;
    uint16_t code = next[lengths[s]]++, reversed = 0;
    for (int b = 0; b < lengths[s]; ++b) reversed = uint16_t(reversed << 1 | ((code >> b) & 1));
    codes[s] = reversed;
  }
  return codes;
}

// Bits into a buffer with eight bytes of room past what is written, lowest first: every put stores
// a whole word and moves on by the bytes it filled, with no branch to mispredict.
class BitWriter {
 public:
  explicit BitWriter(uint8_t* out) : out_(out) {}
  void put(uint64_t value, int bits) {  // bits <= 56
    pending_ |= value << count_;
    count_ += bits;
    std::memcpy(out_, &pending_, 8);  // little-endian, as deflate's bytes fill
    const int bytes = count_ >> 3;
    out_ += bytes;
    pending_ = bytes == 8 ? 0 : pending_ >> (8 * bytes);
    count_ &= 7;
  }
  uint8_t* finish() {
    if (count_ > 0) *out_++ = uint8_t(pending_);
    count_ = 0;
    return out_;
  }

 private:
  uint8_t* out_;
  uint64_t pending_ = 0;
  int count_ = 0;
};

// How far data[0 ..) repeats the bytes `distance` before it, up to `most`, eight bytes a step.
size_t matchLength(const uint8_t* data, size_t distance, size_t most) {
  size_t length = 0;
  for (uint64_t a, b; length + 8 <= most; length += 8) {
    std::memcpy(&a, data + length, 8);
    std::memcpy(&b, data + length - distance, 8);
    if (a != b) return length + size_t(__builtin_ctzll(a ^ b) / 8);
  }
  while (length < most && data[length] == data[length - distance]) ++length;
  return length;
}

// Symbols as the tokenizer writes them: a literal byte (0 .. 255), or a run: 256 + its length - 3.
constexpr size_t kSymbolIds = 256 + 256;
uint16_t runId(size_t length) { return uint16_t(256 + (length - kMinRun)); }

// One block: its symbols' counts, its codes, and each symbol's bits as written (code and extra
// bits in one value).
struct Block {
  size_t begin = 0, end = 0;  // its symbols
  std::vector<uint32_t> counts = std::vector<uint32_t>(kSymbolIds, 0);
  std::vector<uint8_t> literalLengths, distanceLengths, lengthLengths;
  std::vector<uint16_t> codeLengthCodes;
  size_t literalCount = 0, distanceCount = 0, orderCount = 0;
  std::vector<std::array<uint8_t, 2>> lengthSymbols;  // the code lengths run-length coded: (0 .. 18, extra)
  std::vector<uint32_t> value = std::vector<uint32_t>(kSymbolIds, 0);
  std::vector<uint8_t> bitCount = std::vector<uint8_t>(kSymbolIds, 0);
  uint32_t endValue = 0;
  uint8_t endBits = 0;
  uint64_t bits = 0;  // the block's size in bits

  static constexpr uint8_t kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  static constexpr uint8_t kLengthExtraBits[19] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 7};

  void make() {
    const auto& lengths = matchLengthCodes();
    std::vector<uint32_t> literalFreq(kLiteralCodes, 0), distanceFreq(30, 0);
    for (size_t s = 0; s < 256; ++s) literalFreq[s] = counts[s];
    for (size_t length = kMinRun; length <= kMaxRun; ++length) {
      literalFreq[lengths[length].symbol] += counts[runId(length)];
      distanceFreq[0] += counts[runId(length)];  // distance 1: code 0, no extra bits
    }
    literalFreq[kEndOfBlock] = 1;
    literalLengths = codeLengths(literalFreq, kMaxBits);
    distanceLengths = codeLengths(distanceFreq, kMaxBits);  // two codes at least, as for the literals
    const std::vector<uint16_t> literalCodes = canonicalCodes(literalLengths), distanceCodes = canonicalCodes(distanceLengths);
    literalCount = kLiteralCodes, distanceCount = 30;
    while (literalCount > 257 && literalLengths[literalCount - 1] == 0) --literalCount;
    while (distanceCount > 1 && distanceLengths[distanceCount - 1] == 0) --distanceCount;
    std::vector<uint8_t> sequence(literalLengths.begin(), literalLengths.begin() + long(literalCount));
    sequence.insert(sequence.end(), distanceLengths.begin(), distanceLengths.begin() + long(distanceCount));
    runLengthCode(sequence);
    std::vector<uint32_t> lengthFreq(19, 0);
    for (const auto& ls : lengthSymbols) ++lengthFreq[ls[0]];
    lengthLengths = codeLengths(lengthFreq, kMaxCodeLengthBits);
    codeLengthCodes = canonicalCodes(lengthLengths);
    orderCount = 19;
    while (orderCount > 4 && lengthLengths[kOrder[orderCount - 1]] == 0) --orderCount;

    for (size_t s = 0; s < 256; ++s) value[s] = literalCodes[s], bitCount[s] = literalLengths[s];
    for (size_t length = kMinRun; length <= kMaxRun; ++length) {
      const LengthCode& c = lengths[length];
      const uint8_t lengthBits = literalLengths[c.symbol];
      const size_t id = runId(length);
      value[id] = literalCodes[c.symbol] | uint32_t(c.extra) << lengthBits | uint32_t(distanceCodes[0]) << (lengthBits + c.extraBits);
      bitCount[id] = uint8_t(lengthBits + c.extraBits + distanceLengths[0]);
    }
    endValue = literalCodes[kEndOfBlock];
    endBits = literalLengths[kEndOfBlock];
    bits = 3 + 5 + 5 + 4 + 3 * orderCount + endBits;
    for (const auto& ls : lengthSymbols) bits += lengthLengths[ls[0]] + kLengthExtraBits[ls[0]];
    for (size_t id = 0; id < kSymbolIds; ++id) bits += uint64_t(counts[id]) * bitCount[id];
  }

  // Zeros in runs (17: 3 .. 10, 18: 11 .. 138), other lengths repeated (16: 3 .. 6 more), the rest as they are.
  void runLengthCode(const std::vector<uint8_t>& sequence) {
    lengthSymbols.clear();
    for (size_t i = 0; i < sequence.size();) {
      size_t run = 1;
      while (i + run < sequence.size() && sequence[i + run] == sequence[i]) ++run;
      if (sequence[i] == 0 && run >= 3) {
        run = std::min<size_t>(run, 138);
        lengthSymbols.push_back(run >= 11 ? std::array<uint8_t, 2>{18, uint8_t(run - 11)} : std::array<uint8_t, 2>{17, uint8_t(run - 3)});
      } else if (sequence[i] != 0 && run >= 4) {
        run = std::min<size_t>(run, 7);
        lengthSymbols.push_back({sequence[i], 0});
        lengthSymbols.push_back({16, uint8_t(run - 4)});
      } else {
        run = 1;
        lengthSymbols.push_back({sequence[i], 0});
      }
      i += run;
    }
  }

  void write(BitWriter& out, const std::vector<uint16_t>& symbols, bool final) const {
    out.put(final ? 1 : 0, 1);
    out.put(2, 2);  // dynamic Huffman codes
    out.put(uint32_t(literalCount - 257), 5);
    out.put(uint32_t(distanceCount - 1), 5);
    out.put(uint32_t(orderCount - 4), 4);
    for (size_t k = 0; k < orderCount; ++k) out.put(lengthLengths[kOrder[k]], 3);
    for (const auto& ls : lengthSymbols) {
      out.put(codeLengthCodes[ls[0]] | uint32_t(ls[1]) << lengthLengths[ls[0]], lengthLengths[ls[0]] + kLengthExtraBits[ls[0]]);
    }
    for (size_t s = begin; s < end; ++s) out.put(value[symbols[s]], bitCount[symbols[s]]);
    out.put(endValue, endBits);
  }
};

// Whether data[i .. i + 3) repeats the byte before, data[i - 1] (readable: see RunDeflater::add):
// one word's compare where four bytes can be read.
bool startsRun(const uint8_t* data, size_t i, size_t size) {
  if (i + 4 > size) return i + 3 <= size && data[i] == data[i - 1] && data[i + 1] == data[i - 1] && data[i + 2] == data[i - 1];
  uint32_t a, b;
  std::memcpy(&a, data + i, 4);
  std::memcpy(&b, data + i - 1, 4);
  return ((a ^ b) & 0x00FFFFFFu) == 0;  // little-endian: the first three bytes
}

}  // namespace

struct RunDeflater::State {
  std::vector<uint16_t> symbols;
  std::vector<Block> blocks;
  uint32_t adler = 1;
  bool started = false;  // a byte has been added: the next add's byte before it is readable
};

RunDeflater::RunDeflater() : state_(std::make_unique<State>()) {}
RunDeflater::~RunDeflater() = default;

void RunDeflater::reset() {
  state_->symbols.clear();
  state_->blocks.clear();
  state_->adler = 1;
  state_->started = false;
}

void RunDeflater::add(const uint8_t* data, size_t size) {
  if (size == 0) return;
  State& st = *state_;
  std::vector<uint16_t>& symbols = st.symbols;
  st.adler = libdeflate_adler32(st.adler, data, size);
  size_t i = 0;
  if (!st.started) {  // the first byte has nothing before it
    st.started = true;
    st.blocks.emplace_back().begin = 0;
    symbols.push_back(data[0]);
    ++st.blocks.back().counts[data[0]];
    i = 1;
  }
  while (i < size) {
    if (symbols.size() - st.blocks.back().begin >= kBlockSymbols) {  // the block is full: its code, and the next
      st.blocks.back().end = symbols.size();
      st.blocks.back().make();
      st.blocks.emplace_back().begin = symbols.size();
    }
    Block& block = st.blocks.back();
    const size_t blockEnd = block.begin + kBlockSymbols;
    while (i < size && symbols.size() < blockEnd) {
      // A run of the byte before (data[-1] for the first: the last byte added before).
      const size_t run = startsRun(data, i, size) ? matchLength(data + i, 1, std::min(kMaxRun, size - i)) : 0;
      if (run >= kMinRun) {
        const uint16_t id = runId(run);
        symbols.push_back(id);
        ++block.counts[id];
        i += run;
        continue;
      }
      symbols.push_back(data[i]);  // a byte that starts no run
      ++block.counts[data[i]];
      ++i;
    }
  }
}

std::vector<uint8_t> RunDeflater::finish() {
  State& st = *state_;
  if (st.blocks.empty()) st.blocks.emplace_back();  // no bytes: one empty block
  st.blocks.back().end = st.symbols.size();
  st.blocks.back().make();
  uint64_t totalBits = 0;
  for (const Block& block : st.blocks) totalBits += block.bits;
  std::vector<uint8_t> out(2 + (totalBits + 7) / 8 + 4 + 8);  // 8: the writer's last word
  out[0] = 0x78, out[1] = 0x01;  // deflate, 32K window, no dictionary, fastest
  BitWriter bits(out.data() + 2);
  for (size_t b = 0; b < st.blocks.size(); ++b) st.blocks[b].write(bits, st.symbols, b + 1 == st.blocks.size());
  uint8_t* end = bits.finish();
  for (int shift = 24; shift >= 0; shift -= 8) *end++ = uint8_t(st.adler >> shift);
  out.resize(size_t(end - out.data()));
  reset();
  return out;
}

std::vector<uint8_t> zlibCompressRuns(const uint8_t* data, size_t size) {
  RunDeflater deflater;
  deflater.add(data, size);
  return deflater.finish();
}

}  // namespace motorka
