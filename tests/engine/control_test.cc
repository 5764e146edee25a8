// The depth sensor and the PID's options beyond eq. (10), each against what its definition gives
// by hand: the sensor's statistics against its settings, the lag against the exponential step
// response, the filtered derivative against the closed form of a first-order filter on a ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "towsim/engine/depth_sensor.h"
#include "towsim/engine/pid.h"

namespace towsim {
namespace {

constexpr double kDt = 0.01;

TEST(DepthSensor, IdealPassesTheTruthBitForBit) {
  DepthSensor s({}, kDt);
  for (double z : {-15.5, -15.4999999, -3.0, 0.0, -1e-300}) EXPECT_EQ(s.Update(z), z);
}

TEST(DepthSensor, NoiseAndBiasMatchTheirSettings) {
  // 40 000 readings of a still vehicle: the standard error of the mean is 0.02/200 = 1e-4 m
  // (0.2 % of the bias) and that of the standard deviation 1/√80 000 = 0.35 %, so 5 % is > 14σ.
  DepthSensorSettings set;
  set.noise_std_m = 0.02;
  set.bias_m = 0.05;
  DepthSensor s(set, kDt);
  const int n = 40000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = s.Update(-15.0) + 15.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.05, 0.05 * 0.05);
  EXPECT_NEAR(sd, 0.02, 0.05 * 0.02);
}

TEST(DepthSensor, LagFromAStepResponse) {
  // First-order lag: after a unit step the reading is 1 − e^{−t/τ}; it crosses 1 − 1/e at τ.
  DepthSensorSettings set;
  set.lag_s = 0.5;
  DepthSensor s(set, kDt);
  s.Update(0.0);
  double prev = 0.0, t_cross = NAN;
  for (int k = 1; k <= 500 && std::isnan(t_cross); ++k) {
    const double r = s.Update(1.0);
    const double level = 1.0 - std::exp(-1.0);
    if (r >= level) t_cross = (k - 1 + (level - prev) / (r - prev)) * kDt;  // interpolated
    prev = r;
    EXPECT_NEAR(r, 1.0 - std::exp(-k * kDt / 0.5), 1e-12);
  }
  EXPECT_NEAR(t_cross, 0.5, 0.05 * 0.5);
}

TEST(DepthSensor, SampleAndHoldAndResolution) {
  DepthSensorSettings set;
  set.sample_period_s = 0.5;  // 2 Hz
  set.resolution_m = 0.01;
  DepthSensor s(set, kDt);
  // A ramp z = −15 + 0.1 t: the reading is the truth at the last sample instant, rounded.
  for (int k = 0; k <= 300; ++k) {
    const double z = -15.0 + 0.1 * k * kDt;
    const double r = s.Update(z);
    const int sample = (k / 50) * 50;
    const double z_sampled = -15.0 + 0.1 * sample * kDt;
    EXPECT_NEAR(r, z_sampled, 0.005 + 1e-12) << k;
    EXPECT_NEAR(r / 0.01, std::round(r / 0.01), 1e-6) << k;
  }
}

TEST(DepthSensor, SameSeedSameReadingsAndBadSettingsThrow) {
  DepthSensorSettings set;
  set.noise_std_m = 0.01;
  DepthSensor a(set, kDt), b(set, kDt);
  set.seed = 2;
  DepthSensor c(set, kDt);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double ra = a.Update(-5.0);
    EXPECT_EQ(ra, b.Update(-5.0));
    differs = differs || ra != c.Update(-5.0);
  }
  EXPECT_TRUE(differs);
  DepthSensorSettings bad;
  bad.sample_period_s = 0.015;
  EXPECT_THROW(DepthSensor(bad, kDt), std::invalid_argument);
  bad = {};
  bad.noise_std_m = -1.0;
  EXPECT_THROW(DepthSensor(bad, kDt), std::invalid_argument);
}

PidOptions Options() {
  PidOptions o;
  o.period_s = kDt;
  return o;
}

TEST(DepthPidOptions, DefaultsAreEquationTen) {
  // The same inputs through the default options and through eq. (10) written out.
  DepthPid pid(-0.045, -0.000015, -8.5, 0.4, Options());
  double sum = 0.0, prev = -15.8 - -14.5;  // e_{−1} = e_0
  for (double z : {-15.8, -15.79, -15.77}) {
    const double e = z - -14.5;
    sum += e;
    EXPECT_EQ(pid.Update(z, -14.5, 0.0), -0.045 * e + -0.000015 * sum + -8.5 * (e - prev));
    prev = e;
  }
}

