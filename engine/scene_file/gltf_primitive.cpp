#include "scene_file/gltf_primitive.hpp"

#include "geometry/tangents.hpp"

#include "scene_file/gltf_draco.hpp"

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

namespace motorka::scenefile {

// A primitive's arrays, all of one count (but `list`, its indices as the file gives them).
struct GltfPrimitives::Arrays {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec4> colours;
  std::vector<glm::vec4> tangents;  // TANGENT, read where the material has a normal map
  std::vector<glm::uvec4> joints;  // JOINTS_0 and WEIGHTS_0 (weights made to sum to 1)
  std::vector<glm::vec4> weights;
  std::optional<std::vector<uint32_t>> list;  // none: the vertices in order
};

namespace {

// Where a primitive's attributes come from: its accessors, or its decoded Draco mesh.
struct AttributeSource {
  const tinygltf::Primitive& p;
  const GltfAccessors& accessors;
  const DracoMesh* draco;
  std::string what;

  int accessor(const std::string& name) const {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  }
  bool has(const std::string& name) const { return draco ? draco->attributes.count(name) > 0 : accessor(name) >= 0; }
  int components(const std::string& name) const {
    return draco ? draco->attributes.at(name).components : accessors.components(accessor(name), what + " " + name);
  }
  template <int C>
  std::vector<glm::vec<C, float>> vectors(const std::string& name) const {
    if (!draco) return accessors.template vectors<C>(accessor(name), what + " " + name);
    const DracoAttribute& a = draco->attributes.at(name);
    if (a.components != C) accessors.fail(what + " " + name + ": expected " + std::to_string(C) + " components, the Draco attribute has " + std::to_string(a.components));
    std::vector<glm::vec<C, float>> out(a.values.size() / C);
    for (size_t i = 0; i < out.size(); ++i)
      for (int c = 0; c < C; ++c) out[i][c] = a.values[i * C + size_t(c)];
    return out;
  }
  // COLOR_0 as RGBA (RGB gets alpha 1), clamped to [0, 1] as the specification's colours are.
  std::vector<glm::vec4> colours() const {
    std::vector<glm::vec4> out;
    const int n = components("COLOR_0");
    if (n == 3) {
      for (const glm::vec3& c : vectors<3>("COLOR_0")) out.emplace_back(c, 1.0f);
    } else if (n == 4) {
      out = vectors<4>("COLOR_0");
    } else {
      accessors.fail(what + " COLOR_0: must be VEC3 or VEC4");
    }
    for (glm::vec4& c : out) c = glm::clamp(c, 0.0f, 1.0f);
    return out;
  }
};

// JOINTS_0 as whole joint indices (below 65536) and WEIGHTS_0 scaled to sum to 1 (all zero: the
// first joint's alone), as the specification asks of them.
template <class Source, class Arrays>
void skinAttributes(const Source& source, Arrays& a) {
  for (const glm::vec4& j : source.template vectors<4>("JOINTS_0")) {
    for (int k = 0; k < 4; ++k) {
      if (!(j[k] >= 0.0f && j[k] < 65536.0f) || j[k] != std::floor(j[k])) source.accessors.fail(source.what + " JOINTS_0: not joint indices");
    }
    a.joints.emplace_back(j);
  }
  for (glm::vec4 w : source.template vectors<4>("WEIGHTS_0")) {
    w = glm::max(w, glm::vec4(0.0f));
    const float sum = w.x + w.y + w.z + w.w;
    a.weights.push_back(sum > 0.0f ? w / sum : glm::vec4(1, 0, 0, 0));
  }
}

DracoMesh decodeDraco(const tinygltf::Primitive& p, const tinygltf::Value& ext, const GltfAccessors& accessors, const std::string& what) {
  const tinygltf::Value& view = ext.Get("bufferView");
  const tinygltf::Value& attributes = ext.Get("attributes");
  if (!view.IsInt() || !attributes.IsObject()) accessors.fail(what + ": KHR_draco_mesh_compression needs bufferView and attributes");
  std::map<std::string, int> ids;
  for (const std::string& name : attributes.Keys()) {
    const tinygltf::Value& id = attributes.Get(name);
    if (!id.IsInt()) accessors.fail(what + ": KHR_draco_mesh_compression attribute " + name + " is not an integer");
    if (p.attributes.count(name) == 0) accessors.fail(what + ": its Draco attribute " + name + " is not among the primitive's attributes");
    ids[name] = id.Get<int>();
  }
  const auto [data, size] = accessors.bufferView(view.Get<int>(), what + " Draco data");
  try {
    return decodeDracoMesh(data, size, ids);
  } catch (const std::runtime_error& e) {
    accessors.fail(what + ": " + e.what());
  }
}

}  // namespace

GltfPrimitives::Arrays GltfPrimitives::arrays(const tinygltf::Primitive& p, const std::string& what, const GltfSurface& surface) const {
  std::optional<DracoMesh> draco;
  if (auto ext = p.extensions.find("KHR_draco_mesh_compression"); ext != p.extensions.end()) {
    draco = decodeDraco(p, ext->second, accessors_, what);
  }
  const AttributeSource source{p, accessors_, draco ? &*draco : nullptr, what};
  Arrays a;
  if (!source.has("POSITION")) fail(what + ": no POSITION");
  a.positions = source.vectors<3>("POSITION");
  for (size_t k = 0; k < a.positions.size(); ++k) {
    const glm::vec3 v = glm::abs(a.positions[k]);
    if (std::max({v.x, v.y, v.z}) > kMaxCoordinate) {
      fail(what + " POSITION: vertex " + std::to_string(k) + " is out of range (coordinates up to 1e18)");
    }
  }
  const std::string uvSet = "TEXCOORD_" + std::to_string(surface.texcoord);
  if (source.has("NORMAL")) a.normals = source.vectors<3>("NORMAL");
  if (source.has(uvSet)) {
    a.texcoords = source.vectors<2>(uvSet);
    for (glm::vec2& uv : a.texcoords) uv = glm::vec2(surface.uvTransform * glm::dvec3(uv, 1.0));
  } else if (surface.texture) {
    warnings_.push_back(name_ + ": " + what + ": its texture reads " + uvSet + ", which it does not have");
  }
  if (source.has("COLOR_0")) a.colours = source.colours();
  if (surface.material.normalMap && source.has("TANGENT") && source.has("NORMAL")) {
    if (source.components("TANGENT") != 4) fail(what + " TANGENT: must be VEC4");
    a.tangents = source.vectors<4>("TANGENT");
    for (glm::vec4& t : a.tangents) {  // xyz unit, w a sign (the file's w may be off by rounding)
      const float length = glm::length(glm::vec3(t));
      t = length > 0 && std::isfinite(length) ? glm::vec4(glm::vec3(t) / length, t.w < 0 ? -1.0f : 1.0f) : glm::vec4(1, 0, 0, 1);
    }
  }
  if (source.has("JOINTS_0") && source.has("WEIGHTS_0")) skinAttributes(source, a);
  const size_t n = a.positions.size();
  if ((!a.normals.empty() && a.normals.size() != n) || (!a.texcoords.empty() && a.texcoords.size() != n) ||
      (!a.colours.empty() && a.colours.size() != n) || (!a.tangents.empty() && a.tangents.size() != n) || (!a.joints.empty() && (a.joints.size() != n || a.weights.size() != n))) {
    fail(what + ": its attributes have different counts");
  }
  if (draco) {
    a.list = draco->indices;
  } else if (p.indices >= 0) {
    a.list = accessors_.unsignedScalars(p.indices, what + " indices");
  }
  if (a.list) {
    for (uint32_t k : *a.list) {
      if (k >= n) fail(what + " indices: index " + std::to_string(k) + " is past the " + std::to_string(n) + " vertices");
    }
  }
  return a;
}

// Strips and fans become lists (winding kept: every other strip triangle is turned back).
std::vector<uint32_t> GltfPrimitives::triangles(const tinygltf::Primitive& p, std::vector<uint32_t> list, const std::string& what) const {
  if (p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == -1) {
    if (list.size() % 3 != 0) fail(what + ": " + std::to_string(list.size()) + " indices are not whole triangles");
    return list;
  }
  std::vector<uint32_t> out;
  for (size_t i = 2; i < list.size(); ++i) {
    if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      if (i % 2 == 0) out.insert(out.end(), {list[i - 2], list[i - 1], list[i]});
      else out.insert(out.end(), {list[i - 1], list[i - 2], list[i]});
    } else {
      out.insert(out.end(), {list[0], list[i - 1], list[i]});
    }
  }
  return out;
}

