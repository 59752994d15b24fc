#include "scene_file/gltf_loader.hpp"

#include "scene_file/default_view.hpp"

#include "geometry/polygon_mesh.hpp"
#include "image/input_file.hpp"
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
#include <numbers>

namespace motorka::scenefile {
namespace {

constexpr size_t kMaxDepth = 256;  // nested nodes; deeper is refused (the tree is walked recursively)

std::string firstLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  if (auto eol = text.find_first_of("\r\n"); eol != std::string::npos) text = text.substr(0, eol) + " (...)";
  return text;
}

// Images come to us as bytes; the engine's decoder (PNG, JPEG) turns them into RGBA.
bool decodeGltfImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                     const unsigned char* bytes, int size, void*) {
  try {
    Image8 decoded = decodeImage(std::string(reinterpret_cast<const char*>(bytes), size_t(std::max(size, 0))),
                                 "image " + std::to_string(index));
    image->width = int(decoded.width);
    image->height = int(decoded.height);
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(decoded.rgba);
    return true;
  } catch (const std::exception& e) {
    *err += e.what();
    return false;
  }
}

struct FileAccess {
  bool external = true;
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
    std::string bytes = readInput(path, kMaxImageFileBytes, "glTF buffer");
    out->assign(bytes.begin(), bytes.end());
    return true;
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
  Converter(const tinygltf::Model& model, std::string name) : m_(model), name_(std::move(name)) {}
  GltfContent convert();

 private:
  [[noreturn]] void fail(const std::string& message) const { throw GltfError(name_ + ": " + message); }

  struct View {  // an accessor's bytes, checked to lie within its buffer
    const unsigned char* data;
    size_t count, stride, elementSize;
    int componentType, components;
    bool normalized;
  };
  View view(int accessor, const std::string& what) const;
  template <int C>
  std::vector<glm::vec<C, float>> floats(int accessor, const std::string& what) const;
  std::vector<uint32_t> indices(const tinygltf::Primitive& p, size_t vertices, const std::string& what) const;

  std::unique_ptr<Object> node(int index, size_t depth, const glm::dmat4& parent);
  void primitives(int mesh, Object& object);
  std::shared_ptr<const Geometry> geometry(int mesh, size_t primitive, bool closed);
  Material material(int index, std::shared_ptr<const Texture>& texture, bool& closed, int& texcoord);
  std::shared_ptr<const Texture> texture(int index);
  void light(const tinygltf::Node& n, int index, const Object& object);
  void camera(const tinygltf::Node& n, const glm::dmat4& world);
  static Transform transform(const tinygltf::Node& n);

  const tinygltf::Model& m_;
  std::string name_;
  GltfContent out_;
  std::vector<bool> visited_;
  std::map<std::pair<int, size_t>, std::shared_ptr<const Geometry>> geometries_;
  std::map<int, std::shared_ptr<const Texture>> textures_;
};

size_t componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

Converter::View Converter::view(int index, const std::string& what) const {
  if (index < 0 || size_t(index) >= m_.accessors.size()) fail(what + ": accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = m_.accessors[size_t(index)];
  const std::string where = what + " (accessor " + std::to_string(index) + ")";
  if (a.sparse.isSparse) fail(where + ": sparse accessors are not supported");
  if (a.bufferView < 0 || size_t(a.bufferView) >= m_.bufferViews.size()) fail(where + ": no buffer view");
  const tinygltf::BufferView& bv = m_.bufferViews[size_t(a.bufferView)];
  if (bv.buffer < 0 || size_t(bv.buffer) >= m_.buffers.size()) fail(where + ": its buffer view names no buffer");
  const std::vector<unsigned char>& buffer = m_.buffers[size_t(bv.buffer)].data;
  const size_t component = componentSize(a.componentType);
  const int components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  if (component == 0 || components <= 0) fail(where + ": unknown component type or element type");
  const size_t element = component * size_t(components);
  const size_t stride = bv.byteStride == 0 ? element : bv.byteStride;
  if (stride < element) fail(where + ": byteStride " + std::to_string(stride) + " is smaller than an element");
  if (a.count == 0) fail(where + ": no elements");
  // All in 64 bits; each term is bounded by a size_t read from the file, so nothing wraps.
  const uint64_t viewEnd = uint64_t(bv.byteOffset) + uint64_t(bv.byteLength);
  const uint64_t first = uint64_t(bv.byteOffset) + uint64_t(a.byteOffset);
  if (bv.byteOffset > buffer.size() || bv.byteLength > buffer.size() || viewEnd > buffer.size()) {
    fail(where + ": its buffer view reaches past the buffer's " + std::to_string(buffer.size()) + " bytes");
  }
  if (a.count > (viewEnd - std::min(first, viewEnd)) / stride + 1 ||
      first + uint64_t(stride) * (a.count - 1) + element > viewEnd) {
    fail(where + ": " + std::to_string(a.count) + " elements reach past its buffer view");
  }
  return {buffer.data() + first, a.count, stride, element, a.componentType, components, a.normalized};
}

template <int C>
std::vector<glm::vec<C, float>> Converter::floats(int index, const std::string& what) const {
  View v = view(index, what);
  if (v.components != C) fail(what + ": expected " + std::to_string(C) + " components, the accessor has " + std::to_string(v.components));
  std::vector<glm::vec<C, float>> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const unsigned char* p = v.data + i * v.stride;
    for (int c = 0; c < C; ++c) {
      float value = 0.0f;
      if (v.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        std::memcpy(&value, p + 4 * c, 4);
      } else if (v.normalized && v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        value = float(p[c]) / 255.0f;
      } else if (v.normalized && v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        uint16_t s;
        std::memcpy(&s, p + 2 * c, 2);
        value = float(s) / 65535.0f;
      } else {
        fail(what + ": components must be floats (or normalized unsigned bytes or shorts)");
      }
      if (!std::isfinite(value)) fail(what + ": element " + std::to_string(i) + " is not finite");
      out[i][c] = value;
    }
  }
  return out;
}

