#include "scene_file/gltf_loader.hpp"

#include "scene_file/default_view.hpp"
#include "scene/skin.hpp"
#include "scene_file/gltf_accessors.hpp"
#include "scene_file/gltf_animation.hpp"
#include "scene_file/gltf_draco.hpp"
#include "scene_file/gltf_json_edit.hpp"
#include "scene_file/gltf_meshopt.hpp"
#include "scene_file/gltf_materials.hpp"
#include "scene_file/gltf_primitive.hpp"

#include "geometry/polygon_mesh.hpp"
#include "image/input_file.hpp"
#include "image/input_paths.hpp"
#include "scene_file/json_depth.hpp"
#include "scene/texture.hpp"

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string_view>

namespace motorka::scenefile {
namespace {

// The extensions a file may require (extensionsRequired): any other is refused with one line.
constexpr std::string_view kSupportedExtensions[] = {
    "KHR_lights_punctual", "KHR_materials_unlit", "KHR_texture_transform", "KHR_mesh_quantization",
    "KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_meshopt_compression",
};

constexpr size_t kMaxDepth = 256;  // nested nodes; deeper is refused (the tree is walked recursively)

std::string firstLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  if (auto eol = text.find_first_of("\r\n"); eol != std::string::npos) text = text.substr(0, eol) + " (...)";
  return text;
}

// Images come to us as bytes; the engine's decoder (PNG, JPEG) turns them into RGBA, each claimed
// from the meter (if any) by its header's size before its pixels are made. One that cannot be
// decoded is left empty, its reason kept: its materials are drawn without it (GltfMaterials); one
// over the budget or out of memory is an error.
struct ImageDecoding {
  WorkMeter* meter = nullptr;
  std::map<int, std::string> failures;  // by image index: why it was not decoded
};

bool decodeGltfImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                     const unsigned char* bytes, int size, void* user) {
  ImageDecoding& decoding = *static_cast<ImageDecoding*>(user);
  try {
    WorkMeter* meter = decoding.meter;
    const std::string what = "image " + std::to_string(index);
    Image8 decoded = decodeImage(std::string(reinterpret_cast<const char*>(bytes), size_t(std::max(size, 0))), what,
                                 meter ? textureAdmission(*meter, what) : ImageAdmission{});
    image->width = int(decoded.width);
    image->height = int(decoded.height);
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(decoded.rgba);
    return true;
  } catch (const BudgetError& e) {
    *err += e.what();
    return false;
  } catch (const std::bad_alloc&) {
    *err += "out of memory decoding image " + std::to_string(index);
    return false;
  } catch (const std::exception& e) {
    decoding.failures[index] = e.what();
    return true;
  }
}

struct FileAccess {
  bool external = true;
  std::filesystem::path folder;  // the glTF's: what its uris are relative to, and where they must stay
  WorkMeter* meter = nullptr;
  std::string refused;  // the first uri refused: an error even where tinygltf only warns (external images)
};

bool fileExists(const std::string& path, void* user) {
  std::error_code ec;
  return static_cast<FileAccess*>(user)->external && std::filesystem::exists(path, ec);
}
std::string expandPath(const std::string& path, void*) { return path; }  // no shell expansion
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  if (!static_cast<FileAccess*>(user)->external) {
    *err += "external file " + path + " (only embedded data is read here)";
    return false;
  }
  try {
    FileAccess& access = *static_cast<FileAccess*>(user);
    // tinygltf joins the glTF's folder and the uri; the rule is the uri's, as the file names it.
    const std::filesystem::path named = access.folder.empty() ? std::filesystem::path(path) : std::filesystem::path(path).lexically_relative(access.folder);
    std::string file;
    try {
      file = resolveNamedInput(named.empty() ? path : named.string(), access.folder).string();
    } catch (const InputPathError& e) {
      if (access.refused.empty()) access.refused = e.what();
      throw;
    }
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(file, ec);
    if (access.meter && !ec) access.meter->claimBytes(size, "the file " + named.string());
    std::string bytes = readInput(file, kMaxImageFileBytes, "glTF buffer");
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const std::bad_alloc&) {
    *err += "out of memory reading " + path;
    return false;
  } catch (const std::exception& e) {
    *err += e.what();
    return false;
  }
}
bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err += "writing is not supported";
  return false;
}

