// Hull meshes from files: a box in OBJ loads closed with its volume; every failure names the
// file first.
#include "towsim/meshio/hull_mesh_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace towsim {
namespace {

namespace fs = std::filesystem;

// Box of 2 × 1 × 0.5 m centred at the origin as eight OBJ vertices.
constexpr const char* kBoxVertices =
    "v -1 -0.5 -0.25\nv 1 -0.5 -0.25\nv 1 0.5 -0.25\nv -1 0.5 -0.25\n"
    "v -1 -0.5 0.25\nv 1 -0.5 0.25\nv 1 0.5 0.25\nv -1 0.5 0.25\n";
// Its six faces as quads, counter-clockwise seen from outside: bottom, top, front (+x), back,
// starboard (−y), port (+y). Each face carries its own normal, so assimp keeps a copy of each
// corner per face: the loader must join them by position.
constexpr const char* kBoxFaces =
    "vn 0 0 -1\nvn 0 0 1\nvn 1 0 0\nvn -1 0 0\nvn 0 -1 0\nvn 0 1 0\n"
    "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 2//3 3//3 7//3 6//3\n"
    "f 1//4 5//4 8//4 4//4\nf 1//5 2//5 6//5 5//5\n";
constexpr const char* kPortFace = "f 4//6 8//6 7//6 3//6\n";

// Writes `text` to a file of that name in a fresh temporary folder; returns its path.
std::string WriteFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "towsim_test_hull_mesh_io";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string ErrorOf(const std::string& path) {
  try {
    meshio::LoadHullMesh(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(HullMeshIo, BoxLoadsClosedWithItsVolume) {
  const std::string path = WriteFile("box.obj", std::string(kBoxVertices) + kBoxFaces + kPortFace);
  const hydro::TriangleMesh mesh = meshio::LoadHullMesh(path);
  EXPECT_EQ(mesh.vertices.size(), 8u);                           // the per-face copies joined again
  EXPECT_EQ(mesh.triangles.size(), 12u);                         // six quads, two triangles each
  EXPECT_NEAR(hydro::MeshVolume(mesh), 2.0 * 1.0 * 0.5, 1e-12);  // L B D, rounding only
}

TEST(HullMeshIo, ObjectsOfOneFileAreMerged) {
  // The same box twice, the second as its own object shifted 3 m along x: twice the volume.
  const std::string shifted =
      "o second\nv 2 -0.5 -0.25\nv 4 -0.5 -0.25\nv 4 0.5 -0.25\nv 2 0.5 -0.25\n"
      "v 2 -0.5 0.25\nv 4 -0.5 0.25\nv 4 0.5 0.25\nv 2 0.5 0.25\n"
      "f 9 12 11 10\nf 13 14 15 16\nf 10 11 15 14\nf 9 13 16 12\nf 9 10 14 13\nf 12 16 15 11\n";
  const std::string path = WriteFile(
      "two_boxes.obj", "o first\n" + std::string(kBoxVertices) + kBoxFaces + kPortFace + shifted);
  const hydro::TriangleMesh mesh = meshio::LoadHullMesh(path);
  EXPECT_EQ(mesh.triangles.size(), 24u);
  EXPECT_NEAR(hydro::MeshVolume(mesh), 2.0, 1e-12);
}

TEST(HullMeshIo, NodeTransformsAreApplied) {
  // The same box in COLLADA, under a node that scales it by 2 and moves it 5 m along x: eight
  // times the volume, x ∈ [5 − 2, 5 + 2].
  const std::string path = WriteFile("scaled_box.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box">
      <mesh>
        <source id="box-positions">
          <float_array id="box-positions-array" count="24">-1 -0.5 -0.25 1 -0.5 -0.25 1 0.5 -0.25 -1 0.5 -0.25 -1 -0.5 0.25 1 -0.5 0.25 1 0.5 0.25 -1 0.5 0.25</float_array>
          <technique_common>
            <accessor source="#box-positions-array" count="8" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vertices"><input semantic="POSITION" source="#box-positions"/></vertices>
        <triangles count="12">
          <input semantic="VERTEX" source="#box-vertices" offset="0"/>
          <p>0 3 2 0 2 1 4 5 6 4 6 7 1 2 6 1 6 5 0 4 7 0 7 3 0 1 5 0 5 4 3 7 6 3 6 2</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="hull" name="hull">
        <matrix>2 0 0 5 0 2 0 0 0 0 2 0 0 0 0 1</matrix>
        <instance_geometry url="#box"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const hydro::TriangleMesh mesh = meshio::LoadHullMesh(path);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  double x_lo = mesh.vertices[0].x(), x_hi = x_lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    x_lo = std::min(x_lo, v.x());
    x_hi = std::max(x_hi, v.x());
  }
  EXPECT_DOUBLE_EQ(x_lo, 3.0);
  EXPECT_DOUBLE_EQ(x_hi, 7.0);
  EXPECT_NEAR(hydro::MeshVolume(mesh), 8.0, 1e-12);  // 2³ L B D, rounding only
}

TEST(HullMeshIo, MissingFileNamesThePath) {
  const std::string path =
      (fs::temp_directory_path() / "towsim_test_hull_mesh_io" / "missing.obj").string();
  fs::remove(path);
  const std::string msg = ErrorOf(path);
  EXPECT_TRUE(StartsWith(msg, path + ": cannot load mesh: ")) << msg;
}

TEST(HullMeshIo, GarbageFileNamesThePath) {
  const std::string path = WriteFile("garbage.obj", "\x01\x02 this is not a mesh\n\xff\xfe\n");
  const std::string msg = ErrorOf(path);
  EXPECT_TRUE(StartsWith(msg, path + ": cannot load mesh: ")) << msg;
}

TEST(HullMeshIo, OpenMeshNamesThePathAndTheHole) {
  // Without the port face the box has a square hole: four open edges.
  const std::string path = WriteFile("open_box.obj", std::string(kBoxVertices) + kBoxFaces);
  const std::string msg = ErrorOf(path);
  EXPECT_TRUE(StartsWith(msg, path + ": mesh is not closed: 4 open edges, 0 non-manifold edges"))
      << msg;
}

TEST(HullMeshIo, InsideOutMeshNamesThePath) {
  // Every face of the box with its vertices in reverse order: closed, but every normal inwards.
  const std::string path = WriteFile(
      "inside_out.obj", std::string(kBoxVertices) +
                            "f 2 3 4 1\nf 8 7 6 5\nf 6 7 3 2\nf 4 8 5 1\nf 5 6 2 1\nf 3 7 8 4\n");
  const std::string msg = ErrorOf(path);
  EXPECT_TRUE(StartsWith(msg, path + ": mesh is inside out")) << msg;
}

}  // namespace
}  // namespace towsim
