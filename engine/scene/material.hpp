#pragma once
#include <glm/vec3.hpp>
#include <memory>
#include <optional>

namespace motorka {

struct Texture;

// The course's diffuse-specular material: L = ka*La + (kd*cos(theta) + ks*cos(delta)^shininess)*Le.
struct Material {
  glm::vec3 ka{0.1f};
  glm::vec3 kd{0.5f};
  glm::vec3 ks{0.0f};
  float shininess = 1.0f;
  float alpha = 1.0f;  // 1: opaque
  // How much of ks the texture's colour tints, 0 to 1: a metal's highlight has its base colour
  // (glTF's metallic factor); 0 is the course's rule, the texture multiplies ka and kd alone. NPR
  // draws kd + specularTint * ks: a metal's toon colour is its base colour too.
  float specularTint = 0.0f;
  // Light the surface gives off, added to what it reflects, lit or not and untextured (glTF's
  // emissive factor).
  glm::vec3 emission{0.0f};
  // Multiplies the emission where set (glTF's emissiveTexture), read at the object's texture
  // coordinates.
  std::shared_ptr<const Texture> emissionMap;
  // A tangent-space normal map (glTF's normalTexture, linear RGB = (x, y, z) * 0.5 + 0.5) read at the
  // object's texture coordinates, its x and y scaled by normalScale (>= 0), in the per-pixel modes
  // and the reference; Gouraud lights its vertices with their own normals.
  std::shared_ptr<const Texture> normalMap;
  float normalScale = 1.0f;
  // Above 0: alpha-masked (glTF's MASK): drawn opaque where alpha (x texture x vertex colour
  // alpha) is at least the cutoff, not at all elsewhere.
  float alphaCutoff = 0.0f;
  // Blended even at alpha 1: the texture's or the vertices' alpha says how much (glTF's BLEND).
  bool blended = false;
  // The colour as it is, without lights (KHR_materials_unlit): ka, times the texture and vertex
  // colours; kd and ks are not used.
  bool unlit = false;

  // glTF's metallic-roughness material as the file gives it, drawn by --shading pbr
  // (scene/metal_rough.hpp). Without it (the course's materials, an OBJ's) pbr takes base colour
  // kd, metallic 0 and the roughness of the shininess (metalRoughOf).
  struct MetalRough {
    glm::vec3 baseColor{1.0f};  // linear, glTF's baseColorFactor (the texture and vertex colours multiply it)
    float metallic = 1.0f, roughness = 1.0f;
    // Its metallicRoughnessTexture: blue multiplies metallic, green roughness (linear values).
    std::shared_ptr<const Texture> metallicRoughnessMap;
    // Its occlusionTexture (red, linear) at `occlusionStrength`: 1 + strength (red - 1) multiplies
    // the ambient term.
    std::shared_ptr<const Texture> occlusionMap;
    float occlusionStrength = 1.0f;
    bool operator==(const MetalRough&) const = default;
  };
  std::optional<MetalRough> metalRough;
  // Drawn in the blended pass, back to front, and no shadow caster: alpha below 1 (unless masked:
  // a masked alpha only decides what is cut) or blended.
  bool transparent() const { return blended || (alpha < 1.0f && !(alphaCutoff > 0.0f)); }
  bool operator==(const Material&) const = default;
};

}  // namespace motorka
