// Tests of the lumped-mass cable against independent answers: the elastic catenary (drag off),
// a shooting solution of the steady cable equations with drag (uniform current;
// cable_test_support.h), the axial wave speed sqrt(EA/m), and the snap load of a mass on a cable
// that goes slack and tightens again (a one-degree-of-freedom Kelvin-Voigt oscillator integrated
// here).
#include "towsim/hydro/lumped_cable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cable_test_support.h"
#include "towsim/hydro/catenary.h"
#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

// The reference cable and the relaxation helpers: cable_test_support.h.
using testing::MaxSpeed;
using testing::ReferenceLumpedCable;
using testing::RunFixed;

// Nodes evenly spaced on the straight line from a to b.
std::vector<Eigen::Vector3d> StraightLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          int segments) {
  std::vector<Eigen::Vector3d> pts(segments + 1);
  for (int i = 0; i <= segments; ++i) pts[i] = a + (b - a) * (static_cast<double>(i) / segments);
  return pts;
}

// The message LumpedCable::Create throws for p, "" if it accepts p.
std::string CreateError(const LumpedCableParams& p) {
  try {
    LumpedCable::Create(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LumpedCableTest, CreateNamesTheBadField) {
  EXPECT_EQ(CreateError(ReferenceLumpedCable(20)), "");
  LumpedCableParams p = ReferenceLumpedCable(20);
  p.segments = 0;
  EXPECT_EQ(CreateError(p), "segments must be in [1, 100000] (got 0)");
  p = ReferenceLumpedCable(20);
  p.mass_per_length_kgpm = 0.0;
  EXPECT_NE(CreateError(p).find("mass_per_length"), std::string::npos);
  p = ReferenceLumpedCable(20);
  p.normal_drag_coefficient = -1.0;
  EXPECT_NE(CreateError(p).find("normal_drag"), std::string::npos);
  p = ReferenceLumpedCable(20);
  p.axial_stiffness_N = std::nan("");
  EXPECT_NE(CreateError(p).find("axial_stiffness"), std::string::npos);
  // Buoyant (negative net weight) is allowed.
  p = ReferenceLumpedCable(20);
  p.weight_per_length_N_per_m = -0.01;
  EXPECT_EQ(CreateError(p), "");
}

// The sub-step follows the explicit limit of the chain's highest axial mode: with no damping
// dt = fraction * l / c (omega_max = 2 c / l, limit 2 / omega_max). Reference cable, 20
// segments: c = sqrt(265000 / 0.02) = 3640 m/s, l = 1.325 m: dt = 0.5 * 3.640e-4 s.
TEST(LumpedCableTest, SubstepFromAxialWaveSpeed) {
  const LumpedCable cable = LumpedCable::Create(ReferenceLumpedCable(20));
  const double c = std::sqrt(265000.0 / 0.02);
  EXPECT_NEAR(cable.axial_wave_speed_mps(), c, 1e-9 * c);
  EXPECT_NEAR(cable.axial_substep_s(), 0.5 * 1.325 / c, 1e-15);
  // A 0.01 s world step therefore takes ceil(0.01 / 1.82e-4) = 55 sub-steps.
  const std::vector<Eigen::Vector3d> pts =
      StraightLine({0.0, 0.0, 0.0}, {21.0 * 0.98, 0.0, 15.5 * 0.98}, 20);
  LumpedCableState s = cable.MakeState(pts.data(), {0, 0, 0}, {0, 0, 0}, 0.0, nullptr);
  ASSERT_EQ(cable.Advance(0.01, pts.front(), {0, 0, 0}, pts.back(), {0, 0, 0}, nullptr, &s),
            LumpedCableStatus::kOk);
  EXPECT_EQ(s.last_substeps, 55);
}

// Error of the relaxed static shape against the elastic catenary through the same ends.
struct StaticError {
  double force = 0.0;     // max over both ends of |F_lumped - F_catenary| / |F_catenary|
  double position = 0.0;  // max over nodes of |node - catenary point at s_i| [m]
};

StaticError RelaxAndCompare(int segments, const Eigen::Vector3d& top) {
  const LumpedCableParams lp = [&] {
    LumpedCableParams p = ReferenceLumpedCable(segments);
    p.mass_damping_per_s = 2.0;  // relaxation only: zero at rest, so the equilibrium is unchanged
    p.internal_damping_Ns = 20.0;
    return p;
  }();
  const LumpedCable cable = LumpedCable::Create(lp);
  // Start far from the answer: the straight chord (slack: every segment compressed).
  const std::vector<Eigen::Vector3d> pts = StraightLine({0.0, 0.0, 0.0}, top, segments);
  LumpedCableState s = cable.MakeState(pts.data(), {0, 0, 0}, {0, 0, 0}, 0.0, nullptr);
  RunFixed(cable, &s, 40.0, 0.01);
  EXPECT_LT(MaxSpeed(s), 1e-9) << "not at rest after 40 s";

  CatenaryParams cp;
  cp.unstretched_length_m = lp.unstretched_length_m;
  cp.axial_stiffness_N = lp.axial_stiffness_N;
  cp.weight_per_length_N_per_m = lp.weight_per_length_N_per_m;
  const CatenarySolution3d sol = SolveCatenary3d(cp, Eigen::Vector3d::Zero(), top, nullptr);
  EXPECT_EQ(sol.planar.status, CatenaryStatus::kOk);
  std::vector<Eigen::Vector3d> shape(segments + 1);
  CatenaryShape3d(cp, sol, Eigen::Vector3d::Zero(), segments + 1, shape.data());
  StaticError e;
  e.force =
      std::max((s.force_on_bottom_N - sol.force_on_bottom_N).norm() / sol.planar.tension_bottom_N,
               (s.force_on_top_N - sol.force_on_top_N).norm() / sol.planar.tension_top_N);
  for (int i = 0; i <= segments; ++i) {
    e.position = std::max(e.position, (s.position_W[i] - shape[i]).norm());
  }
  return e;
}

// Drag off, the relaxed shape converges to the elastic catenary (hydro::SolveCatenary, itself
// checked against shooting in catenary_shooting_test.cc) as the segments get shorter. Reference
// cable at chord 0.98 L (top tension 8 N, sag ~1.5 m), started from the straight chord. Lumping
// the weight at the nodes is a second-order discretisation: the errors must fall about fourfold
// per halving of the segment (>= 3.5x asked), and their constant must be that of a second-order
// scheme, relative force error <= (l/L)^2 = 1/N^2 and node error <= 0.1 L/N^2. Measured: force
// 6.6e-3, 1.6e-3, 4.1e-4 and nodes 12.5, 3.1, 0.78 mm at 10, 20, 40 segments (N^2 e = 0.65).
TEST(LumpedCableTest, StaticShapeConvergesToCatenary) {
  const Eigen::Vector3d top(0.98 * 26.5 * 21.0 / std::hypot(21.0, 15.5), 0.0,
                            0.98 * 26.5 * 15.5 / std::hypot(21.0, 15.5));
  std::vector<StaticError> errors;
  for (int n : {10, 20, 40}) {
    errors.push_back(RelaxAndCompare(n, top));
    std::printf("static, %d segments: force error %.3e, position error %.3e m\n", n,
                errors.back().force, errors.back().position);
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_GT(errors[i - 1].force / errors[i].force, 3.5) << i;
    EXPECT_GT(errors[i - 1].position / errors[i].position, 3.5) << i;
  }
  EXPECT_LT(errors.back().force, 1.0 / (40.0 * 40.0));
  EXPECT_LT(errors.back().position, 0.1 * 26.5 / (40.0 * 40.0));
}

struct SteadyError {
  double force = 0.0, position = 0.0;
  double tension_top = 0.0;
};

// The steady equations and their shooting solution are in cable_test_support.h (also used across
// the current in cable_3d_test.cc).
SteadyError SteadyCompare(int segments, const Eigen::Vector3d& top, const Eigen::Vector3d& u) {
  LumpedCableParams p = ReferenceLumpedCable(segments);
  p.normal_drag_coefficient = 1.2;
  p.tangential_drag_coefficient = 0.008;
  p.added_mass_coefficient = 0.2;
  p.internal_damping_Ns = 20.0;
  p.mass_damping_per_s = 2.0;  // faster relaxation; zero at rest, so the steady state is unchanged
  p.current_mps = u;
  const LumpedCable cable = LumpedCable::Create(p);
  const std::vector<Eigen::Vector3d> pts = StraightLine({0.0, 0.0, 0.0}, top, segments);
  LumpedCableState s = cable.MakeState(pts.data(), {0, 0, 0}, {0, 0, 0}, 0.0, nullptr);
  RunFixed(cable, &s, 30.0, 0.01);
  EXPECT_LT(MaxSpeed(s), 1e-8) << "not steady after 30 s";

  const Eigen::Vector3d t0 = testing::ShootSteadyCable(p, top);
  std::vector<Eigen::Vector3d> samples;
  const testing::SteadyCableEnd end = testing::IntegrateSteadyCable(p, t0, &samples, segments + 1);
  // The shooting stops at a miss of 1e-12 L (or its rounding floor); 1e-9 m says it converged.
  EXPECT_LT((end.r - top).norm(), 1e-9);
  // Force on the bottom attachment: the tension there pulls it toward the cable, +T(0); on the
  // top one: -T(L).
  SteadyError e;
  e.force = std::max((s.force_on_bottom_N - t0).norm() / t0.norm(),
                     (s.force_on_top_N + end.t_top).norm() / end.t_top.norm());
  for (int i = 0; i <= segments; ++i) {
    e.position = std::max(e.position, (s.position_W[i] - samples[i]).norm());
  }
  e.tension_top = end.t_top.norm();
  return e;
}

// In a uniform current of 1.5 m/s toward -x (a tow at 1.5 m/s seen from the cable) the relaxed
// lumped cable matches the shooting solution of the steady equations (cable_test_support.h). Drag
// at the segment midpoints and lumped at the nodes is again second order: errors fall >= 3.5x per
// halving and stay within the second-order yardstick of the static test. Measured:
// force 4.1e-3, 1.0e-3, 2.6e-4 and nodes 16.6, 4.1, 1.0 mm at 10, 20, 40 segments; top tension 88.5
// N against the 8 N of the weight-only catenary.
TEST(LumpedCableTest, SteadyShapeInUniformCurrentMatchesSteadyEquations) {
  const Eigen::Vector3d top(0.98 * 26.5 * 21.0 / std::hypot(21.0, 15.5), 0.0,
                            0.98 * 26.5 * 15.5 / std::hypot(21.0, 15.5));
  const Eigen::Vector3d u(-1.5, 0.0, 0.0);
  std::vector<SteadyError> errors;
  for (int n : {10, 20, 40}) {
    errors.push_back(SteadyCompare(n, top, u));
    std::printf("current, %d segments: force error %.3e, position error %.3e m (T_top %.2f N)\n", n,
                errors.back().force, errors.back().position, errors.back().tension_top);
  }
  // The drag is what carries the load: far above the 8 N of the weight-only catenary.
  EXPECT_GT(errors.back().tension_top, 50.0);
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_GT(errors[i - 1].force / errors[i].force, 3.5) << i;
    EXPECT_GT(errors[i - 1].position / errors[i].position, 3.5) << i;
  }
  EXPECT_LT(errors.back().force, 1.0 / (40.0 * 40.0));
  EXPECT_LT(errors.back().position, 0.1 * 26.5 / (40.0 * 40.0));
}

// An axial pulse travels at c = sqrt(EA/m). A weightless straight cable, 100 m in 400 segments,
// pretensioned to strain 1e-3, fixed at the top; the bottom end is pulled away with velocity
// V sin^2(pi t / tau) for t < tau, which sends a strain pulse V sin^2 / c. The centroid of the
// tension pulse at the top, t_c = int t dT dt / int dT dt, is the source's (tau / 2) plus the
// zero-frequency group delay of the chain, L / c exactly in unstretched (material) length:
// dispersion of the discrete chain and of the time step shifts only the higher frequencies,
// which do not move a centroid of a linear system. The window ends before the reflection
// returns (3 L / c). Expected: c from t_c within 1e-4. The trapezoidal centroid of a smooth
// pulse sampled 40 times per tau is off by ~(dt/tau)^2/12 tau = 1e-5 of L/c; the tolerance is ten
// times that. Measured: 4e-8.
TEST(LumpedCableTest, AxialPulseTravelsAtWaveSpeed) {
  LumpedCableParams p;
  p.unstretched_length_m = 100.0;
  p.segments = 400;
  p.axial_stiffness_N = 265000.0;
  p.mass_per_length_kgpm = 0.02;
  const LumpedCable cable = LumpedCable::Create(p);
  const double c = cable.axial_wave_speed_mps();
  const double len = p.unstretched_length_m;
  const double strain0 = 1e-3;
  const Eigen::Vector3d top(0.0, 0.0, 0.0), bottom0(-len * (1.0 + strain0), 0.0, 0.0);
  const std::vector<Eigen::Vector3d> pts = StraightLine(bottom0, top, p.segments);
  LumpedCableState s = cable.MakeState(pts.data(), {0, 0, 0}, {0, 0, 0}, 0.0, nullptr);
  const double t0_top = s.force_on_top_N.norm();
  const double tau = 0.2 * len / c;  // pulse 20 m long
  const double v_peak = 0.01;        // m/s: strain rise 2 * (V/2) / c = 2.7e-6 at the fixed end
  const double dt = tau / 40.0;
  double x = bottom0.x();
  double moment = 0.0, area = 0.0, prev_t = 0.0, prev_dtension = 0.0;
  const double t_end = 2.5 * len / c;
  for (double t = 0.0; t < t_end;) {
    const double tn = t + dt;
    auto vel = [&](double tt) {
      return tt < tau ? -v_peak * std::pow(std::sin(kPi * tt / tau), 2) : 0.0;
    };
    // Exact displacement of the end: integral of the velocity.
    auto disp = [&](double tt) {
      const double te = std::min(tt, tau);
      return -v_peak * (0.5 * te - tau / (4.0 * kPi) * std::sin(2.0 * kPi * te / tau));
    };
    x = bottom0.x() + disp(tn);
    ASSERT_EQ(cable.Advance(dt, {x, 0.0, 0.0}, {vel(tn), 0.0, 0.0}, top, {0, 0, 0}, nullptr, &s),
              LumpedCableStatus::kOk);
    const double dtension = s.force_on_top_N.norm() - t0_top;
    // Trapezoidal area and first moment of the tension pulse Delta T(t).
    moment += 0.5 * dt * (tn * dtension + prev_t * prev_dtension);
    area += 0.5 * dt * (dtension + prev_dtension);
    prev_t = tn;
    prev_dtension = dtension;
    t = tn;
  }
  const double t_c = moment / area;
  const double c_measured = len / (t_c - 0.5 * tau);
  std::printf("axial pulse: c = %.3f m/s, measured %.3f m/s (error %.2e)\n", c, c_measured,
              c_measured / c - 1.0);
  EXPECT_NEAR(c_measured, c, 1e-4 * c);
  // The pulse's strain is the end velocity over c, doubled at the fixed end: int Delta T dt =
  // 2 EA D / c with D = V tau / 2 the end's displacement (to 1 %: the pulse's tail is cut).
  const double expected_area = 2.0 * 265000.0 * (0.5 * v_peak * tau) / c;
  EXPECT_NEAR(area, expected_area, 0.01 * expected_area);
}

// The classic 1-DOF snap: a mass M on a massless spring-dashpot that pulls only when stretched
// (k = EA/L, dashpot C/L, no compression), pulled away by a constant F0, integrated here with
// RK4 at 1e-5 s. Returns the largest spring force.
double OneDofPeakTension(double k, double c_dash, double mass, double f0, double x0, double v0,
                         double duration) {
  auto acc = [&](double x, double v) {
    const double spring = x > 0.0 ? std::max(0.0, k * x + c_dash * v) : 0.0;
    return (f0 - spring) / mass;
  };
  double x = x0, v = v0, peak = 0.0;
  const double h = 1e-5;
  for (double t = 0.0; t < duration; t += h) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x > 0.0) peak = std::max(peak, std::max(0.0, k * x + c_dash * v));
  }
  return peak;
}

