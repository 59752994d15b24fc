#include "geometry/polygon_mesh.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <tiny_obj_loader.h>
#include <tuple>

namespace motorka {
namespace {

// tinyobjloader's messages can span lines; keep the first non-empty one.
std::string firstLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
  }
  return "unknown error";
}

bool finite(float x) { return std::isfinite(x); }

// tinyobjloader computes a number as mantissa x 10^exponent with its own int exponent: "0e999999"
// is 0 x infinity = NaN there although it is exactly 0, and an exponent of ten digits such as
// "0e2147483649" overflows that int (undefined; fuzz_obj found both). True where the digits after
// the first e or E (and a sign) are a number above 300; a word without them is not affected.
bool exponentBeyond300(std::string_view word) {
  const size_t e = word.find_first_of("eE");
  if (e == std::string_view::npos) return false;
  std::string_view digits = word.substr(e + 1);
  if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) digits.remove_prefix(1);
  digits = digits.substr(0, std::min(digits.find_first_not_of("0123456789"), digits.size()));
  digits.remove_prefix(std::min(digits.find_first_not_of('0'), digits.size()));
  return digits.size() > 3 || (digits.size() == 3 && digits > "300");
}

// The next line as tinyobjloader cuts it: at "\n", "\r\n" or a lone "\r" (old Mac files), so the
// checks below see the lines, and count the line numbers, that the library parses. False at the end.
bool nextObjLine(std::string_view text, size_t& position, std::string_view& line) {
  if (position >= text.size()) return false;
  const size_t end = std::min(text.find_first_of("\r\n", position), text.size());
  line = text.substr(position, end - position);
  position = end + (end < text.size() && text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
  return true;
}

// tinyobjloader reads an unparsable number as 0; check every coordinate of v, vt and vn lines
// first, so "v nan 0 0" or "v 1 x 2" is refused with its line number, and every word it parses as
// a number for what its parser cannot take.
void checkNumbers(const std::string& text, const std::string& name) {
  size_t position = 0;
  std::string_view line;
  for (size_t number = 1; nextObjLine(text, position, line); ++number) {
    std::istringstream words{std::string(line)};
    std::string keyword;
    words >> keyword;
    // vw (skin weights, unused here): tinyobjloader turns its joint ids into int unchecked, so a
    // number beyond int's range there would be undefined behaviour (fuzz_obj found it).
    const bool weights = keyword == "vw", tag = keyword == "t";
    if (keyword != "v" && keyword != "vt" && keyword != "vn" && !weights && !tag) continue;
    // The words tinyobjloader parses as numbers, a '#' among them or not: three reals and three
    // colours on v, up to three on vt and vn, all on vw and on a tag line ("t name 1/2/0 ints reals
    // strings", whose reals it finds by the counts).
    const size_t parsed = keyword == "v" ? 6 : weights || tag ? SIZE_MAX : 3;
    std::string word;
    int count = 0;
    bool comment = false;
    for (size_t index = 0; words >> word; ++index) {
      if (index < parsed && exponentBeyond300(word)) {
        throw std::runtime_error(name + ":" + std::to_string(number) + ": '" + word + "' has an exponent beyond 300");
      }
      // tinyobjloader reads every word of a vw line as a number, '#' or not (fuzz_obj: "vw #1 9E9"
      // converted 9e9 to int); elsewhere '#' starts a comment.
      comment |= word[0] == '#' && !weights;
      if (comment || tag) continue;
      double value = 0;
      // As strtod reads a decimal number: from_chars takes no '+', which "+1" may have.
      const size_t sign = word.size() > 1 && word[0] == '+' && word[1] != '-' && word[1] != '+' ? 1 : 0;
      auto [end, ec] = std::from_chars(word.data() + sign, word.data() + word.size(), value);
      if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) {
        throw std::runtime_error(name + ":" + std::to_string(number) + ": '" + word + "' is not a finite number");
      }
      if (keyword == "v" && std::abs(value) > kMaxCoordinate) {
        throw std::runtime_error(name + ":" + std::to_string(number) + ": '" + word + "' is out of range (coordinates up to 1e18)");
      }
      // The library reads them as float: 2147483645 rounds up to 2^31, beyond int (fuzz_obj). Up to
      // 2e9 the float stays below 2^31.
      if (weights && std::abs(value) > 2e9) {
        throw std::runtime_error(name + ":" + std::to_string(number) + ": '" + word + "' is out of range for a vw line");
      }
      ++count;
    }
    if (weights || tag) continue;
    if (count < (keyword == "vt" ? 1 : 3)) {
      throw std::runtime_error(name + ":" + std::to_string(number) + ": too few coordinates for '" + keyword + "'");
    }
  }
}

