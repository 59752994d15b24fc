#pragma once
// glTF 2.0 scenes in (docs/scenes.md, "glTF"), read by Debian's tinygltf: .gltf (buffers embedded
// as data URIs or in files beside it) and .glb. What the engine models is taken, the rest ignored:
// - the default scene's node tree becomes Objects (a node's TRS or matrix, decomposed, in its
//   Transform; each mesh primitive one child with the geometry);
// - triangle primitives (lists, strips, fans; indexed or not) with POSITION, NORMAL (flat normals
//   where missing, as the glTF specification asks) and TEXCOORD_0;
// - a material's base colour factor and texture (kd, ka, alpha for BLEND), metallic and roughness
//   mapped onto ks and the shininess, doubleSided -> an open surface (else closed: back faces culled);
// - KHR_lights_punctual point, spot and directional lights, mounted on their nodes;
// - the first camera (perspective) a node carries;
// - one animation (GltfReadOptions::animation): its nodes become AnimatedObjects (gltf_animation.hpp);
// - skins: a skinned node's parts get a Skin whose joints are the objects of the joint nodes
//   (scene/skin.hpp).
// Every accessor is checked against its buffer before it is read; any problem is one line.
#include "scene/scene.hpp"
#include "scene/work_budget.hpp"
#include "scene_file/one_line.hpp"

#include <cctype>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace motorka::scenefile {

// One line: "FILE: what is wrong".
class GltfError : public std::runtime_error {
 public:
  explicit GltfError(const std::string& what) : std::runtime_error(oneLine(what)) {}
};

inline constexpr size_t kMaxLightsInGltf = kMaxLights;  // as many as a scene has (scene/light.hpp)

struct GltfContent {
  std::vector<std::unique_ptr<Object>> roots;  // the default scene's root nodes
  std::vector<Light> lights;                   // mounted on objects in `roots`
  std::optional<Camera> camera;                // the first perspective camera
  std::vector<std::string> warnings;           // what was ignored (lines, points, ...), one line each
  std::string animation;                       // the name of the animation that plays (empty: none)
  double animationLength = 0.0;                // its length in seconds; the nodes loop with it
};

inline bool isGltfPath(const std::string& path) {
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    if (path.size() < s.size()) return false;
    for (size_t i = 0; i < s.size(); ++i) {
      if (std::tolower(static_cast<unsigned char>(path[path.size() - s.size() + i])) != s[i]) return false;
    }
    return true;
  };
  return ends(".gltf") || ends(".glb");
}

// A file's meshes by (mesh, primitive), kept by whoever loads the file more than once (a scene
// file that includes it from many objects), so that each is read and uploaded once.
using GltfGeometries = std::map<std::pair<int, size_t>, std::shared_ptr<const Geometry>>;

struct GltfReadOptions {
  bool externalFiles = true;  // false: buffers and images must be embedded (the fuzz target)
  std::string animation;      // which animation plays: empty for the first, an index or a name
  GltfGeometries* geometries = nullptr;  // set: the meshes already read from this file, and where new ones go
  WorkMeter* meter = nullptr;  // set: accessors, decoded streams and images are claimed from it before they are made
};

// Throws GltfError.
GltfContent loadGltf(const std::string& path, const GltfReadOptions& options = {});
// The same from the file's bytes; `name` is used in errors, `baseDir` for external files; binary
// (.glb) when the bytes start with "glTF".
GltfContent parseGltf(const std::string& bytes, const std::string& name, const std::string& baseDir,
                      const GltfReadOptions& options = {});

// A whole scene: the content, its camera (or one that frames the content's bounding box, looking
// down -z), its lights (or, with none, one directional light from above-front-right).
Scene gltfScene(GltfContent content);

}  // namespace motorka::scenefile
