// End-to-end runs of short scenes: the files, their columns, sensible motion, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/simulation.h"
#include "towsim/study/runner.h"

namespace towsim {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("towsim_test_" + name);
  fs::remove_all(p);
  return p;
}

[[maybe_unused]] uint64_t Fnv1a(const std::string& s) {  // used by the double build only
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

SceneDef Short(double duration) {
  SceneDef s = DefaultScene();
  s.name = "short";
  s.simulation.duration_s = duration;
  s.controller.schedule = {{10.0, -15.0}};
  return s;
}

TEST(Run, WritesTheThreeFilesWithTheDocumentedColumns) {
  const fs::path dir = TempDir("files");
  const study::RunResult r = study::RunScene(Short(20.0), {dir.string(), {}, {}});
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.rows, 201);  // t = 0 and one row per 0.1 s
  const std::string csv = Read(dir / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header,
            "t_s,ship_heave_m,ship_pitch_deg,wave_at_ship_m,towpoint_z_m,vehicle_x_m,vehicle_z_m,"
            "vehicle_pitch_deg,weight_pos_m,weight_moment_Nm,vehicle_lift_N,vehicle_drag_N,"
            "tension_towpoint_N,tension_vehicle_N,target_z_m,weight_command_mps,measured_z_m,"
            "ship_x_m,ship_y_m,ship_roll_deg,ship_yaw_deg,vehicle_y_m,vehicle_roll_deg,"
            "vehicle_yaw_deg");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 202);
  const std::string summary = Read(dir / "summary.json");
  EXPECT_NE(summary.find("\"complete\": true"), std::string::npos);
  EXPECT_NE(summary.find("\"stage_1\""), std::string::npos);
  EXPECT_NE(summary.find("\"warnings\": [],"), std::string::npos);  // the reference wave is gentle
  // The 6-DOF columns' stage figures are there; in the planar model roll and yaw are zero.
  EXPECT_NE(summary.find("\"ship_yaw_deg\": {\"mean\": 0, \"amplitude\": 0,"), std::string::npos);
  EXPECT_NE(summary.find("\"vehicle_roll_deg\": {\"mean\": 0,"), std::string::npos);
  // The scene as run loads back to the same scene.
  const SceneDef back = LoadSceneFile((dir / "scene.yaml").string());
  EXPECT_EQ(SceneToYaml(back), SceneToYaml(Short(20.0)));
}

TEST(Run, SummaryCarriesTheSteepWaveWarning) {
  // H 2.5 m at λ 36 m: H/λ = 1/14.4, beyond the 1/20 where Airy theory loses accuracy.
  SceneDef s = Short(2.0);
  s.waves.height_m = 2.5;
  const fs::path dir = TempDir("steep");
  ASSERT_TRUE(study::RunScene(s, {dir.string(), {}, {}}).completed);
  EXPECT_NE(Read(dir / "summary.json").find("\"warnings\": [\"waves: a steep wave, H/λ = 0.06944"),
            std::string::npos);
}

TEST(Run, MotionIsPhysicallySensible) {
  // 60 s of the reference scene without control: the ship heaves with the encounter period
  // (λ/(c + U) = 3.576 s) about its calm draft, the vehicle hangs behind and well below the
  // towing point on a nearly taut cable.
  SceneDef s = Short(60.0);
  s.controller.enabled = false;
  Simulation sim(s);
  std::vector<double> t, heave;
  Sample last;
  for (int i = 0; i < 6000; ++i) {
    ASSERT_TRUE(sim.Step().ok());
    last = sim.CurrentSample();
    if (last.t_s >= 20.0) {
      t.push_back(last.t_s);
      heave.push_back(last.ship_heave_m);
    }
  }
  double up = 0, first = 0, lastc = 0;
  int n = 0;
  for (size_t i = 1; i < heave.size(); ++i) {
    if (heave[i - 1] < 0 && heave[i] >= 0) {
      up = t[i];
      if (n == 0) first = up;
      lastc = up;
      ++n;
    }
  }
  ASSERT_GE(n, 5);
  // Period from up-crossings of zero at 0.01 s sampling: within 0.02 s of the encounter period.
  EXPECT_NEAR((lastc - first) / (n - 1), 3.576, 0.02);
  EXPECT_LT(last.vehicle_x_m, -10.0);
  EXPECT_LT(last.vehicle_z_m, -10.0);
  EXPECT_GT(last.vehicle_z_m, -26.5);
  const double chord = std::hypot(last.vehicle_x_m, last.vehicle_z_m - last.towpoint_z_m);
  EXPECT_GT(chord, 0.95 * 26.5);
  EXPECT_GT(last.tension_towpoint_N, last.tension_vehicle_N);  // the cable's weight
}

