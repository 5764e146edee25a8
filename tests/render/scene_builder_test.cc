// Filling the visual scene from the simulation: the absolute poses derived from a Sample agree
// with what the simulation itself reports (towing point z, wave at the ship), the cable follows
// its catenary between the right ends, or the lumped cable's simulated nodes, the Figure-13
// instants are the wave phases they name, and a run's CSVs read back.
#include "towsim/render/scene_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/render/timeline.h"
#include "towsim/scene/scene_io.h"
#include "towsim/study/runner.h"

namespace towsim::render {
namespace {

SceneDef Reference() {
  return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
}

TEST(SystemView, PoseAgreesWithTheSimulation) {
  const SceneDef scene = Reference();
  const SystemView view(scene);
  Simulation sim(scene);
  for (int i = 0; i < 1234; ++i) ASSERT_TRUE(sim.Step().ok());
  const Sample s = sim.CurrentSample();
  const SystemPose p = view.PoseOf(s);
  // The towing point is computed from the ship's Bullet pose in the simulation and from the
  // sample here; both are double-precision rigid transforms of the same numbers (1e-9 m).
  // The ship's x (speed · t, derived here) gives back the simulation's wave at the ship; the
  // Bullet integration of x accumulates round-off of ~1e-12 m over the steps (1e-9). With
  // single-precision Bullet every step rounds x (~32 m here) by up to 2e-6 m: over 1234 steps
  // up to 2.3 mm, which moves the wave seen at the ship by ζa k δx = 1e-4 m.
  const double tol = TOWSIM_BULLET_DOUBLE ? 1e-9 : 1e-4;
  EXPECT_NEAR(p.towpoint_W.z(), s.towpoint_z_m, tol);
  EXPECT_NEAR(view.waves().Elevation(p.ship_W.translation().x(), s.t_s), s.wave_at_ship_m, tol);
  EXPECT_NEAR(p.vehicle_W.translation().z(), s.vehicle_z_m, 0.0);
  EXPECT_NEAR(p.vehicle_W.translation().x() - p.towpoint_W.x(), s.vehicle_x_m, 1e-12);
}

TEST(SystemView, CableHangsBelowItsChordBetweenItsEnds) {
  const SceneDef scene = Reference();
  const SystemView view(scene);
  Simulation sim(scene);
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(sim.Step().ok());
  const SystemPose p = view.PoseOf(sim.CurrentSample());
  const std::vector<Eigen::Vector3d> c = view.CableShape(p, 32);
  ASSERT_EQ(c.size(), 32u);
  // Ends: the catenary meets both end points to its solver tolerance (1e-10 × 26.5 m).
  EXPECT_NEAR((c.front() - p.towpoint_W).norm(), 0.0, 1e-8);
  EXPECT_NEAR((c.back() - p.attach_W).norm(), 0.0, 1e-8);
  // A weighted cable sags: every interior point lies strictly below the straight chord.
  for (std::size_t i = 1; i + 1 < c.size(); ++i) {
    const double f = (c[i].x() - c.front().x()) / (c.back().x() - c.front().x());
    const double chord_z = c.front().z() + f * (c.back().z() - c.front().z());
    EXPECT_LT(c[i].z(), chord_z) << "point " << i;
    EXPECT_EQ(c[i].y(), 0.0);
  }
}

SceneDef LumpedReference() {
  SceneDef scene = Reference();
  scene.cable.model = CableModel::kLumped;
  return scene;
}

// Distance from p to the polyline `line` (x–z plane).
double DistanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d d = line[i + 1] - line[i];
    const double f = std::clamp((p - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (line[i] + f * d)).norm());
  }
  return best;
}