// The primitive's morph targets: POSITION, NORMAL and TANGENT deltas, one per vertex each.
std::vector<MeshData::MorphTarget> GltfPrimitives::morphTargets(const tinygltf::Primitive& p, const std::string& what, size_t vertices) const {
  std::vector<MeshData::MorphTarget> out;
  for (size_t t = 0; t < p.targets.size(); ++t) {
    MeshData::MorphTarget target;
    for (const auto& [attribute, accessor] : p.targets[t]) {
      const std::string where = what + " target " + std::to_string(t) + " " + attribute;
      std::vector<glm::vec3>* into = attribute == "POSITION" ? &target.positions : attribute == "NORMAL" ? &target.normals
                                     : attribute == "TANGENT"  ? &target.tangents : nullptr;
      if (!into) continue;  // another attribute's deltas (texture coordinates, colours): not morphed
      // Its count first: a target of another size is refused before its elements are read.
      if (accessor >= 0 && size_t(accessor) < m_.accessors.size() && m_.accessors[size_t(accessor)].count != vertices) {
        fail(where + ": " + std::to_string(m_.accessors[size_t(accessor)].count) + " deltas for " + std::to_string(vertices) + " vertices");
      }
      *into = accessors_.vectors<3>(accessor, where);
      if (into->size() != vertices) fail(where + ": " + std::to_string(into->size()) + " deltas for " + std::to_string(vertices) + " vertices");
      for (const glm::vec3& d : *into) {
        if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) > kMaxCoordinate) {
          fail(where + ": a delta is not a finite number up to 1e18");
        }
      }
    }
    out.push_back(std::move(target));
  }
  return out;
}

