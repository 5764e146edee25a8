#include "towsim/meshio/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

namespace towsim::meshio {
namespace {

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, bool normals,
                MeshFile* out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_transform(transform);
  normal_transform.Inverse().Transpose();
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int base = static_cast<int>(out->positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out->positions.emplace_back(p.x, p.y, p.z);
      if (normals) {
        aiVector3D n =
            mesh.HasNormals() ? normal_transform * mesh.mNormals[v] : aiVector3D(0, 0, 1);
        n.Normalize();
        out->normals.emplace_back(n.x, n.y, n.z);
      }
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
      out->triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    AppendNode(scene, *node.mChildren[c], transform, normals, out);
  }
}

}  // namespace

MeshFile ReadMeshFile(const std::string& path, const MeshReadOptions& options) {
  unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices;
  if (options.normals) flags |= aiProcess_GenNormals;
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw std::runtime_error(path + ": cannot load mesh: " + importer.GetErrorString());
  }
  MeshFile mesh;
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), options.normals, &mesh);
  if (mesh.triangles.empty()) {
    throw std::runtime_error(path + ": cannot load mesh: the file holds no triangles");
  }
  return mesh;
}

}  // namespace towsim::meshio