class Converter {
 public:
  Converter(const tinygltf::Model& model, std::string name, const GltfReadOptions& options, const std::map<int, std::string>& imageFailures)
      : m_(model), name_(name), options_(options), accessors_(model, name, options.meter), materials_(model, name, out_.warnings, imageFailures),
        primitives_(model, accessors_, name, out_.warnings) {}
  GltfContent convert();

 private:
  [[noreturn]] void fail(const std::string& message) const { throw GltfError(name_ + ": " + message); }

  std::unique_ptr<Object> node(int index, size_t depth, const glm::dmat4& parent);
  void primitives(int mesh, Object& object, int skin);
  void makeSkins();
  std::shared_ptr<const Geometry> geometry(int mesh, size_t primitive, const GltfSurface& surface);
  void light(const tinygltf::Node& n, int index, const Object& object);
  std::shared_ptr<std::vector<float>> morphWeights(const tinygltf::Node& n) const;
  void camera(const tinygltf::Node& n, const glm::dmat4& world);
  static Transform transform(const tinygltf::Node& n);

  const tinygltf::Model& m_;
  std::string name_;
  const GltfReadOptions& options_;
  GltfContent out_;
  std::optional<GltfAnimation> animation_;
  GltfAccessors accessors_;
  GltfMaterials materials_;
  GltfPrimitives primitives_;
  std::vector<bool> visited_;
  std::vector<Object*> nodeObjects_;                   // by node index, once built
  std::vector<std::pair<Object*, int>> skinnedParts_;  // a part and its node's skin
  GltfGeometries geometries_;  // without options_.geometries
};

std::shared_ptr<const Geometry> Converter::geometry(int mesh, size_t index, const GltfSurface& surface) {
  GltfGeometries& made = options_.geometries ? *options_.geometries : geometries_;
  auto key = std::make_pair(mesh, index);
  if (auto it = made.find(key); it != made.end()) return it->second;
  const std::string what = "mesh " + std::to_string(mesh) + " primitive " + std::to_string(index);
  MeshData data = primitives_.read(mesh, index, surface);
  auto geometry = isPointsOrLines(data.topology) ? PolygonMesh::fromPointsOrLines(std::move(data), name_ + " " + what)
                                                 : PolygonMesh::fromTriangles(std::move(data), surface.closed, name_ + " " + what);
  made[key] = geometry;
  return geometry;
}

void Converter::primitives(int mesh, Object& object, int skin) {
  if (mesh < 0 || size_t(mesh) >= m_.meshes.size()) fail("mesh " + std::to_string(mesh) + " does not exist");
  const auto& list = m_.meshes[size_t(mesh)].primitives;
  for (size_t i = 0; i < list.size(); ++i) {
    const tinygltf::Primitive& p = list[i];
    if (p.mode < -1 || p.mode > TINYGLTF_MODE_TRIANGLE_FAN) fail("mesh " + std::to_string(mesh) + " primitive " + std::to_string(i) + ": unknown mode " + std::to_string(p.mode));
    const bool pointsOrLines = p.mode >= TINYGLTF_MODE_POINTS && p.mode <= TINYGLTF_MODE_LINE_STRIP;
    auto part = std::make_unique<Object>();
    part->name = object.name + "/" + std::to_string(i);
    GltfSurface surface = materials_.surface(p.material);
    // Points and lines have no surface to light: drawn in their material's colour (as unlit), no
    // maps but the base colour's, casting no shadow.
    if (pointsOrLines) surface.material.unlit = true, surface.material.normalMap = nullptr;
    part->material = surface.material;
    part->texture = surface.texture;
    part->geometry = geometry(mesh, i, surface);
    part->castsShadow = !part->material.transparent() && !pointsOrLines;
    if (!p.targets.empty()) part->morphWeights = object.morphWeights;  // the node's, shared
    if (skin >= 0) skinnedParts_.emplace_back(part.get(), skin);
    object.add(std::move(part));
  }
}