TEST(Run, SameSceneSameBytes) {
  const fs::path a = TempDir("det_a"), b = TempDir("det_b");
  ASSERT_TRUE(study::RunScene(Short(12.0), {a.string(), {}, {}}).completed);
  ASSERT_TRUE(study::RunScene(Short(12.0), {b.string(), {}, {}}).completed);
  const std::string csv = Read(a / "timeseries.csv");
  EXPECT_EQ(csv, Read(b / "timeseries.csv"));
  EXPECT_EQ(Read(a / "summary.json"), Read(b / "summary.json"));
  // Pinned hash of the reference short run. It changes whenever the physics or the output
  // format changes on purpose: then update it in the same commit and say why. It is the
  // double-precision build's: single-precision Bullet rounds differently (the runs above must
  // still agree with each other). Last changed when the 3-D columns (ship_x_m … vehicle_yaw_deg,
  // issue 16) were added: the first 17 columns of the 400 s reference run are byte for byte those
  // of the build before (checked with `cmp` against that build's CLI output); in the planar
  // model ship_x_m is U t and the other new columns are 0. Before that, when measured_z_m was
  // added, and when the clock got one writer.
#if TOWSIM_BULLET_DOUBLE
  EXPECT_EQ(Fnv1a(csv), 0x47ffeb73bdfc10a2ull) << std::hex << "hash is 0x" << Fnv1a(csv);
#endif
}

TEST(Run, StopRequestKeepsWholeRowsAndMarksTheSummary) {
  const fs::path dir = TempDir("stop");
  int polls = 0;
  const study::RunResult r =
      study::RunScene(Short(20.0), {dir.string(), {}, [&] { return ++polls > 500; }});
  EXPECT_FALSE(r.completed);
  const std::string csv = Read(dir / "timeseries.csv");
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1 + 50);  // header, t = 0, 5 s
  EXPECT_NE(Read(dir / "summary.json").find("\"complete\": false"), std::string::npos);
}

// Splits a CSV text into rows of fields (no quoting in towsim's files).
std::vector<std::vector<std::string>> CsvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string>& row = rows.emplace_back(1);
    for (char c : line) {
      if (c == ',') {
        row.emplace_back();
      } else {
        row.back() += c;
      }
    }
  }
  return rows;
}

// A lumped-cable run of `s` into a fresh folder: its timeseries.csv as rows of fields, and its
// cable_nodes.csv as text.
struct LumpedRun {
  std::vector<std::vector<std::string>> ts;
  std::string nodes_text;
};
LumpedRun RunLumped(const SceneDef& s, const std::string& name) {
  const fs::path dir = TempDir(name);
  EXPECT_TRUE(study::RunScene(s, {dir.string(), {}, {}}).completed);
  return {CsvRows(Read(dir / "timeseries.csv")), Read(dir / "cable_nodes.csv")};
}

