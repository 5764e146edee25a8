#include "engine/hull_mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <map>
#include <stdexcept>
#include <tuple>

namespace towsim {
namespace {

// Vertices of one position share one index, across all the file's meshes.
using PositionIndex = std::map<std::tuple<double, double, double>, int>;

int IndexOf(const Eigen::Vector3d& p, PositionIndex* index, hydro::TriangleMesh* out) {
  const auto [it, inserted] =
      index->try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(out->vertices.size()));
  if (inserted) out->vertices.push_back(p);
  return it->second;
}

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                PositionIndex* index, hydro::TriangleMesh* out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
      std::array<int, 3> tri{};
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D p = transform * mesh.mVertices[face.mIndices[k]];
        tri[k] = IndexOf(Eigen::Vector3d(p.x, p.y, p.z), index, out);
      }
      out->triangles.push_back(tri);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    AppendNode(scene, *node.mChildren[c], transform, index, out);
  }
}

}  // namespace

hydro::TriangleMesh LoadHullMesh(const std::string& path) {
  // Read: triangles only, identical vertices joined, no normals generated (they would split
  // vertices along creases).
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw std::runtime_error(path + ": cannot load mesh: " + importer.GetErrorString());
  }
  // Merge every mesh through its node's transform.
  hydro::TriangleMesh mesh;
  PositionIndex index;
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), &index, &mesh);
  if (mesh.triangles.empty()) {
    throw std::runtime_error(path + ": cannot load mesh: the file holds no triangles");
  }
  // Closed, well formed and outward, or the path and what is wrong.
  try {
    hydro::MeshVolume(mesh);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return mesh;
}

}  // namespace towsim