std::vector<uint32_t> Converter::indices(const tinygltf::Primitive& p, size_t vertices, const std::string& what) const {
  std::vector<uint32_t> list;
  if (p.indices < 0) {
    list.resize(vertices);
    for (size_t i = 0; i < vertices; ++i) list[i] = uint32_t(i);
  } else {
    View v = view(p.indices, what + " indices");
    if (v.components != 1) fail(what + " indices: must be scalars");
    list.resize(v.count);
    for (size_t i = 0; i < v.count; ++i) {
      const unsigned char* q = v.data + i * v.stride;
      uint32_t k = 0;
      switch (v.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: k = q[0]; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t s; std::memcpy(&s, q, 2); k = s; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&k, q, 4); break;
        default: fail(what + " indices: must be unsigned bytes, shorts or ints");
      }
      if (k >= vertices) fail(what + " indices: index " + std::to_string(k) + " is past the " + std::to_string(vertices) + " vertices");
      list[i] = k;
    }
  }
  // Strips and fans become lists (winding kept: every other strip triangle is turned back).
  std::vector<uint32_t> triangles;
  if (p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == -1) {
    if (list.size() % 3 != 0) fail(what + ": " + std::to_string(list.size()) + " indices are not whole triangles");
    return list;
  }
  for (size_t i = 2; i < list.size(); ++i) {
    if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      if (i % 2 == 0) triangles.insert(triangles.end(), {list[i - 2], list[i - 1], list[i]});
      else triangles.insert(triangles.end(), {list[i - 1], list[i - 2], list[i]});
    } else {
      triangles.insert(triangles.end(), {list[0], list[i - 1], list[i]});
    }
  }
  return triangles;
}

