#include "scene_file/scene_builder.hpp"

#include "scene_file/gltf_loader.hpp"
#include "scene_file/obj_scene.hpp"

#include "geometry/polygon_mesh.hpp"
#include "geometry/surfaces.hpp"
#include "scene/animated_object.hpp"
#include "scene_file/scene_file_error.hpp"
#include "scene_file/scene_reader.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <string_view>
#include <unordered_map>

namespace motorka::scenefile {

static_assert(kMaxLightsInGltf == kMaxLights, "a glTF scene holds as many lights as a scene file");
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// A track in the file's degrees as the engine's radians: every value scales, the phase is an angle.
Track<double> angleTrack(Track<double> t) {
  t.value = radians(t.value);
  t.rate = radians(t.rate);
  t.amplitude = radians(t.amplitude);
  for (auto& k : t.keys) k.value = radians(k.value);
  t.phase = radians(t.phase);
  return t;
}
// What tells geometries apart most often (equal descriptions hash equal; equality decides), so
// that finding a made one costs the same with 100,000 distinct objects as with ten.
struct GeometryHash {
  size_t operator()(const GeometryDesc& g) const {
    size_t h = std::hash<std::string>{}(g.mesh);
    auto mix = [&h](size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
    mix(size_t(g.surface));
    mix(size_t(g.n.value_or(-1)));
    mix(size_t(g.m.value_or(-1)));
    for (double v : {g.rim, g.majorRadius, g.minorRadius, g.width, g.height, g.amplitude, g.waveNumber}) mix(std::hash<double>{}(v));
    return h;
  }
};

// One name for a file however a scene file spells its path (dir/../a.gltf, ./a.gltf).
std::string canonical(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

struct TextureHash {
  size_t operator()(const TextureDesc& t) const {
    size_t h = std::hash<std::string>{}(t.image);
    h ^= size_t(t.cells.x) * 31 + size_t(t.cells.y) * 1009 + size_t(t.kind) * 7919;
    return h;
  }
};

template <class T>
Track<T> phaseInRadians(Track<T> t) {
  t.phase = radians(t.phase);
  return t;
}

[[noreturn]] void failAt(const SourceRef& at, const std::string& message) {
  throw SceneFileError(at.file, at.line, at.column, at.path, message);
}

class Builder {
 public:
  Builder(const SceneDescription& d, std::filesystem::path base, const BuildOptions& options)
      : d_(d), base_(std::move(base)), n_(options.tessellation.value_or(d.tessellation)), animation_(options.animation),
        strict_(options.strict), meter_(options.budget.value_or(processWorkBudget())) {}

  Scene build();

 private:
  std::unique_ptr<Object> object(const ObjectDesc& o);  // objectOf, out of memory named at the object
  std::unique_ptr<Object> objectOf(const ObjectDesc& o);
  bool meshWithItsMaterials(const ObjectDesc& o, Object& object);
  std::shared_ptr<const Geometry> geometry(const GeometryDesc& g, const std::string& what);
  // Claims the triangles that every part under `root` draws (a glTF's or an OBJ's).
  void claimDrawn(Object& root, const std::string& file);
  // What geometries_ finds a description by: a mesh's file by its canonical path.
  GeometryDesc keyOf(GeometryDesc g) const {
    if (g.surface == SurfaceKind::Mesh) g.mesh = canonical((base_ / g.mesh).string());
    return g;
  }
  std::shared_ptr<const Texture> texture(const TextureDesc& t);
  Light light(const LightDesc& l);
  // Each warning on stderr; strict (--strict), the first is an error at `at` instead.
  void report(const std::vector<std::string>& warnings, const SourceRef& at) const;

  const SceneDescription& d_;
  std::filesystem::path base_;
  int n_;
  std::string animation_;
  bool strict_;
  WorkMeter meter_;
  // What was made, by its description: identical geometry is one mesh, uploaded once.
  std::unordered_map<GeometryDesc, std::shared_ptr<const Geometry>, GeometryHash> geometries_;
  std::unordered_map<TextureDesc, std::shared_ptr<const Texture>, TextureHash> textures_;
  std::map<std::string, const Object*> byName_;
  std::map<std::string, GltfGeometries> gltfGeometries_;  // by file: one included many times is read once
  // The lights that included glTF files bring (mounted on their nodes), after the file's own.
  struct IncludedLight {
    Light light;
    SourceRef at;
  };
  std::vector<IncludedLight> includedLights_;
};

void Builder::report(const std::vector<std::string>& warnings, const SourceRef& at) const {
  if (strict_ && !warnings.empty()) {
    std::string_view first = warnings.front();
    if (first.starts_with(at.file + ": ")) first.remove_prefix(at.file.size() + 2);  // named once
    failAt(at, "warning: " + std::string(first) + " (an error with --strict)");
  }
  for (const std::string& warning : warnings) std::fprintf(stderr, "motorka: warning: %s\n", warning.c_str());
}

std::shared_ptr<const Geometry> Builder::geometry(const GeometryDesc& described, const std::string& what) {
  GeometryDesc g = described;
  const auto [first, second] = defaultTessellation(g.surface, g.n, g.m, n_);
  const int n = first, m = second;  // plain names: lambdas below capture them
  g.n = n;
  g.m = m;
  const GeometryDesc key = keyOf(g);
  if (auto it = geometries_.find(key); it != geometries_.end()) return it->second;
  std::shared_ptr<const Geometry> made;
  auto surface = [&](std::shared_ptr<const ParamSurface> s, bool closed) {
    return std::make_shared<SurfaceGeometry>(std::move(s), n, m, g.closed.value_or(closed));
  };
  switch (g.surface) {
    case SurfaceKind::Sphere: made = surface(std::make_shared<Sphere>(), true); break;
    case SurfaceKind::Plane: made = surface(std::make_shared<Plane>(), false); break;
    case SurfaceKind::Disc: made = surface(std::make_shared<Disc>(), false); break;
    case SurfaceKind::Cylinder: made = surface(std::make_shared<Cylinder>(), false); break;
    case SurfaceKind::ClosedCylinder: {
      auto c = makeClosedCylinder(n, m);
      made = g.closed.value_or(true) ? std::shared_ptr<const Geometry>(c)
                                     : std::make_shared<CompositeGeometry>(c->parts(), false);
      break;
    }
    case SurfaceKind::Paraboloid: made = surface(std::make_shared<Paraboloid>(g.rim), false); break;
    case SurfaceKind::Torus: made = surface(std::make_shared<Torus>(g.majorRadius, g.minorRadius), true); break;
    case SurfaceKind::Flag:
      made = surface(std::make_shared<Flag>(FlagShape{g.width, g.height, g.amplitude, g.waveNumber}), false);
      break;
    case SurfaceKind::Mesh:
      try {
        made = PolygonMesh::load((base_ / g.mesh).string(), g.closed.value_or(false));
      } catch (const std::exception& e) {
        failAt(g.meshAt, std::string("cannot load the mesh: ") + e.what());
      }
      break;
  }
  // Surfaces are tessellated when first drawn: their size is known, and claimed, before that.
  const MeshSize size = made->size();
  meter_.claimBytes(size.bytes(), "the mesh of " + what + " (" + std::to_string(size.vertices) + " vertices)");
  geometries_.emplace(key, made);
  return made;
}

// A mesh object that gives no material or texture of its own takes its OBJ's MTL materials: a
// child per material its faces use (true). An OBJ without materials is one geometry, as before,
// read once (false: geometry() finds it).
bool Builder::meshWithItsMaterials(const ObjectDesc& o, Object& object) {
  const GeometryDesc& g = *o.geometry;
  if (g.surface != SurfaceKind::Mesh || o.materialGiven || o.texture) return false;
  GeometryDesc key = g;
  std::tie(key.n, key.m) = defaultTessellation(g.surface, g.n, g.m, n_);
  key = keyOf(key);
  if (geometries_.count(key)) return false;
  const std::string path = (base_ / g.mesh).string();
  try {
    std::vector<ObjPart> parts = PolygonMesh::loadParts(path, g.closed.value_or(false), objMaterialLibraries(path));
    if (parts.size() == 1 && !parts[0].material) {
      meter_.claimBytes(parts[0].mesh->size().bytes(), "the mesh " + g.mesh);
      geometries_.emplace(key, parts[0].mesh);
      return false;
    }
    std::vector<std::string> warnings;
    auto made = objParts(std::move(parts), path, o.name.empty() ? std::filesystem::path(g.mesh).stem().string() : o.name, &meter_, &warnings);
    report(warnings, g.meshAt);
    for (auto& part : made) {
      meter_.claimTriangles(part->geometry->size().triangles, "'" + part->name + "'");
      part->shading = object.shading;
      part->castsShadow = object.castsShadow;
      part->planarShadowReceiver = object.planarShadowReceiver;
      part->visible = object.visible;
      object.add(std::move(part));
    }
  } catch (const BudgetError& e) {
    failAt(o.at, e.what());
  } catch (const std::exception& e) {
    failAt(g.meshAt, std::string("cannot load the mesh: ") + e.what());
  }
  return true;
}

std::shared_ptr<const Texture> Builder::texture(const TextureDesc& t) {
  if (auto it = textures_.find(t); it != textures_.end()) return it->second;
  static const TextureFilter filters[] = {TextureFilter::Nearest, TextureFilter::Linear, TextureFilter::Trilinear};
  std::shared_ptr<Texture> made;
  if (t.kind == TextureKind::Checkerboard) {
    made = makeCheckerboard(t.cells.x, t.cells.y, glm::vec3(t.first), glm::vec3(t.second));
    if (t.filter) made->filter = filters[int(*t.filter)];
    made->mipmaps = made->filter == TextureFilter::Trilinear;
  } else {
    try {
      const std::string path = (base_ / t.image).string();
      made = loadTexture(path, filters[int(t.filter.value_or(FilterKind::Trilinear))], textureAdmission(meter_, "the texture " + path));
    } catch (const std::exception& e) {
      failAt(t.imageAt, std::string("cannot load the texture: ") + e.what());
    }
  }
  textures_.emplace(t, made);
  return made;
}

void Builder::claimDrawn(Object& root, const std::string& file) {
  root.forEach([&](Object& part) {
    if (part.geometry) meter_.claimTriangles(part.geometry->size().triangles, "'" + part.name + "' of " + file);
  });
}

std::unique_ptr<Object> Builder::object(const ObjectDesc& o) {
  try {
    return objectOf(o);
  } catch (const std::bad_alloc&) {
    failAt(o.at, "out of memory making this object");
  }
}

std::unique_ptr<Object> Builder::objectOf(const ObjectDesc& o) {
  const std::string what = o.name.empty() ? "this object" : "'" + o.name + "'";
  // Only what moves carries tracks: a still object is a plain Object, a third of the size.
  const TransformDesc& t = o.transform;
  const bool waves = o.geometry && o.geometry->surface == SurfaceKind::Flag && o.geometry->phase.animated();
  AnimatedObject* animated = nullptr;
  std::unique_ptr<Object> object;
  if (waves || t.scale.animated() || t.angle.animated() || t.translation.animated()) {
    auto moving = std::make_unique<AnimatedObject>();
    animated = moving.get();
    object = std::move(moving);
  } else {
    object = std::make_unique<Object>();
  }
  object->name = o.name;
  object->material = std::holds_alternative<Material>(o.material) ? std::get<Material>(o.material)
                                                                  : d_.materials.at(std::get<std::string>(o.material));
  object->shading = o.shading.value_or(d_.shading);
  object->keepsShading = o.shading.has_value();
  object->visible = o.visible;
  object->castsShadow = o.castsShadow;
  object->planarShadowReceiver = o.receivesPlanarShadow;
  if (o.texture) object->texture = texture(*o.texture);
  if (o.geometry && !meshWithItsMaterials(o, *object)) {
    try {
      object->geometry = geometry(*o.geometry, what);
      meter_.claimTriangles(object->geometry->size().triangles, what);
    } catch (const BudgetError& e) {
      failAt(o.at, e.what());
    }
    object->keepsTessellation = o.geometry->n || o.geometry->m;
    if (o.geometry->error) object->targetError = o.geometry->error;
    else if (d_.targetError && !o.geometry->n && !o.geometry->m) object->targetError = d_.targetError;
    if (o.geometry->surface == SurfaceKind::Flag) {
      const GeometryDesc& g = *o.geometry;
      Track<double> phase = angleTrack(g.phase);
      object->wave = FlagWave{FlagShape{g.width, g.height, g.amplitude, g.waveNumber}, phase.at(0.0)};
      if (phase.animated()) animated->wavePhase = phase;
    }
  }
  object->transform.axis = glm::vec3(t.axis);
  object->transform.pivot = t.pivot;
  object->transform.scale = glm::vec3(t.scale.at(0.0));
  object->transform.angle = float(angleTrack(t.angle).at(0.0));
  object->transform.translation = t.translation.at(0.0);
  if (t.scale.animated()) animated->tracks.scale = phaseInRadians(t.scale);
  if (t.angle.animated()) animated->tracks.angle = angleTrack(t.angle);
  if (t.translation.animated()) animated->tracks.translation = phaseInRadians(t.translation);
  if (!o.name.empty()) byName_[o.name] = object.get();
  for (const ObjectDesc& child : o.children) object->add(this->object(child));
  if (!o.gltf.empty()) {
    GltfContent content;
    try {
      const std::string path = (base_ / o.gltf).string();
      content = loadGltf(path, {true, animation_, &gltfGeometries_[canonical(path)], &meter_});
      for (auto& root : content.roots) claimDrawn(*root, o.gltf);
    } catch (const std::runtime_error& e) {  // GltfError, BudgetError
      failAt(o.gltfAt, e.what());
    }
    report(content.warnings, o.gltfAt);
    for (const Light& l : content.lights) includedLights_.push_back({l, o.gltfAt});
    for (auto& root : content.roots) {
      root->forEach([&](Object& part) {
        part.shading = object->shading;
        part.castsShadow = part.castsShadow && o.castsShadow;
      });
      object->add(std::move(root));
    }
  }
  return object;
}

Light Builder::light(const LightDesc& l) {
  Light light;
  light.La = glm::vec3(l.ambient);
  light.Le = glm::vec3(l.emission);
  light.position = glm::vec4(l.position);
  light.shadow = l.shadow;
  if (!l.housing.empty()) light.mount.housing = byName_.at(l.housing);
  const glm::dvec3 at(l.position);
  if (l.cone) {
    const glm::dvec3 axis = glm::normalize(l.cone->axis);
    glm::dvec3 rim;
    if (l.cone->rim) {
      rim = *l.cone->rim;
    } else {
      // A point on the rim at the cone's angle: along the axis, turned towards a perpendicular.
      glm::dvec3 other = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
      glm::dvec3 perpendicular = glm::normalize(glm::cross(axis, other));
      const double a = radians(*l.cone->angle);
      rim = at + std::cos(a) * axis + std::sin(a) * perpendicular;
    }
    light.coneAxis = glm::vec3(axis);
    light.coneCos = l.cone->angle ? float(std::cos(radians(*l.cone->angle))) : float(glm::dot(glm::normalize(rim - at), axis));
    light.coneTest = l.cone->test;
    light.mount.localAxis = glm::vec3(l.cone->axis);
    light.mount.localRim = glm::vec3(rim);
  }
  if (!l.mount.empty()) {
    light.mount.object = byName_.at(l.mount);
    light.mount.localPosition = glm::vec4(l.position);
  }
  return light;
}

Scene Builder::build() {
  if (!d_.obj.empty()) {
    std::vector<std::string> warnings;
    Scene scene = objScene((base_ / d_.obj).string(), &meter_, &warnings);
    report(warnings, {(base_ / d_.obj).string(), "", 0, 0});
    for (auto& root : scene.objects) claimDrawn(*root, d_.obj);
    scene.setShading(d_.shading);
    return scene;
  }
  if (!d_.gltf.empty()) {
    const std::string path = (base_ / d_.gltf).string();
    GltfContent content = loadGltf(path, {true, animation_, nullptr, &meter_});
    try {
      for (auto& root : content.roots) claimDrawn(*root, d_.gltf);
    } catch (const BudgetError& e) {
      throw GltfError(path + ": " + e.what());
    }
    report(content.warnings, {path, "", 0, 0});
    Scene scene = gltfScene(std::move(content));
    scene.setShading(d_.shading);
    return scene;
  }
  Scene scene;
  scene.clearColor = glm::vec4(d_.clearColor);
  const CameraDesc& c = d_.camera;
  scene.camera.eye = c.eye;
  scene.camera.lookat = c.lookat;
  scene.camera.up = glm::vec3(c.up);
  scene.camera.fov = float(radians(c.fov));
  scene.camera.nearPlane = float(c.nearPlane);
  scene.camera.farPlane = float(c.farPlane);
  if (c.orbit) {
    const OrbitDesc& o = *c.orbit;
    scene.orbit = CameraOrbit{glm::vec3(o.centre), float(o.radius), float(o.height), float(radians(o.speed)), float(radians(o.phase))};
  }
  scene.shadowPlane = glm::vec4(d_.shadowPlane);
  scene.planarShadowOpacity = float(d_.planarShadowOpacity);
  scene.maxFlip = d_.maxFlip;
  for (const ObjectDesc& o : d_.objects) scene.add(object(o));
  for (const LightDesc& l : d_.lights) scene.lights.push_back(light(l));
  for (const IncludedLight& l : includedLights_) {
    if (scene.lights.size() == kMaxLights) {
      failAt(l.at, "the glTF's lights with the file's make more than " + std::to_string(kMaxLights) + " lights");
    }
    scene.lights.push_back(l.light);
  }
  scene.animate(0.0, 0.0);
  return scene;
}

}  // namespace

std::pair<int, int> defaultTessellation(SurfaceKind surface, std::optional<int> n, std::optional<int> m, int sceneN) {
  auto quarter = [](int k) { return std::max(1, k / 4); };
  switch (surface) {
    case SurfaceKind::Disc:  // rings outwards, segments around
      if (!n && !m) return {quarter(sceneN), sceneN};
      return {n.value_or(quarter(m.value_or(0))), m.value_or(n.value_or(1) * 4)};
    case SurfaceKind::ClosedCylinder: {  // segments around, strips along the side
      int around = n.value_or(sceneN);
      return {around, m.value_or(quarter(around))};
    }
    case SurfaceKind::Torus:
    case SurfaceKind::Flag: {
      int first = n.value_or(sceneN);
      return {first, m.value_or(2 * first)};
    }
    default: {
      int first = n.value_or(sceneN);
      return {first, m.value_or(first)};
    }
  }
}

Scene buildScene(const SceneDescription& description, const std::string& baseDir, const BuildOptions& options) {
  return Builder(description, baseDir, options).build();
}

Scene loadSceneFile(const std::string& path, const BuildOptions& options) {
  return buildScene(readSceneFile(path), std::filesystem::path(path).parent_path().string(), options);
}

}  // namespace motorka::scenefile
