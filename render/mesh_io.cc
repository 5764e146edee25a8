#include "towsim/render/mesh_io.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "towsim/meshio/mesh_file.h"

namespace towsim::render {

std::shared_ptr<const VisualMesh> LoadMesh(const std::string& path) {
  meshio::MeshReadOptions options;
  options.normals = true;
  const meshio::MeshFile file = meshio::ReadMeshFile(path, options);
  auto mesh = std::make_shared<VisualMesh>();
  mesh->name = path;
  mesh->positions.reserve(file.positions.size());
  mesh->normals.reserve(file.normals.size());
  for (const Eigen::Vector3d& p : file.positions) mesh->positions.push_back(p.cast<float>());
  for (const Eigen::Vector3d& n : file.normals) mesh->normals.push_back(n.cast<float>());
  mesh->indices.reserve(3 * file.triangles.size());
  for (const std::array<int, 3>& t : file.triangles) {
    for (int k : t) mesh->indices.push_back(static_cast<std::uint32_t>(k));
  }
  return mesh;
}
std::string ObjText(const VisualMesh& mesh, const std::string& header) {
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
