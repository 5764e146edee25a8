// The elastic catenary solver against an answer found without its closed forms: the cable's
// equilibrium ODE integrated numerically (RK4 in unstretched arc length, with its sensitivities)
// and the end forces found by shooting (damped Newton on the end-position conditions). Covers
// every regime of the catenary and a property test over random geometries, buoyant ones included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "cable_test_support.h"
#include "towsim/hydro/catenary.h"
#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

constexpr double kG = 9.80665;

using testing::Params;  // cable_test_support.h

// The elastic cable ODE in unstretched arc length s from the bottom end, state
//   y = (x, z, Tx, Tz, dx/dH, dz/dH, dx/dV, dz/dV),
//   dr/ds = (1 + |T|/EA) T/|T|,   dT/ds = (0, w),   T(0) = (H, V),
// where T is the tension force the part above s exerts on the part below. The last four
// components are the sensitivities of r to the initial force (variational equations,
// d/ds dr/dq = [(I - t t^T)/|T| + I/EA] dT/dq with dT/dH = (1, 0), dT/dV = (0, 1)).
using State = Eigen::Matrix<double, 8, 1>;

State Rhs(const State& y, double ea) {
  const double tx = y[2], tz = y[3];
  const double t = std::hypot(tx, tz);
  State d = State::Zero();
  if (!(t > 0.0)) return d;  // never reached by the cases below (H > 0)
  const double ux = tx / t, uz = tz / t;
  d[0] = ux + tx / ea;
  d[1] = uz + tz / ea;
  // d[2] = 0, d[3] = w: set by the caller (w is not in the state).
  const double a11 = (1.0 - ux * ux) / t + 1.0 / ea;
  const double a12 = -ux * uz / t;
  const double a22 = (1.0 - uz * uz) / t + 1.0 / ea;
  d[4] = a11;  // d(dr/dH)/ds = A (1, 0)
  d[5] = a12;
  d[6] = a12;  // d(dr/dV)/ds = A (0, 1)
  d[7] = a22;
  return d;
}

// Integrates from s = 0 to L with classical RK4. The step is at most L/2000 and at most 1% of
// the local length scale |T|/|w| over which the direction turns (this resolves the tension
// minimum of a near-vertical cable), and at least 1e-13 L.
State Integrate(const CatenaryParams& p, double h, double v) {
  const double len = p.unstretched_length_m, ea = p.axial_stiffness_N;
  const double w = p.weight_per_length_N_per_m;
  State y = State::Zero();
  y[2] = h;
  y[3] = v;
  auto f = [&](const State& s) {
    State d = Rhs(s, ea);
    d[3] = w;
    return d;
  };
  double s = 0.0;
  while (s < len) {
    double ds = len / 2000.0;
    if (w != 0.0) ds = std::min(ds, 0.01 * std::hypot(y[2], y[3]) / std::fabs(w));
    ds = std::max(ds, 1e-13 * len);
    const bool last = ds >= len - s;
    if (last) ds = len - s;
    const State k1 = f(y);
    const State k2 = f(y + 0.5 * ds * k1);
    const State k3 = f(y + 0.5 * ds * k2);
    const State k4 = f(y + ds * k3);
    y += ds / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    s = last ? len : s + ds;
  }
  return y;
}

struct Shot {
  bool converged = false;
  double h = 0.0, v = 0.0;
  double residual_m = 0.0;
};