// Smooth normals where the file gave none: sum the face normals at each position, weighted by
// the face's angle there (independent of how polygons were split into triangles), so vertices
// that differ only in texture coordinate still get one normal.
void fillMissingNormals(MeshData& mesh, const std::vector<int>& positionOf, size_t positionCount) {
  bool anyMissing = false;
  for (const Vertex& v : mesh.vertices) anyMissing |= v.normal == glm::vec3(0);
  if (!anyMissing) return;
  std::vector<glm::vec3> sum(positionCount, glm::vec3(0));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vertex& a = mesh.vertices[mesh.indices[t]];
    const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
    const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
    glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    float area = glm::length(face);
    if (!(area > 0)) continue;
    const glm::vec3* corners[3] = {&a.position, &b.position, &c.position};
    for (size_t k = 0; k < 3; ++k) {
      glm::vec3 e1 = *corners[(k + 1) % 3] - *corners[k], e2 = *corners[(k + 2) % 3] - *corners[k];
      float l1 = glm::length(e1), l2 = glm::length(e2);
      if (!(l1 > 0 && l2 > 0)) continue;
      float angle = std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0f, 1.0f));
      sum[size_t(positionOf[mesh.indices[t + k]])] += face / area * angle;
    }
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    Vertex& v = mesh.vertices[i];
    if (v.normal != glm::vec3(0)) continue;
    glm::vec3 n = sum[size_t(positionOf[i])];
    float length = glm::length(n);
    v.normal = length > 0 ? n / length : glm::vec3(0, 0, 1);  // an isolated degenerate face
  }
}

// The faces whose material is `material` (all of them with kAllMaterials).
constexpr int kAllMaterials = -2;

MeshData build(const tinyobj::ObjReader& reader, const std::string& name, int material = kAllMaterials) {
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  for (float x : attrib.vertices) {
    if (!finite(x)) throw std::runtime_error(name + ": a vertex position is not a finite number");
  }
  for (float x : attrib.colors) {
    if (!finite(x)) throw std::runtime_error(name + ": a vertex colour is not a finite number");
  }
  MeshData mesh;
  mesh.topology = Topology::Triangles;
  const bool hasNormals = !attrib.normals.empty();
  // Vertex colours (the common "v x y z r g b" extension) only where some vertex is not white: a
  // mesh without them carries none.
  const bool hasColours = attrib.colors.size() == attrib.vertices.size() &&
                          std::any_of(attrib.colors.begin(), attrib.colors.end(), [](float c) { return c != 1.0f; });
  std::map<std::tuple<int, int, int>, uint32_t> shared;
  std::vector<int> positionOf;  // per output vertex: its position index, for smooth normals

  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& indices = shape.mesh.indices;
    size_t offset = 0;
    for (size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
      if (shape.mesh.num_face_vertices[face] != 3) throw std::runtime_error(name + ": a face could not be triangulated");
      const int faceMaterial = face < shape.mesh.material_ids.size() ? shape.mesh.material_ids[face] : -1;
      if (material != kAllMaterials && faceMaterial != material) {
        offset += 3;
        continue;
      }
      for (size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t& idx = indices[offset + k];
        // tinyobjloader passes some out-of-range (e.g. relative) indices through: refuse them here.
        const int positions = int(attrib.vertices.size() / 3), normals = int(attrib.normals.size() / 3),
                  texcoords = int(attrib.texcoords.size() / 2);
        if (idx.vertex_index < 0 || idx.vertex_index >= positions || idx.normal_index < -1 ||
            idx.normal_index >= normals || idx.texcoord_index < -1 || idx.texcoord_index >= texcoords) {
          throw std::runtime_error(name + ": a face refers to a vertex, normal or texture coordinate that does not exist");
        }
        int normal = hasNormals ? idx.normal_index : -1;
        auto key = std::make_tuple(idx.vertex_index, normal, idx.texcoord_index);
        auto [it, inserted] = shared.emplace(key, uint32_t(mesh.vertices.size()));
        if (inserted) {
          Vertex v{};
          v.position = {attrib.vertices[3 * size_t(idx.vertex_index)], attrib.vertices[3 * size_t(idx.vertex_index) + 1],
                        attrib.vertices[3 * size_t(idx.vertex_index) + 2]};
          if (normal >= 0) {
            v.normal = {attrib.normals[3 * size_t(normal)], attrib.normals[3 * size_t(normal) + 1],
                        attrib.normals[3 * size_t(normal) + 2]};
            float length = glm::length(v.normal);
            v.normal = length > 0 && std::isfinite(length) ? v.normal / length : glm::vec3(0);
          }
          if (idx.texcoord_index >= 0) {
            v.texcoord = {attrib.texcoords[2 * size_t(idx.texcoord_index)],
                          attrib.texcoords[2 * size_t(idx.texcoord_index) + 1]};
          }
          mesh.vertices.push_back(v);
          positionOf.push_back(idx.vertex_index);
          if (hasColours) {
            const float* c = &attrib.colors[3 * size_t(idx.vertex_index)];
            mesh.colours.push_back(glm::vec4(glm::clamp(glm::vec3(c[0], c[1], c[2]), 0.0f, 1.0f), 1.0f));
          }
        }
        mesh.indices.push_back(it->second);
      }
      offset += 3;
    }
  }
  if (mesh.indices.empty()) throw std::runtime_error(name + ": no faces");

  fillMissingNormals(mesh, positionOf, attrib.vertices.size() / 3);
  return mesh;
}

