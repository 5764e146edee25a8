// Mesh files: loading any format assimp reads (towsim ships Wavefront OBJ in models/) into a
// VisualMesh, and writing a VisualMesh as OBJ text. No GL.
#pragma once

#include <memory>
#include <string>

#include "towsim/render/visual_scene.h"

namespace towsim::render {

/// Loads a mesh file as one VisualMesh: all its meshes merged with their node transforms,
/// polygons triangulated, normals computed where the file has none; `name` is the path. Throws
/// std::runtime_error "PATH: cannot load mesh: <assimp's message>" if the file is missing,
/// unreadable, or holds no triangles.
std::shared_ptr<const VisualMesh> LoadMesh(const std::string& path);

/// Wavefront OBJ text of the mesh (one `o` object, `v`/`vn` lines with 6 significant digits, `f`
/// with 1-based v//vn indices), after `#`-prefixed comment lines `header` (may be empty).
std::string ObjText(const VisualMesh& mesh, const std::string& header);

}  // namespace towsim::render
