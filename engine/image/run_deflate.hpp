#pragma once
// A zlib stream (RFC 1950/1951) whose only matches are runs: a byte repeated (distance 1), coded in
// one dynamic-Huffman block. A rendered frame after PNG's Sub filter is almost all zero bytes (95%
// of LuxoGrandpa's), which a run finder skips eight at a time; a general compressor spends as long
// on those bytes as on the rest. About ten times faster than libdeflate's level 2 on such frames, at
// a size between its level 1 and zlib's run-length strategy.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace motorka {

std::vector<uint8_t> zlibCompressRuns(const uint8_t* data, size_t size);

}  // namespace motorka
