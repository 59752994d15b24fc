#pragma once
// What an object costs the device, fitted on the device from whole frames' GPU times:
//
//   frame ms = fixed + sum over objects of perTriangle[mode] * triangles + perPixel[mode] * pixels
//
// Per-object timestamps cannot be had inside one render pass on every device (lavapipe runs a
// pass's draws as one job), so the frame's own times are the measurement: frames that differ in
// one mode's tessellation give that mode's per-triangle cost, frames that differ in mode at one
// tessellation give the per-pixel difference. Only differences between modes' per-pixel costs can
// be seen (the pixels are the same in every frame), so Gouraud's is 0 and the others' relative to it.
#include "scene/shading_model.hpp"

#include <array>
#include <string>
#include <vector>

namespace motorka::budget {

// The course's modes by index; pbr is costed as Phong (both shade per pixel; its BRDF's extra
// arithmetic is within what the fit absorbs).
inline size_t costIndex(ShadingMode mode) { return mode == ShadingMode::Pbr ? size_t(ShadingMode::Phong) : size_t(mode); }

struct CostSample {
  double milliseconds;
  // Per mode (Gouraud, Phong, NPR): the triangles and the covered pixels of the objects drawn in it.
  std::array<double, 3> triangles{}, pixels{};  // by costIndex
};

struct CostModel {
  double fixed = 0;
  std::array<double, 3> perTriangle{1e-6, 1e-6, 1e-6};  // ms per triangle
  std::array<double, 3> perPixel{0, 0, 0};              // ms per covered pixel, Gouraud's taken as 0
  double cost(ShadingMode mode, double triangles, double pixels) const;
  std::string describe() const;  // "12.3 ns a triangle (gouraud), ..., phong +2.1 ns a pixel"
};

// Least squares over the samples; costs that come out negative (noise) are held at the smallest
// positive cost, so that more triangles never look free.
CostModel fitCostModel(const std::vector<CostSample>& samples);

}  // namespace motorka::budget
