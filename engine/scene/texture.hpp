#pragma once
// A texture as the scene describes it: pixels plus how to sample them. The renderer uploads it.
#include "image/image.hpp"
#include "scene/work_budget.hpp"

#include <glm/vec3.hpp>

#include <memory>
#include <string>

namespace motorka {

enum class TextureFilter {
  Nearest,    // the course's checkerboard: crisp cells
  Linear,     // bilinear, no mipmaps
  Trilinear,  // bilinear within and linear between mip levels
};

// What a texture coordinate outside [0, 1] reads (glTF's sampler wrapS / wrapT).
enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };

struct Texture {
  std::string name;
  Image8 image;  // stored unencoded, like the colour target (see gpu/offscreen_target.hpp)
  TextureFilter filter = TextureFilter::Nearest;
  TextureWrap wrapU = TextureWrap::Repeat, wrapV = TextureWrap::Repeat;
  bool mipmaps = false;  // build the full mip chain on upload
};

// The course's procedural checkerboard: cellsX x cellsY cells, yellow (1,1,0) and blue (0,0,1)
// unless told other colours (components in [0, 1]), one texel per cell, sampled nearest.
std::shared_ptr<Texture> makeCheckerboard(int cellsX, int cellsY, glm::vec3 first = {1, 1, 0}, glm::vec3 second = {0, 0, 1});

// A PNG or JPEG file (libpng, libjpeg-turbo). Trilinear filtering with mipmaps unless told otherwise.
// An admission that claims a texture's pixels and its mipmaps (4/3 of the RGBA) from `meter`,
// naming `what` when they do not fit.
ImageAdmission textureAdmission(WorkMeter& meter, const std::string& what);

// `admit` sees its size first (image/image.hpp).
std::shared_ptr<Texture> loadTexture(const std::string& path, TextureFilter filter = TextureFilter::Trilinear,
                                     const ImageAdmission& admit = {});

}  // namespace motorka