// TRS as the Transform's scale, rotation about an axis and translation (glTF's M = T * R * S, the
// same order as ours); a matrix is decomposed into the same (the specification asks that it can be).
Transform Converter::transform(const tinygltf::Node& n) {
  glm::dvec3 t(0.0), s(1.0);
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  if (n.matrix.size() == 16) {
    glm::dmat4 M = glm::make_mat4(n.matrix.data());  // column-major, as glTF stores it
    t = glm::dvec3(M[3]);
    glm::dmat3 R(M);
    for (int c = 0; c < 3; ++c) s[c] = glm::length(R[c]);
    if (glm::determinant(R) < 0) s.x = -s.x;
    bool degenerate = false;
    for (int c = 0; c < 3; ++c) {
      if (std::abs(s[c]) > 1e-300) R[c] /= s[c];
      else degenerate = true;
    }
    if (!degenerate) q = glm::normalize(glm::quat_cast(R));
  } else {
    if (n.translation.size() == 3) t = {n.translation[0], n.translation[1], n.translation[2]};
    if (n.scale.size() == 3) s = {n.scale[0], n.scale[1], n.scale[2]};
    if (n.rotation.size() == 4) q = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
  }
  Transform out;
  out.translation = t;
  out.scale = glm::vec3(s);
  out.setRotation(q);
  return out;
}

// A node's morph target weights: its own, else its mesh's, else 0 (none for a mesh without targets).
std::shared_ptr<std::vector<float>> Converter::morphWeights(const tinygltf::Node& n) const {
  if (n.mesh < 0 || size_t(n.mesh) >= m_.meshes.size()) return nullptr;
  const tinygltf::Mesh& mesh = m_.meshes[size_t(n.mesh)];
  size_t targets = 0;
  for (const auto& p : mesh.primitives) targets = std::max(targets, p.targets.size());
  if (targets == 0) return nullptr;
  const std::vector<double>& given = n.weights.size() == targets ? n.weights : mesh.weights;
  auto weights = std::make_shared<std::vector<float>>(targets, 0.0f);
  for (size_t t = 0; t < targets && t < given.size(); ++t) (*weights)[t] = std::isfinite(given[t]) ? float(std::clamp(given[t], -1e6, 1e6)) : 0.0f;
  return weights;
}

void Converter::light(const tinygltf::Node& n, int node, const Object& object) {
  auto ext = n.extensions.find("KHR_lights_punctual");
  if (ext == n.extensions.end() || !ext->second.Has("light")) return;
  const tinygltf::Value& index = ext->second.Get("light");
  const std::string where = "node " + std::to_string(node) + ": ";
  if (!index.IsNumber() && !index.IsInt()) fail(where + "KHR_lights_punctual.light is not a number");
  const double k = index.GetNumberAsDouble();
  if (!(k >= 0) || k >= double(m_.lights.size()) || k != std::floor(k)) {
    char number[32];
    std::snprintf(number, sizeof number, "%g", k);
    fail(where + "light " + number + " does not exist");
  }
  const tinygltf::Light& l = m_.lights[size_t(k)];
  Light out;
  glm::dvec3 colour(1.0);
  for (size_t i = 0; i < 3 && i < l.color.size(); ++i) colour[int(i)] = std::max(0.0, l.color[i]);
  if (!std::isfinite(l.intensity) || l.intensity < 0) fail("light " + std::to_string(size_t(k)) + ": intensity must be a finite number >= 0");
  // The course's lights do not fall off with distance: the intensity scales the emission as it is.
  // Under --shading pbr a point or spot light's falls off as KHR_lights_punctual says (candela / d^2
  // in its range window, the spot's smooth edge); a directional light's is lux, everywhere the same.
  out.Le = glm::vec3(colour * l.intensity);
  if (!std::isfinite(l.range) || l.range < 0) fail("light " + std::to_string(size_t(k)) + ": range must be a finite number > 0");
  out.photometric = true;
  out.range = float(std::min(l.range, 1e30));  // a float holds it
  out.La = glm::vec3(0.1f) * glm::min(out.Le, glm::vec3(1.0f));
  out.mount.object = &object;
  out.mount.housing = nullptr;
  if (l.type == "directional") {
    out.mount.localPosition = {0, 0, 1, 0};  // it shines down the node's -z
  } else if (l.type == "point" || l.type == "spot") {
    out.mount.localPosition = {0, 0, 0, 1};
    if (l.type == "spot") {
      const double a = std::clamp(l.spot.outerConeAngle, 1e-3, std::numbers::pi / 2);
      out.coneAxis = {0, 0, -1};
      out.coneCos = float(std::cos(a));
      out.mount.localAxis = {0, 0, -1};
      out.mount.localRim = glm::vec3(glm::dvec3(std::sin(a), 0.0, -std::cos(a)));
      out.innerConeCos = float(std::cos(std::clamp(l.spot.innerConeAngle, 0.0, a)));
    }
  } else {
    fail("light " + std::to_string(size_t(k)) + ": unknown type '" + l.type + "'");
  }
  if (out_.lights.size() >= kMaxLightsInGltf) fail("more than " + std::to_string(kMaxLightsInGltf) + " lights");
  out_.lights.push_back(out);
}

