#pragma once
// A zlib stream (RFC 1950/1951) whose only matches are runs: a byte repeated (distance 1), coded in
// dynamic-Huffman blocks of 16,384 symbols. A rendered frame after PNG's Sub filter is almost all
// zero bytes (95% of LuxoGrandpa's), which a run finder passes eight at a time; a general
// compressor spends as long on those bytes as on the rest. On a 640x480 LuxoGrandpa frame: 0.62 ms
// against libdeflate level 2's 1.85, 64 KB against its 50 and zlib's run-length strategy's 65.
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
