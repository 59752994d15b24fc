#include "scene_file/scene_writer.hpp"

#include <cmath>

namespace motorka::scenefile {
namespace {

using json = nlohmann::ordered_json;

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }
json vec(const glm::dvec4& v) { return json::array({v.x, v.y, v.z, v.w}); }
json value(double x) { return x; }
json value(const glm::dvec3& v) { return vec(v); }

template <class T>
json track(const Track<T>& t) {
  if (!t.animated() && t.keys.empty() && t.period == 0 && t.phase == 0) return value(t.value);
  json j = json::object();
  if (!t.keys.empty()) {
    json keys = json::array();
    for (const auto& k : t.keys) keys.push_back(json::array({k.time, value(k.value)}));
    j["keys"] = keys;
    if (t.loop) j["loop"] = true;
    return j;
  }
  j["value"] = value(t.value);
  if (t.rate != T{}) j["rate"] = value(t.rate);
  if (t.period > 0) {
    j["amplitude"] = value(t.amplitude);
    j["period"] = t.period;
  }
  if (t.phase != 0) j["phase"] = t.phase;
  return j;
}

json material(const Material& m) {
  const Material d;
  json j = json::object();
  auto colour = [](const glm::vec3& c) { return vec(glm::dvec3(c)); };
  if (m.ka != d.ka) j["ka"] = colour(m.ka);
  if (m.kd != d.kd) j["kd"] = colour(m.kd);
  if (m.ks != d.ks) j["ks"] = colour(m.ks);
  if (m.shininess != d.shininess) j["shininess"] = m.shininess;
  if (m.alpha != d.alpha) j["alpha"] = m.alpha;
  if (m.specularTint != d.specularTint) j["specularTint"] = m.specularTint;
  if (m.emission != d.emission) j["emission"] = colour(m.emission);
  if (m.alphaCutoff != d.alphaCutoff) j["alphaCutoff"] = m.alphaCutoff;
  if (m.blended != d.blended) j["blended"] = m.blended;
  if (m.unlit != d.unlit) j["unlit"] = m.unlit;
  return j;
}

json geometry(const GeometryDesc& g) {
  const GeometryDesc d;
  json j = json::object();
  j["surface"] = surfaceName(g.surface);
  if (g.n) j["n"] = *g.n;
  if (g.m) j["m"] = *g.m;
  if (g.error) j["error"] = *g.error;
  if (g.closed) j["closed"] = *g.closed;
  switch (g.surface) {
    case SurfaceKind::Paraboloid: j["rim"] = g.rim; break;
    case SurfaceKind::Torus:
      j["majorRadius"] = g.majorRadius;
      j["minorRadius"] = g.minorRadius;
      break;
    case SurfaceKind::Flag:
      j["width"] = g.width;
      j["height"] = g.height;
      j["amplitude"] = g.amplitude;
      j["waveNumber"] = g.waveNumber;
      if (g.phase != d.phase) j["phase"] = track(g.phase);
      break;
    case SurfaceKind::Mesh: j["path"] = g.mesh; break;
    default: break;
  }
  return j;
}

json texture(const TextureDesc& t) {
  json j = json::object();
  if (t.kind == TextureKind::Checkerboard) {
    j["checkerboard"] = json::array({t.cells.x, t.cells.y});
    const TextureDesc d;
    if (t.first != d.first || t.second != d.second) j["colors"] = json::array({vec(t.first), vec(t.second)});
  } else {
    j["image"] = t.image;
  }
  if (t.filter) j["filter"] = filterName(*t.filter);
  return j;
}

json transform(const TransformDesc& t) {
  const TransformDesc d;
  json j = json::object();
  if (t.scale != d.scale) j["scale"] = track(t.scale);
  if (t.axis != d.axis) j["axis"] = vec(t.axis);
  if (t.angle != d.angle) j["angle"] = track(t.angle);
  if (t.translation != d.translation) j["translation"] = track(t.translation);
  if (t.pivot != d.pivot) j["pivot"] = vec(t.pivot);
  return j;
}

json object(const ObjectDesc& o) {
  const ObjectDesc d;
  json j = json::object();
  if (!o.name.empty()) j["name"] = o.name;
  if (o.geometry) j["geometry"] = geometry(*o.geometry);
  if (std::holds_alternative<std::string>(o.material)) j["material"] = std::get<std::string>(o.material);
  else if (o.material != d.material || o.materialGiven) j["material"] = material(std::get<Material>(o.material));
  if (o.texture) j["texture"] = texture(*o.texture);
  if (o.shading) j["shading"] = shadingName(*o.shading);
  if (!o.visible) j["visible"] = false;
  if (!o.castsShadow) j["castsShadow"] = false;
  if (o.receivesPlanarShadow) j["receivesPlanarShadow"] = true;
  if (o.transform != d.transform) j["transform"] = transform(o.transform);
  if (!o.children.empty()) {
    json children = json::array();
    for (const ObjectDesc& c : o.children) children.push_back(object(c));
    j["children"] = children;
  }
  if (!o.gltf.empty()) j["gltf"] = o.gltf;
  return j;
}

json light(const LightDesc& l) {
  const LightDesc d;
  json j = json::object();
  if (!l.name.empty()) j["name"] = l.name;
  if (l.ambient != d.ambient) j["ambient"] = vec(l.ambient);
  if (l.emission != d.emission) j["emission"] = vec(l.emission);
  if (!l.mount.empty()) j["mount"] = l.mount;
  j["position"] = vec(l.position);
  if (l.cone) {
    json c = json::object();
    c["axis"] = vec(l.cone->axis);
    if (l.cone->angle) c["angle"] = *l.cone->angle;
    if (l.cone->rim) c["rim"] = vec(*l.cone->rim);
    if (!l.cone->test) c["test"] = false;
    j["cone"] = c;
  }
  if (!l.housing.empty()) j["housing"] = l.housing;
  if (l.shadow != ShadowTechnique::None) j["shadow"] = shadowName(l.shadow);
  return j;
}

json camera(const CameraDesc& c) {
  json j = json::object();
  j["eye"] = vec(c.eye);
  j["lookat"] = vec(c.lookat);
  j["up"] = vec(c.up);
  j["fov"] = c.fov;
  j["near"] = c.nearPlane;
  if (std::isinf(c.farPlane)) j["far"] = "infinite";
  else j["far"] = c.farPlane;
  if (c.orbit) {
    j["orbit"] = {{"centre", vec(c.orbit->centre)}, {"radius", c.orbit->radius}, {"height", c.orbit->height},
                  {"speed", c.orbit->speed}, {"phase", c.orbit->phase}};
  }
  return j;
}

}  // namespace

