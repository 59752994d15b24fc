#include "scene_file/scene_reader.hpp"

#include "scene_file/gltf_loader.hpp"
#include "scene_file/obj_scene.hpp"

#include "image/input_file.hpp"
#include "image/input_paths.hpp"
#include "scene_file/located_json.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace motorka::scenefile {
namespace {

using json = nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxTessellation = 4096;
constexpr double kMaxColour = 1e6;

std::string typeName(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "a value";
  }
}

std::string show(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

class Reader {
 public:
  Reader(const LocatedJson& doc, const ReadOptions& options)
      : doc_(doc), options_(options), base_(std::filesystem::path(doc.file()).parent_path()) {}

  SceneDescription scene();

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    TextPosition p = doc_.valueAt(path);
    throw SceneFileError(doc_.file(), p.line, p.column, path, message);
  }
  [[noreturn]] void failKey(const std::string& path, const std::string& message) const {
    TextPosition p = doc_.keyAt(path);
    throw SceneFileError(doc_.file(), p.line, p.column, path, message);
  }

  // An object whose keys are all among `known` (the first unknown one, in file order, fails).
  const json& object(const json& j, const std::string& path, const std::vector<std::string>& known) const {
    if (!j.is_object()) fail(path, "expected an object, got " + typeName(j));
    std::string first;
    bool unknown = false;
    TextPosition firstAt{1 << 30, 0};
    for (const auto& [key, value] : j.items()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      TextPosition p = doc_.keyAt(childPath(path, key));
      if (std::tie(p.line, p.column) < std::tie(firstAt.line, firstAt.column)) first = key, firstAt = p, unknown = true;
    }
    if (unknown) {
      std::string suggestion = closestMatch(first, known);
      failKey(childPath(path, first), "unknown key '" + first + "'" +
                                          (suggestion.empty() ? " (expected one of: " + joined(known) + ")"
                                                              : " (did you mean '" + suggestion + "'?)"));
    }
    return j;
  }
  const json* find(const json& j, const char* key) const {
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }
  const json& require(const json& j, const std::string& path, const char* key) const {
    if (const json* v = find(j, key)) return *v;
    fail(path, std::string("missing key '") + key + "'");
  }

  double number(const json& j, const std::string& path, double lo = -kInf, double hi = kInf, bool openLo = false,
                bool openHi = false) const {
    if (!j.is_number()) fail(path, "expected a number, got " + typeName(j));
    double x = j.get<double>();
    bool below = openLo ? !(x > lo) : !(x >= lo), above = openHi ? !(x < hi) : !(x <= hi);
    if (below || above) {
      std::string range;
      if (lo == -kInf) range = std::string(openHi ? "< " : "<= ") + show(hi);
      else if (hi == kInf) range = std::string(openLo ? "> " : ">= ") + show(lo);
      else range = "in " + std::string(openLo ? "(" : "[") + show(lo) + ", " + show(hi) + (openHi ? ")" : "]");
      fail(path, "expected a number " + range + ", got " + show(x));
    }
    return x;
  }
  int integer(const json& j, const std::string& path, int lo, int hi) const {
    if (!j.is_number()) fail(path, "expected an integer, got " + typeName(j));
    double x = j.get<double>();
    if (x != std::floor(x)) fail(path, "expected an integer, got " + show(x));
    if (x < lo || x > hi) fail(path, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + show(x));
    return int(x);
  }
  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false, got " + typeName(j));
    return j.get<bool>();
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + typeName(j));
    std::string s = j.get<std::string>();
    if (s.find('\0') != std::string::npos) fail(path, "a string with a NUL character");
    return s;
  }
  template <class E>
  E choice(const json& j, const std::string& path, const std::vector<std::pair<std::string, E>>& words) const {
    std::string s = string(j, path);
    std::vector<std::string> names;
    for (const auto& [word, value] : words) {
      if (word == s) return value;
      names.push_back(word);
    }
    std::string suggestion = closestMatch(s, names);
    fail(path, "unknown value '" + s + "'" +
                   (suggestion.empty() ? " (expected one of: " + joined(names) + ")" : " (did you mean '" + suggestion + "'?)"));
  }
  std::vector<double> numbers(const json& j, const std::string& path, size_t count, double lo = -kInf, double hi = kInf) const {
    if (!j.is_array() || j.size() != count || !std::all_of(j.begin(), j.end(), [](const json& x) { return x.is_number(); })) {
      fail(path, "expected " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i) out.push_back(number(j[i], childPath(path, i), lo, hi));
    return out;
  }
  glm::dvec3 vec3(const json& j, const std::string& path, double lo = -kInf, double hi = kInf) const {
    auto v = numbers(j, path, 3, lo, hi);
    return {v[0], v[1], v[2]};
  }
  glm::dvec3 direction(const json& j, const std::string& path) const {
    glm::dvec3 v = vec3(j, path);
    if (v == glm::dvec3(0.0)) fail(path, "a zero-length direction (an axis needs a length)");
    return v;
  }
  // A colour (or a material's coefficient) as 3 numbers in [0, 1e6] or one number for all three.
  // The bound keeps them (and their products in the lighting) finite in single precision, which
  // materials are stored and shaded in.
  glm::dvec3 colour(const json& j, const std::string& path, double hi = kMaxColour) const {
    if (j.is_number()) return glm::dvec3(number(j, path, 0.0, hi));
    if (!j.is_array() || j.size() != 3) fail(path, "expected 3 numbers (or one for all three)");
    return vec3(j, path, 0.0, hi);
  }

  template <class T, class ValueFn>
  Track<T> track(const json& j, const std::string& path, ValueFn value) const;
  Track<double> scalarTrack(const json& j, const std::string& path) const {
    return track<double>(j, path, [this](const json& v, const std::string& p) { return number(v, p); });
  }
  Track<glm::dvec3> vectorTrack(const json& j, const std::string& path, bool uniformNumber) const {
    return track<glm::dvec3>(j, path, [this, uniformNumber](const json& v, const std::string& p) {
      if (uniformNumber && v.is_number()) return glm::dvec3(number(v, p));
      if (!v.is_array()) fail(p, uniformNumber ? "expected 3 numbers (or one for all three)" : "expected 3 numbers");
      return vec3(v, p);
    });
  }

  std::string file(const json& j, const std::string& path, SourceRef& at) const {
    std::string name = string(j, path);
    if (name.empty()) fail(path, "an empty file name");
    TextPosition p = doc_.valueAt(path);
    at = {doc_.file(), path, p.line, p.column};
    try {
      if (options_.checkFiles) resolveNamedInput(name, base_);
    } catch (const InputPathError& e) {
      fail(path, e.what());
    }
    return name;
  }

  Material material(const json& j, const std::string& path) const;
  GeometryDesc geometry(const json& j, const std::string& path) const;
  TextureDesc texture(const json& j, const std::string& path) const;
  TransformDesc transform(const json& j, const std::string& path) const;
  ObjectDesc objectNode(const json& j, const std::string& path, const SceneDescription& scene);
  LightDesc light(const json& j, const std::string& path) const;
  CameraDesc camera(const json& j, const std::string& path) const;

  const LocatedJson& doc_;
  ReadOptions options_;
  std::filesystem::path base_;
  std::vector<std::string> names_;                          // object names, in file order
  std::unordered_map<std::string, std::string> namePaths_;  // the path of each named object
};