// Shooting: damped Newton on (ln H, V) so that r(L) = (X, Z), from the straight-chord guess
// (tension max(EA (chord/L - 1), |w| L) along the chord, half the weight at each end); the step is
// halved until the end miss decreases. Converged when the miss is below 1e-12 of the length.
Shot ShootForces(const CatenaryParams& p, double x_span, double z_span) {
  const double len = p.unstretched_length_m, ea = p.axial_stiffness_N;
  const double w = p.weight_per_length_N_per_m;
  const double chord = std::hypot(x_span, z_span);
  const double t0 = std::max(ea * (chord / len - 1.0), std::fabs(w) * len);
  // Work with x >= 0 (the problem is symmetric in x).
  const double ax = std::fabs(x_span);
  double h = t0 * ax / chord;
  double v = t0 * z_span / chord - 0.5 * w * len;
  const double tol = 1e-12 * std::max({len, chord, 1.0});
  auto miss = [&](const State& y) { return std::hypot(y[0] - ax, y[1] - z_span); };
  State y = Integrate(p, h, v);
  double res = miss(y);
  Shot out;
  for (int it = 0; it < 200 && res > tol; ++it) {
    // Newton in q = (ln H, V): dr/d ln H = H dr/dH.
    const double j11 = h * y[4], j21 = h * y[5], j12 = y[6], j22 = y[7];
    const double det = j11 * j22 - j12 * j21;
    const double fx = y[0] - ax, fz = y[1] - z_span;
    const double dq1 = -(j22 * fx - j12 * fz) / det;
    const double dq2 = -(-j21 * fx + j11 * fz) / det;
    double alpha = 1.0;
    bool accepted = false;
    for (int ls = 0; ls < 60; ++ls, alpha *= 0.5) {
      const double hn = h * std::exp(std::clamp(alpha * dq1, -20.0, 20.0));
      const double vn = v + alpha * dq2;
      const State yn = Integrate(p, hn, vn);
      const double rn = miss(yn);
      if (std::isfinite(rn) && rn < res) {
        h = hn, v = vn, y = yn, res = rn;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  out.converged = res <= tol;
  out.h = h;
  out.v = v;
  out.residual_m = res;
  return out;
}

// Force on the top end from (H, V): minus the tension at s = L, (-H, -(V + w L)), x mirrored.
Eigen::Vector2d TopForce(const CatenaryParams& p, double h, double v, double sign_x) {
  return {-sign_x * h, -(v + p.weight_per_length_N_per_m * p.unstretched_length_m)};
}

struct Case {
  const char* name;
  CatenaryParams p;
  double x, z;
};

// The reference cable of Yang et al. 2021: L = 26.5 m, k = 1e4 N/m, 0.02 kg/m.
const CatenaryParams kRef = Params(26.5, 1e4 * 26.5, 0.02 * kG);
// The same cable in water with the submerged weight m0 g - rho g pi d^2 / 4 (d = 5 mm): buoyant.
const CatenaryParams kRefInWater =
    Params(26.5, 1e4 * 26.5, 0.02 * kG - 1025.0 * kG * kPi * 0.005 * 0.005 / 4.0);

std::vector<Case> AllRegimes() {
  const double len = 26.5;
  const double cx = 21.0 / std::hypot(21.0, 15.5), cz = 15.5 / std::hypot(21.0, 15.5);
  const CatenaryParams heavy = Params(1000.0, 1e7, 50.0);
  const CatenaryParams light = Params(26.5, 265000.0, 1e-9);
  const CatenaryParams lighter = Params(26.5, 265000.0, 1e-14);
  const CatenaryParams buoyant = Params(26.5, 265000.0, -0.5);
  return {
      {"slack 0.7", kRef, 0.7 * len * cx, 0.7 * len * cz},
      {"slack 0.98", kRef, 0.98 * len * cx, 0.98 * len * cz},
      {"nearly taut 0.999", kRef, 0.999 * len * cx, 0.999 * len * cz},
      {"nearly taut 0.99999", kRef, 0.99999 * len * cx, 0.99999 * len * cz},
      {"taut 1.0", kRef, len * cx, len * cz},
      {"stretched 1.001", kRef, 1.001 * len * cx, 1.001 * len * cz},
      {"stretched 1.05", kRef, 1.05 * len * cx, 1.05 * len * cz},
      {"negative span_x", kRef, -0.9 * len * cx, 0.9 * len * cz},
      {"near-vertical folded", kRef, 1e-3, 10.0},
      {"near-vertical folded 1e-6", kRef, 1e-6, 10.0},
      {"near-vertical hanging", kRef, 1e-3, 26.6},
      {"near-vertical inverted", kRef, 1e-3, -26.7},
      {"level slack", kRef, 20.0, 0.0},
      {"level nearly taut", kRef, 26.49, 0.0},
      {"level stretched", kRef, 26.6, 0.0},
      {"inverted slack", kRef, 15.0, -10.0},
      {"inverted taut", kRef, 18.0, -19.6},
      {"inverted steep", kRef, 2.0, -20.0},
      {"very light slack", light, 0.7 * len * cx, 0.7 * len * cz},
      {"very light nearly taut", light, 0.9999 * len * cx, 0.9999 * len * cz},
      {"very light stretched", light, 1.001 * len * cx, 1.001 * len * cz},
      {"lighter still, slack", lighter, 0.8 * len * cx, 0.8 * len * cz},
      {"buoyant slack", buoyant, 0.8 * len * cx, 0.8 * len * cz},
      {"buoyant nearly taut", buoyant, 0.999 * len * cx, 0.999 * len * cz},
      {"buoyant stretched", buoyant, 1.002 * len * cx, 1.002 * len * cz},
      {"buoyant level", buoyant, 20.0, 0.0},
      {"buoyant inverted", buoyant, 15.0, -10.0},
      {"buoyant near-vertical", buoyant, 1e-3, -10.0},
      {"reference in water (buoyant)", kRefInWater, 0.98 * len * cx, 0.98 * len * cz},
      {"reference in water, taut", kRefInWater, len * cx, len * cz},
      {"heavy long slack", heavy, 600.0, 500.0},
      {"heavy long level", heavy, 900.0, 0.0},
      {"heavy long taut", heavy, 800.0, 605.0},
      {"heavy long inverted", heavy, 700.0, -400.0},
      {"very soft heavy", Params(10.0, 50.0, 20.0), 3.0, 4.0},
  };
}

// Every regime: the solver's end forces agree with shooting to 1e-6 of the larger end tension.
// The shooting answer's own error: RK4 at <= L/2000 (and graded) steps makes the end position
// error ~1e-13 L; the Newton stops at a miss of 1e-12 L; through the end stiffness (at most
// EA/L, plus the geometric stiffness) both give force errors below 1e-8 relative, and the solver's
// own bound 1e-10 L below 1e-7 relative for the stiffest case (stretched 1.001: 1e-10 L * EA/L =
// 2.65e-5 N against 265 N). 1e-6 is the requirement and leaves that margin.
TEST(CatenaryShootingTest, ForcesAgreeWithShootingInEveryRegime) {
  double worst = 0.0;
  for (const Case& c : AllRegimes()) {
    SCOPED_TRACE(c.name);
    const CatenarySolution sol = SolveCatenary(c.p, c.x, c.z, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk) << ToString(sol.status);
    const Shot shot = ShootForces(c.p, c.x, c.z);
    ASSERT_TRUE(shot.converged) << "shooting miss " << shot.residual_m;
    const double sign_x = c.x < 0.0 ? -1.0 : 1.0;
    const Eigen::Vector2d bottom(sign_x * shot.h, shot.v);
    const Eigen::Vector2d top = TopForce(c.p, shot.h, shot.v, sign_x);
    const double scale = std::max(bottom.norm(), top.norm());
    ASSERT_GT(scale, 0.0);
    EXPECT_LE((sol.force_on_bottom_N - bottom).norm(), 1e-6 * scale)
        << std::setprecision(12) << "solver " << sol.force_on_bottom_N.transpose() << " shooting "
        << bottom.transpose();
    EXPECT_LE((sol.force_on_top_N - top).norm(), 1e-6 * scale)
        << std::setprecision(12) << "solver " << sol.force_on_top_N.transpose() << " shooting "
        << top.transpose();
    EXPECT_NEAR(sol.tension_top_N, top.norm(), 1e-6 * scale);
    EXPECT_NEAR(sol.tension_bottom_N, bottom.norm(), 1e-6 * scale);
    worst = std::max({worst, (sol.force_on_bottom_N - bottom).norm() / scale,
                      (sol.force_on_top_N - top).norm() / scale});
  }
  std::printf("catenary vs shooting: largest relative force difference %.2e over %zu regimes\n",
              worst, AllRegimes().size());
}

// A buoyant cable is the mirror image in z of the heavy one: same H, the vertical forces and the
// shape flipped. Expected from the symmetry z -> -z of the equations; exact up to rounding
// (the solver mirrors internally, so the results are equal to the last bits: 1e-12 relative).
TEST(CatenaryShootingTest, BuoyantCableMirrorsHeavyCable) {
  const CatenaryParams heavy = Params(26.5, 265000.0, 0.5);
  const CatenaryParams buoyant = Params(26.5, 265000.0, -0.5);
  const CatenarySolution a = SolveCatenary(heavy, 20.0, -8.0, nullptr);
  const CatenarySolution b = SolveCatenary(buoyant, 20.0, 8.0, nullptr);
  ASSERT_EQ(a.status, CatenaryStatus::kOk);
  ASSERT_EQ(b.status, CatenaryStatus::kOk);
  EXPECT_NEAR(b.horizontal_tension_N, a.horizontal_tension_N, 1e-12 * a.tension_top_N);
  EXPECT_NEAR(b.vertical_force_bottom_N, -a.vertical_force_bottom_N, 1e-12 * a.tension_top_N);
  EXPECT_NEAR(b.force_on_top_N.y(), -a.force_on_top_N.y(), 1e-12 * a.tension_top_N);
  // The buoyant cable rises above the chord: its midpoint is above the chord's midpoint.
  Eigen::Vector2d pa[21], pb[21];
  CatenaryShape(heavy, a, 20.0, 21, pa);
  CatenaryShape(buoyant, b, 20.0, 21, pb);
  for (int i = 0; i < 21; ++i) {
    EXPECT_NEAR(pb[i].x(), pa[i].x(), 1e-12 * 26.5);
    EXPECT_NEAR(pb[i].y(), -pa[i].y(), 1e-12 * 26.5);
  }
  EXPECT_GT(pb[10].y(), 4.0);
  // Force balance: the end forces carry the (negative) weight, w L = -13.25 N.
  const Eigen::Vector2d sum = b.force_on_bottom_N + b.force_on_top_N;
  EXPECT_NEAR(sum.y(), 13.25, 1e-12 * b.tension_top_N);
  // A warm start carries over between buoyant solves.
  CatenaryWarmStart warm;
  SolveCatenary(buoyant, 20.0, 8.0, &warm);
  const CatenarySolution hot = SolveCatenary(buoyant, 20.001, 8.0, &warm);
  ASSERT_EQ(hot.status, CatenaryStatus::kOk);
  EXPECT_LE(hot.iterations, 3);
}

// Property test: thousands of random geometries and cables (fixed seed), buoyant ones included.
// Each solve must converge (kOk: the solver documents a unique solution for every finite input,
// so any other status is a failure, not a fallback), every number finite, the documented
// residual met, and the end point found by integrating the ODE above from the returned (H, V)
// must be the span end within 1e-7 of the length scale (RK4 error ~1e-13, solver bound 1e-10).
TEST(CatenaryShootingTest, RandomGeometriesConvergeAndLandOnTheEnd) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * uni(rng));
  };
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double len = log_uniform(0.1, 2000.0);
    const double ea = log_uniform(100.0, 1e8) * len;
    const double w = (uni(rng) < 0.3 ? -1.0 : 1.0) * log_uniform(1e-10, 1e3);
    const CatenaryParams p = Params(len, ea, w);
    const double pick = uni(rng);
    const double ratio = pick < 0.4 ? uni(rng)
                         : pick < 0.8
                             ? 1.0 + (uni(rng) < 0.5 ? -1.0 : 1.0) * log_uniform(1e-8, 0.02)
                             : 1.0 + 0.3 * uni(rng);
    const double angle = kPi * (2.0 * uni(rng) - 1.0);
    const double x = ratio * len * std::cos(angle), z = ratio * len * std::sin(angle);
    if (std::fabs(x) < 1e-9 * len) continue;  // exactly vertical: closed form, tested elsewhere
    SCOPED_TRACE(::testing::Message() << std::setprecision(17) << "case " << i << " L=" << len
                                      << " EA=" << ea << " w=" << w << " x=" << x << " z=" << z);
    const CatenarySolution sol = SolveCatenary(p, x, z, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk) << ToString(sol.status);
    ASSERT_TRUE(std::isfinite(sol.horizontal_tension_N) &&
                std::isfinite(sol.vertical_force_bottom_N) && sol.force_on_top_N.allFinite() &&
                sol.force_on_bottom_N.allFinite() && std::isfinite(sol.residual_m));
    const double scale = std::max({len, std::hypot(x, z), 1.0, std::fabs(w) * len * len / ea});
    ASSERT_LE(sol.residual_m, 1e-10 * scale);
    if (sol.horizontal_tension_N > 0.0) {
      const State y = Integrate(p, sol.horizontal_tension_N, sol.vertical_force_bottom_N);
      ASSERT_NEAR(y[0], std::fabs(x), 1e-7 * scale);
      ASSERT_NEAR(y[1], z, 1e-7 * scale);
    }
  }
}

// Non-finite input is reported, never solved into NaN forces.
TEST(CatenaryShootingTest, NonFiniteInputIsReportedNotPropagated) {
  const double nan = std::nan("");
  for (const CatenaryParams& p : {Params(nan, 1e5, 1.0), Params(10.0, nan, 1.0),
                                  Params(10.0, 1e5, nan), Params(10.0, 1e5, HUGE_VAL)}) {
    const CatenarySolution sol = SolveCatenary(p, 5.0, 5.0, nullptr);
    EXPECT_EQ(sol.status, CatenaryStatus::kInvalidInput);
    EXPECT_TRUE(sol.force_on_top_N.allFinite());
    EXPECT_THROW(CheckCatenaryParams(p), std::invalid_argument);
  }
  EXPECT_EQ(SolveCatenary(kRef, HUGE_VAL, 1.0, nullptr).status, CatenaryStatus::kInvalidInput);
}

}  // namespace
}  // namespace towsim::hydro
