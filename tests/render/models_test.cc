// The shipped OBJ models: they are what towsim_make_models makes from the reference scene, and
// their geometry is the hydro geometry of that scene (checked against the scene's numbers and
// the paper's masses, not against the generator's own formulas).
#include "towsim/render/models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "towsim/hydro/frames.h"
#include "towsim/render/mesh_io.h"
#include "towsim/scene/scene_io.h"

namespace towsim::render {
namespace {

const std::string kScene = std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml";

Eigen::AlignedBox3d Bounds(const VisualMesh& m) {
  Eigen::AlignedBox3d b;
  for (const Eigen::Vector3f& p : m.positions) b.extend(p.cast<double>());
  return b;
}

// Area of the triangles whose normal points up (n_z > 0.9).
double UpwardArea(const VisualMesh& m) {
  double a = 0.0;
  for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const Eigen::Vector3d p0 = m.positions[m.indices[i]].cast<double>();
    const Eigen::Vector3d p1 = m.positions[m.indices[i + 1]].cast<double>();
    const Eigen::Vector3d p2 = m.positions[m.indices[i + 2]].cast<double>();
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    if (n.norm() > 0 && n.normalized().z() > 0.9) a += 0.5 * n.norm();
  }
  return a;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Models, ShippedFilesAreTheGeneratorsOutputForTheReferenceScene) {
  const SceneDef scene = LoadSceneFile(kScene);
  const SystemModels m = MakeSystemModels(scene);
  const std::shared_ptr<const VisualMesh> made[] = {m.ship_hull, m.ship_deckhouse, m.vehicle_hull,
                                                    m.vehicle_wings, m.weight};
  for (std::size_t i = 0; i < std::size(made); ++i) {
    const std::string path = DefaultModelsDir() + "/" + kModelFiles[i];
    EXPECT_EQ(ReadFile(path), ObjText(*made[i], ModelHeader(scene.name)))
        << path << " is out of date: run towsim_make_models scenes/paper_head_waves.yaml models";
  }
}

// OBJ files keep 6 significant digits: geometry read back is exact to 1e-5 m.
constexpr double kObjTol = 1e-5;

TEST(Models, ShipHullIsTheScenesBox) {
  const SystemModels m = LoadSystemModels(DefaultModelsDir());
  const Eigen::AlignedBox3d b = Bounds(*m.ship_hull);
  // Table 1 of the paper: 9 × 2 × 2.09 m; the scene puts the box centre 0.245 m above the CG.
  EXPECT_NEAR(b.sizes().x(), 9.0, kObjTol);
  EXPECT_NEAR(b.sizes().y(), 2.0, kObjTol);
  EXPECT_NEAR(b.sizes().z(), 2.09, kObjTol);
  EXPECT_NEAR(b.center().z(), 0.245, kObjTol);
  EXPECT_NEAR(b.center().x(), 0.0, kObjTol);
  // The deckhouse stands on the deck (z = 0.245 + 1.045).
  EXPECT_NEAR(Bounds(*m.ship_deckhouse).min().z(), 1.29, kObjTol);
}

TEST(Models, VehicleHullDisplacesThePapersVolume) {
  const SystemModels m = LoadSystemModels(DefaultModelsDir());
  const Eigen::AlignedBox3d b = Bounds(*m.vehicle_hull);
  // The ellipsoid mesh has vertices on its three axes, so its bounds are the semi-axes.
  const Eigen::Vector3d semi = b.sizes() / 2.0;
  EXPECT_NEAR(2.0 * semi.x(), 1.971, kObjTol);  // the paper's length
  // Volume 4/3 π a b c must be the paper's displaced volume (194.211 − 7.16) kg / 1025 kg/m³;
  // the relative tolerance is that of the 6-digit semi-axes.
  const double volume = 4.0 / 3.0 * hydro::kPi * semi.prod();
  EXPECT_NEAR(volume / ((194.211 - 7.16) / 1025.0), 1.0, 3e-5);
  EXPECT_NEAR(b.center().z(), 0.1, kObjTol);  // hull centre 0.1 m above O_2
}

TEST(Models, WingsHaveTheScenesAreaAndSpan) {
  const SceneDef scene = LoadSceneFile(kScene);
  const SystemModels m = LoadSystemModels(DefaultModelsDir());
  // One plate per lifting surface of the scene: their upper faces (tilted by the incidence, a
  // fraction of a degree) add up to the surfaces' planform areas; 6-digit vertices give 1e-5.
  double area = 0.0, span = 0.0;
  for (const hydro::LiftingSurfaceDef& s : scene.vehicle.hull.surfaces) {
    area += s.area_m2;
    span = std::max(span, s.span_m);
  }
  EXPECT_NEAR(UpwardArea(*m.vehicle_wings), area, 1e-5);
  EXPECT_NEAR(Bounds(*m.vehicle_wings).sizes().y(), span, kObjTol);
}

TEST(Models, WeightBlockWeighsFifteenKilograms) {
  const SystemModels m = LoadSystemModels(DefaultModelsDir());
  const Eigen::Vector3d s = Bounds(*m.weight).sizes();
  // Steel 7850 kg/m³; 6-digit sizes give 1e-4 relative.
  EXPECT_NEAR(s.prod() * 7850.0, 15.0, 15.0 * 1e-4);
}

TEST(LoadMesh, MissingFileNamesTheFile) {
  try {
    LoadMesh("/nonexistent/towsim/ship_hull.obj");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/towsim/ship_hull.obj: cannot load mesh"),
              std::string::npos)
        << e.what();
  }
}

TEST(LoadMesh, CorruptFileNamesTheFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "towsim_corrupt_mesh.obj").string();
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";  // a face pointing at a vertex that does not exist
  }
  try {
    LoadMesh(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": cannot load mesh"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace towsim::render
