#include "scene_file/gltf_materials.hpp"

#include "scene_file/gltf_loader.hpp"

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>

namespace motorka::scenefile {
namespace {

TextureWrap wrapOf(int mode) {
  switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::MirroredRepeat;
    default: return TextureWrap::Repeat;
  }
}

double number(const tinygltf::Value& v, double fallback) {
  return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : fallback;
}

// KHR_texture_transform's offset, rotation and scale as one matrix on (u, v, 1): T * R * S, the
// rotation turning (u, v) to (c u + s v, -s u + c v), counter-clockwise in a texture whose v runs
// down (the specification's examples and the sample viewer agree on this sign).
glm::dmat3 uvTransform(const tinygltf::Value& ext) {
  glm::dvec2 offset(0.0), scale(1.0);
  const tinygltf::Value& o = ext.Get("offset");
  const tinygltf::Value& s = ext.Get("scale");
  if (o.IsArray() && o.ArrayLen() == 2) offset = {number(o.Get(0), 0.0), number(o.Get(1), 0.0)};
  if (s.IsArray() && s.ArrayLen() == 2) scale = {number(s.Get(0), 1.0), number(s.Get(1), 1.0)};
  const double r = number(ext.Get("rotation"), 0.0);
  const double c = std::cos(r), sn = std::sin(r);
  const glm::dmat3 T(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);  // columns
  const glm::dmat3 R(c, -sn, 0, sn, c, 0, 0, 0, 1);
  const glm::dmat3 S(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return T * R * S;
}

// The TEXCOORD_n set a texture reads and its KHR_texture_transform (whose texCoord wins).
std::pair<int, glm::dmat3> coordinates(const tinygltf::TextureInfo& info) {
  std::pair<int, glm::dmat3> out{info.texCoord, glm::dmat3(1.0)};
  if (auto t = info.extensions.find("KHR_texture_transform"); t != info.extensions.end()) {
    out.second = uvTransform(t->second);
    const tinygltf::Value& set = t->second.Get("texCoord");
    if (set.IsInt() || set.IsNumber()) out.first = int(number(set, 0.0));
  }
  return out;
}

// An occlusion or normal texture's reference as a plain one (its strength or scale read apart).
template <class Info>
tinygltf::TextureInfo plainInfo(const Info& given) {
  tinygltf::TextureInfo info;
  info.index = given.index;
  info.texCoord = given.texCoord;
  info.extensions = given.extensions;
  return info;
}

}  // namespace

void GltfMaterials::warnOnce(const std::string& line) {
  const std::string full = name_ + ": " + line;
  if (std::find(warnings_.begin(), warnings_.end(), full) == warnings_.end()) warnings_.push_back(full);
}

std::shared_ptr<const Texture> GltfMaterials::texture(int index) {
  if (auto it = textures_.find(index); it != textures_.end()) return it->second;
  auto fail = [&](const std::string& what) { throw GltfError(name_ + ": " + what); };
  if (index < 0 || size_t(index) >= m_.textures.size()) fail("texture " + std::to_string(index) + " does not exist");
  const tinygltf::Texture& t = m_.textures[size_t(index)];
  if (t.source < 0 || size_t(t.source) >= m_.images.size()) fail("texture " + std::to_string(index) + ": no image");
  const tinygltf::Image& image = m_.images[size_t(t.source)];
  if (image.image.empty()) {  // missing or undecodable: the material is drawn without it
    const auto failure = imageFailures_.find(t.source);
    warnOnce("image " + std::to_string(t.source) + " " +
             (failure != imageFailures_.end() ? "cannot be decoded (" + failure->second + ")" : "cannot be read") +
             ": drawn without it");
    textures_[index] = nullptr;
    return nullptr;
  }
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
    made->wrapU = wrapOf(s.wrapS);
    made->wrapV = wrapOf(s.wrapT);
  }
  textures_[index] = made;
  return made;
}

