// Decoding PNG and JPEG textures with libpng and libjpeg-turbo, Debian's own well-fuzzed decoders.
// (stb_image 2.27, which Debian 12 ships, wrote past its arrays on crafted JPEGs and has undefined
// shifts in its JPEG decoder: fuzz_texture found four of them in minutes.) Both libraries report
// errors by longjmp, so nothing with a destructor lives in the frames that call setjmp.
#include "image/image.hpp"

#include <cstdio>
#include <cstring>
#include <optional>
#include <csetjmp>
#include <jpeglib.h>
#include <png.h>
#include <stdexcept>
#include <string>

namespace motorka {
namespace {

// The size check every format shares, before anything is allocated for the pixels. Writes the
// reason into `out` (no std::string: the callers' frames are left by longjmp).
bool tooLarge(uint64_t w, uint64_t h, char* out, size_t n) {
  if (w >= 1 && h >= 1 && w <= kMaxTextureSide && h <= kMaxTextureSide && w * h <= kMaxTexturePixels) return false;
  std::snprintf(out, n, "%llux%llu is larger than a texture may be (%u per side, %llu Mpixels)",
                static_cast<unsigned long long>(w), static_cast<unsigned long long>(h), kMaxTextureSide,
                static_cast<unsigned long long>(kMaxTexturePixels >> 20));
  return true;
}

struct PngInput {
  const uint8_t* data;
  size_t size, at;
  char error[256];
};

void pngRead(png_structp png, png_bytep out, png_size_t length) {
  auto* in = static_cast<PngInput*>(png_get_io_ptr(png));
  if (length > in->size - in->at) png_error(png, "the file ends early");
  std::memcpy(out, in->data + in->at, length);
  in->at += length;
}

void pngError(png_structp png, png_const_charp message) {
  auto* in = static_cast<PngInput*>(png_get_error_ptr(png));
  std::snprintf(in->error, sizeof in->error, "%s", message);
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

// Returns an error text; on success `image` holds the pixels as RGBA8.
std::string decodePng(const std::string& bytes, Image8& image) {
  PngInput in{reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), 0, {}};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &in, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "out of memory";
  }
  // Nothing allocated in this frame after setjmp: a local changed after it is indeterminate once
  // libpng longjmps back (fuzz_texture found a row table leaked that way).
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return in.error[0] ? in.error : "malformed PNG";
  }
  png_set_read_fn(png, &in, pngRead);
  png_set_user_limits(png, kMaxTextureSide, kMaxTextureSide);
  png_read_info(png, info);
  const uint64_t w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  if (tooLarge(w, h, in.error, sizeof in.error)) png_longjmp(png, 1);
  // Whatever the file holds (palette, grey, 16 bits, with or without alpha): 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != w * 4) png_error(png, "unexpected row layout");
  image = Image8(uint32_t(w), uint32_t(h));  // `image` lives outside this frame
  // Row by row into the image (an interlaced file in its passes, each refining the rows).
  for (int pass = 0; pass < passes; ++pass) {
    for (uint64_t y = 0; y < h; ++y) png_read_row(png, image.rgba.data() + y * w * 4, nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return {};
}

struct JpegErrors {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpegError(j_common_ptr cinfo) {
  auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, errors->message);
  std::longjmp(errors->jump, 1);
}

void jpegMessage(j_common_ptr) {}  // warnings: not printed

std::string decodeJpeg(const std::string& bytes, Image8& image) {
  jpeg_decompress_struct cinfo{};
  JpegErrors errors{};
  cinfo.err = jpeg_std_error(&errors.base);
  errors.base.error_exit = jpegError;
  errors.base.output_message = jpegMessage;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return errors.message[0] ? errors.message : "malformed JPEG";
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  if (tooLarge(cinfo.image_width, cinfo.image_height, errors.message, sizeof errors.message)) std::longjmp(errors.jump, 1);
  cinfo.out_color_space = JCS_EXT_RGBA;
  jpeg_start_decompress(&cinfo);
  image = Image8(cinfo.output_width, cinfo.output_height);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = image.rgba.data() + size_t(cinfo.output_scanline) * cinfo.output_width * 4;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return {};
}

uint32_t bigEndian(const uint8_t* p, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = v << 8 | p[i];
  return v;
}

}  // namespace

std::optional<std::pair<uint32_t, uint32_t>> imageHeaderSize(const std::string& bytes) {
  const auto* b = reinterpret_cast<const uint8_t*>(bytes.data());
  const size_t n = bytes.size();
  // PNG: the IHDR chunk comes first, its width and height at bytes 16 and 20.
  if (n >= 24 && png_sig_cmp(b, 0, 8) == 0 && std::memcmp(b + 12, "IHDR", 4) == 0) return std::pair(bigEndian(b + 16, 4), bigEndian(b + 20, 4));
  if (n < 4 || b[0] != 0xFF || b[1] != 0xD8) return std::nullopt;
  // JPEG: segments up to the first start of frame (SOF0..SOF15 but DHT, JPG and DAC), which holds
  // the height and the width.
  for (size_t at = 2; at + 4 <= n;) {
    if (b[at] != 0xFF) return std::nullopt;
    const uint8_t marker = b[at + 1];
    if (marker == 0xFF) {
      ++at;  // fill bytes
      continue;
    }
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
      at += 2;  // markers without a length
      continue;
    }
    const size_t length = bigEndian(b + at + 2, 2);
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      if (at + 9 > n) return std::nullopt;
      return std::pair(bigEndian(b + at + 7, 2), bigEndian(b + at + 5, 2));
    }
    if (marker == 0xDA || length < 2) return std::nullopt;
    at += 2 + length;
  }
  return std::nullopt;
}

Image8 decodeImage(const std::string& bytes, const std::string& name, const ImageAdmission& admit) {
  auto fail = [&](const std::string& why) { return std::runtime_error("cannot read image " + name + ": " + why); };
  const auto* b = reinterpret_cast<const uint8_t*>(bytes.data());
  if (admit) {  // a size past the limits is the decoder's to refuse, as such
    const auto size = imageHeaderSize(bytes);
    char tooLargeBy[256];
    if (size && !tooLarge(size->first, size->second, tooLargeBy, sizeof tooLargeBy)) admit(size->first, size->second);
  }
  Image8 image;
  std::string error;
  try {
    if (bytes.size() >= 8 && png_sig_cmp(b, 0, 8) == 0) error = decodePng(bytes, image);
    else if (bytes.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) error = decodeJpeg(bytes, image);
    else throw fail("not a PNG or JPEG file");
  } catch (const std::bad_alloc&) {
    throw fail("out of memory for its pixels");
  }
  if (!error.empty()) throw fail(error);
  return image;
}

}  // namespace motorka
