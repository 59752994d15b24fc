#pragma once
// LuxoGrandpa, the course's homework scene (docs/course.md, "LuxoGrandpa"): a lamp on a checkerboard plane.
//
// The tree, as the seed draws it: ground plane; then the lamp: closed cylinder base, sphere
// joint 1, cylinder rod 1, sphere joint 2, cylinder rod 2, sphere joint 3, paraboloid shade with a
// point light at its focus. Each joint is a transform node (its sphere and the next rod are its
// children), so a rod's scale does not squash what hangs from it.
//
// The scene is the file scenes/luxo.json (compiled in): one source of truth. Its joint motion
// (angles in degrees, t in seconds), about axes that are not coordinate axes:
//   joint 1 turns:  axis (0.15, 1, 0.1),   angle = 25.8 t                          (full turns)
//   joint 2 swings: axis (1, 0.25, 0.35),  angle = 31.5 + 20 sin(2 pi t / 7.85)
//   joint 3 swings: axis (0.3, 0.2, 1),    angle = 114.6 + 17.2 sin(2 pi t / 4.83 + 57.3 deg)
// Joints 2 and 3 swing rather than spin so the lamp never dips into the ground.
// The camera orbits the lamp at 14.3 degrees per second.
#include "scene/scene.hpp"

namespace motorka {

enum class LampShadow {
  Cone,  // the seed's angle test: the lamp lights what lies inside its shade's opening
  Map,   // a perspective shadow map from the focus: the shade's own geometry blocks the light
};

struct LuxoOptions {
  int tessellation = 32;  // N = M for every curved surface and the ground
  double time = 0.0;      // seconds
  // How the lamp's parts shadow the second light onto the ground.
  ShadowTechnique shadows = ShadowTechnique::Map;
  LampShadow lampShadow = LampShadow::Cone;
  bool glass = false;  // a translucent glass pane stands on the ground beside the lamp
};

// scenes/luxo.json at options.tessellation, with the options applied: the second light's shadow
// technique, the lamp's shadow, the glass pane shown or not, posed at options.time.
Scene makeLuxoScene(const LuxoOptions& options = {});

// The names of the objects, for tests and tools.
namespace luxo {
inline constexpr const char* kGround = "ground";
inline constexpr const char* kBase = "base";
inline constexpr const char* kJoint1 = "joint1";
inline constexpr const char* kJoint2 = "joint2";
inline constexpr const char* kJoint3 = "joint3";
inline constexpr const char* kShade = "shade";
inline constexpr const char* kGlass = "glass";
inline constexpr size_t kLampLight = 0;    // index of the light at the shade's focus
inline constexpr size_t kSecondLight = 1;  // the other point light
}  // namespace luxo

}  // namespace motorka