// glTF's metallic-roughness material on the course's diffuse-specular one, keeping what the author
// meant on metals too (the specification's default metallic factor is 1): with base colour C
// (factor x texture x vertex colour) and metallic m, kd = C (1 - m), the diffuse a metal does not
// have; ks = mix(0.04, C, m), 4% for a dielectric and the base colour for a metal, and the texture
// tints the highlight by m (Material::specularTint), so a textured metal shows its texture in its
// highlights; ka = C, so that a metal under point lights shows its colour in the ambient light
// instead of going black. Roughness r gives the Blinn-Phong exponent 2 / r^4 - 2 (the usual
// equivalence with alpha = r^2), kept within [1, 1000]. The emissive factor is added as it is.
GltfSurface GltfMaterials::surface(int index) {
  GltfSurface out;
  Material& mat = out.material;
  if (index < 0) {  // the specification's default material: white, metallic 1, roughness 1
    mat.kd = mat.ka = glm::vec3(0.8f);
    return out;
  }
  if (size_t(index) >= m_.materials.size()) throw GltfError(name_ + ": material " + std::to_string(index) + " does not exist");
  const tinygltf::Material& m = m_.materials[size_t(index)];
  const auto& pbr = m.pbrMetallicRoughness;
  glm::dvec4 base(1.0);
  for (size_t i = 0; i < 4 && i < pbr.baseColorFactor.size(); ++i) base[int(i)] = std::clamp(pbr.baseColorFactor[i], 0.0, 1.0);
  const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  const double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
  const glm::dvec3 colour(base);
  mat.kd = glm::vec3(colour * (1.0 - metallic));
  mat.ka = glm::vec3(colour);
  mat.ks = glm::vec3(glm::mix(glm::dvec3(0.04), colour, metallic));
  mat.specularTint = float(metallic);
  const double r4 = std::pow(std::max(roughness, 0.01), 4.0);
  mat.shininess = float(std::clamp(2.0 / r4 - 2.0, 1.0, 1000.0));
  for (size_t i = 0; i < 3 && i < m.emissiveFactor.size(); ++i) {
    mat.emission[int(i)] = float(std::isfinite(m.emissiveFactor[i]) ? std::max(m.emissiveFactor[i], 0.0) : 0.0);
  }
  mat.unlit = m.extensions.count("KHR_materials_unlit") > 0;
  if (m.alphaMode == "BLEND") {
    mat.alpha = float(base.a);
    mat.blended = true;
  } else if (m.alphaMode == "MASK") {
    // Drawn where alpha >= cutoff: a cutoff of 0 keeps every fragment, which is opaque.
    mat.alpha = float(base.a);
    mat.alphaCutoff = float(std::isfinite(m.alphaCutoff) ? std::clamp(m.alphaCutoff, 0.0, 1.0) : 0.5);
    if (mat.alphaCutoff == 0.0f) mat.alpha = 1.0f;
  }
  out.closed = !m.doubleSided;
  if (pbr.baseColorTexture.index >= 0) {
    out.texture = texture(pbr.baseColorTexture.index);
    std::tie(out.texcoord, out.uvTransform) = coordinates(pbr.baseColorTexture);
  }
  // One set of coordinates per object: every other map is read at the base colour texture's (or
  // the first map's).
  bool coordinatesTaken = out.texture != nullptr;
  auto mapAt = [&](const tinygltf::TextureInfo& info, const char* what) {
    std::shared_ptr<const Texture> map = texture(info.index);
    const auto [set, transform] = coordinates(info);
    if (!coordinatesTaken) {
      std::tie(out.texcoord, out.uvTransform) = std::tie(set, transform);
      coordinatesTaken = true;
    } else if (set != out.texcoord || transform != out.uvTransform) {
      warnOnce(std::string("an ") + what + " is read at its material's base colour texture coordinates, not its own");
    }
    return map;
  };
  if (m.emissiveTexture.index >= 0) mat.emissionMap = mapAt(m.emissiveTexture, "emissive texture");
  Material::MetalRough authored;
  authored.baseColor = glm::vec3(colour);
  authored.metallic = float(metallic);
  authored.roughness = float(roughness);
  if (pbr.metallicRoughnessTexture.index >= 0) authored.metallicRoughnessMap = mapAt(pbr.metallicRoughnessTexture, "metallic-roughness texture");
  if (m.occlusionTexture.index >= 0) {
    authored.occlusionMap = mapAt(plainInfo(m.occlusionTexture), "occlusion texture");
    authored.occlusionStrength = float(std::isfinite(m.occlusionTexture.strength) ? std::clamp(m.occlusionTexture.strength, 0.0, 1.0) : 1.0);
  }
  mat.metalRough = authored;
  if (m.normalTexture.index >= 0) {
    mat.normalMap = mapAt(plainInfo(m.normalTexture), "normal texture");
    mat.normalScale = float(std::isfinite(m.normalTexture.scale) ? std::clamp(m.normalTexture.scale, 0.0, 1e6) : 1.0);
  }
  return out;
}

}  // namespace motorka::scenefile
