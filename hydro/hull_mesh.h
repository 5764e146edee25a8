// Hull geometry from a closed triangle mesh, so that changing a hull is changing a file: the
// mesh's closedness check, its enclosed volume, and the strips of strip theory
// (hydro/strip_body.h) sliced from it. Pure geometry; Eigen only.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "towsim/hydro/strip_body.h"

namespace towsim::hydro {

/// A triangle mesh: vertex positions [m] and triangles as three indices into `vertices`. A hull
/// mesh is closed and its triangles wind counter-clockwise seen from outside (outward normals by
/// the right-hand rule).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// How a mesh's undirected edges are used. A closed, consistently oriented mesh uses every edge
/// in exactly two triangles that traverse it in opposite directions.
struct MeshEdgeReport {
  int edges = 0;               ///< distinct undirected edges
  int open_edges = 0;          ///< used by one triangle only
  int non_manifold_edges = 0;  ///< used by three or more triangles
  int misoriented_edges = 0;   ///< used by two triangles in the same direction
  Eigen::Vector3d example_a = Eigen::Vector3d::Zero();  ///< one offending edge's end points
  Eigen::Vector3d example_b = Eigen::Vector3d::Zero();  ///< (zero if the mesh is closed)
  bool closed() const {
    return open_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0;
  }
  /// "" if closed, else "mesh is not closed: 12 open edges, 0 non-manifold edges, 0
  /// inconsistently oriented edges, e.g. edge (x, y, z)-(x, y, z)".
  std::string Message() const;
};

/// Counts the mesh's open, non-manifold and inconsistently oriented edges. Throws
/// std::invalid_argument if the mesh is degenerate: no triangles, an index out of range, a
/// triangle that repeats a vertex, or a vertex with a non-finite coordinate.
MeshEdgeReport CheckMeshEdges(const TriangleMesh& mesh);

/// Volume [m³] the mesh encloses, by the divergence theorem: (1/6) Σ a · (b × c) over its
/// triangles (taken about the centre of its bounding box, which keeps the sum's rounding small).
/// Throws std::invalid_argument if the mesh is degenerate (as CheckMeshEdges), not closed
/// (CheckMeshEdges' message) or inside out (a volume <= 0: its normals point inwards).
double MeshVolume(const TriangleMesh& mesh);

/// The strips of a hull given as a closed mesh in the body frame B [m]: `strips` equal-length
/// strips over the mesh's x_B extent, each with the section in which the plane x_B = its
/// mid-station cuts the mesh, tabulated (SectionShape::kTabulated): the section spans the
/// slice's z_B extent (center_z_B its middle, height_m its size) and its breadth at each level
/// is the total length of the horizontal line at that level inside the slice. At the lowest
/// level the breadth is the limit from above (a flat bottom counts), elsewhere the limit from
/// below. A station where the plane misses the mesh (between two parts of it) gets an empty
/// section at center_z_B = 0. `submerged_added_mass_per_density_m2` is left 0 (StripBody fills
/// it). Throws std::invalid_argument for a degenerate, open or inside-out mesh (as MeshVolume),
/// a mesh of zero x_B extent, or `strips` outside [2, 100000].
std::vector<Strip> StripsFromMesh(const TriangleMesh& mesh_B, int strips);

}  // namespace towsim::hydro