TEST(SystemView, LumpedCableIsDrawnThroughItsSimulatedNodesNotTheCatenary) {
  const SceneDef scene = LumpedReference();
  const SystemView view(scene);
  const SystemModels models = MakeSystemModels(scene);
  Simulation sim(scene);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(sim.Step().ok());  // 10 s: towed, with drag
  const Sample s = sim.CurrentSample();
  std::vector<Eigen::Vector2d> rel;
  study::CableNodesRelativeToTowpoint(sim, &rel);
  const SystemPose p = view.PoseOf(s, rel);
  const VisualScene v =
      BuildVisualScene(view, models, p, MakeCamera(view, p, CameraKind::kSide, 16.0 / 9.0), 320,
                       180, StateOverlay(s));
  ASSERT_EQ(v.lines.size(), 1u);
  const std::vector<Eigen::Vector3d>& line = v.lines[0].points;
  // The polyline is the 21 nodes, from the towing point (node 20) down to the vehicle (node 0):
  // relative to its top end, the simulation's own world nodes to round-off.
  const std::span<const Eigen::Vector2d> w = sim.LumpedCableNodes_W();
  ASSERT_EQ(line.size(), 21u);
  ASSERT_EQ(w.size(), 21u);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector2d node = w[20 - i] - w[20];
    EXPECT_NEAR(line[i].x() - line[0].x(), node.x(), 1e-12) << "point " << i;
    EXPECT_NEAR(line[i].z(), w[20 - i].y(), 0.0) << "point " << i;
    EXPECT_EQ(line[i].y(), 0.0);
  }
  // Its ends are the drawn bodies' attachment points (towing point x from U t; see
  // PoseAgreesWithTheSimulation for the single-precision build's drift).
  const double tol = TOWSIM_BULLET_DOUBLE ? 1e-9 : 5e-3;
  EXPECT_NEAR((line.front() - p.towpoint_W).norm(), 0.0, tol);
  EXPECT_NEAR((line.back() - p.attach_W).norm(), 0.0, tol);
  // It is not the catenary through the same two ends: drag bows the simulated cable away from
  // it (measured: the farthest node 0.45 m off a 26.5 m cable).
  const std::vector<Eigen::Vector3d> catenary = view.CableShape(view.PoseOf(s), 400);
  double farthest = 0.0;
  for (const Eigen::Vector3d& q : line)
    farthest = std::max(farthest, DistanceToPolyline(q, catenary));
  std::printf("lumped cable: farthest node %.3f m from the catenary\n", farthest);
  EXPECT_GT(farthest, 0.1);
}

TEST(SystemView, CatenaryCableIsDrawnWithoutNodes) {
  const SceneDef scene = Reference();
  const SystemView view(scene);
  Simulation sim(scene);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(sim.Step().ok());
  std::vector<Eigen::Vector2d> rel;
  study::CableNodesRelativeToTowpoint(sim, &rel);
  EXPECT_TRUE(rel.empty());
  const SystemPose p = view.PoseOf(sim.CurrentSample(), rel);
  EXPECT_EQ(view.CableShape(p, 48).size(), 48u);
}

TEST(Figure13Times, AreTheFourWavePhasesAtTheShip) {
  const SceneDef scene = Reference();
  const SystemView view(scene);
  const Stage stage = FindStage(scene, "I");
  const std::array<double, 4> t = Figure13Times(view, stage);
  // All four within the stage, a quarter encounter period (3.58 s / 4) apart.
  EXPECT_GE(t[0], stage.t_start_s);
  EXPECT_LE(t[3], stage.t_end_s);
  const std::vector<Sample> s = SimulateAt(scene, {t.begin(), t.end()});
  // The simulation's own wave at the ship, at the nearest step (|Δt| <= dt/2 = 0.005 s, so
  // |Δη| <= ζa ω_e dt/2 = 0.25 · 1.757 · 0.005 = 2.2 mm): trough, rising zero, crest, falling zero.
  // With single-precision Bullet the ship's x (~500 m by then) is rounded every step by up to
  // ulp(500 m)/2 = 3e-5 m; over 19 500 steps it drifts by up to tenths of a metre from U t,
  // shifting the wave seen at the ship by ζa k δx: 1 cm allows 0.23 m of drift (measured 4 mm).
  const double a = 0.25, tol = TOWSIM_BULLET_DOUBLE ? 0.0023 : 0.01;
  EXPECT_NEAR(s[0].wave_at_ship_m, -a, tol);
  EXPECT_NEAR(s[1].wave_at_ship_m, 0.0, tol);
  EXPECT_NEAR(s[2].wave_at_ship_m, a, tol);
  EXPECT_NEAR(s[3].wave_at_ship_m, 0.0, tol);
  // Rising between trough and crest: the wave a little later is higher (and lower after (d)).
  const std::vector<Sample> later = SimulateAt(scene, {t[1] + 0.1, t[3] + 0.1});
  EXPECT_GT(later[0].wave_at_ship_m, s[1].wave_at_ship_m);
  EXPECT_LT(later[1].wave_at_ship_m, s[3].wave_at_ship_m);
}

TEST(FindStage, NamesAndErrors) {
  const SceneDef scene = Reference();
  EXPECT_EQ(FindStage(scene, "III").name, "stage_3");
  EXPECT_EQ(FindStage(scene, "free").name, "free");
  EXPECT_THROW(FindStage(scene, "V"), std::invalid_argument);
}