TEST(Run, LumpedCableWritesItsNodesRowForRowWithTheTimeseries) {
  SceneDef s = Short(2.0);
  s.cable.model = CableModel::kLumped;
  const LumpedRun run = RunLumped(s, "lumped_nodes");
  const auto& ts = run.ts;
  const std::string& text = run.nodes_text;
  const auto nodes = CsvRows(text);
  // Header: t_s, then x and z of the 21 nodes of 20 segments, node 0 at the vehicle.
  std::string header = "t_s";
  for (int i = 0; i <= 20; ++i)
    header += ",x" + std::to_string(i) + "_m,z" + std::to_string(i) + "_m";
  EXPECT_EQ(text.substr(0, text.find('\n')), header);
  EXPECT_EQ(text.back(), '\n');
  ASSERT_EQ(nodes.size(), ts.size());  // header and 21 rows, 0 to 2 s every 0.1 s
  ASSERT_EQ(nodes.size(), 22u);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(ts[0].begin(), ts[0].end(), name) - ts[0].begin());
  };
  const double ax = s.vehicle.attach_B.x(), az = s.vehicle.attach_B.y();
  for (std::size_t r = 1; r < nodes.size(); ++r) {
    ASSERT_EQ(nodes[r].size(), 43u) << "row " << r;
    EXPECT_EQ(nodes[r][0], ts[r][col("t_s")]);  // the same times, the same text
    // Node 20 is the towing point: x 0 (x is relative to it), z the towpoint_z_m column.
    EXPECT_EQ(nodes[r][41], "0");
    EXPECT_EQ(nodes[r][42], ts[r][col("towpoint_z_m")]);
    // Node 0 is the vehicle's attachment P_t = O_2 + R(pitch) attach_B, within the 9 digits.
    const double th = std::stod(ts[r][col("vehicle_pitch_deg")]) * hydro::kPi / 180.0;
    const double vx = std::stod(ts[r][col("vehicle_x_m")]),
                 vz = std::stod(ts[r][col("vehicle_z_m")]);
    EXPECT_NEAR(std::stod(nodes[r][1]), vx + ax * std::cos(th) - az * std::sin(th), 1e-6);
    EXPECT_NEAR(std::stod(nodes[r][2]), vz + ax * std::sin(th) + az * std::cos(th), 1e-6);
  }
  // The last row is the world's state at 2 s, to the CSV's 9 significant digits.
  Simulation sim(s);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(sim.Step().ok());
  std::vector<Eigen::Vector2d> now;
  study::CableNodesRelativeToTowpoint(sim, &now);
  ASSERT_EQ(now.size(), 21u);
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_NEAR(std::stod(nodes.back()[1 + 2 * i]), now[i].x(), 1e-8 * 30);
    EXPECT_NEAR(std::stod(nodes.back()[2 + 2 * i]), now[i].y(), 1e-8 * 30);
  }
  EXPECT_EQ(now.back().x(), 0.0);
  EXPECT_EQ(sim.LumpedCableNodes_W().size(), 21u);
  ASSERT_EQ(sim.LumpedCableNodes3_W().size(), 21u);
  for (std::size_t i = 0; i < 21; ++i) {
    // The planar view is the 3-D nodes' x and z, and the planar model's y is exactly 0.
    EXPECT_EQ(sim.LumpedCableNodes_W()[i].x(), sim.LumpedCableNodes3_W()[i].x());
    EXPECT_EQ(sim.LumpedCableNodes_W()[i].y(), sim.LumpedCableNodes3_W()[i].z());
    EXPECT_EQ(sim.LumpedCableNodes3_W()[i].y(), 0.0);
  }
}

TEST(Run, SixDofLumpedCableWritesEachNodesYRelativeToTheTowingPoint) {
  // A 6-DOF run in bow-quartering waves and a 0.3 m/s cross current, the towing point 0.5 m
  // off the centre plane: the nodes have a y of their own (the current's drag carries the
  // cable sideways).
  SceneDef s = Short(3.0);
  s.current.velocity_mps = {0.0, 0.3, 0.0};
  s.simulation.motion = Motion::kSixDof;
  s.cable.model = CableModel::kLumped;
  s.waves.heading_rad = 135.0 * hydro::kPi / 180.0;
  s.waves.ramp_time_s = 1.0;
  s.ship.towpoint_y_B_m = 0.5;
  const LumpedRun run = RunLumped(s, "lumped_nodes_6dof");
  const auto& ts = run.ts;
  const std::string& text = run.nodes_text;
  const auto nodes = CsvRows(text);
  // Header: t_s, then x, y and z of the 21 nodes, node 0 at the vehicle.
  std::string header = "t_s";
  for (int i = 0; i <= 20; ++i) {
    const std::string n = std::to_string(i);
    header += ",x" + n + "_m,y" + n + "_m,z" + n + "_m";
  }
  EXPECT_EQ(text.substr(0, text.find('\n')), header);
  ASSERT_EQ(nodes.size(), ts.size());  // header and 31 rows, 0 to 3 s every 0.1 s
  ASSERT_EQ(nodes.size(), 32u);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(ts[0].begin(), ts[0].end(), name) - ts[0].begin());
  };
  for (std::size_t r = 1; r < nodes.size(); ++r) {
    ASSERT_EQ(nodes[r].size(), 64u) << "row " << r;
    EXPECT_EQ(nodes[r][0], ts[r][col("t_s")]);
    // Node 20 is the towing point: x and y 0 (relative to it), z the towpoint_z_m column.
    EXPECT_EQ(nodes[r][61], "0");
    EXPECT_EQ(nodes[r][62], "0");
    EXPECT_EQ(nodes[r][63], ts[r][col("towpoint_z_m")]);
  }
  // The last row is the world's 3-D nodes at 3 s, less the towing point's x and y, to the 9
  // significant digits written (|x| < 30 m, so 30 × 1e-8 m).
  Simulation sim(s);
  for (int i = 0; i < 300; ++i) ASSERT_TRUE(sim.Step().ok());
  const std::span<const Eigen::Vector3d> w = sim.LumpedCableNodes3_W();
  ASSERT_EQ(w.size(), 21u);
  double widest_y = 0.0;  // how far the nodes are from the towing point's y
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Eigen::Vector3d rel(w[i].x() - w.back().x(), w[i].y() - w.back().y(), w[i].z());
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(std::stod(nodes.back()[1 + 3 * i + static_cast<std::size_t>(axis)]), rel[axis],
                  1e-8 * 30)
          << "node " << i << " axis " << axis;
    }
    widest_y = std::max(widest_y, std::abs(rel.y()));
  }
  std::printf("nodes up to %.3f m to the side of the towing point\n", widest_y);
  // The y is really there (a file without it would read 0): the current carries the cable's
  // lower part sideways, 0.83 m at the vehicle's end at 3 s (measured; 0.3 m/s × 3 s is 0.9 m).
  EXPECT_GT(widest_y, 0.3);
  // The 3-D accessor's relative nodes are what the file holds.
  std::vector<Eigen::Vector3d> now;
  study::CableNodesRelativeToTowpoint(sim, &now);
  ASSERT_EQ(now.size(), 21u);
  EXPECT_EQ(now.back(), Eigen::Vector3d(0.0, 0.0, w.back().z()));
  EXPECT_EQ(now[0].y(), w[0].y() - w.back().y());
}

