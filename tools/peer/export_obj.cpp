// A model as vkmark draws it, written as OBJ for `motorka bench --mesh`: read by assimp with the
// post-processing vkmark asks for (triangulate, sort by primitive type dropping lines and points,
// generate missing normals, join identical vertices), then every mesh's own vertices and normals,
// without the node transforms and before vkmark's y flip (motorka frames the mesh itself).
// usage: export_obj MODEL OUT.obj
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: export_obj MODEL OUT.obj\n");
    return 2;
  }
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  const aiScene* scene = importer.ReadFile(
      argv[1], aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_GenNormals | aiProcess_JoinIdenticalVertices);
  if (!scene) {
    std::fprintf(stderr, "export_obj: %s: %s\n", argv[1], importer.GetErrorString());
    return 1;
  }
  std::ofstream out(argv[2]);
  out.precision(7);
  out << "# " << argv[1] << " as vkmark reads it: its meshes' own vertices and normals\n";
  unsigned first = 1;  // OBJ numbers vertices from 1, across the meshes
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    out << "o mesh" << m << "\n";
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      out << "v " << v.x << ' ' << v.y << ' ' << v.z << "\n";
    }
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& n = mesh->mNormals[i];
      out << "vn " << n.x << ' ' << n.y << ' ' << n.z << "\n";
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      out << 'f';
      for (unsigned k = 0; k < face.mNumIndices; ++k) out << ' ' << first + face.mIndices[k] << "//" << first + face.mIndices[k];
      out << "\n";
    }
    first += mesh->mNumVertices;
  }
  return out ? 0 : 1;
}
