#pragma once
// A glTF material as the course's (docs/scenes.md, "glTF materials"): the metallic-roughness
// mapping, emission, alpha modes, KHR_materials_unlit, and the base colour texture with its
// sampler and KHR_texture_transform. Used by gltf_loader.cpp.
#include "scene/material.hpp"
#include "scene/texture.hpp"

#include <glm/mat3x3.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace motorka::scenefile {

struct GltfSurface {
  Material material;
  std::shared_ptr<const Texture> texture;  // the base colour texture, if any
  bool closed = true;                      // not doubleSided: back faces culled
  int texcoord = 0;                        // the TEXCOORD_n set the texture reads
  glm::dmat3 uvTransform{1.0};             // applied to those coordinates (KHR_texture_transform)
};

class GltfMaterials {
 public:
  // `imageFailures`: why images (by index) were not decoded; their textures are left out, warned.
  GltfMaterials(const tinygltf::Model& model, std::string name, std::vector<std::string>& warnings,
                const std::map<int, std::string>& imageFailures)
      : m_(model), name_(std::move(name)), warnings_(warnings), imageFailures_(imageFailures) {}
  // Material `index` (-1: the specification's default material).
  GltfSurface surface(int index);

 private:
  std::shared_ptr<const Texture> texture(int index);
  void warnOnce(const std::string& line);

  const tinygltf::Model& m_;
  std::string name_;
  std::vector<std::string>& warnings_;
  const std::map<int, std::string>& imageFailures_;
  std::map<int, std::shared_ptr<const Texture>> textures_;
};

}  // namespace motorka::scenefile