// Snap load: a 100 kg mass held by a 10 m weightless cable (k = 1e4 N/m, C = 50 N s, 0.02 kg/m)
// against a constant 100 N pull, kicked toward the fixed end at 1 m/s. The cable goes slack
// (tension exactly zero: no compression stiffness) for 1.1 s, then snaps taut: the peak
// tension, ~11 times the static 100 N, must match the 1-DOF oscillator above (energy: F0 +
// v sqrt(k M) = 1100 N without damping) to 2 mu = 0.4 %, mu = m L / M = 0.002 being the
// cable-to-mass ratio that the 1-DOF model neglects (the cable's kinetic energy is ~mu/3 of the
// mass's, and the wave it carries away when jerked taut at most mu). The mass is integrated
// here by symplectic Euler at 1e-4 s with the cable's force, as the engine couples a body.
// Measured: peak 1093.9 N against 1095.1 N (-1.1e-3).
TEST(LumpedCableTest, SnapLoadWhenSlackCableTightens) {
  LumpedCableParams p;
  p.unstretched_length_m = 10.0;
  p.segments = 20;
  p.axial_stiffness_N = 1e5;
  p.mass_per_length_kgpm = 0.02;
  p.internal_damping_Ns = 50.0;
  const LumpedCable cable = LumpedCable::Create(p);
  const double mass = 100.0, f0 = 100.0, v0 = 1.0;
  const double k = p.axial_stiffness_N / p.unstretched_length_m;
  // Static equilibrium: stretched by F0 / k, mass at x < 0, pull toward -x.
  const Eigen::Vector3d top(0.0, 0.0, 0.0);
  Eigen::Vector3d xm(-(p.unstretched_length_m + f0 / k), 0.0, 0.0);
  Eigen::Vector3d vm(v0, 0.0, 0.0);  // toward the fixed end
  const std::vector<Eigen::Vector3d> pts = StraightLine(xm, top, p.segments);
  LumpedCableState s = cable.MakeState(pts.data(), vm, {0, 0, 0}, 0.0, nullptr);
  EXPECT_NEAR(s.force_on_bottom_N.x(), f0 + 50.0 * (-v0 / 10.0), 1e-6);  // elastic + dashpot
  const double dt = 1e-4;
  double peak = 0.0, slack_time = 0.0;
  bool was_slack = false, snapped = false;
  for (int i = 0; i < 40000; ++i) {
    // Mass: F0 toward -x plus the cable's force.
    const Eigen::Vector3d f = Eigen::Vector3d(-f0, 0.0, 0.0) + s.force_on_bottom_N;
    vm += dt * f / mass;
    xm += dt * vm;
    ASSERT_EQ(cable.Advance(dt, xm, vm, top, {0, 0, 0}, nullptr, &s), LumpedCableStatus::kOk);
    const double t_bottom = s.force_on_bottom_N.norm();
    const bool all_slack = *std::max_element(s.tension_N.begin(), s.tension_N.end()) == 0.0;
    if (all_slack) {
      // Slack everywhere: the mass feels exactly nothing (no compression stiffness).
      ASSERT_EQ(t_bottom, 0.0);
      was_slack = true;
      slack_time += dt;
    } else if (was_slack && t_bottom > 0.0) {
      snapped = true;
      peak = std::max(peak, t_bottom);
    }
  }
  ASSERT_TRUE(snapped);
  const double expected = OneDofPeakTension(k, p.internal_damping_Ns / p.unstretched_length_m, mass,
                                            f0, f0 / k, -v0, 4.0);
  const double mu = p.mass_per_length_kgpm * p.unstretched_length_m / mass;
  std::printf("snap: slack %.3f s, peak %.2f N, 1-DOF %.2f N (error %.2e, mu %.1e)\n", slack_time,
              peak, expected, peak / expected - 1.0, mu);
  EXPECT_GT(slack_time, 1.0);
  EXPECT_GT(peak, 10.0 * f0);
  EXPECT_NEAR(peak, expected, 2.0 * mu * expected);
}

