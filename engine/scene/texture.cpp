#include "scene/texture.hpp"

#include <stdexcept>

namespace motorka {

std::shared_ptr<Texture> makeCheckerboard(int cellsX, int cellsY) {
  if (cellsX < 1 || cellsY < 1) throw std::invalid_argument("a checkerboard needs at least one cell each way");
  auto texture = std::make_shared<Texture>();
  texture->name = "checkerboard";
  texture->image = Image8(uint32_t(cellsX), uint32_t(cellsY));
  for (uint32_t y = 0; y < uint32_t(cellsY); ++y) {
    for (uint32_t x = 0; x < uint32_t(cellsX); ++x) {
      bool yellow = ((x ^ y) & 1u) == 0;
      texture->image.set(x, y, yellow ? std::array<uint8_t, 4>{255, 255, 0, 255} : std::array<uint8_t, 4>{0, 0, 255, 255});
    }
  }
  texture->filter = TextureFilter::Nearest;
  return texture;
}

std::shared_ptr<Texture> loadTexture(const std::string& path, TextureFilter filter) {
  auto texture = std::make_shared<Texture>();
  texture->name = path;
  texture->image = readImage(path);
  texture->filter = filter;
  texture->mipmaps = filter == TextureFilter::Trilinear;
  return texture;
}

}  // namespace motorka
