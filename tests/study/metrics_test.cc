// Control metrics against closed forms (a first-order step response), and their bookkeeping.
#include "towsim/study/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace towsim {
namespace {

// A scene with one stage: target -14.5 m from t = 100 s to the end at 200 s.
SceneDef OneStage() {
  SceneDef s = DefaultScene();
  s.simulation.duration_s = 200.0;
  s.simulation.summary_window_s = 50.0;
  s.controller.schedule = {{100.0, -14.5}};
  return s;
}

// Columns as the runner writes them, with depth z(t) and weight L(t) given.
template <class Z, class L>
Timeseries Series(double T, double dt, Z z, L weight) {
  std::vector<std::vector<double>> cols(SampleColumnNames().size());
  const auto col = [&](const std::string& name) -> std::vector<double>& {
    for (size_t i = 0; i < cols.size(); ++i) {
      if (SampleColumnNames()[i] == name) return cols[i];
    }
    throw std::logic_error(name);
  };
  for (long i = 0; i * dt <= T + 1e-9; ++i) {
    const double t = i * dt;
    for (auto& c : cols) c.push_back(0.0);
    col("t_s").back() = t;
    col("vehicle_z_m").back() = z(t);
    col("weight_pos_m").back() = weight(t);
    col("tension_towpoint_N").back() = 900.0 + t;
  }
  return Timeseries(SampleColumnNames(), cols);
}

TEST(Metrics, FirstOrderStepMatchesClosedForms) {
  // z = zt + D e^{-(t - 100)/tau} after the step, D = -1.5 m (from -16 m up to -14.5 m).
  const double zt = -14.5, D = -1.5, tau = 10.0, t0 = 100.0, T = 100.0;
  const Timeseries ts = Series(
      200.0, 0.1, [&](double t) { return t < t0 ? -16.0 : zt + D * std::exp(-(t - t0) / tau); },
      [](double t) { return t < 100 ? 0.0 : 0.4 * std::min(1.0, (t - 100) / 4.0); });
  const study::RunMetrics m = study::ComputeRunMetrics(OneStage(), ts);
  ASSERT_EQ(m.stages.size(), 1u);
  const study::StageMetrics& s = m.stages[0];
  // IAE = |D| tau (1 - e^{-T/tau}); ITAE = |D| tau^2 (1 - e^{-T/tau} (1 + T/tau)).
  // The trapezoid rule at dt = 0.1 s on a 10 s exponential errs by (dt/tau)^2/12 ~ 1e-5
  // relative; 1e-4 leaves room.
  const double r = std::exp(-T / tau);
  EXPECT_NEAR(m.iae, 1.5 * tau * (1 - r), 1e-4 * m.iae);
  EXPECT_NEAR(m.itae, 1.5 * tau * tau * (1 - r * (1 + T / tau)), 1e-4 * m.itae);
  // Settling into 2% of 14.5 m = 0.29 m: t_s = tau ln(|D| / 0.29) = 16.43 s; the metric
  // reports the first sample inside the band for good, so it is late by less than dt = 0.1 s.
  const double ts_exact = tau * std::log(1.5 / 0.29);
  EXPECT_GE(s.settling_s, ts_exact);
  EXPECT_LT(s.settling_s, ts_exact + 0.1 + 1e-9);
  EXPECT_EQ(s.overshoot_m, 0.0);  // a first-order response never passes its target
  // Summary window 150-200 s: |e| = 1.5 e^{-5} at its start, the largest: 0.0101 m = 0.0697%.
  EXPECT_NEAR(s.max_deviation_pct, 100 * 1.5 * std::exp(-5.0) / 14.5, 1e-9);
  EXPECT_NEAR(s.weight_travel_m, 0.4, 1e-12);
  EXPECT_NEAR(s.weight_max_abs_m, 0.4, 1e-12);
  // At the stop (within 1 mm of 0.4 m) from t = 103.99 s on: 96.0 s, to a sample.
  EXPECT_NEAR(s.weight_at_stop_s, 96.0, 0.1 + 1e-9);
  EXPECT_NEAR(s.tension_mean_N, 900.0 + 175.0, 1e-9);  // mean of 900 + t over 150-200 s
  EXPECT_NEAR(s.tension_max_N, 1100.0, 1e-9);
  EXPECT_EQ(m.Value(study::Objective::kIae), m.iae);
  EXPECT_EQ(m.Value(study::Objective::kMaxDev), m.max_deviation_pct);
}

TEST(Metrics, OvershootIsMeasuredInTheStepsDirection) {
  // Rises from -16 m, passes -14.5 m by 0.3 m at t = 120 s, comes back and stays.
  const Timeseries ts = Series(
      200.0, 0.1,
      [](double t) {
        if (t < 100) return -16.0;
        if (t < 120) return -16.0 + 1.8 * (t - 100) / 20.0;
        if (t < 140) return -14.2 - 0.3 * (t - 120) / 20.0;
        return -14.5;
      },
      [](double) { return 0.0; });
  const study::RunMetrics m = study::ComputeRunMetrics(OneStage(), ts);
  ASSERT_EQ(m.stages.size(), 1u);
  EXPECT_NEAR(m.stages[0].overshoot_m, 0.3, 1e-9);
  // The 0.3 m overshoot leaves the 0.29 m band; it is back inside for good from z = -14.21 m
  // on the way down, at t = 120 + 20 * 0.01 / 0.3 s; reported at the next sample (< 0.1 s).
  const double back = 20.0 + 20.0 * 0.01 / 0.3;
  EXPECT_GE(m.stages[0].settling_s, back);
  EXPECT_LT(m.stages[0].settling_s, back + 0.1 + 1e-9);
}

TEST(Metrics, NeverSettlingIsNaNAndUnreachedStagesAreLeftOut) {
  SceneDef s = OneStage();
  s.controller.schedule.push_back({150.0, -17.0});
  // Stays at -16 m: outside both bands (0.29 m and 0.34 m) all the time; the run stops at 160 s.
  const Timeseries ts = Series(
      160.0, 0.1, [](double) { return -16.0; }, [](double) { return 0; });
  const study::RunMetrics m = study::ComputeRunMetrics(s, ts);
  ASSERT_EQ(m.stages.size(), 2u);
  EXPECT_TRUE(std::isnan(m.stages[0].settling_s));
  const std::vector<double> v = study::MetricValues(m, 3);  // a third stage never reached: NaN
  EXPECT_EQ(v.size(), 3u + 3u * 8u);
  EXPECT_TRUE(std::isnan(v.back()));
  EXPECT_EQ(study::MetricColumns(s).size(), 3u + 2u * 8u);
  study::Objective o;
  EXPECT_TRUE(study::ParseObjective("itae", &o));
  EXPECT_EQ(o, study::Objective::kItae);
  EXPECT_FALSE(study::ParseObjective("ise", &o));
}

}  // namespace
}  // namespace towsim
