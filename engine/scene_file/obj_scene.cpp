#include "scene_file/obj_scene.hpp"

#include "image/input_file.hpp"
#include "image/input_paths.hpp"
#include "scene/texture.hpp"
#include "scene_file/default_view.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace motorka::scenefile {

Material objMaterial(const ObjMaterial& m) {
  Material out;
  out.kd = glm::clamp(m.kd, glm::vec3(0.0f), glm::vec3(1.0f));
  out.ka = out.kd;
  out.ks = glm::clamp(m.ks, glm::vec3(0.0f), glm::vec3(1.0f));
  out.shininess = std::clamp(std::isfinite(m.shininess) ? m.shininess : 1.0f, 1.0f, 1000.0f);
  out.alpha = std::clamp(std::isfinite(m.dissolve) ? m.dissolve : 1.0f, 0.0f, 1.0f);
  return out;
}

PolygonMesh::LibraryReader objMaterialLibraries(const std::string& objPath) {
  return [objPath](const std::string& library) -> std::optional<std::string> {
    const std::filesystem::path folder = std::filesystem::path(objPath).parent_path();
    std::error_code ec;
    if (!std::filesystem::exists(folder.empty() ? std::filesystem::path(library) : folder / library, ec)) return std::nullopt;
    try {
      return readInput(resolveNamedInput(library, folder).string(), kMaxMaterialLibraryBytes, "material library");
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot load mesh " + objPath + ": mtllib " + e.what());
    }
  };
}

std::vector<std::unique_ptr<Object>> objParts(const std::string& path, bool closed, const std::string& stem, WorkMeter* meter,
                                              std::vector<std::string>* warnings) {
  return objParts(PolygonMesh::loadParts(path, closed, objMaterialLibraries(path)), path, stem, meter, warnings);
}

std::vector<std::unique_ptr<Object>> objParts(std::vector<ObjPart> parts, const std::string& path, const std::string& stem, WorkMeter* meter,
                                              std::vector<std::string>* warnings) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::unique_ptr<Object>> out;
  for (ObjPart& part : parts) {
    auto object = std::make_unique<Object>();
    object->name = part.material ? stem + "/" + part.material->name : stem;
    object->geometry = part.mesh;
    if (meter) meter->claimBytes(part.mesh->size().bytes(), "the mesh of '" + object->name + "'");
    if (part.material) {
      object->material = objMaterial(*part.material);
      if (!part.material->diffuseMap.empty()) {
        const std::string where = path + ": material " + part.material->name + ": map_Kd: ";
        auto leaveOut = [&](const std::string& why) {  // missing or unreadable: drawn without it
          if (!warnings) throw std::runtime_error(where + why);
          const std::string line = where + why + " (drawn without it)";
          if (std::find(warnings->begin(), warnings->end(), line) == warnings->end()) warnings->push_back(line);
        };
        std::error_code ec;
        if (!std::filesystem::exists(folder / part.material->diffuseMapName, ec)) {
          leaveOut("'" + part.material->diffuseMapName + "' does not exist");
        } else {
          std::string map;
          try {  // outside the folders files may be read from, or not a file: refused
            map = resolveNamedInput(part.material->diffuseMapName, folder).string();
          } catch (const InputPathError& e) {
            throw std::runtime_error(where + e.what());
          }
          try {
            object->texture = loadTexture(map, TextureFilter::Trilinear, meter ? textureAdmission(*meter, "the texture " + map) : ImageAdmission{});
          } catch (const BudgetError&) {
            throw;
          } catch (const std::bad_alloc&) {
            throw;
          } catch (const std::exception& e) {
            leaveOut(e.what());
          }
        }
      }
    } else {
      object->material.ka = object->material.kd = glm::vec3(0.7f);
    }
    if (isPointsOrLines(part.mesh->data().topology)) {  // l and p: unlit, in the material's colour
      object->material.unlit = true;
      object->castsShadow = false;
    }
    out.push_back(std::move(object));
  }
  return out;
}

Scene objScene(const std::string& path, WorkMeter* meter, std::vector<std::string>* warnings) {
  Scene scene;
  scene.clearColor = {0.05f, 0.05f, 0.07f, 1.0f};
  for (auto& object : objParts(path, false, std::filesystem::path(path).stem().string(), meter, warnings)) scene.add(std::move(object));
  scene.lights.push_back(defaultLight());
  frameScene(scene);
  return scene;
}

}  // namespace motorka::scenefile
