// The alternative: ReadPly through assimp (libassimp-dev), into the same TriangleMesh.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "sim/ply_mesh.h"

namespace ifl::sim {

Result<TriangleMesh> ReadMeshAssimp(const std::filesystem::path& path, bool join) {
  Assimp::Importer importer;
  unsigned flags = aiProcess_Triangulate;
  if (join) flags |= aiProcess_JoinIdenticalVertices;
  const aiScene* scene = importer.ReadFile(path.string(), flags);
  if (scene == nullptr)
    return MakeError(ErrorCode::kInvalidArgument, importer.GetErrorString(), path.string());
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v)
      mesh.vertices.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  return mesh;
}

}  // namespace ifl::sim
