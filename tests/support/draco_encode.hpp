#pragma once
// A glTF primitive compressed with KHR_draco_mesh_compression, for the tests: the triangles of an
// uncompressed one (positions, normals, texture coordinates and, if given, colours; one point per
// corner) encoded by libdraco without quantization, so that every value decodes exactly.
#include "support/gltf_builder.hpp"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <stdexcept>

namespace motorka::test {

inline nlohmann::json dracoPrimitive(GltfBuilder& b, const std::vector<glm::vec3>& p, const std::vector<glm::vec3>& n,
                                     const std::vector<glm::vec2>& uv, const std::vector<uint32_t>& indices,
                                     const std::vector<glm::vec4>& colours = {}) {
  const size_t faces = indices.size() / 3;
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(int(faces));
  const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int nor = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
  const int tex = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  const int col = colours.empty() ? -1 : builder.AddAttribute(draco::GeometryAttribute::COLOR, 4, draco::DT_FLOAT32);
  for (size_t f = 0; f < faces; ++f) {
    const uint32_t a = indices[3 * f], c = indices[3 * f + 1], d = indices[3 * f + 2];
    builder.SetAttributeValuesForFace(pos, draco::FaceIndex(uint32_t(f)), &p[a], &p[c], &p[d]);
    builder.SetAttributeValuesForFace(nor, draco::FaceIndex(uint32_t(f)), &n[a], &n[c], &n[d]);
    builder.SetAttributeValuesForFace(tex, draco::FaceIndex(uint32_t(f)), &uv[a], &uv[c], &uv[d]);
    if (col >= 0) builder.SetAttributeValuesForFace(col, draco::FaceIndex(uint32_t(f)), &colours[a], &colours[c], &colours[d]);
  }
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  if (!mesh) throw std::runtime_error("draco: the mesh did not build");
  draco::Encoder encoder;
  draco::EncoderBuffer buffer;
  if (!encoder.EncodeMeshToBuffer(*mesh, &buffer).ok()) throw std::runtime_error("draco: the mesh did not encode");
  const int view = int(b.json["bufferViews"].size());
  b.accessor(buffer.data(), buffer.size(), 5121, "SCALAR", buffer.size());  // its buffer view holds the bytes
  b.json["accessors"].erase(b.json["accessors"].size() - 1);
  const size_t points = mesh->num_points();
  auto unbacked = [&](const char* type) {  // accessors without a buffer view: Draco fills them
    return b.add("accessors", {{"componentType", 5126}, {"type", type}, {"count", points}});
  };
  nlohmann::json attributes = {{"POSITION", unbacked("VEC3")}, {"NORMAL", unbacked("VEC3")}, {"TEXCOORD_0", unbacked("VEC2")}};
  nlohmann::json ids = {{"POSITION", mesh->attribute(pos)->unique_id()}, {"NORMAL", mesh->attribute(nor)->unique_id()},
                        {"TEXCOORD_0", mesh->attribute(tex)->unique_id()}};
  if (col >= 0) {
    attributes["COLOR_0"] = unbacked("VEC4");
    ids["COLOR_0"] = mesh->attribute(col)->unique_id();
  }
  const int list = b.add("accessors", {{"componentType", 5125}, {"type", "SCALAR"}, {"count", faces * 3}});
  b.json["extensionsUsed"].push_back("KHR_draco_mesh_compression");
  b.json["extensionsRequired"].push_back("KHR_draco_mesh_compression");
  return {{"attributes", attributes}, {"indices", list},
          {"extensions", {{"KHR_draco_mesh_compression", {{"bufferView", view}, {"attributes", ids}}}}}};
}

}  // namespace motorka::test