void Converter::camera(const tinygltf::Node& n, const glm::dmat4& world) {
  if (out_.camera || n.camera < 0) return;
  if (size_t(n.camera) >= m_.cameras.size()) fail("camera " + std::to_string(n.camera) + " does not exist");
  const tinygltf::Camera& c = m_.cameras[size_t(n.camera)];
  if (c.type != "perspective") {
    out_.warnings.push_back(name_ + ": camera " + std::to_string(n.camera) + " is " + c.type + "; only perspective cameras are used");
    return;
  }
  const auto& p = c.perspective;
  if (!(p.yfov > 0 && p.yfov < std::numbers::pi) || !(p.znear > 0) || !(p.zfar == 0 || p.zfar > p.znear)) {
    fail("camera " + std::to_string(n.camera) + ": needs 0 < yfov < pi, znear > 0 and zfar > znear");
  }
  Camera out;
  out.eye = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3 forward(world * glm::dvec4(0, 0, -1, 0));
  const glm::dvec3 up(world * glm::dvec4(0, 1, 0, 0));
  if (!(glm::length(forward) > 0) || !(glm::length(up) > 0)) fail("camera " + std::to_string(n.camera) + ": its node's matrix is singular");
  out.lookat = out.eye + glm::normalize(forward);
  out.up = glm::vec3(glm::normalize(up));
  out.fov = float(p.yfov);
  out.nearPlane = float(p.znear);
  out.farPlane = p.zfar == 0 ? std::numeric_limits<float>::infinity() : float(p.zfar);
  out_.camera = out;
}

std::unique_ptr<Object> Converter::node(int index, size_t depth, const glm::dmat4& parent) {
  if (index < 0 || size_t(index) >= m_.nodes.size()) fail("node " + std::to_string(index) + " does not exist");
  if (depth > kMaxDepth) fail("nodes nested deeper than " + std::to_string(kMaxDepth));
  if (visited_[size_t(index)]) fail("node " + std::to_string(index) + " is reached twice (nodes must form a tree)");
  visited_[size_t(index)] = true;
  const tinygltf::Node& n = m_.nodes[size_t(index)];
  std::unique_ptr<Object> object = std::make_unique<Object>();
  if (animation_ && (animation_->nodes.count(index) || animation_->weights.count(index))) {  // the animation drives it
    auto animated = std::make_unique<AnimatedObject>();
    if (animation_->nodes.count(index)) animated->tracks = animation_->nodes.at(index);
    if (animation_->weights.count(index)) animated->weightTracks = animation_->weights.at(index);
    object = std::move(animated);
  }
  object->morphWeights = morphWeights(n);
  object->name = n.name.empty() ? "node " + std::to_string(index) : n.name;
  object->transform = transform(n);
  const glm::dmat4 world = parent * object->transform.matrix();
  nodeObjects_[size_t(index)] = object.get();
  if (n.skin >= 0 && size_t(n.skin) >= m_.skins.size()) fail("node " + std::to_string(index) + ": skin " + std::to_string(n.skin) + " does not exist");
  if (n.mesh >= 0) primitives(n.mesh, *object, n.skin);
  light(n, index, *object);
  camera(n, world);
  for (int child : n.children) object->add(node(child, depth + 1, world));
  return object;
}

