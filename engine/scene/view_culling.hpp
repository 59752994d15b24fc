#pragma once
// "Do not compute what is not needed": the frame's draw list without what the camera cannot see.
// Each object has a box (its geometry's bounds, Geometry::bounds: whatever its tessellation, the
// flag's wave included) and each subtree one around its own and its children's, in the subtree
// root's space; a subtree whose box lies outside the camera's view volume is left out whole,
// before anything of it is drawn or tessellated. Shadows can come from what is not seen: a caster
// outside the camera's view stays while it is inside a view that shadows are drawn from.
#include "scene/object.hpp"

#include <glm/mat4x4.hpp>
#include <vector>

namespace motorka {

// One per object, in the order the tree is walked (pre-order).
struct SubtreeBounds {
  Box own = Box::none();         // the object's own geometry, its space
  Box box = Box::none();         // the subtree's, in the same space
  bool unbounded = false;        // holds a skinned mesh: its joints put it anywhere, never culled
  bool casters = false;          // holds a shadow caster
  uint32_t draws = 0, size = 1;  // draws in the subtree, objects in it
};

struct ViewCulling {
  glm::dmat4 cameraClip{1.0};           // world to the camera's clip space (Vulkan: depth 0..w)
  std::vector<glm::dmat4> casterViews;  // world to each clip space a caster can show in (shadow
                                        // views; the planar shadow: cameraClip * its projection)
  bool keepAllCasters = false;          // every caster stays (a view is fitted to them all)
  // Out: the draws left out, and those kept only to cast shadows (DrawItem::inView false).
  size_t culled = 0, castOnly = 0;
  std::vector<SubtreeBounds> bounds;  // scratch, kept between frames so that a frame allocates nothing
};

class Scene;

// Scene::collectDraws with culling, into `draws` (cleared first): the same draws in the same
// order, less what `culling` says cannot show in the frame.
void collectVisibleDraws(const Scene& scene, ViewCulling& culling, std::vector<DrawItem>& draws);

}  // namespace motorka
