#pragma once
// A glTF mesh primitive's triangles as a MeshData: its attributes from accessors or from its
// KHR_draco_mesh_compression buffer view; POSITION, NORMAL (flat normals where missing, as the
// specification asks), the TEXCOORD_n set its texture reads (through the texture's transform) and
// COLOR_0; strips and fans made lists; points kept, lines, loops and strips made pairs; every
// index checked. Used by gltf_loader.cpp.
#include "geometry/mesh_data.hpp"
#include "scene_file/gltf_accessors.hpp"
#include "scene_file/gltf_materials.hpp"

#include <string>
#include <vector>

namespace tinygltf {
class Model;
struct Primitive;
}

namespace motorka::scenefile {

class GltfPrimitives {
 public:
  GltfPrimitives(const tinygltf::Model& model, const GltfAccessors& accessors, std::string name, std::vector<std::string>& warnings)
      : m_(model), accessors_(accessors), name_(std::move(name)), warnings_(warnings) {}
  // Throws GltfError.
  MeshData read(int mesh, size_t index, const GltfSurface& surface) const;

 private:
  struct Arrays;
  Arrays arrays(const tinygltf::Primitive& p, const std::string& what, const GltfSurface& surface) const;
  std::vector<uint32_t> triangles(const tinygltf::Primitive& p, std::vector<uint32_t> list, const std::string& what) const;
  std::vector<MeshData::MorphTarget> morphTargets(const tinygltf::Primitive& p, const std::string& what, size_t vertices) const;
  std::vector<uint32_t> pointsOrLines(const tinygltf::Primitive& p, std::vector<uint32_t> list, const std::string& what) const;
  [[noreturn]] void fail(const std::string& message) const { accessors_.fail(message); }

  const tinygltf::Model& m_;
  const GltfAccessors& accessors_;
  std::string name_;
  std::vector<std::string>& warnings_;
};

}  // namespace motorka::scenefile