template <class T, class ValueFn>
Track<T> Reader::track(const json& j, const std::string& path, ValueFn value) const {
  Track<T> t;
  if (!j.is_object()) {
    t.value = value(j, path);
    return t;
  }
  object(j, path, {"value", "rate", "amplitude", "period", "phase", "keys", "loop"});
  if (const json* v = find(j, "value")) t.value = value(*v, childPath(path, "value"));
  if (const json* v = find(j, "rate")) t.rate = value(*v, childPath(path, "rate"));
  if (const json* v = find(j, "amplitude")) t.amplitude = value(*v, childPath(path, "amplitude"));
  if (const json* v = find(j, "period")) t.period = number(*v, childPath(path, "period"), 0.0, kInf, true);
  if (const json* v = find(j, "phase")) t.phase = number(*v, childPath(path, "phase"));
  if (find(j, "amplitude") && !find(j, "period")) fail(childPath(path, "amplitude"), "a swing needs a period (seconds)");
  if (const json* keys = find(j, "keys")) {
    const std::string kp = childPath(path, "keys");
    for (const char* other : {"value", "rate", "amplitude", "period", "phase"}) {
      if (find(j, other)) failKey(childPath(path, other), std::string("'") + other + "' cannot be combined with 'keys'");
    }
    if (!keys->is_array() || keys->empty()) fail(kp, "expected a list of [time, value] pairs");
    for (size_t i = 0; i < keys->size(); ++i) {
      const json& k = (*keys)[i];
      const std::string p = childPath(kp, i);
      if (!k.is_array() || k.size() != 2) fail(p, "expected a [time, value] pair");
      Keyframe<T> key{number(k[0], childPath(p, 0)), value(k[1], childPath(p, 1))};
      if (!t.keys.empty() && !(key.time > t.keys.back().time)) {
        fail(childPath(p, 0), "keyframes out of time order: " + show(key.time) + " s after " + show(t.keys.back().time) + " s");
      }
      t.keys.push_back(key);
    }
    if (const json* loop = find(j, "loop")) t.loop = boolean(*loop, childPath(path, "loop"));
  } else if (find(j, "loop")) {
    failKey(childPath(path, "loop"), "'loop' goes with 'keys'");
  }
  return t;
}

