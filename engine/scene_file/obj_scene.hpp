#pragma once
// A Wavefront OBJ as a whole scene (`--scene model.obj`): an object per MTL material its faces
// use, lit and framed as a glTF without camera or lights is (default_view.hpp).
#include "geometry/polygon_mesh.hpp"
#include "scene/scene.hpp"
#include "scene/work_budget.hpp"

#include <string>

namespace motorka::scenefile {

inline bool isObjPath(const std::string& path) {
  return path.size() > 4 && (path.compare(path.size() - 4, 4, ".obj") == 0 || path.compare(path.size() - 4, 4, ".OBJ") == 0);
}

// An MTL material on the course's: kd = Kd, ka = Kd (so that what the lights miss still shows its
// colour, as a glTF's base colour does), ks = Ks, shininess = Ns within [1, 1000], alpha = d;
// map_Kd is the texture. A part without a material gets the course's default grey.
Material objMaterial(const ObjMaterial& m);

// An object per part of the OBJ (PolygonMesh::loadParts), named `stem`/material, with its MTL
// material and map_Kd texture. The material libraries and their maps must lie where the OBJ may
// name files (image/input_paths.hpp); `meter` (if given) claims each part's mesh and texture.
// Throws std::runtime_error naming the file for what loadParts refuses and for a map_Kd outside
// those folders. A map_Kd that is missing or cannot be decoded leaves its material untextured,
// with a line added to `warnings` (without `warnings`, it is an error too).
std::vector<std::unique_ptr<Object>> objParts(const std::string& path, bool closed, const std::string& stem, WorkMeter* meter = nullptr,
                                              std::vector<std::string>* warnings = nullptr);
// The same from parts already read.
std::vector<std::unique_ptr<Object>> objParts(std::vector<ObjPart> parts, const std::string& path, const std::string& stem,
                                              WorkMeter* meter = nullptr, std::vector<std::string>* warnings = nullptr);
// Reads the material libraries the OBJ at `objPath` names (mtllib) from its folder under those
// rules, each at most kMaxMaterialLibraryBytes (nothing for one that does not exist).
PolygonMesh::LibraryReader objMaterialLibraries(const std::string& objPath);

// The parts, lit and framed. Throws as objParts.
Scene objScene(const std::string& path, WorkMeter* meter = nullptr, std::vector<std::string>* warnings = nullptr);

}  // namespace motorka::scenefile
