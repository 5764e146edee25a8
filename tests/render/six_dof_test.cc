// The renderer in six degrees of freedom: the bodies at their full 3-D pose (against the
// simulation and against the attitude conventions written out by hand), body points and lifting
// surfaces off the centre plane, vertical fins, the catenary in the vertical plane through its
// ends, the lumped cable at its 3-D nodes (from a live scene and from a run's files), the 3-D
// sea's surface across the beam, and the top and cable cameras in rendered pictures (the hull's
// orientation and the wave crests read from the pixels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/render/models.h"
#include "towsim/render/osmesa_renderer.h"
#include "towsim/render/scene_builder.h"
#include "towsim/render/timeline.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/simulation.h"
#include "towsim/study/runner.h"

namespace towsim::render {
namespace {

constexpr double kDeg = hydro::kPi / 180.0;

// The reference scene in 6-DOF, its waves from `heading_deg` (travelling toward it), ramped in.
SceneDef SixDof(double heading_deg = 180.0) {
  SceneDef scene = LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
  scene.simulation.motion = Motion::kSixDof;
  scene.waves.heading_rad = heading_deg * kDeg;
  scene.waves.ramp_time_s = 30.0;
  return scene;
}

// A towed state by hand: the ship at (30, 2) m, the vehicle 21 m behind and 3 m to starboard.
Sample HandSample() {
  Sample s;
  s.t_s = 12.0;
  s.ship_x_m = 30.0;
  s.ship_y_m = 2.0;
  s.ship_heave_m = 0.05;
  s.vehicle_x_m = -21.0;
  s.vehicle_y_m = -3.0;
  s.vehicle_z_m = -15.0;
  s.weight_pos_m = 0.2;
  return s;
}

TEST(SixDofPose, AgreesWithTheSimulation) {
  const SceneDef scene = SixDof(135.0);
  const SystemView view(scene);
  Simulation sim(scene);
  for (int i = 0; i < 4000; ++i) ASSERT_TRUE(sim.Step().ok());  // 40 s in bow-quartering seas
  const Sample s = sim.CurrentSample();
  std::printf("ship roll %.3f yaw %.3f deg, vehicle y %.3f m roll %.3f yaw %.3f deg\n",
              s.ship_roll_deg, s.ship_yaw_deg, s.vehicle_y_m, s.vehicle_roll_deg,
              s.vehicle_yaw_deg);
  ASSERT_GT(std::abs(s.ship_roll_deg), 0.05);  // the pose is really three-dimensional
  ASSERT_GT(std::abs(s.vehicle_y_m), 1e-3);
  const SystemPose p = view.PoseOf(s);
  const BodyState ship = sim.StateOf(Body::kShip), vehicle = sim.StateOf(Body::kVehicle);
  // Positions: the sample's numbers are the bodies' own (z through the equilibrium, the vehicle
  // through the towing point, which the simulation takes from Bullet's transform and the pose
  // from the Euler angles: round-off of 1e-12 m in double; single-precision Bullet rounds the
  // ~100 m state to 1e-5 m).
  const double tol_m = TOWSIM_BULLET_DOUBLE ? 1e-9 : 1e-4;
  EXPECT_NEAR((p.ship_W.translation() - ship.position_m).norm(), 0.0, tol_m);
  EXPECT_NEAR((p.vehicle_W.translation() - vehicle.position_m).norm(), 0.0, tol_m);
  EXPECT_NEAR(p.towpoint_W.z(), s.towpoint_z_m, tol_m);
  // Attitudes: the Euler angles of the sample give back the bodies' orientation (the degrees'
  // round trip is exact to 1e-12; a float quaternion is unit only to a few 1.2e-7).
  const double tol_r = TOWSIM_BULLET_DOUBLE ? 1e-10 : 1e-5;
  EXPECT_LT((p.ship_W.linear() - ship.orientation.normalized().toRotationMatrix()).norm(), tol_r);
  EXPECT_LT((p.vehicle_W.linear() - vehicle.orientation.normalized().toRotationMatrix()).norm(),
            tol_r);
  // The sea drawn at the ship is the sea the simulation reports there (the same function).
  EXPECT_NEAR(view.Elevation(s.ship_x_m, s.ship_y_m, s.t_s), s.wave_at_ship_m, 1e-12);
  // The weight on its slider: Bullet holds it there to its constraint error (measured 2e-6 m;
  // 1 mm is a tenth of the drawn block's smallest size, 8 cm).
  const BodyState weight = sim.StateOf(Body::kWeight);
  const double off = (p.weight_W.translation() - weight.position_m).norm();
  std::printf("weight drawn %.2e m from the simulated one\n", off);
  EXPECT_LT(off, 1e-3);
}

TEST(SixDofPose, FollowsTheAttitudeConventions) {
  const SystemView view(SixDof());
  const Eigen::Vector3d cg(30.0, 2.0, view.ship_equilibrium_z_m() + 0.05);
  const Eigen::Vector3d bow(4.5, 0.0, 0.0), port(0.0, 1.0, 0.0);
  Sample s = HandSample();
  // Yaw 30° to port (counter-clockwise from above) and roll 10° starboard down: R_z(ψ) R_x(φ),
  // written out. The bow turns toward +y; the port side rises by sin φ and turns with the yaw.
  s.ship_yaw_deg = 30.0;
  s.ship_roll_deg = 10.0;
  SystemPose p = view.PoseOf(s);
  const double c = std::cos(30 * kDeg), sn = std::sin(30 * kDeg);
  const double cr = std::cos(10 * kDeg), sr = std::sin(10 * kDeg);
  EXPECT_LT((p.ship_W * bow - (cg + Eigen::Vector3d(4.5 * c, 4.5 * sn, 0.0))).norm(), 1e-12);
  EXPECT_LT((p.ship_W * port - (cg + Eigen::Vector3d(-sn * cr, c * cr, sr))).norm(), 1e-12);
  // Pitch 5° nose up: the bow rises.
  s.ship_yaw_deg = s.ship_roll_deg = 0.0;
  s.ship_pitch_deg = 5.0;
  p = view.PoseOf(s);
  const Eigen::Vector3d up(4.5 * std::cos(5 * kDeg), 0.0, 4.5 * std::sin(5 * kDeg));
  EXPECT_LT((p.ship_W * bow - (cg + up)).norm(), 1e-12);
  // The vehicle: 21 m behind and 3 m to starboard of the towing point, at its own depth.
  EXPECT_LT((p.vehicle_W.translation() - (p.towpoint_W + Eigen::Vector3d(-21.0, -3.0, 0.0)))
                .head<2>()
                .norm(),
            1e-12);
  EXPECT_EQ(p.vehicle_W.translation().z(), -15.0);
}

TEST(SixDofPose, IsThePlanarPoseOnThePlane) {
  // A 6-DOF sample with no lateral motion draws as the planar model draws the same state (its
  // own 2-D arithmetic): to round-off.
  SceneDef planar_scene = SixDof();
  planar_scene.simulation.motion = Motion::kPlanar;
  planar_scene.waves.ramp_time_s = 0.0;
  const SystemView planar(planar_scene), six(SixDof());
  Sample s = HandSample();
  s.ship_y_m = s.vehicle_y_m = 0.0;
  s.ship_x_m = planar_scene.ship.speed_mps * s.t_s;
  s.ship_pitch_deg = 1.5;
  s.vehicle_pitch_deg = -2.0;
  const SystemPose a = planar.PoseOf(s), b = six.PoseOf(s);
  for (const auto& [x, y] : {std::pair{a.ship_W, b.ship_W}, std::pair{a.vehicle_W, b.vehicle_W},
                             std::pair{a.weight_W, b.weight_W}}) {
    EXPECT_LT((x.matrix() - y.matrix()).norm(), 1e-12);
  }
  EXPECT_LT((a.attach_W - b.attach_W).norm(), 1e-12);
}

TEST(SixDofCable, HangsInTheVerticalPlaneThroughItsEnds) {
  const SystemView view(SixDof());
  const SystemPose p = view.PoseOf(HandSample());
  const std::vector<Eigen::Vector3d> c = view.CableShape(p, 40);
  ASSERT_EQ(c.size(), 40u);
  // Ends: the catenary's solver tolerance (1e-10 of 26.5 m) and the plane's round-off.
  EXPECT_LT((c.front() - p.towpoint_W).norm(), 1e-8);
  EXPECT_LT((c.back() - p.attach_W).norm(), 1e-8);
  // Every point in the vertical plane through the ends, below the chord (a weighted cable).
  const Eigen::Vector3d chord = p.attach_W - p.towpoint_W;
  const Eigen::Vector2d across = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
  for (std::size_t i = 1; i + 1 < c.size(); ++i) {
    const Eigen::Vector3d d = c[i] - p.towpoint_W;
    EXPECT_NEAR(across.dot(d.head<2>()), 0.0, 1e-9) << "point " << i;
    const double f = d.head<2>().norm() / chord.head<2>().norm();
    EXPECT_LT(c[i].z(), p.towpoint_W.z() + f * chord.z()) << "point " << i;
  }
  // Lumped-cable nodes without their y (x relative to the towing point, z absolute: a 6-DOF
  // cable_nodes.csv of an older towsim) go on that plane too.
  const std::vector<Eigen::Vector2d> rel = {
      {chord.x(), p.attach_W.z()}, {0.5 * chord.x(), -9.0}, {0.0, p.towpoint_W.z()}};
  const SystemPose q = view.PoseOf(HandSample(), rel);
  ASSERT_EQ(q.cable_nodes_W.size(), 3u);
  EXPECT_LT((q.cable_nodes_W[0] - p.attach_W).norm(), 1e-12);
  EXPECT_LT((q.cable_nodes_W[2] - p.towpoint_W).norm(), 1e-12);
  EXPECT_NEAR(q.cable_nodes_W[1].y(), p.towpoint_W.y() + 0.5 * chord.y(), 1e-12);
}

// The reference scene in 6-DOF in bow-quartering seas and a 0.3 m/s current from starboard,
// with the lumped cable, its towing point 0.5 m to port of the ship's centre plane: a cable
// whose nodes leave the vertical plane through its ends.
SceneDef LumpedInCrossCurrent() {
  SceneDef scene = SixDof(135.0);
  scene.cable.model = CableModel::kLumped;
  scene.current.velocity_mps = {0.0, 0.3, 0.0};
  scene.ship.towpoint_y_B_m = 0.5;
  return scene;
}

// How far the drawn cable gets from the vertical plane through its two ends [m].
double FarthestFromTheEndsPlane(const std::vector<Eigen::Vector3d>& line) {
  const Eigen::Vector3d chord = line.back() - line.front();
  const Eigen::Vector2d across = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
  double farthest = 0.0;
  for (const Eigen::Vector3d& q : line) {
    farthest = std::max(farthest, std::abs(across.dot((q - line.front()).head<2>())));
  }
  return farthest;
}

TEST(SixDofCable, LumpedNodesOfALiveSceneAreDrawnAtTheirThreeDimensionalPlaces) {
  // As `towsim render SCENE` takes them: SimulateStatesAt's nodes at the frame's step.
  const SceneDef scene = LumpedInCrossCurrent();
  const SystemView view(scene);
  const std::vector<FrameState> states = SimulateStatesAt(scene, {15.0});
  ASSERT_EQ(states.size(), 1u);
  const SystemPose p = view.PoseOf(states[0].sample, states[0].cable_nodes);
  const std::vector<Eigen::Vector3d> line = view.CableShape(p, 48);
  Simulation sim(scene);
  for (int i = 0; i < 1500; ++i) ASSERT_TRUE(sim.Step().ok());
  const std::span<const Eigen::Vector3d> w = sim.LumpedCableNodes3_W();
  ASSERT_EQ(line.size(), w.size());
  // x and y go through the pose's towing point, which is the simulation's to the round-off of
  // the pose (as in AgreesWithTheSimulation: 1e-12 m in double, ~1e-5 m for single-precision
  // Bullet's ~100 m state); z is the node's own.
  const double tol = TOWSIM_BULLET_DOUBLE ? 1e-9 : 1e-4;
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_LT((line[i] - w[w.size() - 1 - i]).norm(), tol) << "node " << i;
    EXPECT_EQ(line[i].z(), w[w.size() - 1 - i].z()) << "node " << i;
  }
  // The ends are the drawn bodies' attachment points (the towing point off the centre plane).
  EXPECT_LT((line.front() - p.towpoint_W).norm(), tol);
  EXPECT_LT((line.back() - p.attach_W).norm(), tol);
  // And the cable is really off the plane the drawing without y put it on (there to 1e-12 m):
  // the current bows it sideways by 0.019 m at 15 s (measured, double Bullet); 0.01 m is 100
  // times the single-precision tolerance above.
  const double off = FarthestFromTheEndsPlane(line);
  std::printf("lumped cable up to %.3f m off the vertical plane through its ends\n", off);
  EXPECT_GT(off, 0.01);
}

TEST(SixDofCable, LumpedNodesFromARunAreDrawnAtTheirY) {
  // As `towsim render --from-run` takes them: the run's timeseries.csv and cable_nodes.csv (with
  // y, a 6-DOF run), at a row's time.
  const SceneDef scene = LumpedInCrossCurrent();
  SceneDef run = scene;
  run.simulation.duration_s = 15.0;
  const std::string dir =
      (std::filesystem::temp_directory_path() / "towsim_render_six_dof_nodes").string();
  ASSERT_TRUE(study::RunScene(run, {dir, {}, {}}).completed);
  bool with_y = false;
  const std::vector<CableNodesRow> rows = ReadCableNodes(dir + "/cable_nodes.csv", &with_y);
  EXPECT_TRUE(with_y);
  const SystemView view(scene);
  const SystemPose p = view.PoseOf(InterpolateSample(ReadRunSamples(dir + "/timeseries.csv"), 15.0),
                                   InterpolateCableNodes(rows, 15.0), with_y);
  Simulation sim(scene);
  for (int i = 0; i < 1500; ++i) ASSERT_TRUE(sim.Step().ok());
  const std::span<const Eigen::Vector3d> w = sim.LumpedCableNodes3_W();
  ASSERT_EQ(p.cable_nodes_W.size(), w.size());
  // The files' 9 significant digits: ≤ 5e-8 m on each node's relative x, y, z (|x| < 30 m) and
  // on the ship's x and y that place the towing point (~30 m), 2e-10 rad on its angles (at
  // 4.5 m): 1e-6 m covers their sum. Single-precision Bullet: the pose's round-off, as above.
  const double tol = TOWSIM_BULLET_DOUBLE ? 1e-6 : 1e-4;
  double widest_y = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_LT((p.cable_nodes_W[i] - w[i]).norm(), tol) << "node " << i;
    widest_y = std::max(widest_y, std::abs(w[i].y() - w.back().y()));
  }
  // The nodes' y is their own, not the towing point's (which a file without y would give):
  // the current has carried the vehicle's end 2.4 m to the side of it at 15 s (measured).
  std::printf("nodes up to %.3f m to the side of the towing point\n", widest_y);
  EXPECT_GT(widest_y, 1.0);
  std::filesystem::remove_all(dir);
}

