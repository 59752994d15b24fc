// libFuzzer target: the texture loader (stb_image behind decodeImage) accepts PNG and JPEG bytes
// or refuses them with one std::runtime_error, never crashes, and never decodes a picture larger
// than a texture may be (a few header bytes can claim gigabytes).
#include "image/image.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    motorka::Image8 image = motorka::decodeImage(bytes, "fuzz.png");
    if (image.width < 1 || image.height < 1 || image.width > motorka::kMaxTextureSide ||
        image.height > motorka::kMaxTextureSide || image.rgba.size() != size_t(image.width) * image.height * 4) {
      __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