TEST(ReadRunSamples, ReadsBackARunAndInterpolates) {
  SceneDef scene = Reference();
  scene.simulation.duration_s = 2.0;
  const std::string dir =
      (std::filesystem::temp_directory_path() / "towsim_render_read_run").string();
  study::RunOptions opt;
  opt.out_dir = dir;
  ASSERT_TRUE(study::RunScene(scene, opt).completed);
  const std::vector<Sample> rows = ReadRunSamples(dir + "/timeseries.csv");
  const std::vector<Sample> direct = SimulateAt(scene, {0.0, 1.0, 2.0});
  ASSERT_EQ(rows.size(), 21u);  // 0 to 2 s every 0.1 s
  // The CSV keeps 9 significant digits: 1e-8 relative.
  EXPECT_NEAR(rows[10].vehicle_z_m, direct[1].vehicle_z_m, 1e-8 * 16);
  EXPECT_NEAR(rows[20].ship_heave_m, direct[2].ship_heave_m, 1e-8);
  // Halfway between two rows: their mean.
  const Sample mid = InterpolateSample(rows, 1.05);
  EXPECT_DOUBLE_EQ(mid.vehicle_z_m, 0.5 * (rows[10].vehicle_z_m + rows[11].vehicle_z_m));
  EXPECT_DOUBLE_EQ(mid.t_s, 1.05);
  std::filesystem::remove_all(dir);
}