// Points stay as they are; a loop and a strip become pairs (a loop closed back to its first vertex).
std::vector<uint32_t> GltfPrimitives::pointsOrLines(const tinygltf::Primitive& p, std::vector<uint32_t> list, const std::string& what) const {
  if (p.mode == TINYGLTF_MODE_POINTS) return list;
  if (p.mode == TINYGLTF_MODE_LINE) {
    if (list.size() % 2 != 0) fail(what + ": " + std::to_string(list.size()) + " indices are not whole lines");
    return list;
  }
  std::vector<uint32_t> out;
  for (size_t i = 1; i < list.size(); ++i) out.insert(out.end(), {list[i - 1], list[i]});
  if (p.mode == TINYGLTF_MODE_LINE_LOOP && list.size() > 2) out.insert(out.end(), {list.back(), list.front()});
  return out;
}

MeshData GltfPrimitives::read(int mesh, size_t index, const GltfSurface& surface) const {
  const tinygltf::Primitive& p = m_.meshes[size_t(mesh)].primitives[index];
  const std::string what = "mesh " + std::to_string(mesh) + " primitive " + std::to_string(index);
  Arrays a = arrays(p, what, surface);
  std::vector<uint32_t> sequence;
  if (!a.list) {
    sequence.resize(a.positions.size());
    for (size_t i = 0; i < sequence.size(); ++i) sequence[i] = uint32_t(i);
  }
  auto vertex = [&](uint32_t k) {
    Vertex v{a.positions[k], a.normals.empty() ? glm::vec3(0) : a.normals[k], a.texcoords.empty() ? glm::vec2(0) : a.texcoords[k]};
    const float length = glm::length(v.normal);
    v.normal = length > 0 ? v.normal / length : glm::vec3(0, 0, 1);
    return v;
  };
  MeshData data;
  const std::vector<MeshData::MorphTarget> targets = morphTargets(p, what, a.positions.size());
  if (p.mode >= TINYGLTF_MODE_POINTS && p.mode <= TINYGLTF_MODE_LINE_STRIP) {  // unlit: no normals made
    data.topology = p.mode == TINYGLTF_MODE_POINTS ? Topology::Points : Topology::Lines;
    for (size_t k = 0; k < a.positions.size(); ++k) data.vertices.push_back(vertex(uint32_t(k)));
    data.indices = pointsOrLines(p, a.list ? std::move(*a.list) : std::move(sequence), what);
    if (data.indices.empty()) fail(what + ": no " + (p.mode == TINYGLTF_MODE_POINTS ? "points" : "lines"));
    data.targets = targets;
    data.colours = std::move(a.colours);
    data.joints = std::move(a.joints);
    data.weights = std::move(a.weights);
    return data;
  }
  const std::vector<uint32_t> list = triangles(p, a.list ? std::move(*a.list) : std::move(sequence), what);
  if (list.empty()) fail(what + ": no triangles");
  data.topology = Topology::Triangles;
  if (!a.normals.empty()) {
    for (size_t k = 0; k < a.positions.size(); ++k) data.vertices.push_back(vertex(uint32_t(k)));
    data.indices = list;
    data.colours = std::move(a.colours);
    data.joints = std::move(a.joints);
    data.weights = std::move(a.weights);
    data.tangents = std::move(a.tangents);
    data.targets = targets;
    if (surface.material.normalMap && data.tangents.empty()) generateTangents(data);
    return data;
  }
  // No normals: flat shading, each triangle its own three vertices with the face's normal (its
  // targets move the corners; the face normal stays the base shape's).
  data.targets.resize(targets.size());
  for (size_t t = 0; t < list.size(); t += 3) {
    Vertex v[3] = {vertex(list[t]), vertex(list[t + 1]), vertex(list[t + 2])};
    const glm::vec3 face = glm::cross(v[1].position - v[0].position, v[2].position - v[0].position);
    const float length = glm::length(face);
    for (int k = 0; k < 3; ++k) {
      v[k].normal = length > 0 ? face / length : glm::vec3(0, 0, 1);
      data.indices.push_back(uint32_t(data.vertices.size()));
      data.vertices.push_back(v[k]);
      if (!a.colours.empty()) data.colours.push_back(a.colours[list[t + size_t(k)]]);
      for (size_t m = 0; m < targets.size(); ++m)
        if (!targets[m].positions.empty()) data.targets[m].positions.push_back(targets[m].positions[list[t + size_t(k)]]);
      if (!a.joints.empty()) {
        data.joints.push_back(a.joints[list[t + size_t(k)]]);
        data.weights.push_back(a.weights[list[t + size_t(k)]]);
      }
    }
  }
  if (surface.material.normalMap) generateTangents(data);  // flat: TANGENT goes with NORMAL
  return data;
}

}  // namespace motorka::scenefile