// The file's polylines (l, as pairs) or points (p) over all its shapes, as one mesh: positions,
// texture coordinates where given, vertex colours as faces take them; empty where it has none.
MeshData pointsOrLines(const tinyobj::ObjReader& reader, const std::string& name, Topology topology) {
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  MeshData mesh;
  mesh.topology = topology;
  const bool hasColours = attrib.colors.size() == attrib.vertices.size() &&
                          std::any_of(attrib.colors.begin(), attrib.colors.end(), [](float c) { return c != 1.0f; });
  const int positions = int(attrib.vertices.size() / 3), texcoords = int(attrib.texcoords.size() / 2);
  auto add = [&](const tinyobj::index_t& idx) {
    if (idx.vertex_index < 0 || idx.vertex_index >= positions || idx.texcoord_index < -1 || idx.texcoord_index >= texcoords) {
      throw std::runtime_error(name + ": a line or point refers to a vertex or texture coordinate that does not exist");
    }
    Vertex v{};
    v.position = {attrib.vertices[3 * size_t(idx.vertex_index)], attrib.vertices[3 * size_t(idx.vertex_index) + 1],
                  attrib.vertices[3 * size_t(idx.vertex_index) + 2]};
    if (!finite(v.position.x) || !finite(v.position.y) || !finite(v.position.z)) throw std::runtime_error(name + ": a vertex position is not a finite number");
    v.normal = {0, 0, 1};  // unlit: not used
    if (idx.texcoord_index >= 0) v.texcoord = {attrib.texcoords[2 * size_t(idx.texcoord_index)], attrib.texcoords[2 * size_t(idx.texcoord_index) + 1]};
    if (hasColours) {
      const float* c = &attrib.colors[3 * size_t(idx.vertex_index)];
      mesh.colours.push_back(glm::vec4(glm::clamp(glm::vec3(c[0], c[1], c[2]), 0.0f, 1.0f), 1.0f));
    }
    mesh.indices.push_back(uint32_t(mesh.vertices.size()));
    mesh.vertices.push_back(v);
  };
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    if (topology == Topology::Points) {
      for (const tinyobj::index_t& idx : shape.points.indices) add(idx);
      continue;
    }
    size_t offset = 0;
    for (int count : shape.lines.num_line_vertices) {
      if (count < 0 || offset + size_t(count) > shape.lines.indices.size()) throw std::runtime_error(name + ": a line's vertices are missing");
      for (int k = 1; k < count; ++k) {
        add(shape.lines.indices[offset + size_t(k) - 1]);
        add(shape.lines.indices[offset + size_t(k)]);
      }
      offset += size_t(count);
    }
  }
  return mesh;
}

std::shared_ptr<PolygonMesh> finish(tinyobj::ObjReader& reader, bool ok, const std::string& name) {
  if (!ok) throw std::runtime_error("cannot load mesh " + name + ": " + firstLine(reader.Error()));
  // tinyobjloader reports some malformed input only as a warning (e.g. an index out of range).
  if (reader.Warning().find("line") != std::string::npos && reader.Warning().find("out of") != std::string::npos) {
    throw std::runtime_error("cannot load mesh " + name + ": " + firstLine(reader.Warning()));
  }
  return nullptr;
}