TEST(SixDofPose, BodyPointsOffTheCentrePlane) {
  // ship.towpoint: [-4.5, 0.5, -0.69] and vehicle.attach: [0.2, -0.1, 0.4].
  SceneDef scene = SixDof(135.0);
  scene.ship.towpoint_y_B_m = 0.5;
  scene.vehicle.attach_y_B_m = -0.1;
  const SystemView view(scene);
  const Eigen::Vector2d tp = scene.ship.towpoint_B, at = scene.vehicle.attach_B;
  // By hand: the ship yawed 30° to port, level: P_s = CG + R_z(30°) (x_B, 0.5, z_B).
  Sample s = HandSample();
  s.ship_yaw_deg = 30.0;
  const SystemPose h = view.PoseOf(s);
  const double c = std::cos(30 * kDeg), sn = std::sin(30 * kDeg);
  const Eigen::Vector3d cg = h.ship_W.translation();
  EXPECT_LT(
      (h.towpoint_W - (cg + Eigen::Vector3d(tp.x() * c - 0.5 * sn, tp.x() * sn + 0.5 * c, tp.y())))
          .norm(),
      1e-12);
  // Against the simulation, 15 s into bow-quartering seas: the body points turned by the
  // bodies' simulated orientations, and the drawn catenary ends there (the pose's round-off as
  // in AgreesWithTheSimulation, and the catenary's solver tolerance, 1e-10 of 26.5 m).
  Simulation sim(scene);
  for (int i = 0; i < 1500; ++i) ASSERT_TRUE(sim.Step().ok());
  const SystemPose p = view.PoseOf(sim.CurrentSample());
  const BodyState ship = sim.StateOf(Body::kShip), vehicle = sim.StateOf(Body::kVehicle);
  const Eigen::Vector3d ps =
      ship.position_m + ship.orientation.normalized() * Eigen::Vector3d(tp.x(), 0.5, tp.y());
  const Eigen::Vector3d pt =
      vehicle.position_m + vehicle.orientation.normalized() * Eigen::Vector3d(at.x(), -0.1, at.y());
  const double tol = TOWSIM_BULLET_DOUBLE ? 1e-8 : 1e-4;
  EXPECT_LT((p.towpoint_W - ps).norm(), tol);
  EXPECT_LT((p.attach_W - pt).norm(), tol);
  const std::vector<Eigen::Vector3d> line = view.CableShape(p, 48);
  EXPECT_LT((line.front() - ps).norm(), tol);
  EXPECT_LT((line.back() - pt).norm(), tol);
  // The towing point is half a metre to port of the centre line, turned by the roll and yaw.
  const Eigen::Vector3d on_plane =
      ship.position_m + ship.orientation.normalized() * Eigen::Vector3d(tp.x(), 0.0, tp.y());
  EXPECT_NEAR((p.towpoint_W - on_plane).norm(), 0.5, tol);
}

