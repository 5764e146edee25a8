// Window statistics on signals whose mean, amplitude and period are known.
#include "towsim/study/stats.h"

#include <gtest/gtest.h>

#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim {
namespace {

TEST(WindowStats, SineWave) {
  std::vector<double> t, v;
  const double T = 3.58, A = 0.35, mean = -0.1;
  for (int i = 0; i <= 5000; ++i) {
    t.push_back(i * 0.01);
    v.push_back(mean + A * std::sin(2 * hydro::kPi * t.back() / T));
  }
  const study::WindowStats s = study::ComputeWindowStats(t, v, 0.0, 50.0);
  // Sampling at 0.01 s misses the peak by at most A(1 − cos(π·0.01/T)) ≈ 1.3e-5 A.
  EXPECT_NEAR(s.amplitude, A, 1e-4);
  // The mean over a non-integer number of periods is off by at most A T/(π · 50 s).
  EXPECT_NEAR(s.mean, mean, A * T / (hydro::kPi * 50.0));
  // Interpolated up-crossings: period to well under a sample spacing.
  EXPECT_NEAR(s.period_s, T, 1e-3);
  EXPECT_EQ(s.samples, 5001);
  // std of a sine is A/√2. Over 13.97 periods the partial period's cos 2ωt term changes the
  // variance by at most A² T/(4π · 50 s), so the std by that over 2 A/√2: 4.0e-3 A
  // (measured 7.6e-4 A).
  EXPECT_NEAR(s.std, A / std::sqrt(2.0), 4.0e-3 * A);
}

TEST(WindowStats, EmptyWindow) {
  const study::WindowStats s = study::ComputeWindowStats({0.0, 1.0}, {1.0, 2.0}, 5.0, 6.0);
  EXPECT_EQ(s.samples, 0);
  EXPECT_EQ(s.period_s, 0.0);
}

}  // namespace
}  // namespace towsim
