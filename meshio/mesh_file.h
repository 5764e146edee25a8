// Mesh files: the one reader of any format assimp reads (Wavefront OBJ, STL, PLY, COLLADA, …),
// for hull meshes (meshio/hull_mesh_io.h) and the pictures' models (render/mesh_io.h) alike.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace towsim::meshio {

/// A mesh file's triangles: all its meshes merged, each through its node's transform, in the
/// file's order. Each mesh's vertices follow the previous mesh's; within a mesh assimp joins
/// identical vertices. Coordinates as the file gives them after those transforms (and any unit
/// or up-axis conversion the importer puts into them, e.g. COLLADA's <unit> and <up_axis>).
struct MeshFile {
  std::vector<Eigen::Vector3d> positions;
  /// One unit normal per position (the file's, or computed where it has none) when read with
  /// MeshReadOptions::normals; empty otherwise.
  std::vector<Eigen::Vector3d> normals;
  std::vector<std::array<int, 3>> triangles;  ///< indices into positions
};

struct MeshReadOptions {
  /// Read (or compute) vertex normals. Computing them splits vertices along creases, which a
  /// closed hull must not have; the pictures want them.
  bool normals = false;
};

/// Reads the mesh file `path`: polygons triangulated, lines and points dropped. Throws
/// std::runtime_error "PATH: cannot load mesh: <assimp's message>" if the file is missing or
/// unreadable, and "PATH: cannot load mesh: the file holds no triangles" if it has none.
MeshFile ReadMeshFile(const std::string& path, const MeshReadOptions& options = {});

}  // namespace towsim::meshio
