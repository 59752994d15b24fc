#pragma once
// Every surface of the course side by side on the checkerboard: sphere, torus, closed cylinder,
// paraboloid, disc and a waving flag (and, optionally, a mesh from an OBJ file in the middle).
// The scene is scenes/gallery.json (compiled in); the options add to it.
#include "scene/scene.hpp"

#include <string>

namespace motorka {

struct GalleryOptions {
  int tessellation = 32;
  double time = 0.0;
  std::string meshPath;     // optional OBJ, scaled to fit a unit sphere
  std::string texturePath;  // optional PNG/JPEG for the sphere (trilinear, mipmapped)
};

Scene makeGalleryScene(const GalleryOptions& options = {});

// The flag's phase turns at `speed` radians per second; the wave itself is evaluated on the GPU.
class FlagObject final : public Object {
 public:
  FlagObject(FlagShape shape, double speed);
  void animate(double t0, double t1) override;

 private:
  double speed_;
};

}  // namespace motorka