Material Reader::material(const json& j, const std::string& path) const {
  object(j, path, {"ka", "kd", "ks", "shininess", "alpha", "specularTint", "emission", "alphaCutoff", "blended", "unlit"});
  Material m;
  if (const json* v = find(j, "ka")) m.ka = glm::vec3(colour(*v, childPath(path, "ka")));
  if (const json* v = find(j, "kd")) m.kd = glm::vec3(colour(*v, childPath(path, "kd")));
  if (const json* v = find(j, "ks")) m.ks = glm::vec3(colour(*v, childPath(path, "ks")));
  if (const json* v = find(j, "shininess")) m.shininess = float(number(*v, childPath(path, "shininess"), 0.0, 1e4));
  if (const json* v = find(j, "alpha")) m.alpha = float(number(*v, childPath(path, "alpha"), 0.0, 1.0));
  if (const json* v = find(j, "specularTint")) m.specularTint = float(number(*v, childPath(path, "specularTint"), 0.0, 1.0));
  if (const json* v = find(j, "emission")) m.emission = glm::vec3(colour(*v, childPath(path, "emission")));
  if (const json* v = find(j, "alphaCutoff")) m.alphaCutoff = float(number(*v, childPath(path, "alphaCutoff"), 0.0, 1.0));
  if (const json* v = find(j, "blended")) m.blended = boolean(*v, childPath(path, "blended"));
  if (const json* v = find(j, "unlit")) m.unlit = boolean(*v, childPath(path, "unlit"));
  return m;
}