TEST(SixDofModels, SurfacesOffTheCentrePlaneAndVerticalFins) {
  // A pair of canards at y_B = ±0.4 and a vertical fin on top at 5° incidence.
  SceneDef scene = SixDof();
  std::vector<hydro::LiftingSurfaceDef>& surfaces = scene.vehicle.hull.surfaces;
  hydro::LiftingSurfaceDef canard = surfaces.back();
  canard.area_m2 = 0.02;
  canard.span_m = 0.2;
  canard.center_B = {0.6, 0.0};
  for (double y : {0.4, -0.4}) {
    canard.center_y_B_m = y;
    surfaces.push_back(canard);
  }
  hydro::LiftingSurfaceDef fin = canard;
  fin.orientation = hydro::SurfaceOrientation::kVertical;
  fin.area_m2 = 0.06;
  fin.span_m = 0.3;
  fin.center_B = {-0.8, 0.35};
  fin.center_y_B_m = 0.0;
  fin.incidence_rad = 5.0 * kDeg;
  surfaces.push_back(fin);
  const SystemModels models = MakeSystemModels(scene);
  const VisualMesh& wings = *models.vehicle_wings;
  ASSERT_EQ(wings.positions.size(), 24 * surfaces.size());  // a box of 6 faces × 4 per plate
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const hydro::LiftingSurfaceDef& d = surfaces[k];
    const bool vertical = d.orientation == hydro::SurfaceOrientation::kVertical;
    const Eigen::Vector3d ac(d.center_B.x(), d.center_y_B_m, d.center_B.y());
    // The plate's own axes: chord along x_B turned by the incidence (about y_B for a horizontal
    // surface, leading edge up; about z_B for a fin, leading edge toward its normal +y_B).
    const Eigen::Matrix3d r =
        vertical ? Eigen::AngleAxisd(d.incidence_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix()
                 : Eigen::AngleAxisd(-d.incidence_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Eigen::AlignedBox3d box;  // in the plate's axes, from the aerodynamic centre
    for (std::size_t i = 24 * k; i < 24 * (k + 1); ++i) {
      box.extend(r.transpose() * (wings.positions[i].cast<double>() - ac));
    }
    const double chord = d.area_m2 / d.span_m;
    const Eigen::Vector3d size =
        vertical ? Eigen::Vector3d(chord, 0.03, d.span_m) : Eigen::Vector3d(chord, d.span_m, 0.03);
    // The vertices are floats: 6e-8 of coordinates under 1 m.
    EXPECT_LT((box.sizes() - size).norm(), 1e-6) << "surface " << k;
    EXPECT_LT((box.center() - Eigen::Vector3d(-chord / 4.0, 0.0, 0.0)).norm(), 1e-6)
        << "surface " << k;
  }
  // The fin stands up: its span is its height, and it is narrower than 5 cm across (its 3 cm
  // thickness and 0.2 m chord turned 5°: 0.047 m), where a horizontal plate would be 0.3 m.
  Eigen::AlignedBox3d fin_box;
  for (std::size_t i = 24 * (surfaces.size() - 1); i < wings.positions.size(); ++i) {
    fin_box.extend(wings.positions[i].cast<double>());
  }
  EXPECT_NEAR(fin_box.sizes().z(), 0.3, 1e-6);
  EXPECT_LT(fin_box.sizes().y(), 0.05);
}

TEST(SixDofSea, SurfaceIsTheThreeDimensionalSeaAcrossTheBeam) {
  const SceneDef head = SixDof(180.0), beam = SixDof(90.0);
  const SystemModels models = MakeSystemModels(head);
  const Sample s = HandSample();
  for (const SceneDef* scene : {&head, &beam}) {
    const SystemView view(*scene);
    const SystemPose p = view.PoseOf(s);
    const VisualScene v = BuildVisualScene(
        view, models, p, MakeCamera(view, p, CameraKind::kSide, 16.0 / 9.0), 320, 180, {});
    const SurfaceGrid& g = v.water.grid;
    ASSERT_GE(g.nx, 2);
    ASSERT_GE(g.ny, 2);
    EXPECT_TRUE(v.water.profile.empty());
    // The grid is the 3-D sea at its samples, and spans the 16 m box around the ship's y.
    EXPECT_NEAR(g.y0_m, s.ship_y_m - 8.0, 1e-12);
    EXPECT_NEAR(g.y1_m(), s.ship_y_m + 8.0, 1e-9);
    double widest = 0.0;  // the largest range of η across y at one x
    for (int i = 0; i < g.nx; i += 7) {
      double lo = 1e9, hi = -1e9;
      for (int j = 0; j < g.ny; ++j) {
        const double eta = g.At(i, j);
        EXPECT_EQ(eta, view.waves3().Elevation(g.x0_m + i * g.dx_m, g.y0_m + j * g.dy_m, s.t_s));
        lo = std::min(lo, eta);
        hi = std::max(hi, eta);
      }
      widest = std::max(widest, hi - lo);
    }
    const double zeta = 0.25 * hydro::DirectionalSea::RampFactor(s.t_s, scene->waves.ramp_time_s);
    if (scene == &head) {
      EXPECT_EQ(widest, 0.0);  // head seas: exactly the same at every y (hydro/directional_sea.h)
    } else {
      // Beam seas: 16 m across a 36 m wave is 160° of phase, over which a cosine varies by at
      // least 1 − cos 80° = 0.83 of its amplitude wherever the arc lies.
      EXPECT_GT(widest, 0.8 * zeta);
    }
  }
}

// Rendered pictures (OSMesa), 640 × 360 so the 9 m hull is ~100 pixels long in the top view.
constexpr int kW = 640, kH = 360;

// The pixels where two images differ: their count, centroid (column, row) and the direction of
// their long axis from the second moments, in degrees counter-clockwise from the +column axis
// with rows counted upward (so that in the top view it is the angle from +x toward +y).
struct Blob {
  int count = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double axis_deg = 0.0;
};
Blob DiffBlob(const Image& a, const Image& b) {
  Blob blob;
  std::vector<Eigen::Vector2d> px;
  for (int r = 0; r < a.height; ++r) {
    for (int c = 0; c < a.width; ++c) {
      const std::uint8_t *p = a.Pixel(c, r), *q = b.Pixel(c, r);
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) px.emplace_back(c + 0.5, r + 0.5);
    }
  }
  blob.count = static_cast<int>(px.size());
  if (px.empty()) return blob;
  for (const Eigen::Vector2d& q : px) blob.centroid += q / px.size();
  double m20 = 0, m02 = 0, m11 = 0;
  for (const Eigen::Vector2d& q : px) {
    const double u = q.x() - blob.centroid.x(), v = -(q.y() - blob.centroid.y());
    m20 += u * u;
    m02 += v * v;
    m11 += u * v;
  }
  blob.axis_deg = 0.5 * std::atan2(2.0 * m11, m20 - m02) / kDeg;
  return blob;
}

