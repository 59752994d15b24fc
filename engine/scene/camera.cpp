#include "scene/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

namespace motorka {

glm::mat4 Camera::view() const { return glm::mat4(viewDouble()); }

glm::dmat4 Camera::viewDouble() const { return lookAtView(eye, lookat, glm::dvec3(up)); }

glm::mat4 Camera::viewRotation() const {
  glm::dmat4 V = viewDouble();
  V[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  return glm::mat4(V);
}

void Camera::setAspect(float widthOverHeight) {
  aspect = widthOverHeight;
  if (framing) frame(*framing);
}

void Camera::frame(const Framing& box) {
  framing = box;
  const glm::dvec3 centre = (box.low + box.high) * 0.5;
  const glm::dvec3 w = glm::normalize(box.direction);
  up = {0.0f, 1.0f, 0.0f};
  // The view's axes from the direction alone (lookAtView's, without an eye: a box 1e18 from the
  // origin has no eye one unit from its centre in double).
  const glm::dvec3 side = glm::cross(glm::dvec3(up), w);
  const glm::dvec3 u = glm::length(side) > 1e-9 ? glm::normalize(side) : glm::normalize(glm::cross(glm::dvec3(1, 0, 0), w));
  const glm::dvec3 v = glm::cross(w, u);
  const double tanY = std::tan(double(fov) * 0.5) / 1.05, tanX = tanY * double(aspect > 0.0f ? aspect : 1.0f);
  // A corner at (x, y, z) in the view's axes (z toward the eye) lies at depth D - z from an eye at
  // distance D: inside the view where |x| <= tanX (D - z) and |y| <= tanY (D - z).
  double distance = 0.0, nearest = std::numeric_limits<double>::max(), farthest = 0.0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? box.high.x : box.low.x, (k & 2) ? box.high.y : box.low.y, (k & 4) ? box.high.z : box.low.z);
    const glm::dvec3 p = corner - centre;
    const double x = glm::dot(p, u), y = glm::dot(p, v), z = glm::dot(p, w);
    distance = std::max({distance, z + std::abs(x) / tanX, z + std::abs(y) / tanY});
  }
  const double radius = std::max(glm::length(box.high - box.low) * 0.5, 1e-6);
  // Far enough that the eye is another point than the centre in double, however far out the box.
  distance = std::max({distance, radius * 1e-3, 1e-9 * std::max(1.0, glm::length(centre))});
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? box.high.x : box.low.x, (k & 2) ? box.high.y : box.low.y, (k & 4) ? box.high.z : box.low.z);
    const double depthThere = distance - glm::dot(corner - centre, w);
    nearest = std::min(nearest, depthThere);
    farthest = std::max(farthest, depthThere);
  }
  lookat = centre;
  eye = centre + w * distance;
  nearPlane = float(std::max(nearest * 0.5, distance * 1e-3));
  farPlane = float(std::max(farthest * 1.5, double(nearPlane) * 2.0));
}

glm::mat4 Camera::projection() const { return perspectiveVulkan(fov, aspect, nearPlane, farPlane, depth); }

glm::dmat4 lookAtView(const glm::dvec3& eye, const glm::dvec3& lookat, const glm::dvec3& up) {
  glm::dvec3 toEye = eye - lookat;
  if (!(glm::length(toEye) > 0.0)) throw std::invalid_argument("camera eye and lookat coincide (or are not finite)");
  glm::dvec3 w = glm::normalize(toEye);
  glm::dvec3 side = glm::cross(up, w);
  if (!(glm::length(side) >= 1e-9 * glm::length(up)) || glm::length(up) == 0.0) {
    // Up is parallel to the view direction: take the coordinate axis least aligned with w.
    glm::dvec3 a = glm::abs(w);
    glm::dvec3 fallback = (a.x <= a.y && a.x <= a.z) ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
    side = glm::cross(fallback, w);
  }
  glm::dvec3 u = glm::normalize(side);
  glm::dvec3 v = glm::cross(w, u);
  glm::dmat4 V(1.0);  // GLM is column-major: V[column][row]
  for (int c = 0; c < 3; ++c) {
    V[c][0] = u[c];
    V[c][1] = v[c];
    V[c][2] = w[c];
  }
  V[3][0] = -glm::dot(u, eye);
  V[3][1] = -glm::dot(v, eye);
  V[3][2] = -glm::dot(w, eye);
  return V;
}

glm::mat4 perspectiveVulkan(float fov, float aspect, float n, float f, DepthMode depth) {
  if (!(fov > 0.0f && fov < 3.14159265f)) throw std::invalid_argument("field of view must be in (0, pi)");
  if (!(aspect > 0.0f)) throw std::invalid_argument("aspect ratio must be positive");
  if (!(n > 0.0f && f > n)) throw std::invalid_argument("need 0 < near < far");
  const float sy = 1.0f / std::tan(fov / 2.0f);
  glm::mat4 P(0.0f);
  P[0][0] = sy / aspect;
  P[1][1] = -sy;   // Vulkan's y points down
  P[2][3] = -1.0f;  // w_clip = -z_view: the camera looks down -z
  // depth = (A * z + B) / -z, chosen so that z = -n and z = -f land on the mode's ends.
  const bool infinite = std::isinf(f);
  if (depth == DepthMode::Reversed) {
    P[2][2] = infinite ? 0.0f : n / (f - n);
    P[3][2] = infinite ? n : n * f / (f - n);
  } else {
    P[2][2] = infinite ? -1.0f : f / (n - f);
    P[3][2] = infinite ? -n : n * f / (n - f);
  }
  return P;
}

glm::dmat4 Camera::clipFromWorld() const {
  return glm::dmat4(projection()) * glm::dmat4(viewRotation()) * glm::translate(glm::dmat4(1.0), -glm::dvec3(eye));
}

}  // namespace motorka