GeometryDesc Reader::geometry(const json& j, const std::string& path) const {
  if (!j.is_object()) fail(path, "expected an object, got " + typeName(j));
  GeometryDesc g;
  if (!find(j, "surface")) {
    // A typo of 'surface' itself gets its did-you-mean before the key is missed.
    object(j, path, {"surface", "closed", "n", "m", "error", "rim", "majorRadius", "minorRadius", "width", "height",
                     "amplitude", "waveNumber", "phase", "path"});
  }
  g.surface = choice<SurfaceKind>(require(j, path, "surface"), childPath(path, "surface"),
                                  {{"sphere", SurfaceKind::Sphere}, {"plane", SurfaceKind::Plane}, {"disc", SurfaceKind::Disc},
                                   {"cylinder", SurfaceKind::Cylinder}, {"closedCylinder", SurfaceKind::ClosedCylinder},
                                   {"paraboloid", SurfaceKind::Paraboloid}, {"torus", SurfaceKind::Torus},
                                   {"flag", SurfaceKind::Flag}, {"mesh", SurfaceKind::Mesh}});
  std::vector<std::string> known{"surface", "closed"};
  if (g.surface != SurfaceKind::Mesh) known.insert(known.end(), {"n", "m", "error"});
  switch (g.surface) {
    case SurfaceKind::Paraboloid: known.push_back("rim"); break;
    case SurfaceKind::Torus: known.insert(known.end(), {"majorRadius", "minorRadius"}); break;
    case SurfaceKind::Flag: known.insert(known.end(), {"width", "height", "amplitude", "waveNumber", "phase"}); break;
    case SurfaceKind::Mesh: known.push_back("path"); break;
    default: break;
  }
  object(j, path, known);
  auto p = [&](const char* key) { return childPath(path, key); };
  if (const json* v = find(j, "n")) g.n = integer(*v, p("n"), 1, kMaxTessellation);
  if (const json* v = find(j, "m")) g.m = integer(*v, p("m"), 1, kMaxTessellation);
  if (const json* v = find(j, "error")) {
    if (g.n || g.m) failKey(p("error"), "'error' chooses n and m itself: give either 'error' or 'n'/'m'");
    g.error = number(*v, p("error"), 0.0, 100.0, true);
  }
  if (const json* v = find(j, "closed")) g.closed = boolean(*v, p("closed"));
  if (const json* v = find(j, "rim")) g.rim = number(*v, p("rim"), 0.0, 1e6, true);
  if (const json* v = find(j, "majorRadius")) g.majorRadius = number(*v, p("majorRadius"), 0.0, 1e6, true);
  if (const json* v = find(j, "minorRadius")) g.minorRadius = number(*v, p("minorRadius"), 0.0, 1e6, true);
  if (const json* v = find(j, "width")) g.width = number(*v, p("width"), 0.0, 1e6, true);
  if (const json* v = find(j, "height")) g.height = number(*v, p("height"), 0.0, 1e6, true);
  if (const json* v = find(j, "amplitude")) g.amplitude = number(*v, p("amplitude"), -1e6, 1e6);
  if (const json* v = find(j, "waveNumber")) g.waveNumber = number(*v, p("waveNumber"), -1e6, 1e6);
  if (const json* v = find(j, "phase")) g.phase = scalarTrack(*v, p("phase"));
  if (g.surface == SurfaceKind::Mesh) g.mesh = file(require(j, path, "path"), p("path"), g.meshAt);
  return g;
}

