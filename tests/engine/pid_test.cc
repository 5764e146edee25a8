// The discrete PID against eq. (10) of the reference paper, evaluated by hand.
#include "towsim/engine/pid.h"

#include <gtest/gtest.h>

namespace towsim {
namespace {

TEST(DepthPid, MatchesEquationTenStepByStep) {
  // v_n = Kp e_n + Ki Σ_{i<=n} e_i + Kd (e_n − e_{n−1}), e = z − z_target, e_{−1} = e_0.
  const double kp = -0.045, ki = -0.000015, kd = -8.5;
  DepthPid pid(kp, ki, kd, 0.4);
  const double target = -14.5;
  const double z[] = {-15.8, -15.79, -15.77, -15.74, -15.70};
  double sum = 0.0, prev = z[0] - target;
  for (double zi : z) {
    const double e = zi - target;
    sum += e;
    const double expected = kp * e + ki * sum + kd * (e - prev);
    prev = e;
    EXPECT_DOUBLE_EQ(pid.Update(zi, target, 0.0), expected);
  }
  // Below the target (e < 0) with negative gains the command is aft (positive): nose up, ascend.
  DepthPid fresh(kp, ki, kd, 0.4);
  EXPECT_GT(fresh.Update(-16.0, -14.5, 0.0), 0.0);
}

TEST(DepthPid, ZeroBeyondTheSafeRangeUnlessPointingBack) {
  DepthPid pid(-0.045, 0.0, 0.0, 0.4);
  // e < 0 → v > 0 (aft); at L = +0.4 that is cut, at L = −0.4 it passes.
  EXPECT_EQ(pid.Update(-16.0, -14.5, 0.4), 0.0);
  EXPECT_GT(pid.Update(-16.0, -14.5, -0.4), 0.0);
  EXPECT_GT(pid.Update(-16.0, -14.5, 0.39), 0.0);
  // e > 0 → v < 0 (forward); cut at −0.4, passed at +0.4.
  EXPECT_EQ(pid.Update(-13.0, -14.5, -0.41), 0.0);
  EXPECT_LT(pid.Update(-13.0, -14.5, 0.41), 0.0);
}

TEST(DepthPid, ScheduleLookup) {
  const std::vector<ScheduleEntry> s = {{100, -14.5}, {200, -17.0}};
  double z = 0.0;
  EXPECT_FALSE(TargetAt(s, 99.99, &z));
  EXPECT_TRUE(TargetAt(s, 100.0, &z));
  EXPECT_EQ(z, -14.5);
  EXPECT_TRUE(TargetAt(s, 250.0, &z));
  EXPECT_EQ(z, -17.0);
  EXPECT_FALSE(TargetAt({}, 5.0, &z));
}

}  // namespace
}  // namespace towsim