std::shared_ptr<const Geometry> Converter::geometry(int mesh, size_t index, bool closed) {
  auto key = std::make_pair(mesh, index);
  if (auto it = geometries_.find(key); it != geometries_.end()) return it->second;
  const tinygltf::Primitive& p = m_.meshes[size_t(mesh)].primitives[index];
  const std::string what = "mesh " + std::to_string(mesh) + " primitive " + std::to_string(index);
  auto attribute = [&](const char* name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  };
  if (attribute("POSITION") < 0) fail(what + ": no POSITION");
  const auto positions = floats<3>(attribute("POSITION"), what + " POSITION");
  for (size_t k = 0; k < positions.size(); ++k) {
    const glm::vec3 a = glm::abs(positions[k]);
    if (std::max({a.x, a.y, a.z}) > kMaxCoordinate) {
      fail(what + " POSITION: vertex " + std::to_string(k) + " is out of range (coordinates up to 1e18)");
    }
  }
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  if (attribute("NORMAL") >= 0) normals = floats<3>(attribute("NORMAL"), what + " NORMAL");
  if (attribute("TEXCOORD_0") >= 0) texcoords = floats<2>(attribute("TEXCOORD_0"), what + " TEXCOORD_0");
  if ((!normals.empty() && normals.size() != positions.size()) || (!texcoords.empty() && texcoords.size() != positions.size())) {
    fail(what + ": its attributes have different counts");
  }
  MeshData data;
  data.topology = Topology::Triangles;
  const std::vector<uint32_t> list = indices(p, positions.size(), what);
  if (list.empty()) fail(what + ": no triangles");
  auto vertex = [&](uint32_t k) {
    Vertex v{positions[k], normals.empty() ? glm::vec3(0) : normals[k], texcoords.empty() ? glm::vec2(0) : texcoords[k]};
    const float length = glm::length(v.normal);
    v.normal = length > 0 ? v.normal / length : glm::vec3(0, 0, 1);
    return v;
  };
  if (!normals.empty()) {
    for (size_t k = 0; k < positions.size(); ++k) data.vertices.push_back(vertex(uint32_t(k)));
    data.indices = list;
  } else {
    // No normals: flat shading, each triangle its own three vertices with the face's normal.
    for (size_t t = 0; t < list.size(); t += 3) {
      Vertex a = vertex(list[t]), b = vertex(list[t + 1]), c = vertex(list[t + 2]);
      glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
      const float length = glm::length(face);
      a.normal = b.normal = c.normal = length > 0 ? face / length : glm::vec3(0, 0, 1);
      for (const Vertex& v : {a, b, c}) {
        data.indices.push_back(uint32_t(data.vertices.size()));
        data.vertices.push_back(v);
      }
    }
  }
  auto made = PolygonMesh::fromTriangles(std::move(data), closed, name_ + " " + what);
  geometries_[key] = made;
  return made;
}

std::shared_ptr<const Texture> Converter::texture(int index) {
  if (auto it = textures_.find(index); it != textures_.end()) return it->second;
  if (index < 0 || size_t(index) >= m_.textures.size()) fail("texture " + std::to_string(index) + " does not exist");
  const tinygltf::Texture& t = m_.textures[size_t(index)];
  if (t.source < 0 || size_t(t.source) >= m_.images.size()) fail("texture " + std::to_string(index) + ": no image");
  const tinygltf::Image& image = m_.images[size_t(t.source)];
  if (image.component != 4 || image.bits != 8 || image.width <= 0 || image.height <= 0 ||
      image.image.size() != size_t(image.width) * size_t(image.height) * 4) {
    fail("image " + std::to_string(t.source) + " was not decoded");
  }
  auto made = std::make_shared<Texture>();
  made->name = name_ + " image " + std::to_string(t.source);
  made->image.width = uint32_t(image.width);
  made->image.height = uint32_t(image.height);
  made->image.rgba = image.image;
  made->filter = TextureFilter::Trilinear;
  made->mipmaps = true;
  if (t.sampler >= 0 && size_t(t.sampler) < m_.samplers.size()) {
    const tinygltf::Sampler& s = m_.samplers[size_t(t.sampler)];
    if (s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST && s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) {
      made->filter = TextureFilter::Nearest;
      made->mipmaps = false;
    } else if (s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR || s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) {
      made->filter = TextureFilter::Linear;
      made->mipmaps = false;
    }
  }
  textures_[index] = made;
  return made;
}

// glTF's metallic-roughness material on the course's diffuse-specular one, keeping what the author
// meant on metals too (the specification's default metallic factor is 1): with base colour C
// (factor x texture) and metallic m, kd = C (1 - m), the diffuse a metal does not have;
// ks = mix(0.04, C, m), 4% for a dielectric and the base colour for a metal, and the texture tints
// the highlight by m (Material::specularTint), so a textured metal shows its texture in its
// highlights; ka = C, so that a metal under point lights shows its colour in the ambient light
// instead of going black. Roughness r gives the Blinn-Phong exponent 2 / r^4 - 2 (the usual
// equivalence with alpha = r^2), kept within [1, 1000].
Material Converter::material(int index, std::shared_ptr<const Texture>& tex, bool& closed, int& texcoord) {
  Material out;
  closed = true;
  texcoord = 0;
  if (index < 0) {  // the specification's default material: white, metallic 1, roughness 1
    out.kd = out.ka = glm::vec3(0.8f);
    return out;
  }
  if (size_t(index) >= m_.materials.size()) fail("material " + std::to_string(index) + " does not exist");
  const tinygltf::Material& m = m_.materials[size_t(index)];
  const auto& pbr = m.pbrMetallicRoughness;
  glm::dvec4 base(1.0);
  for (size_t i = 0; i < 4 && i < pbr.baseColorFactor.size(); ++i) base[int(i)] = std::clamp(pbr.baseColorFactor[i], 0.0, 1.0);
  const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  const double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
  const glm::dvec3 colour(base);
  out.kd = glm::vec3(colour * (1.0 - metallic));
  out.ka = glm::vec3(colour);
  out.ks = glm::vec3(glm::mix(glm::dvec3(0.04), colour, metallic));
  out.specularTint = float(metallic);
  const double r4 = std::pow(std::max(roughness, 0.01), 4.0);
  out.shininess = float(std::clamp(2.0 / r4 - 2.0, 1.0, 1000.0));
  out.alpha = m.alphaMode == "BLEND" ? float(base.a) : 1.0f;
  closed = !m.doubleSided;
  if (pbr.baseColorTexture.index >= 0) {
    tex = texture(pbr.baseColorTexture.index);
    texcoord = pbr.baseColorTexture.texCoord;
  }
  return out;
}