// A water velocity field is sampled once per node per Advance and added to the current: a field
// equal to a uniform 1.5 m/s gives the same state, bit for bit, as the current itself.
TEST(LumpedCableTest, FieldAddsToCurrent) {
  struct Uniform : WaterVelocityField {
    Eigen::Vector3d VelocityAt(const Eigen::Vector3d&, double) const override {
      return {-1.5, 0.0, 0.0};
    }
  };
  LumpedCableParams p = ReferenceLumpedCable(10);
  p.normal_drag_coefficient = 1.2;
  LumpedCableParams pc = p;
  pc.current_mps = {-1.5, 0.0, 0.0};
  const LumpedCable a = LumpedCable::Create(p), b = LumpedCable::Create(pc);
  const std::vector<Eigen::Vector3d> pts = StraightLine({0, 0, 0}, {20.0, 0.0, 15.0}, 10);
  const Uniform field;
  LumpedCableState sa = a.MakeState(pts.data(), {0, 0, 0}, {0, 0, 0}, 0.0, &field);
  LumpedCableState sb = b.MakeState(pts.data(), {0, 0, 0}, {0, 0, 0}, 0.0, nullptr);
  for (int i = 0; i < 100; ++i) {
    a.Advance(0.01, pts.front(), {0, 0, 0}, pts.back(), {0, 0, 0}, &field, &sa);
    b.Advance(0.01, pts.front(), {0, 0, 0}, pts.back(), {0, 0, 0}, nullptr, &sb);
  }
  for (size_t i = 0; i < sa.position_W.size(); ++i) EXPECT_EQ(sa.position_W[i], sb.position_W[i]);
  EXPECT_EQ(sa.force_on_top_N, sb.force_on_top_N);
  EXPECT_GT(MaxSpeed(sa), 0.0);  // the drag did move the cable
}

}  // namespace
}  // namespace towsim::hydro