TextureDesc Reader::texture(const json& j, const std::string& path) const {
  object(j, path, {"checkerboard", "colors", "image", "filter"});
  TextureDesc t;
  auto p = [&](const char* key) { return childPath(path, key); };
  const json* board = find(j, "checkerboard");
  const json* image = find(j, "image");
  if (!board && !image) fail(path, "a texture is a 'checkerboard' or an 'image'");
  if (board && image) failKey(p("image"), "a texture is a 'checkerboard' or an 'image', not both");
  if (board) {
    t.kind = TextureKind::Checkerboard;
    if (board->is_number()) {
      t.cells = glm::ivec2(integer(*board, p("checkerboard"), 1, kMaxTessellation));
    } else {
      if (!board->is_array() || board->size() != 2) fail(p("checkerboard"), "expected a cell count or 2 cell counts");
      t.cells = {integer((*board)[0], childPath(p("checkerboard"), 0), 1, kMaxTessellation),
                 integer((*board)[1], childPath(p("checkerboard"), 1), 1, kMaxTessellation)};
    }
    if (const json* colors = find(j, "colors")) {
      if (!colors->is_array() || colors->size() != 2) fail(p("colors"), "expected two colours");
      t.first = vec3((*colors)[0], childPath(p("colors"), 0), 0.0, 1.0);
      t.second = vec3((*colors)[1], childPath(p("colors"), 1), 0.0, 1.0);
    }
  } else {
    if (find(j, "colors")) failKey(p("colors"), "'colors' belong to a checkerboard");
    t.kind = TextureKind::Image;
    t.image = file(*image, p("image"), t.imageAt);
  }
  if (const json* v = find(j, "filter")) {
    t.filter = choice<FilterKind>(*v, p("filter"),
                                  {{"nearest", FilterKind::Nearest}, {"linear", FilterKind::Linear}, {"trilinear", FilterKind::Trilinear}});
  }
  return t;
}

TransformDesc Reader::transform(const json& j, const std::string& path) const {
  object(j, path, {"scale", "axis", "angle", "translation", "pivot"});
  TransformDesc t;
  auto p = [&](const char* key) { return childPath(path, key); };
  if (const json* v = find(j, "scale")) {
    t.scale = vectorTrack(*v, p("scale"), true);
    auto zero = [](const glm::dvec3& s) { return s.x == 0 || s.y == 0 || s.z == 0; };
    if (t.scale.keys.empty() && !t.scale.animated() && zero(t.scale.value)) fail(p("scale"), "a zero scale (the object would have no inverse)");
  }
  if (const json* v = find(j, "axis")) t.axis = direction(*v, p("axis"));
  if (const json* v = find(j, "angle")) t.angle = scalarTrack(*v, p("angle"));
  if (const json* v = find(j, "translation")) t.translation = vectorTrack(*v, p("translation"), false);
  if (const json* v = find(j, "pivot")) t.pivot = vec3(*v, p("pivot"));
  return t;
}

