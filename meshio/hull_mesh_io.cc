#include "towsim/meshio/hull_mesh_io.h"

#include <map>
#include <stdexcept>
#include <tuple>

#include "towsim/meshio/mesh_file.h"

namespace towsim::meshio {

hydro::TriangleMesh LoadHullMesh(const std::string& path) {
  // Read without normals: computing them would split vertices along creases.
  const MeshFile file = ReadMeshFile(path);
  // Vertices of one position share one index across all the file's meshes, numbered in the
  // order the triangles first use them.
  hydro::TriangleMesh mesh;
  std::map<std::tuple<double, double, double>, int> index;
  for (const std::array<int, 3>& t : file.triangles) {
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = file.positions[t[k]];
      const auto [it, inserted] =
          index.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back(p);
      tri[k] = it->second;
    }
    mesh.triangles.push_back(tri);
  }
  // Closed, well formed and outward, or the path and what is wrong.
  try {
    hydro::MeshVolume(mesh);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return mesh;
}

}  // namespace towsim::meshio