// Each skinned part's Skin: its joints as the objects their nodes became, and their inverse bind
// matrices (identity where the skin gives none). Every vertex's joint index must name one.
void Converter::makeSkins() {
  std::map<int, std::shared_ptr<Skin>> made;
  for (auto [part, index] : skinnedParts_) {
    const std::string what = "skin " + std::to_string(index);
    std::shared_ptr<Skin>& skin = made[index];
    if (!skin) {
      const tinygltf::Skin& s = m_.skins[size_t(index)];
      skin = std::make_shared<Skin>();
      for (int j : s.joints) {
        if (j < 0 || size_t(j) >= nodeObjects_.size() || !nodeObjects_[size_t(j)]) fail(what + ": joint node " + std::to_string(j) + " is not in the scene");
        skin->joints.push_back(nodeObjects_[size_t(j)]);
      }
      if (skin->joints.empty()) fail(what + ": no joints");
      skin->inverseBind.assign(skin->joints.size(), glm::dmat4(1.0));
      if (s.inverseBindMatrices >= 0) {
        const std::vector<float> v = accessors_.values(s.inverseBindMatrices, what + " inverseBindMatrices", 16);
        if (v.size() != 16 * skin->joints.size()) fail(what + ": " + std::to_string(v.size() / 16) + " inverse bind matrices for " + std::to_string(skin->joints.size()) + " joints");
        for (size_t j = 0; j < skin->joints.size(); ++j) skin->inverseBind[j] = glm::dmat4(glm::make_mat4(&v[16 * j]));
      }
    }
    const MeshData mesh = part->geometry->mesh();
    if (mesh.joints.empty()) continue;  // a skin on a mesh without JOINTS_0: nothing moves
    for (const glm::uvec4& j : mesh.joints) {
      if (glm::any(glm::greaterThanEqual(j, glm::uvec4(uint32_t(skin->joints.size()))))) {
        fail(what + ": a vertex of " + part->name + " names a joint past its " + std::to_string(skin->joints.size()));
      }
    }
    part->skin = skin;
  }
}

GltfContent Converter::convert() {
  visited_.assign(m_.nodes.size(), false);
  nodeObjects_.assign(m_.nodes.size(), nullptr);
  animation_ = readAnimation(m_, accessors_, options_.animation, out_.warnings, name_);
  if (animation_) {
    out_.animation = animation_->name;
    out_.animationLength = animation_->length;
  }
  std::vector<int> roots;
  if (!m_.scenes.empty()) {
    const int scene = m_.defaultScene >= 0 ? m_.defaultScene : 0;
    if (size_t(scene) >= m_.scenes.size()) fail("scene " + std::to_string(scene) + " does not exist");
    roots = m_.scenes[size_t(scene)].nodes;
  } else {  // no scene: every node that is no other's child
    std::vector<bool> child(m_.nodes.size(), false);
    for (const auto& n : m_.nodes) {
      for (int c : n.children) if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
    }
    for (size_t i = 0; i < m_.nodes.size(); ++i) if (!child[i]) roots.push_back(int(i));
  }
  for (int r : roots) out_.roots.push_back(node(r, 0, glm::dmat4(1.0)));
  makeSkins();
  bool drawable = false;
  for (auto& root : out_.roots) root->forEach([&](Object& o) { drawable |= o.geometry != nullptr; });
  if (!drawable) fail("nothing to draw (no triangles, lines or points)");
  return std::move(out_);
}

}  // namespace

