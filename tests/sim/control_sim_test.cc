// The sensor, the servo and the external controller mode in a running world. The servo's
// expected motions are kinematics written out by hand (a delay shifts the motion, an
// acceleration limit makes L = a t²/2, a dead band swallows small commands); the sensor's
// statistics are checked against its settings over a long calm run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "towsim/scene/scene.h"
#include "towsim/sim/simulation.h"
#include "towsim/sim/step_loop.h"
#include "towsim/sim/timeseries.h"
#include "towsim/study/metrics.h"

namespace towsim {
namespace {

// The reference scene in calm water, controlled (by the PID or externally) from t = 0.
SceneDef Calm(ControllerMode mode) {
  SceneDef s = DefaultScene();
  s.waves.enabled = false;
  s.controller.mode = mode;
  s.controller.schedule = {{0.0, -15.5}};
  return s;
}

// How still a held weight stays: the slider's limits hold it to the solver's tolerance, ~1e-8 m
// in double precision; single-precision Bullet rounds positions to ε = 1.19e-7 of coordinates
// that reach 15-30 m here (2-4e-6 m), and holds it to a few of those.
constexpr double kHeldM = TOWSIM_BULLET_DOUBLE ? 1e-6 : 2e-5;

// Steps `sim` until time t (a whole number of steps).
void RunTo(Simulation& sim, double t_s) {
  while (sim.time_s() < t_s - 1e-9) ASSERT_TRUE(sim.Step().ok());
}

TEST(ControlInTheWorld, SensorNoiseAndBiasOverALongCalmRun) {
  // 60 s at 0.01 s: 6000 readings; the standard errors are 0.02/√6000 = 2.6e-4 m on the mean
  // (0.5 % of the bias) and 1/√12 000 = 0.9 % on the standard deviation, so 5 % is > 5σ.
  SceneDef s = Calm(ControllerMode::kPid);
  s.controller.enabled = false;
  s.sensor.depth.noise_std_m = 0.02;
  s.sensor.depth.bias_m = 0.05;
  Simulation sim(s);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  while (sim.time_s() < 60.0 - 1e-9) {
    ASSERT_TRUE(sim.Step().ok());
    const Sample x = sim.CurrentSample();
    const double e = x.measured_z_m - x.vehicle_z_m;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.05, 0.05 * 0.05);
  EXPECT_NEAR(sd, 0.02, 0.05 * 0.02);
}

TEST(ControlInTheWorld, IdealSensorReadsTheTruth) {
  Simulation sim(Calm(ControllerMode::kPid));
  for (int k = 0; k < 200; ++k) {
    const Sample x = sim.CurrentSample();
    EXPECT_EQ(x.measured_z_m, x.vehicle_z_m);
    ASSERT_TRUE(sim.Step().ok());
  }
}

TEST(ControlInTheWorld, ExternalCommandMovesTheWeightWithinTheLimits) {
  Simulation sim(Calm(ControllerMode::kExternal));
  sim.SetWeightCommand(0.05);
  RunTo(sim, 2.0);
  // The command acts from the first control period (t = 0.01 s) on: L = 0.05 (t − 0.01). The
  // motor reaches its speed within a step (75 N of its 500 N), so 1 mm covers the rest.
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.05 * 1.99, 1e-3);
  EXPECT_DOUBLE_EQ(sim.CurrentSample().weight_command_mps, 0.05);
  // Beyond the speed limit (0.2 m/s) the command is clipped; at the travel limit it stops.
  sim.SetWeightCommand(5.0);
  RunTo(sim, 3.0);
  EXPECT_DOUBLE_EQ(sim.CurrentSample().weight_command_mps, 0.2);
  RunTo(sim, 6.0);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.4, 1e-3);
  EXPECT_NEAR(sim.CurrentSample().weight_command_mps, 0.0, 1e-3);
}

TEST(ControlInTheWorld, ExternalModeHoldsTheWeightBeforeTheScheduleAndPidModeRefuses) {
  SceneDef s = Calm(ControllerMode::kExternal);
  s.controller.schedule = {{1.0, -15.5}};
  Simulation sim(s);
  sim.SetWeightCommand(0.1);
  RunTo(sim, 0.9);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.0, kHeldM);
  RunTo(sim, 2.0);
  EXPECT_GT(sim.CurrentSample().weight_pos_m, 0.09);
  Simulation pid(Calm(ControllerMode::kPid));
  EXPECT_THROW(pid.SetWeightCommand(0.1), std::logic_error);
}

TEST(ControlInTheWorld, ServoDelayShiftsTheMotion) {
  SceneDef s = Calm(ControllerMode::kExternal);
  s.vehicle.weight.delay_s = 0.3;
  Simulation sim(s);
  sim.SetWeightCommand(0.1);
  RunTo(sim, 0.3);  // the first command (t = 0.01 s) reaches the servo at 0.31 s
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.0, kHeldM);
  RunTo(sim, 1.31);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.1 * 1.0, 1e-3);
}

TEST(ControlInTheWorld, ServoAccelerationLimitGivesAParabola) {
  SceneDef s = Calm(ControllerMode::kExternal);
  s.vehicle.weight.max_acceleration_mps2 = 0.1;
  Simulation sim(s);
  sim.SetWeightCommand(0.2);
  // Speed ramps at 0.1 m/s² from t = 0.01 s (in steps of 0.001 m/s): L = a τ²/2, τ = t − 0.01,
  // up to τ = 2 s where the speed reaches the command; the stepping's error is ≤ a dt τ/2.
  RunTo(sim, 1.01);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.5 * 0.1 * 1.0, 1e-3);
  RunTo(sim, 2.01);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.5 * 0.1 * 4.0, 2e-3);
  RunTo(sim, 2.51);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.2 + 0.2 * 0.5, 2e-3);
}

TEST(ControlInTheWorld, ServoDeadBandSwallowsSmallCommands) {
  SceneDef s = Calm(ControllerMode::kExternal);
  s.vehicle.weight.dead_band_mps = 0.02;
  Simulation sim(s);
  sim.SetWeightCommand(0.015);
  RunTo(sim, 1.0);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.0, kHeldM);
  sim.SetWeightCommand(0.03);
  RunTo(sim, 2.0);
  EXPECT_NEAR(sim.CurrentSample().weight_pos_m, 0.03 * 1.0, 1e-3);
}

TEST(ControlInTheWorld, ClampAntiWindupLowersTheStageTwoOvershoot) {
  // The reference scene (regular head waves, the paper's gains): eq. (10) winds up while the
  // weight rests on its stop after the 2.5 m step of stage II and overshoots; conditional
  // integration does not wind up, so it overshoots less.
  const auto overshoot = [](AntiWindup aw) {
    SceneDef s = DefaultScene();
    s.controller.anti_windup = aw;
    s.simulation.duration_s = 300.0;  // through stage II
    std::string error;
    const std::vector<Sample> samples = SimulateSamples(s, &error);
    EXPECT_TRUE(error.empty()) << error;
    const study::RunMetrics m = study::ComputeRunMetrics(s, TimeseriesFromSamples(samples));
    EXPECT_GE(m.stages.size(), 2u);
    if (m.stages.size() < 2) return std::numeric_limits<double>::quiet_NaN();  // fails below
    EXPECT_GT(m.stages[1].weight_at_stop_s, 1.0);  // it does rest on the stop
    return m.stages[1].overshoot_m;
  };
  const double none = overshoot(AntiWindup::kNone), clamp = overshoot(AntiWindup::kClamp);
  EXPECT_LT(clamp, none);
  EXPECT_GT(none, 0.0);
}

}  // namespace
}  // namespace towsim