// An OBJ file larger than this is refused before it is read.
constexpr size_t kMaxObjFileBytes = size_t(1) << 30;

std::string readObjFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > kMaxObjFileBytes) {
    throw std::runtime_error("cannot read mesh " + path + ": larger than " + std::to_string(kMaxObjFileBytes >> 20) + " MiB");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open mesh " + path);
  std::stringstream text;
  text << file.rdbuf();
  if (file.bad()) throw std::runtime_error("cannot read mesh " + path);
  return text.str();
}

// OBJ is ASCII (UTF-8 in practice); a UTF-16 file reads as no lines at all to the parser, so it is
// named as what it is. A UTF-8 byte order mark would make the first line's keyword unknown.
std::string_view withoutByteOrderMark(std::string_view text, const std::string& name) {
  const bool bom = text.size() >= 2 && ((text[0] == '\xff' && text[1] == '\xfe') || (text[0] == '\xfe' && text[1] == '\xff'));
  const bool noBom = text.size() >= 4 && ((text[0] != '\0' && text[1] == '\0' && text[2] != '\0' && text[3] == '\0') ||
                                          (text[0] == '\0' && text[1] != '\0' && text[2] == '\0' && text[3] != '\0'));
  const bool utf16 = bom || noBom;
  if (utf16) throw std::runtime_error("cannot load mesh " + name + ": it is UTF-16 text; OBJ is read as ASCII or UTF-8 (save it so)");
  if (text.substr(0, 3) == "\xef\xbb\xbf") text.remove_prefix(3);
  return text;
}

// Windows exports name files with backslashes ("maps\wall.jpg", ".\wall.jpg"); no name here
// means a backslash itself.
std::string withSlashes(std::string name) {
  std::replace(name.begin(), name.end(), '\\', '/');
  return name;
}

void checkObjText(const std::string& objText, const std::string& name) {
  try {
    checkNumbers(objText, name);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot load mesh " + std::string(e.what()));
  }
}

// The material libraries the OBJ names with mtllib, read from its folder; one that is missing
// leaves its faces the default.
std::string readMaterialLibraries(const std::string& objText, const std::filesystem::path& folder, const std::string& path,
                                  const PolygonMesh::LibraryReader& readLibrary) {
  std::string mtlText;
  size_t position = 0;
  std::string_view line;
  while (nextObjLine(objText, position, line)) {
    std::istringstream words{std::string(line)};
    std::string keyword, library;
    words >> keyword;
    if (keyword != "mtllib") continue;
    while (words >> library) {
      library = withSlashes(library);
      std::string content;
      if (readLibrary) {
        std::optional<std::string> read = readLibrary(library);
        if (!read) continue;
        content = std::move(*read);
      } else {
        std::ifstream mtl(folder / library, std::ios::binary);
        if (!mtl) continue;
        std::stringstream text;
        text << mtl.rdbuf();
        content = text.str();
      }
      if (mtlText.size() + content.size() > kMaxMaterialLibraryBytes) {
        throw std::runtime_error("cannot load mesh " + path + ": its material libraries exceed 16 MiB");
      }
      mtlText += content + "\n";
    }
  }
  return mtlText;
}

ObjMaterial objMaterial(const tinyobj::material_t& m, const std::filesystem::path& folder) {
  ObjMaterial out;
  out.name = m.name;
  out.kd = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
  out.ks = {m.specular[0], m.specular[1], m.specular[2]};
  out.shininess = float(m.shininess);
  out.dissolve = float(m.dissolve);
  if (!m.diffuse_texname.empty()) {
    out.diffuseMapName = withSlashes(m.diffuse_texname);
    out.diffuseMap = (folder / out.diffuseMapName).string();
  }
  return out;
}

}  // namespace

PolygonMesh::PolygonMesh(MeshData mesh, bool closed) : mesh_(std::move(mesh)), closed_(closed), bounds_(Box::none()) {
  for (const Vertex& v : mesh_.vertices) bounds_.add(glm::dvec3(v.position));
}

// Reads the OBJ at `path` with `read`, naming the file when its mesh does not fit in memory.
template <class Read>
auto readNamingMemory(const std::string& path, Read read) {
  const std::string objText = readObjFile(path);
  try {
    return read(objText);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("cannot load mesh " + path + ": out of memory for its " + std::to_string(objText.size() >> 20) +
                             " MiB of OBJ");
  }
}

