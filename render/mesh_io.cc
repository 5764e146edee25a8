#include "render/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace towsim::render {
namespace {

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                TriangleMesh* out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_transform(transform);
  normal_transform.Inverse().Transpose();
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const auto base = static_cast<std::uint32_t>(out->positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      aiVector3D n = mesh.HasNormals() ? normal_transform * mesh.mNormals[v] : aiVector3D(0, 0, 1);
      n.Normalize();
      out->positions.emplace_back(p.x, p.y, p.z);
      out->normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
      for (unsigned k = 0; k < 3; ++k) out->indices.push_back(base + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    AppendNode(scene, *node.mChildren[c], transform, out);
  }
}

}  // namespace

std::shared_ptr<const TriangleMesh> LoadMesh(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw std::runtime_error(path + ": cannot load mesh: " + importer.GetErrorString());
  }
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->name = path;
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh.get());
  if (mesh->indices.empty()) {
    throw std::runtime_error(path + ": cannot load mesh: the file holds no triangles");
  }
  return mesh;
}

std::string ObjText(const TriangleMesh& mesh, const std::string& header) {
  std::ostringstream os;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) os << "# " << line << "\n";
  os << "o " << mesh.name << "\n";
  char buf[96];
  auto put3 = [&](const char* tag, const Eigen::Vector3f& v) {
    std::snprintf(buf, sizeof buf, "%s %.6g %.6g %.6g\n", tag, v.x(), v.y(), v.z());
    os << buf;
  };
  for (const Eigen::Vector3f& p : mesh.positions) put3("v", p);
  for (const Eigen::Vector3f& n : mesh.normals) put3("vn", n);
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i] + 1, b = mesh.indices[i + 1] + 1,
                        c = mesh.indices[i + 2] + 1;
    std::snprintf(buf, sizeof buf, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
    os << buf;
  }
  return os.str();
}

}  // namespace towsim::render
