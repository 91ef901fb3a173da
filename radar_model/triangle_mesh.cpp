#include "radar_model/triangle_mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>

namespace radar {

namespace {
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out,
             const std::string& path) {
  const aiMatrix4x4 xf = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
    if (!(m->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON))) continue;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D p = xf * m->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw MeshError(path, "vertex " + std::to_string(v) + " of mesh " + std::to_string(i) +
                                  " is not finite");
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices < 3) continue;  // points and lines
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= m->mNumVertices)
          throw MeshError(path, "face " + std::to_string(f) + " indexes a missing vertex");
      // A polygon as a fan from its first corner (a triangle is one fan of one).
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
        out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[k], base + face.mIndices[k + 1]});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], xf, out, path);
}
}  // namespace

TriangleMesh load_mesh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw MeshError(path, "no such file");
  Assimp::Importer importer;
  // Normals, colours and texture coordinates are dropped before joining: STL carries a normal
  // per face corner, and vertices that differ only in normal would otherwise stay separate.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS);
  // No aiProcess_Triangulate: Debian's assimp 5.2 is built with its asserts on, and its
  // triangulation abort()s the process on some malformed faces (found by fuzz_terrain: "ai_assert
  // failure in TriangulateProcess.cpp(238)"); polygons are cut into fans in collect() instead.
  // ValidateDataStructure refuses a scene whose faces index past its vertices, with a message.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices);
  if (!scene) {
    const std::string why = importer.GetErrorString();
    throw MeshError(path, "cannot read mesh: " + (why.empty() ? std::string("unknown importer error") : why));
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) throw MeshError(path, "incomplete scene (no usable mesh data)");
  if (!scene->mRootNode || scene->mNumMeshes == 0) throw MeshError(path, "file holds no mesh");
  TriangleMesh out;
  collect(scene, scene->mRootNode, aiMatrix4x4(), out, path);
  if (out.triangles.empty()) throw MeshError(path, "mesh has no triangles");
  return out;
}

}  // namespace radar