std::shared_ptr<PolygonMesh> PolygonMesh::load(const std::string& path, bool closed) {
  return readNamingMemory(path, [&](const std::string& text) { return parse(text, path, closed); });
}

std::shared_ptr<PolygonMesh> PolygonMesh::parse(const std::string& file, const std::string& name, bool closed) {
  const std::string_view text = withoutByteOrderMark(file, name);
  const std::string objText = text.size() == file.size() ? std::string() : std::string(text);
  return parseText(objText.empty() ? file : objText, name, closed);
}

std::shared_ptr<PolygonMesh> PolygonMesh::parseText(const std::string& objText, const std::string& name, bool closed) {
  checkObjText(objText, name);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;  // "v x y z r g b"; white where a line gives no colour
  tinyobj::ObjReader reader;
  bool ok = reader.ParseFromString(objText, "", config);
  finish(reader, ok, name);
  try {
    return std::shared_ptr<PolygonMesh>(new PolygonMesh(build(reader, name), closed));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot load mesh " + std::string(e.what()));
  }
}

std::vector<ObjPart> PolygonMesh::loadParts(const std::string& path, bool closed, const LibraryReader& readLibrary) {
  return readNamingMemory(path, [&](const std::string& text) { return partsOf(text, path, closed, readLibrary); });
}

std::vector<ObjPart> PolygonMesh::partsOf(const std::string& file, const std::string& path, bool closed, const LibraryReader& readLibrary) {
  const std::string_view text = withoutByteOrderMark(file, path);
  const std::string stripped = text.size() == file.size() ? std::string() : std::string(text);
  const std::string& objText = stripped.empty() ? file : stripped;
  checkObjText(objText, path);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  const std::string mtlText = readMaterialLibraries(objText, folder, path, readLibrary);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;  // "v x y z r g b"; white where a line gives no colour
  tinyobj::ObjReader reader;
  const bool ok = reader.ParseFromString(objText, mtlText, config);
  finish(reader, ok, path);
  std::vector<ObjPart> parts;
  try {
    const auto& materials = reader.GetMaterials();
    std::set<int> used;
    bool faces = false;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
      used.insert(shape.mesh.material_ids.begin(), shape.mesh.material_ids.end());
      faces |= !shape.mesh.indices.empty();
    }
    if (materials.empty() || used.empty()) used = {kAllMaterials};
    // Its lines and points: a part each, without a material (drawn unlit in the default colour).
    for (Topology t : {Topology::Lines, Topology::Points}) {
      MeshData drawn = pointsOrLines(reader, path, t);
      if (!drawn.indices.empty()) parts.push_back({PolygonMesh::fromPointsOrLines(std::move(drawn), path), std::nullopt});
    }
    if (!faces && !parts.empty()) return parts;
    for (int id : used) {
      ObjPart part;
      part.mesh = std::shared_ptr<PolygonMesh>(new PolygonMesh(build(reader, path, id), closed));
      if (id >= 0 && size_t(id) < materials.size()) {
        part.material = objMaterial(materials[size_t(id)], folder);
      }
      parts.push_back(std::move(part));
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot load mesh " + std::string(e.what()));
  }
  return parts;
}

std::shared_ptr<PolygonMesh> PolygonMesh::fromPointsOrLines(MeshData mesh, const std::string& name) {
  const size_t per = mesh.topology == Topology::Lines ? 2 : 1;
  if (!isPointsOrLines(mesh.topology) || mesh.indices.empty() || mesh.indices.size() % per != 0) {
    throw std::runtime_error(name + ": not a whole number of " + (per == 2 ? "lines" : "points"));
  }
  for (uint32_t index : mesh.indices) {
    if (index >= mesh.vertices.size()) throw std::runtime_error(name + ": an index is past the vertices");
  }
  return std::shared_ptr<PolygonMesh>(new PolygonMesh(std::move(mesh), false));
}

std::shared_ptr<PolygonMesh> PolygonMesh::fromTriangles(MeshData mesh, bool closed, const std::string& name) {
  if (mesh.topology != Topology::Triangles || mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
    throw std::runtime_error(name + ": not a whole number of triangles");
  }
  for (uint32_t index : mesh.indices) {
    if (index >= mesh.vertices.size()) throw std::runtime_error(name + ": an index is past the vertices");
  }
  return std::shared_ptr<PolygonMesh>(new PolygonMesh(std::move(mesh), closed));
}

}  // namespace motorka
