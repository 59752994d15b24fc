#include "scene/texture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motorka {

namespace {

std::array<uint8_t, 4> rgba8(glm::vec3 c) {
  auto byte = [](float x) { return uint8_t(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  return {byte(c.r), byte(c.g), byte(c.b), 255};
}

}  // namespace

std::shared_ptr<Texture> makeCheckerboard(int cellsX, int cellsY, glm::vec3 first, glm::vec3 second) {
  if (cellsX < 1 || cellsY < 1) throw std::invalid_argument("a checkerboard needs at least one cell each way");
  auto texture = std::make_shared<Texture>();
  texture->name = "checkerboard";
  texture->image = Image8(uint32_t(cellsX), uint32_t(cellsY));
  for (uint32_t y = 0; y < uint32_t(cellsY); ++y) {
    for (uint32_t x = 0; x < uint32_t(cellsX); ++x) {
      texture->image.set(x, y, ((x ^ y) & 1u) == 0 ? rgba8(first) : rgba8(second));
    }
  }
  texture->filter = TextureFilter::Nearest;
  return texture;
}

ImageAdmission textureAdmission(WorkMeter& meter, const std::string& what) {
  return [&meter, what](uint32_t w, uint32_t h) {
    meter.claimBytes(uint64_t(w) * h * 4 * 4 / 3, what + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  };
}

std::shared_ptr<Texture> loadTexture(const std::string& path, TextureFilter filter, const ImageAdmission& admit) {
  auto texture = std::make_shared<Texture>();
  texture->name = path;
  texture->image = readImage(path, admit);
  texture->filter = filter;
  texture->mipmaps = filter == TextureFilter::Trilinear;
  return texture;
}

}  // namespace motorka
