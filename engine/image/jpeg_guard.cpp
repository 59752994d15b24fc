#include "image/jpeg_guard.hpp"

#include <cstdint>

namespace motorka {

std::string jpegHuffmanProblem(const std::string& bytes) {
  const auto* b = reinterpret_cast<const uint8_t*>(bytes.data());
  const size_t n = bytes.size();
  // stb takes a JPEG as FF (FF...) D8: fill bytes may come before the start-of-image marker.
  size_t i = 0;
  if (n < 2 || b[0] != 0xFF) return {};  // not a JPEG: stb decides
  while (i < n && b[i] == 0xFF) ++i;
  if (i >= n || b[i] != 0xD8) return {};
  ++i;
  while (i + 1 < n) {
    if (b[i] != 0xFF) {
      ++i;  // entropy-coded data (after a scan) until the next marker
      continue;
    }
    const uint8_t marker = b[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0x00 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {  // stuffed byte, RSTn, TEM
      i += 2;
      continue;
    }
    if (marker == 0xD9) return {};  // end of image
    if (i + 3 >= n) return {};      // truncated: stb refuses it itself
    const size_t length = size_t(b[i + 2]) << 8 | b[i + 3];
    const size_t end = i + 2 + length;
    if (marker == 0xC4) {
      // DHT: tables of (class/id, 16 counts, symbols), read as stb reads them: while the segment
      // has bytes left, and a byte past the end of the data as 0.
      auto at = [&](size_t k) { return k < n ? b[k] : uint8_t(0); };
      long left = long(length) - 2;
      size_t p = i + 4;
      while (left > 0) {
        unsigned codes = 0;
        for (size_t k = 1; k <= 16; ++k) codes += at(p + k);
        if (codes > 256) return "a JPEG Huffman table of " + std::to_string(codes) + " codes (at most 256)";
        p += 17 + codes;
        left -= long(17 + codes);
      }
    }
    if (length < 2) return {};  // malformed: stb refuses it
    i = end;
  }
  return {};
}

}  // namespace motorka
