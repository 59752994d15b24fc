#include "image/png_encode.hpp"

#include "image/run_deflate.hpp"

#include <libdeflate.h>
#include <cstring>
#include <bit>
#include <memory>
#include <new>

namespace motorka {
namespace {

static_assert(std::endian::native == std::endian::little, "words are stored and compared as little-endian bytes");

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

// A chunk: its length, its type and data, and the CRC-32 of those two.
void chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size) {
  put32(out, uint32_t(size));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put32(out, uint32_t(libdeflate_crc32(0, out.data() + start, size + 4)));
}

// Each byte less the byte one pixel before it, eight bytes (two pixels) at once: a per-byte
// subtraction in a word, the high bits apart so that no borrow crosses a byte.
uint64_t subtractBytes(uint64_t a, uint64_t b) {
  constexpr uint64_t high = 0x8080808080808080ull;
  return ((a | high) - (b & ~high)) ^ ((a ^ ~b) & high);
}

// Row y's filter byte 1 and its bytes (Sub: every byte less the byte one pixel to its left), from
// RGBA pixels, keeping `Channels` of each (3: the alpha left out), at `out` (room for 8 bytes past
// the row). Each pixel's four bytes are stored as one word; with three kept, the next overwrites
// the fourth.
// Returns the and of the row's pixels (alpha 255 everywhere: the high byte 255).
template <size_t Channels>
uint32_t subFilterRow(const Image8& image, uint32_t y, uint8_t* out) {
  const uint8_t* in = image.rgba.data() + size_t(y) * image.width * 4;
  uint8_t* o = out;
  *o++ = 1;
  uint64_t previous = 0;  // the pixel before the pair, in the high half
  uint64_t all = ~0ull;
  uint32_t x = 0;
  for (; x + 2 <= image.width; x += 2, o += 2 * Channels) {
    uint64_t pair;
    std::memcpy(&pair, in + size_t(x) * 4, 8);
    all &= pair;
    const uint64_t filtered = subtractBytes(pair, pair << 32 | previous >> 32);
    const uint32_t first = uint32_t(filtered), second = uint32_t(filtered >> 32);
    std::memcpy(o, &first, 4);
    std::memcpy(o + Channels, &second, 4);
    previous = pair;
  }
  if (x < image.width) {
    uint32_t pixel;
    std::memcpy(&pixel, in + size_t(x) * 4, 4);
    const uint32_t filtered = uint32_t(subtractBytes(pixel, previous >> 32));
    std::memcpy(o, &filtered, 4);
    all &= uint64_t(pixel) << 32 | pixel;
  }
  return uint32_t(all) & uint32_t(all >> 32);
}

// The filtered rows into the run deflater one at a time, each while it is in the cache (a frame's
// megabyte of filtered bytes never exists whole); `whole`, if given, receives them all as well.
// With `opaque` null, the rows are RGB while every alpha is 255, and *opaque says whether it was
// (if not, the stream is of no use: the caller starts again with four channels).
template <size_t Channels>
std::vector<uint8_t> deflateRows(const Image8& image, std::vector<uint8_t>* whole, bool* opaque = nullptr) {
  thread_local RunDeflater deflater;  // its buffers kept between frames: fresh ones are page faults
  thread_local std::vector<uint8_t> row;
  const size_t bytes = size_t(image.width) * Channels + 1;
  row.resize(1 + bytes + 8);  // the byte before (the last row's last) and room for the last word
  if (whole) whole->resize(bytes * image.height);
  deflater.reset();
  uint32_t all = ~0u;
  for (uint32_t y = 0; y < image.height; ++y) {
    all &= subFilterRow<Channels>(image, y, row.data() + 1);
    if (opaque && (all >> 24) != 0xFF) {
      *opaque = false;
      deflater.reset();
      return {};
    }
    deflater.add(row.data() + 1, bytes);
    if (whole) std::memcpy(whole->data() + y * bytes, row.data() + 1, bytes);
    row[0] = row[bytes];
  }
  if (opaque) *opaque = true;
  return deflater.finish();
}

// The file around the rows' zlib stream (`packed`, from the run deflater: replaced by libdeflate's
// where that packs smaller).
std::vector<uint8_t> pngFile(const Image8& image, bool opaque, std::vector<uint8_t> packed);

struct FreeCompressor {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::vector<uint8_t> encodePng(const Image8& image) {
  bool opaque = false;
  std::vector<uint8_t> packed = deflateRows<3>(image, nullptr, &opaque);
  return opaque ? pngFile(image, true, std::move(packed)) : encodePng(image, false);
}

std::vector<uint8_t> encodePng(const Image8& image, bool opaque) {
  // Runs first (run_deflate.hpp): a rendered frame packs to about a sixteenth of its bytes that
  // way. What does not (photographs, noise, plots' repeated shapes) is filtered again for
  // libdeflate, and the smaller stream is kept.
  return pngFile(image, opaque, opaque ? deflateRows<3>(image, nullptr) : deflateRows<4>(image, nullptr));
}

namespace {

std::vector<uint8_t> pngFile(const Image8& image, bool opaque, std::vector<uint8_t> packed) {
  const size_t rawSize = (size_t(image.width) * (opaque ? 3 : 4) + 1) * image.height;
  if (packed.size() > rawSize / 12) {
    std::vector<uint8_t> raw;
    (void)(opaque ? deflateRows<3>(image, &raw) : deflateRows<4>(image, &raw));
    // One compressor per thread (the PNG queue's worker and the main thread), made once: it
    // holds a few hundred kilobytes of tables.
    thread_local std::unique_ptr<libdeflate_compressor, FreeCompressor> compressor(libdeflate_alloc_compressor(2));
    if (!compressor) throw std::bad_alloc();
    std::vector<uint8_t> general(libdeflate_zlib_compress_bound(compressor.get(), raw.size()));
    general.resize(libdeflate_zlib_compress(compressor.get(), raw.data(), raw.size(), general.data(), general.size()));
    if (general.empty()) throw std::bad_alloc();  // the bound holds every input: only memory can fail
    if (general.size() < packed.size()) packed = std::move(general);
  }

  std::vector<uint8_t> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  file.reserve(packed.size() + 64);
  std::vector<uint8_t> header;
  put32(header, image.width);
  put32(header, image.height);
  // 8 bits a channel, RGB (2) or RGBA (6), deflate, the five filter types, no interlace.
  const uint8_t format[5] = {8, uint8_t(opaque ? 2 : 6), 0, 0, 0};
  header.insert(header.end(), format, format + 5);
  chunk(file, "IHDR", header.data(), header.size());
  chunk(file, "IDAT", packed.data(), packed.size());
  chunk(file, "IEND", nullptr, 0);
  return file;
}

}  // namespace

}  // namespace motorka