// The scene of a pose seen by a camera, without overlay text.
VisualScene SceneOf(const SystemView& view, const SystemModels& models, const SystemPose& p,
                    CameraKind kind) {
  return BuildVisualScene(view, models, p, MakeCamera(view, p, kind, double(kW) / kH), kW, kH, {});
}

TEST(TopView, ShowsXToTheRightAndPortUp) {
  const SystemView view(SixDof());
  const SystemPose p = view.PoseOf(HandSample());
  const VisualScene v = SceneOf(view, MakeSystemModels(view.scene()), p, CameraKind::kTop);
  const Eigen::Vector3d o = p.ship_W.translation();
  const Eigen::Vector2d at = *ProjectToPixel(v, o);
  const Eigen::Vector2d ahead = *ProjectToPixel(v, o + Eigen::Vector3d(5, 0, 0));
  const Eigen::Vector2d port = *ProjectToPixel(v, o + Eigen::Vector3d(0, 5, 0));
  EXPECT_GT(ahead.x() - at.x(), 10.0);
  EXPECT_NEAR(ahead.y(), at.y(), 1e-6);
  EXPECT_LT(port.y() - at.y(), -10.0);  // rows count down: port is up
  EXPECT_NEAR(port.x(), at.x(), 1e-6);
  // The whole system is in the picture: the ship and the vehicle.
  for (const Eigen::Vector3d& q : {o, Eigen::Vector3d(p.vehicle_W.translation())}) {
    const Eigen::Vector2d px = *ProjectToPixel(v, q);
    EXPECT_TRUE(px.x() > 0 && px.x() < kW && px.y() > 0 && px.y() < kH) << q.transpose();
  }
}