TEST(Run, StoppedLumpedRunKeepsAsManyWholeNodeRowsAsSampleRows) {
  SceneDef s = Short(20.0);
  s.cable.model = CableModel::kLumped;
  const fs::path dir = TempDir("lumped_stop");
  int polls = 0;
  ASSERT_FALSE(study::RunScene(s, {dir.string(), {}, [&] { return ++polls > 55; }}).completed);
  const std::string ts = Read(dir / "timeseries.csv"), nodes = Read(dir / "cable_nodes.csv");
  EXPECT_EQ(nodes.back(), '\n');
  EXPECT_EQ(std::count(nodes.begin(), nodes.end(), '\n'), 1 + 1 + 5);  // header, t = 0, 0.5 s
  EXPECT_EQ(std::count(nodes.begin(), nodes.end(), '\n'), std::count(ts.begin(), ts.end(), '\n'));
}

TEST(Run, CatenaryWritesNoCableNodesAndRemovesAStaleFile) {
  const fs::path dir = TempDir("catenary_nodes");
  fs::create_directories(dir);
  std::ofstream(dir / "cable_nodes.csv") << "t_s,x0_m,z0_m,x1_m,z1_m\n0,0,0,0,0\n";
  ASSERT_TRUE(study::RunScene(Short(1.0), {dir.string(), {}, {}}).completed);
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir / "cable_nodes.csv"));
  Simulation sim(Short(1.0));
  EXPECT_TRUE(sim.LumpedCableNodes_W().empty());
  EXPECT_TRUE(sim.LumpedCableNodes3_W().empty());
}

TEST(Run, UnwritableOutputIsReported) {
  EXPECT_THROW(study::RunScene(Short(1.0), {"/proc/towsim_cannot_write_here", {}, {}}),
               std::runtime_error);
}

}  // namespace
}  // namespace towsim

namespace towsim {
namespace {

// Embedding: several worlds in one process do not share state. Two simulations
// stepped alternately give, bit for bit, what each gives alone.
TEST(Run, InterleavedWorldsAreIndependent) {
  SceneDef a = Short(6.0), b = Short(6.0);
  b.waves.height_m = 1.0;  // a different world, so that any shared state would show
  const auto alone = [](const SceneDef& s) {
    Simulation sim(s);
    for (int i = 0; i < 600; ++i) EXPECT_TRUE(sim.Step().ok());
    return sim.CurrentSample();
  };
  const Sample a_alone = alone(a), b_alone = alone(b);
  Simulation sa(a), sb(b);
  for (int i = 0; i < 600; ++i) {
    EXPECT_TRUE(sa.Step().ok());
    EXPECT_TRUE(sb.Step().ok());
  }
  // Equal values, or both NaN (the target before the schedule starts).
  const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  for (const SampleColumn& c : SampleColumns()) {
    double Sample::*f = c.field;
    EXPECT_TRUE(same(sa.CurrentSample().*f, a_alone.*f));
    EXPECT_TRUE(same(sb.CurrentSample().*f, b_alone.*f));
  }
  EXPECT_NE(a_alone.ship_heave_m, b_alone.ship_heave_m);
}

}  // namespace
}  // namespace towsim
