#pragma once
// What an object's share of the frame's FLIP will be at a shading mode and tessellation N, from
// the shares measured so far. The model's shape is the geometry's, its two numbers the frame's:
//
//   e(mode, N) = floor + k * shape(mode, N)
//
// shape(Phong, N) = 1 - cos(pi / N): the chord error of a curve cut into N segments, relative to
// its radius, which also bounds the angle between an interpolated normal and the true one (the
// silhouette's and the shading's error, both a fraction of what the object covers);
// shape(Gouraud, N) = 1 - cos(pi / N)^s for a Blinn exponent s >= 1 (s = 1 without a highlight):
// the worst loss of a highlight whose peak lies between two vertices, an angle pi/N from the
// normals that are shaded. NPR thresholds interpolated normals per pixel: Phong's shape.
// floor is what no tessellation removes (the depth pass's and the rasterizer's sampling, 8-bit
// rounding, shadow texels); k scales the shape to the object's size, curvature and light.
// Both are fitted per object and mode by least squares over its measured points, the newer ones
// weighing more, with floor and k kept at or above 0. A mesh (no N) has a floor per mode and no k.
//
// Errors move with an object's size on screen, so each point is stored per unit of `area` (the
// square of its projected radius in pixels, the planner's proxy for coverage) and predicted at
// the area it has in the frame being planned.
#include "scene/shading_model.hpp"

#include <array>
#include <vector>

namespace motorka::budget {

double errorShape(ShadingMode mode, int n, double shininess);

struct ErrorPoint {
  ShadingMode mode;
  int n;          // 0: the object's own mesh
  double error;   // its share of the frame's mean FLIP
  double area;    // its projected radius squared, pixels^2, when it was measured (> 0)
};

class ObjectErrorModel {
 public:
  explicit ObjectErrorModel(double shininess = 1.0) : shininess_(shininess) {}
  // Keeps the newest `window` points of each mode (older poses and lights count less than the frame's own).
  void add(const ErrorPoint& point, size_t window = 8);
  bool knows(ShadingMode mode) const;
  // The predicted share at `area` (pixels^2). Requires knows(mode).
  double predict(ShadingMode mode, int n, double area) const;
  // The fitted per-area floor and k of a mode ({0, 0} if unknown).
  std::array<double, 2> fit(ShadingMode mode) const;

 private:
  double shininess_;
  std::vector<ErrorPoint> points_;
};

}  // namespace motorka::budget
