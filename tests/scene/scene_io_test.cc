// Scene loading: every error names the file, line, column and key; round trips are exact.
#include "towsim/scene/scene_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "towsim/hydro/frames.h"

namespace towsim {
namespace {

std::string ErrorOf(const std::string& yaml, const std::vector<Override>& o = {}) {
  try {
    LoadSceneFromString(yaml, "t.yaml", o);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneIo, EmptySceneGivesDefaults) {
  const SceneDef s = LoadSceneFromString("", "t.yaml");
  EXPECT_DOUBLE_EQ(s.simulation.dt_s, DefaultScene().simulation.dt_s);
  EXPECT_EQ(s.controller.schedule.size(), 3u);
}

TEST(SceneIo, ReadsValuesAndDegrees) {
  const SceneDef s = LoadSceneFromString(
      "waves: {height: 1.5, phase_deg: 90}\n"
      "controller:\n  schedule: [{t: 5, z: -3}]\n",
      "t.yaml");
  EXPECT_DOUBLE_EQ(s.waves.height_m, 1.5);
  EXPECT_NEAR(s.waves.phase_rad, hydro::kPi / 2, 1e-15);
  ASSERT_EQ(s.controller.schedule.size(), 1u);
  EXPECT_DOUBLE_EQ(s.controller.schedule[0].z_m, -3.0);
}

TEST(SceneIo, ErrorsNameFileLineColumnAndKey) {
  EXPECT_EQ(ErrorOf("vehicle:\n  mass_in_air: -3\n"),
            "t.yaml:2:16: vehicle.mass_in_air: must be > 0, got -3");
  EXPECT_EQ(ErrorOf("waves:\n  hieght: 1\n"),
            "t.yaml:2:3: waves.hieght: unknown key; did you mean 'height'?");
  EXPECT_EQ(ErrorOf("waves:\n  height: .nan\n"),
            "t.yaml:2:11: waves.height: must be a number, got NaN");
  EXPECT_EQ(ErrorOf("waves:\n  height: .inf\n"),
            "t.yaml:2:11: waves.height: must be finite, got .inf");
  EXPECT_EQ(ErrorOf("waves:\n  height: abc\n"),
            "t.yaml:2:11: waves.height: must be a number, got 'abc'");
  EXPECT_EQ(ErrorOf("ship:\n  hull: {shape: sphere}\n"),
            "t.yaml:2:17: ship.hull.shape: must be one of box, ellipsoid, mesh, got 'sphere'");
  EXPECT_EQ(ErrorOf("controller:\n  schedule: [{t: 5, z: 1}, {t: 2, z: 1}]\n"),
            "t.yaml:2:13: controller.schedule: times must increase");
  EXPECT_EQ(ErrorOf("simulation: {dt: 0.01, output_interval: 0.015}\n"),
            "t.yaml:1:41: simulation.output_interval: must be a whole multiple of simulation.dt");
  // A list item's key whose default would be invalid (a wing without a span) is required.
  // Found by the fuzzer (tests/fuzz/regressions/surface_missing_span.yaml): such a scene
  // loaded, but the scene it wrote out did not.
  EXPECT_EQ(ErrorOf("vehicle:\n  hull:\n    surfaces:\n      - {area: 1.0}\n"),
            "t.yaml:4:9: vehicle.hull.surfaces[0].span: missing; must be given (> 0)");
  // Runs too long for time or memory are refused up front, with the limit named.
  EXPECT_EQ(ErrorOf("simulation: {duration: 2e7, dt: 0.01}\n"),
            "t.yaml:1:24: simulation.duration: duration / dt = 2000000000 steps exceeds the "
            "limit of 1e9");
  EXPECT_EQ(ErrorOf("simulation: {duration: 2e6, dt: 0.01, output_interval: 0.1}\n"),
            "t.yaml:1:56: simulation.output_interval: duration / output_interval = 20000000 "
            "rows exceeds the limit of 1e7");
  EXPECT_NE(ErrorOf("waves: [1, 2\n").find("t.yaml:"), std::string::npos);
  EXPECT_NE(ErrorOf("waves: [1, 2\n").find("invalid YAML"), std::string::npos);
}

TEST(SceneIo, OverridesAreCheckedAndNamed) {
  const SceneDef s = LoadSceneFromString("", "t.yaml", {ParseOverride("waves.height=1.0")});
  EXPECT_DOUBLE_EQ(s.waves.height_m, 1.0);
  const SceneDef s2 =
      LoadSceneFromString("", "t.yaml", {ParseOverride("controller.schedule=[{t: 100, z: -16}]")});
  ASSERT_EQ(s2.controller.schedule.size(), 1u);
  EXPECT_DOUBLE_EQ(s2.controller.schedule[0].z_m, -16.0);
  // List elements are addressed by index when the file has the list.
  const std::string with_list =
      "vehicle:\n  hull:\n    surfaces: [{area: 1, span: 1}, {area: 2, span: 1}]\n";
  const SceneDef s3 = LoadSceneFromString(with_list, "t.yaml",
                                          {ParseOverride("vehicle.hull.surfaces[1].area=0.5")});
  EXPECT_DOUBLE_EQ(s3.vehicle.hull.surfaces[1].area_m2, 0.5);
  EXPECT_EQ(ErrorOf(with_list, {ParseOverride("vehicle.hull.surfaces[7].area=1")}),
            "--set vehicle.hull.surfaces[7].area: index 7 is out of range for 'surfaces'");
  EXPECT_EQ(ErrorOf("", {ParseOverride("vehicle.hull.surfaces[0].area=1")}),
            "--set vehicle.hull.surfaces[0].area: 'surfaces' has no list to index");
  EXPECT_EQ(ErrorOf("", {ParseOverride("waves.height=-1")}),
            "--set waves.height: must be >= 0, got -1");
  EXPECT_EQ(ErrorOf("", {ParseOverride("waves.hight=1")}),
            "--set waves.hight: unknown key; did you mean 'height'?");
  EXPECT_THROW(ParseOverride("waves.height"), SceneError);
}

TEST(SceneIo, BodyPointsTakeAnOptionalY) {
  // [x, z] is [x, 0, z]; [x, y, z] gives the y (6dof only); a hull's centre stays on the
  // centre plane; the scene as run writes [x, z] for y = 0, so old scenes keep their bytes.
  const std::string six = "simulation: {motion: 6dof}\n";
  const SceneDef a = LoadSceneFromString(six + "ship: {towpoint: [-4.5, 0.3, -0.69]}\n", "t.yaml");
  EXPECT_EQ(a.ship.towpoint_B, Eigen::Vector2d(-4.5, -0.69));
  EXPECT_EQ(a.ship.towpoint_y_B_m, 0.3);
  const SceneDef b = LoadSceneFromString(six + "ship: {towpoint: [-4.5, 0, -0.69]}\n", "t.yaml");
  const SceneDef c = LoadSceneFromString(six + "ship: {towpoint: [-4.5, -0.69]}\n", "t.yaml");
  EXPECT_EQ(b.ship.towpoint_y_B_m, 0.0);
  EXPECT_EQ(SceneToYaml(b), SceneToYaml(c));
  EXPECT_NE(SceneToYaml(c).find("towpoint: [-4.5, -0.69]"), std::string::npos);
  const std::string yaml = SceneToYaml(a);
  EXPECT_NE(yaml.find("towpoint: [-4.5, 0.3, -0.69]"), std::string::npos);
  EXPECT_EQ(SceneToYaml(LoadSceneFromString(yaml, "as_run.yaml")), yaml);
  const SceneDef d =
      LoadSceneFromString(six +
                              "vehicle:\n  attach: [0.2, -0.1, 0.4]\n  hull:\n    surfaces:\n"
                              "      - {area: 1, span: 1, position: [-0.05, 0.25, 0]}\n",
                          "t.yaml");
  EXPECT_EQ(d.vehicle.attach_y_B_m, -0.1);
  EXPECT_EQ(d.vehicle.hull.surfaces[0].center_y_B_m, 0.25);
  EXPECT_EQ(d.vehicle.hull.surfaces[0].center_B, Eigen::Vector2d(-0.05, 0.0));
  const SceneDef e =
      LoadSceneFromString(six, "t.yaml", {ParseOverride("ship.towpoint=[-4.5, -0.2, -0.69]")});
  EXPECT_EQ(e.ship.towpoint_y_B_m, -0.2);
  // Errors name the file, line, column and key.
  EXPECT_EQ(ErrorOf("ship: {towpoint: [1, 2, 3, 4]}\n"),
            "t.yaml:1:18: ship.towpoint: must be a pair [x, z] or a triple [x, y, z]");
  EXPECT_EQ(ErrorOf(six + "ship:\n  hull: {center: [0, 0.1, 0.245]}\n"),
            "t.yaml:3:22: ship.hull.center: must lie on the centre plane (y = 0): the hull's "
            "strips are symmetric about y_B = 0; move the body's origin (its CG) instead, got "
            "y = 0.1");
  // The planar model has no y: it names the key and what to set.
  EXPECT_NE(ErrorOf("ship: {towpoint: [-4.5, 0.3, -0.69]}\n")
                .find("ship.towpoint: a towing point "
                      "off the centre plane"),
            std::string::npos);
  EXPECT_NE(ErrorOf("vehicle: {attach: [0.2, 0.1, 0.4]}\n").find("vehicle.attach"),
            std::string::npos);
  EXPECT_NE(ErrorOf("vehicle:\n  hull:\n    surfaces: [{area: 1, span: 1, position: [0, 1, 0]}]\n")
                .find("vehicle.hull.surfaces[0].position"),
            std::string::npos);
}

TEST(SceneIo, RampTimeIsANumberOrAuto) {
  // waves.ramp_time defaults to auto (NaN inside, resolved by the model: WaveRampTimeOf) and is
  // written back as auto; a number >= 0 is taken as it is.
  EXPECT_TRUE(std::isnan(LoadSceneFromString("", "t.yaml").waves.ramp_time_s));
  EXPECT_TRUE(std::isnan(LoadSceneFromString("waves: {ramp_time: 5}\n", "t.yaml",
                                             {ParseOverride("waves.ramp_time=auto")})
                             .waves.ramp_time_s));
  EXPECT_EQ(LoadSceneFromString("simulation: {motion: 6dof}\nwaves: {ramp_time: 12.5}\n", "t.yaml")
                .waves.ramp_time_s,
            12.5);
  const std::string yaml = SceneToYaml(DefaultScene());
  EXPECT_NE(yaml.find("ramp_time: auto"), std::string::npos);
  EXPECT_TRUE(std::isnan(LoadSceneFromString(yaml, "as_run.yaml").waves.ramp_time_s));
  EXPECT_EQ(ErrorOf("waves:\n  ramp_time: soon\n"),
            "t.yaml:2:14: waves.ramp_time: must be a number >= 0 or auto, got 'soon'");
  EXPECT_EQ(ErrorOf("waves:\n  ramp_time: [1, 2]\n"),
            "t.yaml:2:14: waves.ramp_time: must be a number >= 0 or auto");
  EXPECT_EQ(ErrorOf("simulation: {motion: 6dof}\nwaves:\n  ramp_time: -1\n"),
            "t.yaml:3:14: waves.ramp_time: must be >= 0, got -1");
}

TEST(SceneIo, SceneAsRunRoundTrips) {
  SceneDef s = DefaultScene();
  s.waves.height_m = 0.123456789012345;
  s.water.depth_m = 30.0;
  const std::string yaml = SceneToYaml(s);
  const SceneDef back = LoadSceneFromString(yaml, "as_run.yaml");
  EXPECT_EQ(SceneToYaml(back), yaml);
  EXPECT_EQ(back.waves.height_m, s.waves.height_m);
  // Deep water is written as .inf and read back.
  EXPECT_TRUE(std::isinf(LoadSceneFromString(SceneToYaml(DefaultScene()), "x").water.depth_m));
}

TEST(SceneIo, ReferenceSceneLoadsAndEqualsDefaults) {
  // The committed reference scene spells out the defaults: both must describe the same scene.
  SceneDef file = LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
  SceneDef def = DefaultScene();
  file.name = def.name;
  EXPECT_EQ(SceneToYaml(file), SceneToYaml(def));
}

TEST(SceneIo, MissingFileIsNamed) {
  try {
    LoadSceneFile("/nonexistent/scene.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.yaml: cannot open scene file");
  }
}

// The error's parts are fields as well as text (the Python module raises them as attributes).
TEST(SceneIo, ErrorCarriesFileLineColumnKeyAndMessage) {
  try {
    LoadSceneFromString("waves:\n  height: -1\n", "t.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 11);
    EXPECT_EQ(e.key(), "waves.height");
    EXPECT_EQ(std::string(e.what()), "t.yaml:2:11: waves.height: " + e.message());
  }
  try {
    LoadSceneFromString("", "t.yaml", {{"waves.height", "-1"}});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.column(), 0);
    EXPECT_EQ(e.key(), "waves.height");
    EXPECT_EQ(std::string(e.what()), "--set waves.height: " + e.message());
  }
  try {
    LoadSceneFromString("waves: [1\n", "t.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.key(), "");
    EXPECT_EQ(e.message().rfind("invalid YAML", 0), 0u) << e.message();
  }
}

TEST(SceneIo, SensorSamplePeriodAndServoDelayAreWholeSteps) {
  EXPECT_EQ(ErrorOf("sensor:\n  depth:\n    sample_period: 0.015\n"),
            "t.yaml:3:20: sensor.depth.sample_period: must be 0 or a whole multiple of "
            "simulation.dt");
  EXPECT_EQ(ErrorOf("", {{"vehicle.weight.delay", "0.005"}}),
            "--set vehicle.weight.delay: must be 0 or a whole multiple of simulation.dt");
  // One command is kept per step of the delay: a delay beyond the run would only exhaust memory.
  EXPECT_EQ(ErrorOf("", {{"vehicle.weight.delay", "1e7"}}),
            "--set vehicle.weight.delay: must not exceed simulation.duration");
  EXPECT_EQ(ErrorOf("controller: {mode: manual}\n").rfind("t.yaml:1:20: controller.mode:", 0), 0u)
      << ErrorOf("controller: {mode: manual}\n");
  const SceneDef s = LoadSceneFromString(
      "sensor: {depth: {sample_period: 0.5, noise_std: 0.015}}\n"
      "vehicle: {weight: {delay: 0.05, max_acceleration: 0.5}}\n"
      "controller: {anti_windup: back_calculation, setpoint_rate: .inf}\n",
      "t.yaml");
  EXPECT_EQ(s.sensor.depth.sample_period_s, 0.5);
  EXPECT_EQ(s.vehicle.weight.max_acceleration_mps2, 0.5);
  EXPECT_EQ(s.controller.anti_windup, AntiWindup::kBackCalculation);
  EXPECT_TRUE(std::isinf(s.controller.setpoint_rate_mps));
}

TEST(SceneIo, KeyReferenceListsEveryKey) {
  const std::string md = SceneKeysMarkdown();
  for (const char* key : {"simulation.duration", "simulation.dt", "waves.height", "waves.length",
                          "ship.speed", "controller.enabled", "controller.kp", "controller.ki",
                          "controller.kd", "controller.period", "controller.schedule"}) {
    EXPECT_NE(md.find(std::string("`") + key + "`"), std::string::npos) << key;
  }
}

TEST(SceneIo, WaveTypesAndTheirErrors) {
  const SceneDef s = LoadSceneFromString(
      "waves: {type: jonswap, hs: 1.2, tp: 6, gamma: 2, seed: 7, heading_deg: 150,\n"
      "        components: [{height: 0.2, period: 9, heading_deg: 0}]}\n",
      "t.yaml");
  EXPECT_EQ(s.waves.type, WaveType::kJonswap);
  EXPECT_DOUBLE_EQ(s.waves.hs_m, 1.2);
  EXPECT_EQ(s.waves.seed, 7);
  EXPECT_NEAR(s.waves.heading_rad, 150 * hydro::kPi / 180, 1e-15);
  ASSERT_EQ(s.waves.components.size(), 1u);
  EXPECT_DOUBLE_EQ(s.waves.components[0].period_s, 9.0);
  EXPECT_EQ(ErrorOf("waves:\n  type: swell\n"),
            "t.yaml:2:9: waves.type: must be one of regular, jonswap, pm, none, got 'swell'");
  EXPECT_EQ(ErrorOf("waves:\n  type: jonswap\n  gamma: 30\n"),
            "t.yaml:3:10: waves.gamma: must be in [1, 20]");
  EXPECT_EQ(ErrorOf("waves:\n  components: [{height: 0.1}]\n"),
            "t.yaml:2:16: waves.components[0].period: missing; must be given (> 0)");
  EXPECT_EQ(ErrorOf("", {ParseOverride("waves.hs=-1")}), "--set waves.hs: must be > 0, got -1");
  // The regular wave and 512 extra components are 513.
  std::string many = "waves:\n  components:\n";
  for (int i = 0; i < 512; ++i) many += "    - {height: 0.01, period: 5}\n";
  EXPECT_EQ(ErrorOf(many),
            "t.yaml:3:5: waves.components: the sea may have at most 512 components in all");
  EXPECT_EQ(ErrorOf("waves: {type: pm, gamma: 25}\n"), "");  // γ is JONSWAP's only
}

TEST(SceneIo, MeshHullsNeedTheirFileAndNoDisplacementScaling) {
  EXPECT_EQ(ErrorOf("ship:\n  hull: {shape: mesh}\n"),
            "t.yaml:2:17: ship.hull.shape: mesh needs ship.hull.mesh, the hull's mesh file");
  EXPECT_EQ(ErrorOf("vehicle:\n  hull: {shape: mesh, mesh: v.obj}\n"),
            "t.yaml:2:17: vehicle.hull.shape: mesh needs vehicle.match_displacement: false (the "
            "file fixes the hull's volume)");
}

TEST(SceneIo, MeshPathsAreRelativeToTheSceneFile) {
  // Named in the file: relative to the file's folder; by --set: to the working directory. Both
  // end absolute, so the scene as written finds the mesh from anywhere.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "towsim_mesh_path";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "s.yaml").string();
  std::ofstream(file) << "ship:\n  hull: {shape: mesh, mesh: hulls/a.obj}\n";
  const SceneDef s = LoadSceneFile(file);
  EXPECT_EQ(s.ship.hull.mesh_path, (dir / "hulls/a.obj").lexically_normal().string());
  const SceneDef t = LoadSceneFile(file, {ParseOverride("ship.hull.mesh=b.obj")});
  EXPECT_EQ(t.ship.hull.mesh_path,
            (std::filesystem::current_path() / "b.obj").lexically_normal().string());
  EXPECT_EQ(LoadSceneFromString(SceneToYaml(s), "w.yaml").ship.hull.mesh_path,
            s.ship.hull.mesh_path);
}

TEST(SceneIo, WavesSteeperThanTheBreakingLimitAreRefused) {
  // Michell's limit H/λ = 1/7 for deep-water waves: H 3 m at λ 20 m (0.15) does not exist.
  EXPECT_EQ(ErrorOf("waves:\n  height: 3\n  length: 20\n"),
            "t.yaml:2:11: waves.height: H/λ = 0.15 at λ = 20 m exceeds the breaking limit 1/7: no "
            "such wave exists");
  // The wavelength from the period by the dispersion relation: T = 2 s gives λ = 6.243 m in
  // deep water (g T²/2π, g = 9.80665), so H 1 m is 0.1602.
  EXPECT_NE(ErrorOf("waves: {height: 1, length: 0, period: 2}\n").find("breaking limit"),
            std::string::npos);
  EXPECT_NE(ErrorOf("waves:\n  components: [{height: 1, period: 2}]\n")
                .find("waves.components: H/λ = 0.1602 at λ = 6.243 m"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("waves: {height: 2.8, length: 20}\n"), "");  // 0.14: steep, not breaking
}

TEST(SceneIo, SteepWavesAreWarnedAbout) {
  // Beyond 1/20 the linear theory loses accuracy: warned, not refused. The reference wave
  // (0.5 m at 36 m, 1/72) is not steep.
  EXPECT_TRUE(SceneWarnings(DefaultScene()).empty());
  const SceneDef steep = LoadSceneFromString("waves: {height: 2.5, length: 36}\n", "t.yaml");
  const std::vector<std::string> w = SceneWarnings(steep);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("waves: a steep wave, H/λ = 0.06944 at λ = 36 m", 0), 0u) << w[0];
}

}  // namespace
}  // namespace towsim