TEST(ReadCableNodes, ReadsBackALumpedRunAndInterpolates) {
  SceneDef scene = LumpedReference();
  scene.simulation.duration_s = 2.0;
  const std::string dir =
      (std::filesystem::temp_directory_path() / "towsim_render_read_nodes").string();
  study::RunOptions opt;
  opt.out_dir = dir;
  ASSERT_TRUE(study::RunScene(scene, opt).completed);
  const std::vector<Sample> samples = ReadRunSamples(dir + "/timeseries.csv");
  bool with_y = true;
  const std::vector<CableNodesRow> rows = ReadCableNodes(dir + "/cable_nodes.csv", &with_y);
  EXPECT_FALSE(with_y);  // the planar file: x and z, and y 0
  ASSERT_EQ(rows.size(), samples.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].t_s, samples[r].t_s);
    ASSERT_EQ(rows[r].nodes.size(), 21u);
    for (const Eigen::Vector3d& q : rows[r].nodes) EXPECT_EQ(q.y(), 0.0);
  }
  // The rows are the simulated nodes (9 significant digits), as the render of the scene itself
  // takes them.
  const std::vector<FrameState> direct = SimulateStatesAt(scene, {1.0, 2.0});
  ASSERT_EQ(direct[0].cable_nodes.size(), 21u);
  for (std::size_t i = 0; i < 21; ++i) {
    EXPECT_NEAR((rows[10].nodes[i] - direct[0].cable_nodes[i]).norm(), 0.0, 1e-8 * 30);
    EXPECT_NEAR((rows[20].nodes[i] - direct[1].cable_nodes[i]).norm(), 0.0, 1e-8 * 30);
  }
  // Halfway between two rows: their mean; outside the rows: the end rows.
  const std::vector<Eigen::Vector3d> mid = InterpolateCableNodes(rows, 1.05);
  for (std::size_t i = 0; i < 21; ++i) {
    EXPECT_NEAR((mid[i] - 0.5 * (rows[10].nodes[i] + rows[11].nodes[i])).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(InterpolateCableNodes(rows, 5.0), rows.back().nodes);
  std::filesystem::remove_all(dir);
}

TEST(ReadCableNodes, MalformedFilesNameTheirLine) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "towsim_render_bad_nodes";
  std::filesystem::create_directories(dir);
  const auto message = [&](const std::string& text) {
    const std::string path = (dir / "cable_nodes.csv").string();
    std::ofstream(path, std::ios::binary) << text;
    try {
      ReadCableNodes(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).substr(path.size());
    }
    return std::string("no error");
  };
  const std::string h = "t_s,x0_m,z0_m,x1_m,z1_m\n";
  EXPECT_EQ(message(h + "0,-20,-15,0,-1\n0.1,-20,-15,0\n"), ":3: 4 fields, the header has 5");
  EXPECT_EQ(message(h + "0,-20,-15,0,-1\n0.1,-20,abc,0,-1\n"),
            ":3: z0_m: not a finite number: 'abc'");
  EXPECT_EQ(message(h + "0,-20,-15,0,-1\n0,-20,-15,0,-1\n"),
            ":3: t_s = 0 does not come after the previous row's");
  EXPECT_EQ(message(h + "0,nan,-15,0,-1\n"), ":2: x0_m: not a finite number: 'nan'");
  const std::string neither =
      ":1: the header is neither t_s,x0_m,z0_m,x1_m,z1_m,... nor "
      "t_s,x0_m,y0_m,z0_m,x1_m,y1_m,z1_m,...: ";
  EXPECT_EQ(message("t_s,x0_m,z0_m,x1_m\n0,1,2,3\n"), neither + "'t_s,x0_m,z0_m,x1_m'");
  EXPECT_EQ(message(h), ":2: no rows");
  // The 6-DOF layout: three columns a node, and the same checks.
  const std::string h3 = "t_s,x0_m,y0_m,z0_m,x1_m,y1_m,z1_m\n";
  EXPECT_EQ(message(h3 + "0,-20,1,-15,0,0,-1\n0.1,-20,q,-15,0,0,-1\n"),
            ":3: y0_m: not a finite number: 'q'");
  EXPECT_EQ(message(h3 + "0,-20,1,-15,0,0\n"), ":2: 6 fields, the header has 7");
  EXPECT_EQ(message("t_s,x0_m,y0_m,z0_m,x1_m,z1_m,y1_m\n0,1,2,3,4,5,6\n"),
            neither + "'t_s,x0_m,y0_m,z0_m,x1_m,z1_m,y1_m'");
  EXPECT_EQ(message("t_s,x0_m,y0_m,z0_m\n0,1,2,3\n"), neither + "'t_s,x0_m,y0_m,z0_m'");
  {  // a well-formed one reads back its y
    std::ofstream(dir / "cable_nodes.csv", std::ios::binary)
        << h3 << "0,-20,1.5,-15,0,0,-1\n0.1,-19,2.5,-14,0,0,-2\n";
    bool with_y = false;
    const std::vector<CableNodesRow> rows =
        ReadCableNodes((dir / "cable_nodes.csv").string(), &with_y);
    EXPECT_TRUE(with_y);
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[1].nodes.size(), 2u);
    EXPECT_EQ(rows[1].nodes[0], Eigen::Vector3d(-19.0, 2.5, -14.0));
    EXPECT_EQ(rows[1].nodes[1], Eigen::Vector3d(0.0, 0.0, -2.0));
    // halfway: the mean, y too (all the numbers are exact in binary: 0.5 of whole and half metres)
    EXPECT_EQ(InterpolateCableNodes(rows, 0.05)[0], Eigen::Vector3d(-19.5, 2.0, -14.5));
  }
  EXPECT_EQ(message(""), ":1: no header (empty file)");
  EXPECT_THROW(ReadCableNodes((dir / "missing.csv").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(BuildVisualScene, PlacesTheModelsAtTheirPoses) {
  const SceneDef scene = Reference();
  const SystemView view(scene);
  const SystemModels models = MakeSystemModels(scene);
  Sample s;
  s.t_s = 10.0;
  s.ship_pitch_deg = 2.0;
  s.vehicle_x_m = -21.0;
  s.vehicle_z_m = -15.0;
  s.vehicle_pitch_deg = -3.0;
  s.weight_pos_m = 0.3;
  const SystemPose p = view.PoseOf(s);
  const VisualScene v =
      BuildVisualScene(view, models, p, MakeCamera(view, p, CameraKind::kSide, 16.0 / 9.0), 320,
                       180, StateOverlay(s));
  ASSERT_EQ(v.meshes.size(), 5u);
  // Ship at x = U t = 25.72 m; its bow (body x = +4.5) rises with the 2° nose-up pitch.
  const Eigen::Vector3d bow = v.meshes[0].pose_W * Eigen::Vector3d(4.5, 0, 0);
  EXPECT_NEAR(bow.x(), 25.72 + 4.5 * std::cos(2.0 * hydro::kPi / 180.0), 1e-9);
  EXPECT_GT(bow.z(), p.ship_W.translation().z());
  // The weight at L = 0.3 m aft along the pitched vehicle axis, on its track 0.1 m below O_2.
  const Eigen::Vector3d w = v.meshes[3].pose_W.translation();
  const double th = -3.0 * hydro::kPi / 180.0;
  EXPECT_NEAR(w.x(), p.vehicle_W.translation().x() - 0.3 * std::cos(th) + 0.1 * std::sin(th),
              1e-12);
  EXPECT_NEAR(w.z(), -15.0 - 0.3 * std::sin(th) - 0.1 * std::cos(th), 1e-12);
  // The water profile is the wave at t.
  for (const Eigen::Vector2d& q : v.water.profile) {
    EXPECT_DOUBLE_EQ(q.y(), view.waves().Elevation(q.x(), 10.0));
  }
  ASSERT_EQ(v.texts.size(), 4u);
  EXPECT_EQ(v.texts[0].text, "t = 10.00 s");
}

}  // namespace
}  // namespace towsim::render