json toJson(const SceneDescription& s) {
  if (!s.gltf.empty()) throw std::invalid_argument("a glTF scene (" + s.gltf + ") is not written as a scene file");
  const SceneDescription d;
  json j = json::object();
  if (s.targetError) j["tessellation"] = {{"error", *s.targetError}};
  else j["tessellation"] = s.tessellation;
  if (s.maxFlip) j["budget"] = {{"maxFlip", *s.maxFlip}};
  if (s.shading != d.shading) j["shading"] = shadingName(s.shading);
  j["clearColor"] = vec(s.clearColor);
  j["camera"] = camera(s.camera);
  if (s.shadowPlane != d.shadowPlane || s.planarShadowOpacity != d.planarShadowOpacity) {
    j["planarShadows"] = {{"plane", vec(s.shadowPlane)}, {"opacity", s.planarShadowOpacity}};
  }
  if (!s.materials.empty()) {
    json materials = json::object();
    for (const auto& [name, m] : s.materials) materials[name] = material(m);
    j["materials"] = materials;
  }
  if (!s.lights.empty()) {
    json lights = json::array();
    for (const LightDesc& l : s.lights) lights.push_back(light(l));
    j["lights"] = lights;
  }
  json objects = json::array();
  for (const ObjectDesc& o : s.objects) objects.push_back(object(o));
  j["objects"] = objects;
  return j;
}

std::string writeSceneText(const SceneDescription& scene) { return toJson(scene).dump(2) + "\n"; }

}  // namespace motorka::scenefile
