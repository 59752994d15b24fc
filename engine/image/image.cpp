#include "image/image.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stb_image.h>
#include <stb_image_write.h>
#include <stdexcept>
#include <unistd.h>

namespace motorka {

void writePng(const std::string& path, const Image8& image) {
  // zlib level 2 instead of stb's 8: files about a fifth larger, encoding several times faster,
  // which is what keeps a captured sequence close to the renderer's own throughput.
  static const bool fastCompression = [] {
    stbi_write_png_compression_level = 2;
    return true;
  }();
  (void)fastCompression;
  if (image.width == 0 || image.height == 0) throw std::runtime_error("cannot write an empty image to " + path);
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path temp = target;
  temp += ".tmp" + std::to_string(::getpid());
  int stride = int(image.width * 4);
  if (!stbi_write_png(temp.c_str(), int(image.width), int(image.height), 4, image.rgba.data(), stride)) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno ? errno : EIO));
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

Image8 readImage(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!pixels) throw std::runtime_error("cannot read image " + path + ": " + stbi_failure_reason());
  Image8 image{uint32_t(w), uint32_t(h)};
  std::memcpy(image.rgba.data(), pixels, image.rgba.size());
  stbi_image_free(pixels);
  return image;
}

}  // namespace motorka