void Converter::primitives(int mesh, Object& object) {
  if (mesh < 0 || size_t(mesh) >= m_.meshes.size()) fail("mesh " + std::to_string(mesh) + " does not exist");
  const auto& list = m_.meshes[size_t(mesh)].primitives;
  for (size_t i = 0; i < list.size(); ++i) {
    const tinygltf::Primitive& p = list[i];
    if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      out_.warnings.push_back(name_ + ": mesh " + std::to_string(mesh) + " primitive " + std::to_string(i) +
                              ": points and lines are not drawn");
      continue;
    }
    auto part = std::make_unique<Object>();
    part->name = object.name + "/" + std::to_string(i);
    bool closed = true;
    int texcoord = 0;
    part->material = material(p.material, part->texture, closed, texcoord);
    if (texcoord != 0) out_.warnings.push_back(name_ + ": a base colour texture uses TEXCOORD_" + std::to_string(texcoord) + "; TEXCOORD_0 is used");
    part->geometry = geometry(mesh, i, closed);
    part->castsShadow = part->material.alpha >= 1.0f;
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
    const double length = glm::length(q);
    q = length > 0 && std::isfinite(length) ? q / length : glm::dquat(1.0, 0.0, 0.0, 0.0);
  }
  Transform out;
  out.translation = t;
  out.scale = glm::vec3(s);
  if (q.w < 0) q = -q;
  const glm::dvec3 v(q.x, q.y, q.z);
  const double sinHalf = glm::length(v);
  if (sinHalf > 1e-12) {
    out.axis = glm::vec3(v / sinHalf);
    out.angle = float(2.0 * std::atan2(sinHalf, q.w));
  } else {
    out.axis = {0.0f, 0.0f, 1.0f};
    out.angle = 0.0f;
  }
  return out;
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
  out.Le = glm::vec3(colour * l.intensity);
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
  auto object = std::make_unique<Object>();
  object->name = n.name.empty() ? "node " + std::to_string(index) : n.name;
  object->transform = transform(n);
  const glm::dmat4 world = parent * object->transform.matrix();
  if (n.mesh >= 0) primitives(n.mesh, *object);
  light(n, index, *object);
  camera(n, world);
  for (int child : n.children) object->add(node(child, depth + 1, world));
  return object;
}

GltfContent Converter::convert() {
  visited_.assign(m_.nodes.size(), false);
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
  bool drawable = false;
  for (auto& root : out_.roots) root->forEach([&](Object& o) { drawable |= o.geometry != nullptr; });
  if (!drawable) fail("no triangles to draw");
  return std::move(out_);
}

}  // namespace

GltfContent parseGltf(const std::string& bytes, const std::string& name, const std::string& baseDir, const GltfReadOptions& options) {
  tinygltf::TinyGLTF loader;
  FileAccess access{options.externalFiles};
  loader.SetImageLoader(decodeGltfImage, nullptr);
  loader.SetFsCallbacks({fileExists, expandPath, readWholeFile, refuseWrite, &access});
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                 unsigned(bytes.size()), baseDir)
                   : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir);
  if (!ok) throw GltfError(name + ": " + firstLine(err.empty() ? "not a glTF file" : err));
  for (const std::string& required : model.extensionsRequired) {
    if (required != "KHR_lights_punctual") throw GltfError(name + ": requires the extension " + required + ", which motorka does not support");
  }
  return Converter(model, name).convert();
}

GltfContent loadGltf(const std::string& path, const GltfReadOptions& options) {
  std::string bytes;
  try {
    bytes = readInput(path, kMaxImageFileBytes, "glTF file");
  } catch (const std::exception& e) {
    throw GltfError(e.what());
  }
  return parseGltf(bytes, path, std::filesystem::path(path).parent_path().string(), options);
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