TEST(TopView, ShowsTheHullTurnedByItsYaw) {
  const SystemView view(SixDof());
  const SystemModels models = MakeSystemModels(view.scene());
  const hydro::StripBodyDef& hull = view.scene().ship.hull;
  OsMesaRenderer r(kW, kH);
  for (double yaw : {0.0, 30.0, -30.0, 75.0}) {
    Sample s = HandSample();
    s.ship_yaw_deg = yaw;
    const SystemPose p = view.PoseOf(s);
    VisualScene with = SceneOf(view, models, p, CameraKind::kTop);
    with.lines.clear();  // the cable would cover a strip of the hull in one image only
    VisualScene without = with;
    without.meshes.erase(without.meshes.begin(), without.meshes.begin() + 2);  // hull, deckhouse
    const Blob b = DiffBlob(r.Render(BuildDrawList(with)), r.Render(BuildDrawList(without)));
    // Expected, from the sample by hand: the hull's centre at the CG plus its body offset turned
    // by the yaw; its long axis at the yaw in the picture (+x right, +y up).
    const double c = std::cos(yaw * kDeg), sn = std::sin(yaw * kDeg);
    const Eigen::Vector3d centre(
        s.ship_x_m + c * hull.hull_center_B.x(), s.ship_y_m + sn * hull.hull_center_B.x(),
        view.ship_equilibrium_z_m() + s.ship_heave_m + hull.hull_center_B.y());
    const Eigen::Vector2d expected = *ProjectToPixel(with, centre);
    std::printf("yaw %5.1f deg: %d pixels, axis %6.2f deg, centroid off by %.2f px\n", yaw, b.count,
                b.axis_deg, (b.centroid - expected).norm());
    // The 9 × 2 m box covers ~4000 pixels from above (measured 4100-4800); a hull drawn
    // elsewhere or not at all would leave far fewer than the 1500 asked.
    EXPECT_GT(b.count, 1500);
    // The axis of a rasterised rectangle ~60 px wide and ~250 px long is its own to a few tenths
    // of a degree (the staircase edges; measured 0.2°); perspective scales the deck 1.1 m above
    // the centre and the keel below it about the picture's centre, which keeps directions: 1°.
    EXPECT_NEAR(b.axis_deg, yaw, 1.0);
    // The centroid: that perspective makes the deck up to 1.1/60 larger than the keel about the
    // picture's centre, ~150 px away: a shift of up to 3 px.
    EXPECT_LT((b.centroid - expected).norm(), 3.0);
  }
}

