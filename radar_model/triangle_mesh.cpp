#include "radar_model/triangle_mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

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
// A PLY file (assimp picks its importer by the "ply" magic, whatever the file's name) must end
// its header with an end_header line. Debian's assimp 5.2 reads a header without one past the end
// of its buffer: a truncated header ("...property float x" then the end of the file) loops for
// ever, and one cut in the middle of a line before binary data is a SEGV (both found by
// fuzz_terrain). The header is text of a few hundred bytes; 64 KB bounds the search.
void check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  if (in.gcount() < 3 || std::tolower(static_cast<unsigned char>(magic[0])) != 'p' || std::tolower(static_cast<unsigned char>(magic[1])) != 'l' ||
      std::tolower(static_cast<unsigned char>(magic[2])) != 'y') return;
  in.seekg(0);
  constexpr std::size_t kMaxHeader = 64 * 1024;
  std::string head(kMaxHeader, '\0');
  in.read(head.data(), static_cast<std::streamsize>(kMaxHeader));
  head.resize(static_cast<std::size_t>(in.gcount()));
  for (std::size_t at = 0; (at = head.find("end_header", at)) != std::string::npos; at += 10) {
    const bool line_start = at > 0 && (head[at - 1] == '\n' || head[at - 1] == '\r');
    const std::size_t end = at + 10;
    const bool line_end = end < head.size() && (head[end] == '\n' || head[end] == '\r');
    if (line_start && line_end) {
      // Every header line before it must be text: a NUL or other control byte is a cut header.
      for (std::size_t i = 0; i < at; ++i) {
        const auto c = static_cast<unsigned char>(head[i]);
        if (c < 0x20 && c != '\n' && c != '\r' && c != '\t')
          throw MeshError(path, "PLY header holds a control byte (" + std::to_string(c) + ") at byte " + std::to_string(i) +
                                    ", before its end_header line: a cut or corrupt header");
      }
      return;
    }
  }
  throw MeshError(path, "PLY header has no end_header line in its first " + std::to_string(kMaxHeader / 1024) +
                            " KB: a truncated or corrupt PLY file");
}
}  // namespace

TriangleMesh load_mesh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw MeshError(path, "no such file");
  check_ply_header(path);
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
