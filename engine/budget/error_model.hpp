#pragma once
// What an object's share of the frame's FLIP will be at a shading mode and tessellation N, from
// the shares measured so far. The model's shapes are the geometry's, its numbers the frame's:
//
//   e(Phong, N)   = area * (floor + k * (1 - cos(pi / N))^0.7)
//   e(Gouraud, N) = e(Phong, N) + area * (floor' + k' * (1 - cos(pi / N)^s)^0.85)
//
// 1 - cos(pi / N) is the chord error of a curve cut into N segments, relative to its radius, and
// the most an interpolated normal is off from the true one: the silhouette's and the shading's
// error. FLIP compresses colour differences by a power of 0.7 (its qc), so the mean FLIP of an
// error that shrinks as x shrinks as x^0.7. Gouraud draws the same geometry and loses, besides,
// what per-vertex shading loses: at worst a highlight whose peak lies between two vertices, an
// angle pi/N from the normals that are shaded, 1 - cos^s(pi/N) for a Blinn exponent s (>= 1;
// 1 without a highlight); its power 0.85 is what the highlight sphere's rows fit best (docs/budget.md).
// NPR thresholds interpolated normals per pixel: Phong's shape. area is the square of the
// object's projected radius in pixels (its share follows its size on screen); floor is what no
// tessellation removes (the depth pass's and the rasterizer's sampling, 8-bit rounding, shadow
// texels), k scales the shape to the object's curvature, light and coverage. Each pair is fitted
// per object by least squares over its measured points, newer ones weighing more, held at or
// above 0 (Gouraud's floor over Phong's may be below); Gouraud's over what Phong's predicts at
// each point's N where both modes were measured.
// A mesh (no N) has a floor per mode and no k.
#include "scene/shading_model.hpp"

#include <array>
#include <vector>

namespace motorka::budget {

constexpr double kFlipExponent = 0.7, kHighlightExponent = 0.85;

// Phong's and NPR's (1 - cos(pi / N))^0.7; Gouraud's (1 - cos(pi / N)^s)^0.85, beyond Phong's; 0 for n <= 0.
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
  // The fitted per-area floor and k of a mode ({0, 0} if unknown); Gouraud's over Phong's where
  // both are known.
  std::array<double, 2> fit(ShadingMode mode) const;

 private:
  std::array<double, 2> fitOf(ShadingMode mode, bool overPhong) const;
  bool gouraudOverPhong() const;
  double shininess_;
  std::vector<ErrorPoint> points_;
};

}  // namespace motorka::budget
