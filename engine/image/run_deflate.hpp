#pragma once
// A zlib stream (RFC 1950/1951) whose only matches are runs: a byte repeated (distance 1), coded in
// one dynamic-Huffman block. A rendered frame after PNG's Sub filter is almost all zero bytes (95%
// of LuxoGrandpa's), which a run finder skips eight at a time; a general compressor spends as long
// on those bytes as on the rest. About ten times faster than libdeflate's level 2 on such frames, at
// a size between its level 1 and zlib's run-length strategy.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace motorka {

// The stream of bytes added piece by piece (a PNG's rows as they are filtered, each while it is
// in the cache). A piece after the first must have the previous piece's last byte at data[-1]:
// runs continue across pieces.
class RunDeflater {
 public:
  RunDeflater();
  ~RunDeflater();
  void add(const uint8_t* data, size_t size);
  // The zlib stream of everything added; the deflater is then empty again, its buffers kept.
  std::vector<uint8_t> finish();
  void reset();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

std::vector<uint8_t> zlibCompressRuns(const uint8_t* data, size_t size);

}  // namespace motorka