// The world point on the calm surface z = 0 that pixel (column, row)'s centre sees.
Eigen::Vector3d OnCalmSurface(const VisualScene& v, double col, double row) {
  const double aspect = double(v.width_px) / v.height_px;
  const Eigen::Matrix4d inv =
      (ProjectionMatrix(v.camera, aspect) * ViewMatrix(v.camera, Eigen::Vector3d::Zero()))
          .inverse();
  const Eigen::Vector4d ndc(2.0 * col / v.width_px - 1.0, 1.0 - 2.0 * row / v.height_px, 0.5, 1.0);
  const Eigen::Vector4d h = inv * ndc;
  const Eigen::Vector3d p = h.head<3>() / h.w(), e = v.camera.eye_W;
  return e + (p - e) * (-e.z() / (p.z() - e.z()));
}

TEST(TopView, ShowsTheWaveCrestsWhereTheyAre) {
  const SystemModels models = MakeSystemModels(SixDof());
  OsMesaRenderer r(kW, kH);
  Sample s = HandSample();
  s.t_s = 40.0;  // after the 30 s ramp: full waves
  for (double heading : {90.0, 180.0, 135.0}) {
    const SystemView view(SixDof(heading));
    const SystemPose p = view.PoseOf(s);
    VisualScene v = SceneOf(view, models, p, CameraKind::kTop);
    v.meshes.clear();  // water alone
    v.lines.clear();
    const Image img = r.Render(BuildDrawList(v));
    // Every 8th pixel: its brightness and the sea's η where it looks, computed here from the
    // 3-D sea (not from the picture's grid).
    std::vector<double> bright, eta;
    double widest_column = 0.0;  // the largest brightness range down one column (across y)
    for (int c = 4; c < kW; c += 8) {
      double lo = 1e9, hi = -1e9;
      for (int row = 4; row < kH; row += 8) {
        const std::uint8_t* px = img.Pixel(c, row);
        const double b = px[0] + px[1] + px[2];
        const Eigen::Vector3d q = OnCalmSurface(v, c + 0.5, row + 0.5);
        bright.push_back(b);
        eta.push_back(view.waves3().Elevation(q.x(), q.y(), s.t_s));
        lo = std::min(lo, b);
        hi = std::max(hi, b);
      }
      widest_column = std::max(widest_column, hi - lo);
    }
    double mb = 0, me = 0;
    for (std::size_t i = 0; i < bright.size(); ++i) mb += bright[i] / bright.size();
    for (std::size_t i = 0; i < eta.size(); ++i) me += eta[i] / eta.size();
    double sbe = 0, sbb = 0, see = 0;
    for (std::size_t i = 0; i < bright.size(); ++i) {
      sbe += (bright[i] - mb) * (eta[i] - me);
      sbb += (bright[i] - mb) * (bright[i] - mb);
      see += (eta[i] - me) * (eta[i] - me);
    }
    const double correlation = sbe / std::sqrt(sbb * see);
    std::printf("heading %.0f deg: brightness-η correlation %.3f, widest column range %.0f\n",
                heading, correlation, widest_column);
    // Crests are drawn brighter (WaterVolume::crest_brightness): the picture's brightness
    // follows η. The slope shading, a quarter wave out of phase, is a tenth of it (slopes
    // kζ = 0.04): a correlation above 0.9.
    EXPECT_GT(correlation, 0.9);
    if (heading == 180.0) {
      // Head seas: the same at every y, so the same colour down a column (the rasteriser's
      // interpolation of equal vertex values: 1 level per channel).
      EXPECT_LE(widest_column, 3.0);
    } else {
      // Beam and bow-quartering seas vary across y: the ±30 % crest brightness of a surface
      // colour ~150 levels summed over the channels, seen through alpha 0.55: tens of levels.
      EXPECT_GT(widest_column, 20.0);
    }
  }
}