namespace {

// Debian's tinygltf checks a GLB's BIN chunk against the file's length without the chunk's own
// 8-byte header, so a chunk that claims up to 8 bytes more than there are is read past the end:
// the chunks are checked here first.
void checkGlbChunks(const std::string& bytes, const std::string& name) {
  auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return uint64_t(v);
  };
  if (bytes.size() < 20) throw GltfError(name + ": a GLB shorter than its header");
  const uint64_t length = std::min<uint64_t>(u32(8), bytes.size()), json = 20 + u32(12);
  if (json > length) throw GltfError(name + ": the GLB's JSON chunk reaches past its end");
  if (json + 8 <= length && json + 8 + u32(size_t(json)) > length) throw GltfError(name + ": the GLB's BIN chunk reaches past its end");
}

// The JSON's nesting, checked before tinygltf (whose values for extras and extensions recurse) or
// nlohmann's dump sees it.
void checkGltfDepth(const std::string& file, const std::string& name) {
  const bool binary = file.size() >= 20 && file.compare(0, 4, "glTF") == 0;
  std::string_view json(file);
  if (binary) {
    uint32_t length;
    std::memcpy(&length, file.data() + 12, 4);
    json = json.substr(20, std::min<size_t>(length, file.size() - 20));
  }
  if (const auto deep = findDepthExcess(json)) {
    throw GltfError(name + ": line " + std::to_string(deep->line) + ", column " + std::to_string(deep->column) + ": " +
                    (binary ? "its JSON chunk nests" : "arrays and objects nested") +
                    " deeper than " + std::to_string(kMaxJsonDepth) + " levels (the most motorka reads)");
  }
}

}  // namespace

GltfContent parseGltf(const std::string& file, const std::string& name, const std::string& baseDir, const GltfReadOptions& options) {
  checkGltfDepth(file, name);
  // What tinygltf refuses of Draco and meshopt files, edited out of their JSON first.
  const bool edits = file.find("KHR_draco_mesh_compression") != std::string::npos || file.find("meshopt_compression") != std::string::npos;
  const std::string bytes = !edits ? file : editGltfJson(file, [](nlohmann::json& j) {
    const bool draco = eraseDracoIndices(j);
    return stubMeshoptFallbacks(j) || draco;
  });
  tinygltf::TinyGLTF loader;
  FileAccess access{options.externalFiles, baseDir, options.meter};
  ImageDecoding decoding{options.meter, {}};
  loader.SetImageLoader(decodeGltfImage, &decoding);
  loader.SetFsCallbacks({fileExists, expandPath, readWholeFile, refuseWrite, &access});
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (binary) checkGlbChunks(bytes, name);
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                 unsigned(bytes.size()), baseDir)
                   : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir);
  if (!access.refused.empty()) throw GltfError(name + ": uri " + access.refused);
  if (!ok) throw GltfError(name + ": " + firstLine(err.empty() ? "not a glTF file" : err));
  for (const std::string& required : model.extensionsRequired) {
    if (std::find(std::begin(kSupportedExtensions), std::end(kSupportedExtensions), required) == std::end(kSupportedExtensions)) {
      throw GltfError(name + ": requires the extension " + required + ", which motorka does not support");
    }
  }
  decodeMeshoptViews(model, name, options.meter);
  return Converter(model, name, options, decoding.failures).convert();
}

GltfContent loadGltf(const std::string& path, const GltfReadOptions& options) {
  std::string bytes;
  try {
    bytes = readInput(path, kMaxImageFileBytes, "glTF file");
  } catch (const std::exception& e) {
    throw GltfError(e.what());
  }
  try {
    return parseGltf(bytes, path, std::filesystem::path(path).parent_path().string(), options);
  } catch (const std::bad_alloc&) {
    throw GltfError(path + ": out of memory: its buffers, images and meshes need more than this process may have");
  } catch (const BudgetError& e) {
    throw GltfError(path + ": " + e.what());
  }
}

Scene gltfScene(GltfContent content) {
  Scene scene;
  scene.clearColor = {0.05f, 0.05f, 0.07f, 1.0f};
  for (auto& root : content.roots) scene.add(std::move(root));
  scene.lights = std::move(content.lights);
  if (scene.lights.empty()) {
    scene.lights.push_back(defaultLight());
  }
  if (content.camera) {
    scene.camera = *content.camera;
    return scene;
  }
  frameScene(scene);
  return scene;
}

}  // namespace motorka::scenefile
