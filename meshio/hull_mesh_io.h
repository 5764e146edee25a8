// Hull meshes from files: any format assimp reads (Wavefront OBJ, STL, PLY, …) loaded as the
// closed hydro::TriangleMesh that hydro/hull_mesh.h slices into strips (read by
// meshio/mesh_file.h).
#pragma once

#include <string>

#include "towsim/hydro/hull_mesh.h"

namespace towsim::meshio {

/// Loads the hull mesh in `path`: all the file's meshes merged, each through its node's
/// transform, polygons triangulated, vertices at the same position joined (so that a file with
/// per-face normals or several parts still gives one closed surface); lines and points dropped.
/// The file's coordinates, after those transforms (and any unit or up-axis conversion the
/// importer puts into them, e.g. COLLADA's <unit> and <up_axis>), are taken as the body frame B
/// in metres. Throws std::runtime_error whose message starts with the path if the file is
/// missing or unreadable ("PATH: cannot load mesh: <assimp's message>"), holds no triangles, or
/// the mesh is not closed, degenerate or inside out ("PATH: mesh is not closed: 12 open edges,
/// …").
hydro::TriangleMesh LoadHullMesh(const std::string& path);

}  // namespace towsim::meshio