TEST(CableView, SeesTheVehicleLargeAtTheCentre) {
  const SystemView view(SixDof());
  const SystemModels models = MakeSystemModels(view.scene());
  Sample s = HandSample();
  s.vehicle_roll_deg = 10.0;
  s.vehicle_yaw_deg = -5.0;
  const SystemPose p = view.PoseOf(s);
  OsMesaRenderer r(kW, kH);
  const auto vehicle_blob = [&](CameraKind kind) {
    const VisualScene with = SceneOf(view, models, p, kind);
    VisualScene without = with;
    without.meshes.erase(without.meshes.begin() + 2, without.meshes.end());  // wings, weight, hull
    return DiffBlob(r.Render(BuildDrawList(with)), r.Render(BuildDrawList(without)));
  };
  const Blob cable = vehicle_blob(CameraKind::kCable), side = vehicle_blob(CameraKind::kSide);
  std::printf("vehicle: %d pixels in the cable view, %d in the side view; centroid (%.1f, %.1f)\n",
              cable.count, side.count, cable.centroid.x(), cable.centroid.y());
  // The camera looks at O_2, ~0.1 m from the middle of the drawn vehicle: at ~49 px/m, within
  // 5 % of the picture's height (18 px) of its centre.
  EXPECT_LT((cable.centroid - Eigen::Vector2d(kW / 2.0, kH / 2.0)).norm(), 0.05 * kH);
  // Scale: the side view frames ~55 m over 640 px (12 px/m), the cable view's 15° at ~28 m is
  // 7.4 m over 360 px (49 px/m): 4× in length, 17× in area, less the foreshortening of a
  // vehicle seen from ~40° above (its length × 0.64): at least 5 times the side view's pixels.
  EXPECT_GT(cable.count, 5 * side.count);
  EXPECT_GT(side.count, 0);
}

}  // namespace
}  // namespace towsim::render
