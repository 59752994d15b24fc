#pragma once
// A scene file's content as plain data, in the file's own units (angles in degrees, angular rates
// in degrees per second, times in seconds). Reading fills it (scene_reader), writing prints it
// (scene_writer), building turns it into a Scene (scene_builder). Equality compares what the file
// says; where in the file a value stood (SourceRef) does not take part.
#include "scene/animation.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/material.hpp"
#include "scene/shading_model.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace motorka::scenefile {

// Where a value stood in its file, for errors found after reading (a mesh that does not load).
struct SourceRef {
  std::string file, path;
  int line = 0, column = 0;
  bool operator==(const SourceRef&) const { return true; }
};

enum class SurfaceKind { Sphere, Plane, Disc, Cylinder, ClosedCylinder, Paraboloid, Torus, Flag, Mesh };

struct GeometryDesc {
  SurfaceKind surface = SurfaceKind::Sphere;
  std::optional<int> n, m;      // unset: from the scene's tessellation (see docs/scenes.md)
  std::optional<double> error;  // a target error in pixels instead of n and m
  std::optional<bool> closed;   // unset: the surface's own (sphere, torus, closed cylinder, mesh)
  double rim = 2.0;             // paraboloid: rim radius
  double majorRadius = 1.0, minorRadius = 0.5;  // torus
  double width = 2.0, height = 1.2, amplitude = 0.1, waveNumber = 6.0;  // flag
  Track<double> phase;          // flag: the wave's phase, degrees
  std::string mesh;             // mesh: OBJ path, relative to the scene file
  SourceRef meshAt;
  bool operator==(const GeometryDesc&) const = default;
};

struct TransformDesc {
  Track<glm::dvec3> scale{glm::dvec3(1.0)};
  glm::dvec3 axis{0.0, 0.0, 1.0};
  Track<double> angle;  // degrees
  Track<glm::dvec3> translation;
  glm::dvec3 pivot{0.0};
  bool operator==(const TransformDesc&) const = default;
};

enum class TextureKind { Checkerboard, Image };
enum class FilterKind { Nearest, Linear, Trilinear };

struct TextureDesc {
  TextureKind kind = TextureKind::Checkerboard;
  glm::ivec2 cells{8, 8};
  glm::dvec3 first{1, 1, 0}, second{0, 0, 1};
  std::string image;  // relative to the scene file
  SourceRef imageAt;
  std::optional<FilterKind> filter;  // unset: nearest for a checkerboard, trilinear for an image
  bool operator==(const TextureDesc&) const = default;
};

struct ObjectDesc {
  std::string name;
  std::optional<GeometryDesc> geometry;  // unset: a joint
  std::variant<std::string, Material> material = Material{};  // a name from `materials`, or inline
  bool materialGiven = false;  // false: a mesh takes its OBJ's MTL materials
  std::optional<TextureDesc> texture;
  std::optional<ShadingMode> shading;  // unset: the scene's
  bool visible = true;
  bool castsShadow = true;
  bool receivesPlanarShadow = false;
  TransformDesc transform;
  std::vector<ObjectDesc> children;
  // A glTF file (relative to the scene file) whose node tree joins `children`: its meshes,
  // materials and transforms (not its lights or cameras), shaded and casting as this object says.
  std::string gltf;
  SourceRef gltfAt;
  SourceRef at;
  bool operator==(const ObjectDesc&) const = default;
};

struct ConeDesc {
  glm::dvec3 axis{0, -1, 0};
  std::optional<double> angle;       // half-angle, degrees
  std::optional<glm::dvec3> rim;     // or a point on the opening's rim
  bool test = true;                  // false: the cone only frames the light's shadow map
  bool operator==(const ConeDesc&) const = default;
};

struct LightDesc {
  std::string name;
  glm::dvec3 ambient{0.0}, emission{1.0};
  glm::dvec4 position{0, 0, 1, 0};  // w = 1: a point; w = 0: the direction the light comes from
  std::string mount;                // an object's name: position and cone are in its frame
  std::string housing;              // an object the light reaches without the cone test
  std::optional<ConeDesc> cone;
  ShadowTechnique shadow = ShadowTechnique::None;
  SourceRef at;
  bool operator==(const LightDesc&) const = default;
};

struct OrbitDesc {
  glm::dvec3 centre{0.0};
  double radius = 5.0, height = 1.0;
  double speed = 0.0;  // degrees per second
  double phase = 0.0;  // degrees
  bool operator==(const OrbitDesc&) const = default;
};

struct CameraDesc {
  glm::dvec3 eye{0, 0, 5}, lookat{0.0}, up{0, 1, 0};
  double fov = 45.0;  // vertical, degrees
  double nearPlane = 0.1;
  double farPlane = 100.0;  // +infinity: an infinite far plane
  std::optional<OrbitDesc> orbit;
  bool operator==(const CameraDesc&) const = default;
};

struct SceneDescription {
  int tessellation = 32;                // N for every surface that does not set its own
  std::optional<double> targetError;    // pixels: every surface tessellated for this error instead
  std::optional<double> maxFlip;        // "budget": {"maxFlip": E}: the frame's error budget (docs/budget.md)
  ShadingMode shading = ShadingMode::Phong;
  glm::dvec4 clearColor{0, 0, 0, 1};
  CameraDesc camera;
  glm::dvec4 shadowPlane{0, 1, 0, 0};  // n.x + d = 0, for planar shadows
  double planarShadowOpacity = 0.5;
  std::map<std::string, Material> materials;
  std::vector<LightDesc> lights;
  std::vector<ObjectDesc> objects;
  // Set: the whole scene is this glTF file (what reading a .gltf or .glb gives), lights and
  // camera included; the fields above are not used. Relative to the folder buildScene is given.
  std::string gltf;
  std::string obj;  // the same for an OBJ file (obj_scene.hpp)
  bool operator==(const SceneDescription&) const = default;
};

using motorka::kMaxLights;  // scene/light.hpp

const char* surfaceName(SurfaceKind kind);
const char* shadingName(ShadingMode mode);
const char* shadowName(ShadowTechnique technique);
const char* filterName(FilterKind filter);

}  // namespace motorka::scenefile