TEST(DepthPidOptions, SetpointRampsAtItsRate) {
  PidOptions o = Options();
  o.setpoint_rate_mps = 0.05;  // 1 m in 20 s = 2000 periods
  DepthPid pid(-0.045, 0.0, 0.0, 0.4, o);
  pid.Update(-15.0, -14.0, 0.0);
  EXPECT_NEAR(pid.setpoint_m(), -15.0 + 0.05 * kDt, 1e-12);
  for (int n = 2; n <= 1000; ++n) pid.Update(-15.0, -14.0, 0.0);
  EXPECT_NEAR(pid.setpoint_m(), -15.0 + 0.05 * kDt * 1000, 1e-9);
  for (int n = 0; n < 2000; ++n) pid.Update(-15.0, -14.0, 0.0);
  EXPECT_EQ(pid.setpoint_m(), -14.0);  // arrives and stays
}

TEST(DepthPidOptions, FilteredDerivativeOnTheMeasurement) {
  // A step of the target with the vehicle still: eq. (10) kicks by Kd Δe, the derivative on the
  // measurement does not.
  PidOptions o = Options();
  o.derivative_filter_s = 0.2;
  const double kd = -8.5;
  DepthPid measured(0.0, 0.0, kd, 0.4, o), error(0.0, 0.0, kd, 0.4, Options());
  measured.Update(-15.0, -15.0, 0.0);
  error.Update(-15.0, -15.0, 0.0);
  EXPECT_EQ(measured.Update(-15.0, -14.0, 0.0), 0.0);
  EXPECT_EQ(error.Update(-15.0, -14.0, 0.0), kd * -1.0);
  // A ramp z_n = s T n through the filter y_n = y_{n−1} + (1 − a)(z_n − y_{n−1}), a = e^{−T/T_f},
  // y_0 = z_0: Δy_n = s T (1 − a^n), so the command is Kd s T (1 − a^n).
  DepthPid ramp(0.0, 0.0, kd, 0.4, o);
  const double s = 0.3, a = std::exp(-kDt / 0.2);
  ramp.Update(0.0, 0.0, 0.0);
  for (int n = 1; n <= 200; ++n) {
    EXPECT_NEAR(ramp.Update(s * kDt * n, 0.0, 0.0), kd * s * kDt * (1.0 - std::pow(a, n)), 1e-12);
  }
}

TEST(DepthPidOptions, ClampStopsTheIntegralWhileLimited) {
  // A pure integral controller against a limit of 0.1 m/s that its error drives it past.
  PidOptions clamp = Options();
  clamp.anti_windup = AntiWindup::kClamp;
  DepthPid none(0.0, -0.01, 0.0, 1.0, Options()), held(0.0, -0.01, 0.0, 1.0, clamp);
  double u_none = 0.0, u_held = 0.0;
  for (int n = 0; n < 100; ++n) {  // e = −1.5 m: v = 0.015 n grows past the limit at n ≈ 6
    u_none = none.Update(-16.0, -14.5, 0.0, -0.1, 0.1);
    u_held = held.Update(-16.0, -14.5, 0.0, -0.1, 0.1);
  }
  EXPECT_EQ(u_none, 0.1);
  EXPECT_EQ(u_held, 0.1);
  EXPECT_NEAR(none.integral_mps(), 1.5, 1e-12);  // wound up: 100 × 0.015
  // Clamped: it stopped with the first sum that took the command past the limit (7 × 0.015).
  EXPECT_NEAR(held.integral_mps(), 0.105, 1e-12);
  // The weight on its stop (hi = 0, as the drive passes at L = limit): one period's error, then
  // no growth.
  DepthPid at_stop(0.0, -0.01, 0.0, 1.0, clamp);
  for (int n = 0; n < 50; ++n) EXPECT_EQ(at_stop.Update(-16.0, -14.5, 0.4, -0.2, 0.0), 0.0);
  EXPECT_NEAR(at_stop.integral_mps(), 0.015, 1e-15);
  // An error of the other sign integrates at once (it drives the command back inside).
  at_stop.Update(-13.5, -14.5, 0.4, -0.2, 0.0);
  EXPECT_NEAR(at_stop.integral_mps(), 0.005, 1e-15);
}

TEST(DepthPidOptions, BackCalculationSettlesWhereItsRuleSays) {
  // I_n = I_{n−1} + Ki e + g T (u_{n−1} − v_{n−1}); saturated at u = hi with v = I (no P, D), the
  // fixed point is I* = hi + Ki e / (g T).
  PidOptions o = Options();
  o.anti_windup = AntiWindup::kBackCalculation;
  o.anti_windup_gain_ps = 2.0;
  const double ki = -0.001, e = -1.5, hi = 0.1;
  DepthPid pid(0.0, ki, 0.0, 1.0, o);
  for (int n = 0; n < 5000; ++n) pid.Update(-16.0, -14.5, 0.0, -hi, hi);
  EXPECT_NEAR(pid.integral_mps(), hi + ki * e / (2.0 * kDt), 1e-9);
}

}  // namespace
}  // namespace towsim