ObjectDesc Reader::objectNode(const json& j, const std::string& path, const SceneDescription& scene) {
  object(j, path, {"name", "geometry", "material", "texture", "shading", "visible", "castsShadow", "receivesPlanarShadow",
                   "transform", "children", "gltf"});
  ObjectDesc o;
  TextPosition at = doc_.valueAt(path);
  o.at = {doc_.file(), path, at.line, at.column};
  auto p = [&](const char* key) { return childPath(path, key); };
  if (const json* v = find(j, "name")) {
    o.name = string(*v, p("name"));
    if (!o.name.empty() && !namePaths_.emplace(o.name, path).second) {
      fail(p("name"), "duplicate object name '" + o.name + "' (first at " + namePaths_.at(o.name) + ")");
    }
    names_.push_back(o.name);
  }
  if (const json* v = find(j, "geometry")) o.geometry = geometry(*v, p("geometry"));
  if (const json* v = find(j, "material")) {
    o.materialGiven = true;
    if (v->is_string()) {
      std::string name = string(*v, p("material"));
      if (!scene.materials.count(name)) {
        std::vector<std::string> names;
        for (const auto& [n, m] : scene.materials) names.push_back(n);
        std::string suggestion = closestMatch(name, names);
        fail(p("material"), "no material named '" + name + "' in 'materials'" +
                                (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
      }
      o.material = name;
    } else {
      o.material = material(*v, p("material"));
    }
  }
  if (const json* v = find(j, "texture")) o.texture = texture(*v, p("texture"));
  if (const json* v = find(j, "shading")) {
    o.shading = choice<ShadingMode>(*v, p("shading"), {{"gouraud", ShadingMode::Gouraud}, {"phong", ShadingMode::Phong}, {"npr", ShadingMode::Npr}, {"pbr", ShadingMode::Pbr}});
  }
  if (const json* v = find(j, "visible")) o.visible = boolean(*v, p("visible"));
  if (const json* v = find(j, "castsShadow")) o.castsShadow = boolean(*v, p("castsShadow"));
  if (const json* v = find(j, "receivesPlanarShadow")) o.receivesPlanarShadow = boolean(*v, p("receivesPlanarShadow"));
  if (const json* v = find(j, "transform")) o.transform = transform(*v, p("transform"));
  if (const json* v = find(j, "children")) {
    if (!v->is_array()) fail(p("children"), "expected a list of objects, got " + typeName(*v));
    for (size_t i = 0; i < v->size(); ++i) o.children.push_back(objectNode((*v)[i], childPath(p("children"), i), scene));
  }
  if (const json* v = find(j, "gltf")) {
    o.gltf = file(*v, p("gltf"), o.gltfAt);
    if (!isGltfPath(o.gltf)) fail(p("gltf"), "expected a .gltf or .glb file, got '" + o.gltf + "'");
  }
  return o;
}

LightDesc Reader::light(const json& j, const std::string& path) const {
  object(j, path, {"name", "ambient", "emission", "position", "mount", "housing", "cone", "shadow"});
  LightDesc l;
  TextPosition at = doc_.valueAt(path);
  l.at = {doc_.file(), path, at.line, at.column};
  auto p = [&](const char* key) { return childPath(path, key); };
  if (const json* v = find(j, "name")) l.name = string(*v, p("name"));
  if (const json* v = find(j, "ambient")) l.ambient = colour(*v, p("ambient"));
  if (const json* v = find(j, "emission")) l.emission = colour(*v, p("emission"));
  auto pos = numbers(require(j, path, "position"), p("position"), 4);
  l.position = {pos[0], pos[1], pos[2], pos[3]};
  if (pos[3] != 0.0 && pos[3] != 1.0) fail(p("position"), "w must be 1 (a point light) or 0 (a directional light), got " + show(pos[3]));
  if (pos[3] == 0.0 && glm::dvec3(l.position) == glm::dvec3(0.0)) fail(p("position"), "a directional light (w = 0) needs a direction");
  if (const json* v = find(j, "mount")) l.mount = string(*v, p("mount"));
  if (const json* v = find(j, "housing")) l.housing = string(*v, p("housing"));
  if (const json* v = find(j, "cone")) {
    const std::string cp = p("cone");
    object(*v, cp, {"axis", "angle", "rim", "test"});
    ConeDesc c;
    c.axis = direction(require(*v, cp, "axis"), childPath(cp, "axis"));
    const json* angle = find(*v, "angle");
    const json* rim = find(*v, "rim");
    if (!angle && !rim) fail(cp, "a cone needs an 'angle' (degrees) or a 'rim' point");
    if (angle && rim) failKey(childPath(cp, "rim"), "give a cone's 'angle' or its 'rim', not both");
    if (angle) c.angle = number(*angle, childPath(cp, "angle"), 0.0, 180.0, true, true);
    if (rim) c.rim = vec3(*rim, childPath(cp, "rim"));
    if (const json* t = find(*v, "test")) c.test = boolean(*t, childPath(cp, "test"));
    if (pos[3] == 0.0) fail(cp, "a directional light has no cone");
    l.cone = c;
  }
  if (const json* v = find(j, "shadow")) {
    l.shadow = choice<ShadowTechnique>(*v, p("shadow"),
                                       {{"none", ShadowTechnique::None}, {"map", ShadowTechnique::Map}, {"planar", ShadowTechnique::Planar}});
    if (l.shadow == ShadowTechnique::Map && pos[3] == 0.0) {
      fail(p("shadow"), "shadow maps are made from a point (w = 1); a directional light can cast planar shadows");
    }
  }
  return l;
}

CameraDesc Reader::camera(const json& j, const std::string& path) const {
  object(j, path, {"eye", "lookat", "up", "fov", "near", "far", "orbit"});
  CameraDesc c;
  auto p = [&](const char* key) { return childPath(path, key); };
  if (const json* v = find(j, "eye")) c.eye = vec3(*v, p("eye"));
  if (const json* v = find(j, "lookat")) c.lookat = vec3(*v, p("lookat"));
  if (const json* v = find(j, "up")) c.up = direction(*v, p("up"));
  if (const json* v = find(j, "fov")) c.fov = number(*v, p("fov"), 0.0, 180.0, true, true);
  if (const json* v = find(j, "near")) c.nearPlane = number(*v, p("near"), 0.0, 1e30, true);
  if (const json* v = find(j, "far")) {
    if (v->is_string()) {
      if (string(*v, p("far")) != "infinite") fail(p("far"), "expected a number or \"infinite\"");
      c.farPlane = kInf;
    } else {
      c.farPlane = number(*v, p("far"), 0.0, 1e30, true);
    }
  }
  if (!(c.farPlane > c.nearPlane)) fail(find(j, "far") ? p("far") : p("near"), "the far plane must lie beyond the near plane");
  if (const json* v = find(j, "orbit")) {
    const std::string op = p("orbit");
    object(*v, op, {"centre", "radius", "height", "speed", "phase"});
    OrbitDesc o;
    if (const json* x = find(*v, "centre")) o.centre = vec3(*x, childPath(op, "centre"));
    if (const json* x = find(*v, "radius")) o.radius = number(*x, childPath(op, "radius"), 0.0, 1e30, true);
    if (const json* x = find(*v, "height")) o.height = number(*x, childPath(op, "height"));
    if (const json* x = find(*v, "speed")) o.speed = number(*x, childPath(op, "speed"));
    if (const json* x = find(*v, "phase")) o.phase = number(*x, childPath(op, "phase"));
    c.orbit = o;
  } else if (c.eye == c.lookat) {
    fail(find(j, "eye") ? p("eye") : path, "the eye and the look-at point are the same point");
  }
  return c;
}

SceneDescription Reader::scene() {
  const json& root = doc_.root();
  object(root, "", {"$schema", "tessellation", "budget", "shading", "clearColor", "camera", "planarShadows", "materials", "lights",
                  "objects"});
  SceneDescription s;
  if (const json* v = find(root, "$schema")) string(*v, "$schema");
  if (const json* v = find(root, "tessellation")) {
    if (v->is_object()) {
      object(*v, "tessellation", {"error"});
      s.targetError = number(require(*v, "tessellation", "error"), "tessellation.error", 0.0, 100.0, true);
    } else {
      s.tessellation = integer(*v, "tessellation", 1, kMaxTessellation);
    }
  }
  if (const json* v = find(root, "budget")) {
    object(*v, "budget", {"maxFlip"});
    s.maxFlip = number(require(*v, "budget", "maxFlip"), "budget.maxFlip", 0.0, 1.0, true, true);
  }
  if (const json* v = find(root, "shading")) {
    s.shading = choice<ShadingMode>(*v, "shading", {{"gouraud", ShadingMode::Gouraud}, {"phong", ShadingMode::Phong}, {"npr", ShadingMode::Npr}, {"pbr", ShadingMode::Pbr}});
  }
  if (const json* v = find(root, "clearColor")) {
    if (v->is_array() && v->size() == 3) {
      s.clearColor = glm::dvec4(vec3(*v, "clearColor", 0.0, 1.0), 1.0);
    } else {
      if (!v->is_array() || v->size() != 4) fail("clearColor", "expected 3 or 4 numbers in [0, 1]");
      auto c = numbers(*v, "clearColor", 4, 0.0, 1.0);
      s.clearColor = {c[0], c[1], c[2], c[3]};
    }
  }
  if (const json* v = find(root, "camera")) s.camera = camera(*v, "camera");
  if (const json* v = find(root, "planarShadows")) {
    object(*v, "planarShadows", {"plane", "opacity"});
    if (const json* plane = find(*v, "plane")) {
      auto n = numbers(*plane, "planarShadows.plane", 4);
      s.shadowPlane = {n[0], n[1], n[2], n[3]};
      if (glm::dvec3(s.shadowPlane) == glm::dvec3(0.0)) fail("planarShadows.plane", "the plane's normal (its first 3 numbers) has zero length");
    }
    if (const json* o = find(*v, "opacity")) s.planarShadowOpacity = number(*o, "planarShadows.opacity", 0.0, 1.0);
  }
  if (const json* v = find(root, "materials")) {
    if (!v->is_object()) fail("materials", "expected an object of named materials, got " + typeName(*v));
    for (const auto& [name, m] : v->items()) s.materials[name] = material(m, childPath("materials", name));
  }
  const json& objects = require(root, "", "objects");
  if (!objects.is_array()) fail("objects", "expected a list of objects, got " + typeName(objects));
  for (size_t i = 0; i < objects.size(); ++i) s.objects.push_back(objectNode(objects[i], childPath("objects", i), s));
  if (const json* v = find(root, "lights")) {
    if (!v->is_array()) fail("lights", "expected a list of lights, got " + typeName(*v));
    if (v->size() > kMaxLights) fail(childPath("lights", kMaxLights), "more than " + std::to_string(kMaxLights) + " lights (the shaders take at most " + std::to_string(kMaxLights) + ")");
    for (size_t i = 0; i < v->size(); ++i) {
      const std::string path = childPath("lights", i);
      LightDesc l = light((*v)[i], path);
      for (auto [field, key] : {std::pair{&l.mount, "mount"}, std::pair{&l.housing, "housing"}}) {
        if (field->empty() || namePaths_.count(*field)) continue;
        std::string suggestion = closestMatch(*field, names_);
        fail(childPath(path, key), "no object named '" + *field + "'" + (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
      }
      if (l.cone && l.cone->rim && l.mount.empty() && *l.cone->rim == glm::dvec3(l.position)) {
        fail(childPath(path, "cone.rim"), "the rim point is the light's own position");
      }
      s.lights.push_back(l);
    }
  }
  return s;
}

}  // namespace

SceneDescription readSceneText(const std::string& text, const std::string& file, const ReadOptions& options) {
  LocatedJson doc = LocatedJson::parse(text, file);
  return Reader(doc, options).scene();
}

SceneDescription readSceneFile(const std::string& path, const ReadOptions& options) {
  if (isGltfPath(path) || isObjPath(path)) {  // a whole model as the scene: read when it is built
    std::error_code ec;
    if (options.checkFiles && !std::filesystem::is_regular_file(path, ec)) {
      const std::string kind = nonRegularKind(path);
      throw SceneFileError(path, 0, 0, "", kind.empty() ? "no such file" : "is " + kind + ", not a file");
    }
    SceneDescription model;
    (isObjPath(path) ? model.obj : model.gltf) = std::filesystem::path(path).filename().string();
    // A glTF is drawn with the BRDF its materials were authored for; an OBJ's MTL is a Phong model.
    if (!model.gltf.empty()) model.shading = ShadingMode::Pbr;
    return model;
  }
  std::string text;
  try {
    text = readInput(path, kMaxSceneFileBytes, "the scene file");
  } catch (const std::runtime_error& e) {
    // "cannot read the scene file PATH: why" as one SceneFileError naming the file.
    std::string why = e.what();
    throw SceneFileError(path, 0, 0, "", "cannot read the scene file (" + why.substr(why.rfind(": ") + 2) + ")");
  }
  try {
    return readSceneText(text, path, options);
  } catch (const std::bad_alloc&) {  // named, as every other allocation that fails
    throw SceneFileError(path, 0, 0, "", "out of memory parsing its " + std::to_string((text.size() >> 20) + 1) + " MiB of JSON");
  }
}

}  // namespace motorka::scenefile
