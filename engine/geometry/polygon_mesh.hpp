#pragma once
// A mesh read from a Wavefront OBJ file (tinyobjloader), kept as an indexed triangle list.
#include "geometry/geometry.hpp"

#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace motorka {

class PolygonMesh;

// A material of an OBJ's MTL library, as the file gives it.
struct ObjMaterial {
  std::string name;
  glm::vec3 kd{0.8f}, ks{0.0f};
  float shininess = 1.0f;  // Ns
  float dissolve = 1.0f;   // d: 1 opaque
  std::string diffuseMap;      // map_Kd, beside the OBJ (empty: none)
  std::string diffuseMapName;  // the same as the MTL names it (relative to the OBJ's folder, or absolute)
};

// The faces of an OBJ that share a material, and that material (none: the file gives none).
struct ObjPart {
  std::shared_ptr<PolygonMesh> mesh;
  std::optional<ObjMaterial> material;
};

// An OBJ's material libraries together may be this large (a bound on what one file claims).
constexpr size_t kMaxMaterialLibraryBytes = size_t(16) << 20;

class PolygonMesh final : public Geometry {
 public:
  // Reads `path`: its positions, normals, texture coordinates and vertex colours (r g b after a
  // vertex's x y z, kept where some vertex is not white); faces with more than three
  // vertices are triangulated; where the file has no normals, smooth normals are computed
  // (area-weighted face normals summed at each position). Vertices that share position, normal and
  // texture coordinate are shared. Throws std::runtime_error naming the file (and the line, where
  // the parser reports one) if the file is missing, malformed, or has no faces.
  static std::shared_ptr<PolygonMesh> load(const std::string& path, bool closed = false);
  // The file split by material: a part per MTL material its faces use (the libraries it names with
  // mtllib, read from its folder; a library that is missing leaves its faces without a material),
  // or one part of every face when it uses none. Errors as load's.
  // `readLibrary` (if given) reads a library by the name mtllib gives (nothing: it is missing; it
  // throws to refuse one); else each is read from the OBJ's folder.
  using LibraryReader = std::function<std::optional<std::string>(const std::string& library)>;
  static std::vector<ObjPart> loadParts(const std::string& path, bool closed = false, const LibraryReader& readLibrary = {});
  // The same from OBJ text in memory; `name` is used in error messages.
  static std::shared_ptr<PolygonMesh> parse(const std::string& objText, const std::string& name, bool closed = false);

  // An indexed triangle list made elsewhere (a glTF primitive); throws std::runtime_error naming
  // `name` unless it is a whole number of triangles whose indices name vertices.
  static std::shared_ptr<PolygonMesh> fromTriangles(MeshData mesh, bool closed, const std::string& name);
  // Points or lines (Topology::Points, Topology::Lines): whole primitives whose indices name vertices.
  static std::shared_ptr<PolygonMesh> fromPointsOrLines(MeshData mesh, const std::string& name);
  MeshData mesh() const override { return mesh_; }
  MeshSize size() const override { return {mesh_.vertices.size(), mesh_.indices.size(), mesh_.triangleCount()}; }
  bool closed() const override { return closed_; }
  Box bounds() const override { return bounds_; }
  const MeshData& data() const { return mesh_; }

 private:
  static std::shared_ptr<PolygonMesh> parseText(const std::string& objText, const std::string& name, bool closed);
  static std::vector<ObjPart> partsOf(const std::string& objText, const std::string& path, bool closed, const LibraryReader& readLibrary);
  PolygonMesh(MeshData mesh, bool closed);
  MeshData mesh_;
  bool closed_;
  Box bounds_;
};

}  // namespace motorka
