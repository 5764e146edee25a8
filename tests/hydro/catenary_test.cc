// Tests of the elastic catenary solver against independent answers: the classic inextensible
// catenary, the straight elastic spring, RK4 shooting of the cable ODE, and random geometries.
#include "towsim/hydro/catenary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "cable_test_support.h"
#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

constexpr double kG = 9.80665;

// The reference cable of Yang et al. 2021: L = 26.5 m, k = 10000 N/m, 0.02 kg/m.
CatenaryParams ReferenceParams() {
  CatenaryParams p;
  p.unstretched_length_m = 26.5;
  p.axial_stiffness_N = 10000.0 * 26.5;
  p.weight_per_length_N_per_m = 0.02 * kG;
  return p;
}

using testing::Params;  // cable_test_support.h

// The solver's documented convergence bound: 1e-10 * max(L, chord, 1 m, w L^2 / EA).
double SolverTol(const CatenaryParams& p, double x, double z) {
  const double len = p.unstretched_length_m;
  const double stretch = p.weight_per_length_N_per_m * len * len / p.axial_stiffness_N;
  return 1e-10 * std::max({len, std::hypot(x, z), 1.0, stretch});
}

// Independent end position: RK4 integration of the elastic cable ODE from the bottom end,
//   dx/ds = H/T + H/EA,  dz/ds = (V + w s)/T + (V + w s)/EA,  T = sqrt(H^2 + (V + w s)^2),
// with steps graded to 1% of the local length scale T/w (resolves the tension minimum of a
// near-vertical folded cable) and at most L/4000.
Eigen::Vector2d ShootEnd(const CatenaryParams& p, double h, double v, double sign_x) {
  const double len = p.unstretched_length_m;
  const double ea = p.axial_stiffness_N;
  const double w = p.weight_per_length_N_per_m;
  auto rhs = [&](double s) {
    const double u = v + w * s;
    const double t = std::sqrt(h * h + u * u);
    const double inv_t = t > 0.0 ? 1.0 / t : 0.0;
    return Eigen::Vector2d(sign_x * (h * inv_t + h / ea), u * inv_t + u / ea);
  };
  const double ds_max = len / 4000.0;
  const double ds_min = 1e-12 * len;
  Eigen::Vector2d y = Eigen::Vector2d::Zero();
  double s = 0.0;
  while (s < len) {
    double ds = ds_max;
    if (w > 0.0) {
      const double u = v + w * s;
      ds = std::clamp(0.01 * std::sqrt(h * h + u * u) / w, ds_min, ds_max);
    }
    const bool last = ds >= len - s;
    if (last) ds = len - s;
    // The right-hand side does not depend on the state, so k2 == k3.
    const Eigen::Vector2d k1 = rhs(s);
    const Eigen::Vector2d k2 = rhs(s + 0.5 * ds);
    const Eigen::Vector2d k4 = rhs(s + ds);
    y += ds / 6.0 * (k1 + 4.0 * k2 + k4);
    s = last ? len : s + ds;
  }
  return y;
}

bool AllFinite(const CatenarySolution& s) {
  return std::isfinite(s.horizontal_tension_N) && std::isfinite(s.vertical_force_bottom_N) &&
         s.force_on_bottom_N.allFinite() && s.force_on_top_N.allFinite() &&
         std::isfinite(s.tension_bottom_N) && std::isfinite(s.tension_top_N) &&
         std::isfinite(s.residual_m);
}

// Root of the decreasing function f on [lo, hi] by bisection (f(lo) > 0 > f(hi)).
template <class F>
double Bisect(F f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) > 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Inextensible limit, level ends. Expected from the classic catenary z = a cosh(x/a): the
// parameter a solves L = 2 a sinh(X / 2a) (bisection here), H = w a, sag = a (cosh(X/2a) - 1).
// EA = 1e14 N makes the strain ~1e-13, so the elastic correction to H is negligible. Tolerance
// 1e-9 relative: the solver's guaranteed position residual 3e-9 m times the sensitivity
// dH/dX ~ 0.12 H per m is 3.5e-10 H.
TEST(CatenaryTest, InextensibleLimitLevelEnds) {
  const double len = 30.0, span = 20.0, w = 2.0;
  const CatenaryParams p = Params(len, 1e14, w);
  const double a =
      Bisect([&](double aa) { return 2.0 * aa * std::sinh(span / (2.0 * aa)) - len; }, 0.5, 1e4);
  const double sag = a * (std::cosh(span / (2.0 * a)) - 1.0);

  const CatenarySolution sol = SolveCatenary(p, span, 0.0, nullptr);
  ASSERT_EQ(sol.status, CatenaryStatus::kOk);
  EXPECT_NEAR(sol.horizontal_tension_N, w * a, 1e-9 * w * a);
  // Level ends: each end carries half the weight.
  EXPECT_NEAR(sol.vertical_force_bottom_N, -0.5 * w * len, 1e-9 * w * len);

  // The midpoint (s = L/2, index 50 of 101) is the lowest point, at depth = sag, x = X/2.
  std::vector<Eigen::Vector2d> pts(101);
  CatenaryShape(p, sol, span, 101, pts.data());
  EXPECT_NEAR(pts[50].y(), -sag, 1e-9 * len);
  EXPECT_NEAR(pts[50].x(), 0.5 * span, 1e-9 * len);
}

// Inextensible limit, inclined ends. Expected from the catenary through two points:
// sqrt(L^2 - Z^2) = 2 a sinh(X / 2a), H = w a, and V_top + V_bottom = w Z / tanh(X / 2a).
// Tolerance 1e-9 relative as above (residual 5e-9 m, dH/dX ~ 0.08 H per m: 4e-10 H).
TEST(CatenaryTest, InextensibleLimitInclinedEnds) {
  const double len = 50.0, x = 30.0, z = 25.0, w = 7.0;
  const CatenaryParams p = Params(len, 1e15, w);
  const double chord_free = std::sqrt(len * len - z * z);
  const double a = Bisect(
      [&](double aa) { return 2.0 * aa * std::sinh(x / (2.0 * aa)) - chord_free; }, 0.5, 1e5);
  const CatenarySolution sol = SolveCatenary(p, x, z, nullptr);
  ASSERT_EQ(sol.status, CatenaryStatus::kOk);
  EXPECT_NEAR(sol.horizontal_tension_N, w * a, 1e-9 * w * a);
  const double v_sum = 2.0 * sol.vertical_force_bottom_N + w * len;  // V_bottom + V_top
  EXPECT_NEAR(v_sum, w * z / std::tanh(x / (2.0 * a)), 1e-9 * w * len);
}

// Straight elastic spring: for w = 0 (and w = 1e-12 N/m, whose weight 2.7e-11 N is 1e-14 of the
// tension) the tension is EA (chord/L - 1) = 1060 N along the chord. Tolerance 1e-7 relative:
// w = 0 is closed form (exact to rounding); for w = 1e-12 the guaranteed position residual
// 1e-10 * 26.6 m maps through the axial stiffness EA/L = 1e4 N/m to <= 2.7e-5 N = 2.5e-8 T.
TEST(CatenaryTest, StraightElasticSpring) {
  for (double w : {0.0, 1e-12}) {
    for (double sign : {1.0, -1.0}) {
      const CatenaryParams p = Params(26.5, 265000.0, w);
      const double dir_x = sign * 0.8, dir_z = 0.6;
      const double chord = 1.004 * 26.5;
      const double t_expected = 265000.0 * (chord / 26.5 - 1.0);
      const CatenarySolution sol = SolveCatenary(p, chord * dir_x, chord * dir_z, nullptr);
      ASSERT_EQ(sol.status, CatenaryStatus::kOk) << "w=" << w;
      EXPECT_NEAR(sol.tension_bottom_N, t_expected, 1e-7 * t_expected);
      EXPECT_NEAR(sol.tension_top_N, t_expected, 1e-7 * t_expected);
      // Pulls the bottom end toward the top end along the chord, and vice versa.
      EXPECT_NEAR(sol.force_on_bottom_N.x(), t_expected * dir_x, 1e-7 * t_expected);
      EXPECT_NEAR(sol.force_on_bottom_N.y(), t_expected * dir_z, 1e-7 * t_expected);
      EXPECT_NEAR(sol.force_on_top_N.x(), -t_expected * dir_x, 1e-7 * t_expected);
      EXPECT_NEAR(sol.force_on_top_N.y(), -t_expected * dir_z, 1e-7 * t_expected);
    }
  }
}

// A weightless string with chord <= L carries no tension (any slack shape is in equilibrium).
TEST(CatenaryTest, WeightlessSlackStringHasZeroTension) {
  const CatenaryParams p = Params(26.5, 265000.0, 0.0);
  for (double ratio : {0.0, 0.5, 0.999, 1.0}) {
    const CatenarySolution sol = SolveCatenary(p, 0.8 * ratio * 26.5, 0.6 * ratio * 26.5, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk);
    EXPECT_EQ(sol.tension_bottom_N, 0.0);
    EXPECT_EQ(sol.tension_top_N, 0.0);
    EXPECT_EQ(sol.residual_m, 0.0);
  }
}

// Independent shooting check over all regimes: RK4 integration of the cable ODE from the solved
// (H, V) must land on the span end within 1e-6 * max(L, chord). (Solver tolerance is 1e-10, the
// graded RK4 error is ~1e-9 relative, so 1e-6 leaves a wide margin while still catching any wrong
// H or V.) For the near-vertical cases the x end is also checked relative to |span_x| itself.
struct ShootCase {
  const char* name;
  CatenaryParams p;
  double x, z;
};

TEST(CatenaryTest, ShootingCheckAllRegimes) {
  const CatenaryParams ref = ReferenceParams();
  const double len = ref.unstretched_length_m;
  const double cx = 21.0 / std::hypot(21.0, 15.5), cz = 15.5 / std::hypot(21.0, 15.5);
  const std::vector<ShootCase> cases = {
      {"slack 0.7", ref, 0.7 * len * cx, 0.7 * len * cz},
      {"nearly taut 0.999", ref, 0.999 * len * cx, 0.999 * len * cz},
      {"taut 1.0", ref, len * cx, len * cz},
      {"stretched 1.005", ref, 1.005 * len * cx, 1.005 * len * cz},
      {"negative span_x", ref, -0.9 * len * cx, 0.9 * len * cz},
      {"near-vertical folded", ref, 1e-6, 10.0},
      {"near-vertical hanging", ref, 1e-6, 26.6},
      {"near-vertical inverted taut", ref, -1e-6, -26.7},
      {"vertical folded x=0", ref, 0.0, 10.0},
      {"vertical hanging x=0", ref, 0.0, 26.6},
      {"vertical inverted x=0", ref, 0.0, -26.7},
      {"coincident ends", ref, 0.0, 0.0},
      {"level slack", ref, 20.0, 0.0},
      {"level stretched", ref, 26.6, 0.0},
      {"inverted slack", ref, 15.0, -10.0},
      {"inverted taut", ref, 18.0, -19.6},
      {"inverted steep slack", ref, 2.0, -20.0},
      {"heavy long", Params(1000.0, 1e4 * 1000.0, 50.0), 600.0, 500.0},
      {"heavy long level", Params(1000.0, 1e4 * 1000.0, 50.0), 900.0, 0.0},
      {"heavy long taut", Params(1000.0, 1e4 * 1000.0, 50.0), 800.0, 605.0},
      {"light slack", Params(26.5, 265000.0, 1e-9), 0.7 * len * cx, 0.7 * len * cz},
      {"light nearly taut", Params(26.5, 265000.0, 1e-9), 0.9999 * len * cx, 0.9999 * len * cz},
      {"light stretched", Params(26.5, 265000.0, 1e-9), 1.001 * len * cx, 1.001 * len * cz},
      {"very soft heavy", Params(10.0, 50.0, 20.0), 3.0, 4.0},
  };
  for (const ShootCase& c : cases) {
    SCOPED_TRACE(c.name);
    const CatenarySolution sol = SolveCatenary(c.p, c.x, c.z, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk) << ToString(sol.status);
    ASSERT_TRUE(AllFinite(sol));
    EXPECT_LE(sol.residual_m, SolverTol(c.p, c.x, c.z));
    const Eigen::Vector2d end = ShootEnd(c.p, sol.horizontal_tension_N, sol.vertical_force_bottom_N,
                                         c.x < 0.0 ? -1.0 : 1.0);
    const double scale = std::max(c.p.unstretched_length_m, std::hypot(c.x, c.z));
    EXPECT_NEAR(end.x(), c.x, 1e-6 * scale);
    EXPECT_NEAR(end.y(), c.z, 1e-6 * scale);
    if (std::fabs(c.x) < 1e-3) {
      // The tiny horizontal excursion itself must be right (not just ~0): 1e-4 relative.
      EXPECT_NEAR(end.x(), c.x, 1e-4 * std::fabs(c.x) + 1e-12 * scale);
    }
    // Force balance: the two end forces carry the weight.
    const Eigen::Vector2d sum = sol.force_on_bottom_N + sol.force_on_top_N;
    const double weight = c.p.weight_per_length_N_per_m * c.p.unstretched_length_m;
    EXPECT_NEAR(sum.x(), 0.0, 1e-12 * sol.tension_top_N);
    EXPECT_NEAR(sum.y(), -weight, 1e-12 * (sol.tension_top_N + weight));
  }
}

// The near-vertical solution tends continuously to the x = 0 closed form (H -> 0, same V).
TEST(CatenaryTest, NearVerticalTendsToVertical) {
  const CatenaryParams p = ReferenceParams();
  for (double z : {10.0, 26.6, -26.7, 0.0}) {
    const CatenarySolution vert = SolveCatenary(p, 0.0, z, nullptr);
    const CatenarySolution near = SolveCatenary(p, 1e-7, z, nullptr);
    ASSERT_EQ(vert.status, CatenaryStatus::kOk);
    ASSERT_EQ(near.status, CatenaryStatus::kOk);
    EXPECT_EQ(vert.horizontal_tension_N, 0.0);
    EXPECT_LT(near.horizontal_tension_N, 1e-4 * (near.tension_top_N + 1.0));
    // V changes by O(span_x / L) relative (taut) or O(span_x / L * log) (folded).
    EXPECT_NEAR(near.vertical_force_bottom_N, vert.vertical_force_bottom_N,
                1e-4 * (std::fabs(vert.vertical_force_bottom_N) + 1e-3));
  }
  // Coincident ends: the loop hangs from both ends, each carrying about half the weight.
  const CatenarySolution loop = SolveCatenary(p, 0.0, 0.0, nullptr);
  const double weight = p.weight_per_length_N_per_m * p.unstretched_length_m;
  EXPECT_NEAR(loop.vertical_force_bottom_N, -0.5 * weight, 1e-6 * weight);
}

// Reference configuration sweep chord/L = 0.98 -> 1.01 along the (21, 15.5) direction.
// Expected: tension increases monotonically; at 1.01 it approaches the straight spring
// EA (chord/L - 1) = 2650 N (sag correction ~ (wL)^2/T^2 ~ 1e-8, so 1e-3 relative is loose);
// and the elastic-catenary identity T_top - T_bottom = w (Z - (V L + w L^2 / 2) / EA), which
// follows from z(L) = (V L + w L^2/2)/EA + (T_top - T_bottom)/w. (For the elastic cable the naive
// "T_top - T_bottom = w Z" holds only up to w times the elastic vertical stretch; checked too.)
TEST(CatenaryTest, ReferenceConfigSweep) {
  const CatenaryParams p = ReferenceParams();
  const double len = p.unstretched_length_m, ea = p.axial_stiffness_N;
  const double w = p.weight_per_length_N_per_m;
  const double cx = 21.0 / std::hypot(21.0, 15.5), cz = 15.5 / std::hypot(21.0, 15.5);
  double prev_top = -1.0, prev_bottom = -1.0;
  CatenarySolution first, last;
  for (int i = 0; i <= 300; ++i) {
    const double ratio = 0.98 + 0.03 * i / 300.0;
    const double x = ratio * len * cx, z = ratio * len * cz;
    const CatenarySolution sol = SolveCatenary(p, x, z, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk) << "ratio " << ratio;
    EXPECT_GT(sol.tension_top_N, prev_top) << "ratio " << ratio;
    EXPECT_GT(sol.tension_bottom_N, prev_bottom) << "ratio " << ratio;
    prev_top = sol.tension_top_N;
    prev_bottom = sol.tension_bottom_N;
    EXPECT_GT(sol.tension_top_N, sol.tension_bottom_N);
    // Exact identity at the solved z(L), which differs from z by at most the residual
    // (tolerance: w * residual_m, plus 1e-12 * T for the difference of two ~T numbers).
    const double v = sol.vertical_force_bottom_N;
    const double elastic_dz = (v * len + 0.5 * w * len * len) / ea;
    EXPECT_NEAR(sol.tension_top_N - sol.tension_bottom_N, w * (z - elastic_dz),
                1e-12 * sol.tension_top_N + w * sol.residual_m);
    EXPECT_NEAR(sol.tension_top_N - sol.tension_bottom_N, w * z, w * std::fabs(elastic_dz) + 1e-9);
    if (i == 0) first = sol;
    if (i == 300) last = sol;
  }
  // Slack end of the sweep (top tension ~8 N): close to the inextensible catenary through the
  // ends, H = w a with sqrt(L^2 - Z^2) = 2 a sinh(X / 2a). The elastic stretch T L / EA ~ 1 mm
  // against a slack of L - chord = 0.53 m lowers H by O(0.1 %) (0.06 % here); 1 % is the bound.
  const double x0 = 0.98 * len * cx, z0 = 0.98 * len * cz;
  const double a = Bisect(
      [&](double aa) {
        return 2.0 * aa * std::sinh(x0 / (2.0 * aa)) - std::sqrt(len * len - z0 * z0);
      },
      0.01, 1e6);
  EXPECT_NEAR(first.horizontal_tension_N, w * a, 0.01 * w * a);
  EXPECT_NEAR(first.tension_top_N, 8.0, 0.5);  // the brief's "~8 N"
  const double t_spring = ea * 0.01;
  EXPECT_NEAR(last.tension_top_N, t_spring, 1e-3 * t_spring);
}

// Warm start: after a 1 mm move of the top end, the warm-started solve takes <= 3 Newton steps
// and agrees with a cold solve of the moved geometry. Both are converged to 1e-10 * 26.5 m in
// position; the end stiffness J^-1 is at most EA/L = 1e4 N/m, which bounds the force difference
// by 2 * 2.65e-9 m * 1e4 N/m = 5.3e-5 N, hence 1e-4 N.
TEST(CatenaryTest, WarmStartAfterSmallMove) {
  const CatenaryParams p = ReferenceParams();
  const double len = p.unstretched_length_m;
  const double cx = 21.0 / std::hypot(21.0, 15.5), cz = 15.5 / std::hypot(21.0, 15.5);
  for (double ratio : {0.5, 0.9, 0.98, 0.999, 1.0, 1.003, 1.01}) {
    for (const Eigen::Vector2d& move :
         {Eigen::Vector2d(1e-3, 0.0), Eigen::Vector2d(0.0, 1e-3), Eigen::Vector2d(-7e-4, 7e-4),
          Eigen::Vector2d(1e-3 * cx, 1e-3 * cz), Eigen::Vector2d(-1e-3 * cx, -1e-3 * cz)}) {
      SCOPED_TRACE(ratio);
      const double x0 = ratio * len * cx, z0 = ratio * len * cz;
      CatenaryWarmStart warm;
      const CatenarySolution s0 = SolveCatenary(p, x0, z0, &warm);
      ASSERT_EQ(s0.status, CatenaryStatus::kOk);
      ASSERT_TRUE(warm.valid);
      EXPECT_EQ(warm.horizontal_tension_N, s0.horizontal_tension_N);
      // Same geometry again: already converged, no Newton step.
      CatenaryWarmStart warm_same = warm;
      EXPECT_EQ(SolveCatenary(p, x0, z0, &warm_same).iterations, 0);

      const double x1 = x0 + move.x(), z1 = z0 + move.y();
      const CatenarySolution hot = SolveCatenary(p, x1, z1, &warm);
      const CatenarySolution cold = SolveCatenary(p, x1, z1, nullptr);
      ASSERT_EQ(hot.status, CatenaryStatus::kOk);
      ASSERT_EQ(cold.status, CatenaryStatus::kOk);
      EXPECT_LE(hot.iterations, 3);
      EXPECT_NEAR(hot.horizontal_tension_N, cold.horizontal_tension_N, 1e-4);
      EXPECT_NEAR(hot.vertical_force_bottom_N, cold.vertical_force_bottom_N, 1e-4);
      EXPECT_EQ(warm.horizontal_tension_N, hot.horizontal_tension_N);
    }
  }
}

// A simulated trajectory: the top end moves by up to a few mm per step through slack, taut and
// stretched states; every warm-started solve must converge within 3 steps.
TEST(CatenaryTest, WarmStartTrajectory) {
  const CatenaryParams p = ReferenceParams();
  CatenaryWarmStart warm;
  int max_iter = 0;
  for (int i = 0; i < 20000; ++i) {
    const double t = 1e-3 * i;  // s
    const double ratio = 0.995 + 0.012 * std::sin(0.7 * t);
    const double angle = 0.64 + 0.05 * std::sin(1.3 * t);
    const double chord = ratio * p.unstretched_length_m;
    const CatenarySolution sol =
        SolveCatenary(p, chord * std::cos(angle), chord * std::sin(angle), &warm);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk) << "step " << i;
    if (i > 0) max_iter = std::max(max_iter, sol.iterations);
  }
  EXPECT_LE(max_iter, 3);
}

// Property test: random geometries across all regimes (fixed seed). Every solve must be kOk,
// finite, with the documented residual bound, balance the weight, and its end point (from
// CatenaryShape) must agree with the span; every 50th is also checked by RK4 shooting.
TEST(CatenaryTest, RandomGeometriesProperty) {
  std::mt19937_64 rng(20210607);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * uni(rng));
  };
  int max_iter = 0;
  long total_iter = 0;
  const int n_cases = 20000;
  for (int i = 0; i < n_cases; ++i) {
    const double len = log_uniform(0.05, 3000.0);
    const double ea = log_uniform(10.0, 1e8) * len;
    const double w_pick = uni(rng);
    const double w = w_pick < 0.05 ? 0.0 : log_uniform(1e-12, 1e3);
    const CatenaryParams p = Params(len, ea, w);
    // Chord ratio: uniform slack..stretched, clustered near taut, or exactly zero.
    const double r_pick = uni(rng);
    double ratio;
    if (r_pick < 0.45) {
      ratio = 1.05 * uni(rng);
    } else if (r_pick < 0.9) {
      ratio = 1.0 + (uni(rng) < 0.5 ? -1.0 : 1.0) * log_uniform(1e-9, 3e-2);
    } else if (r_pick < 0.98) {
      ratio = 1.0 + 0.5 * uni(rng);  // strongly stretched
    } else {
      ratio = 0.0;
    }
    // Direction: any angle, exactly vertical, exactly level, or nearly vertical.
    const double a_pick = uni(rng);
    double x, z;
    const double chord = ratio * len;
    if (a_pick < 0.05) {
      x = 0.0;
      z = (uni(rng) < 0.5 ? -1.0 : 1.0) * chord;
    } else if (a_pick < 0.1) {
      x = (uni(rng) < 0.5 ? -1.0 : 1.0) * chord;
      z = 0.0;
    } else if (a_pick < 0.2) {
      x = (uni(rng) < 0.5 ? -1.0 : 1.0) * chord * log_uniform(1e-14, 1e-2);
      z = (uni(rng) < 0.5 ? -1.0 : 1.0) * chord;
    } else {
      const double angle = kPi * (2.0 * uni(rng) - 1.0);
      x = chord * std::cos(angle);
      z = chord * std::sin(angle);
    }
    SCOPED_TRACE(::testing::Message() << std::setprecision(17) << "case " << i << " L=" << len
                                      << " EA=" << ea << " w=" << w << " x=" << x << " z=" << z);
    const CatenarySolution sol = SolveCatenary(p, x, z, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk) << ToString(sol.status);
    ASSERT_TRUE(AllFinite(sol));
    ASSERT_GE(sol.horizontal_tension_N, 0.0);
    const double tol = SolverTol(p, x, z);
    ASSERT_LE(sol.residual_m, tol);
    max_iter = std::max(max_iter, sol.iterations);
    total_iter += sol.iterations;
    const Eigen::Vector2d sum = sol.force_on_bottom_N + sol.force_on_top_N;
    const double weight = w * len;
    ASSERT_NEAR(sum.x(), 0.0, 1e-12 * sol.tension_top_N);
    ASSERT_NEAR(sum.y(), -weight, 1e-12 * (sol.tension_top_N + weight));
    const bool weightless_slack = w == 0.0 && std::hypot(x, z) <= len;
    if (!weightless_slack) {
      Eigen::Vector2d pts[3];
      CatenaryShape(p, sol, x, 3, pts);
      ASSERT_TRUE(pts[0].isZero(0.0));
      // The shape uses the same closed forms, so only rounding separates it from residual_m.
      ASSERT_LE(std::hypot(pts[2].x() - x, pts[2].y() - z), 2.0 * tol);
    }
    if (i % 50 == 0 && !weightless_slack) {
      const Eigen::Vector2d end =
          ShootEnd(p, sol.horizontal_tension_N, sol.vertical_force_bottom_N, x < 0 ? -1.0 : 1.0);
      const double scale = std::max(len, std::hypot(x, z));
      ASSERT_NEAR(end.x(), x, 1e-6 * scale);
      ASSERT_NEAR(end.y(), z, 1e-6 * scale);
    }
  }
  std::printf("random geometries: %d cases, max Newton iterations %d, mean %.2f\n", n_cases,
              max_iter, static_cast<double>(total_iter) / n_cases);
  // Observed max is ~11 over 1e6 such cases; the cap is 100.
  EXPECT_LE(max_iter, 25);
}

// Property test of the hardest region: nearly vertical cables whose top end sits near the
// vertical taut thresholds z = +-L or +-(L + w L^2 / 2EA), where the tension nearly vanishes at an
// end and the equations are far from linear. Same checks as above, every 25th by RK4 shooting.
TEST(CatenaryTest, RandomNearVerticalProperty) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * uni(rng));
  };
  auto random_sign = [&]() { return uni(rng) < 0.5 ? -1.0 : 1.0; };
  int max_iter = 0;
  for (int i = 0; i < 20000; ++i) {
    const double len = log_uniform(0.05, 3000.0);
    const double ea = log_uniform(10.0, 1e8) * len;
    const double w = log_uniform(1e-12, 1e3);
    const CatenaryParams p = Params(len, ea, w);
    const double z_taut = len + 0.5 * w * len * len / ea;
    const int mode = i % 4;
    double z;
    if (mode == 0) {
      z = random_sign() * z_taut * (1.0 + random_sign() * log_uniform(1e-12, 1e-1));
    } else if (mode == 1) {
      z = random_sign() * len * (1.0 + random_sign() * log_uniform(1e-12, 1e-1));
    } else if (mode == 2) {
      z = len * (2.0 * uni(rng) - 1.0);
    } else {
      z = random_sign() * len * (1.0 + log_uniform(1e-6, 1e-1));
    }
    const double x = random_sign() * len * log_uniform(1e-13, 0.3);
    SCOPED_TRACE(::testing::Message() << std::setprecision(17) << "case " << i << " L=" << len
                                      << " EA=" << ea << " w=" << w << " x=" << x << " z=" << z);
    const CatenarySolution sol = SolveCatenary(p, x, z, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk) << ToString(sol.status);
    ASSERT_TRUE(AllFinite(sol));
    ASSERT_LE(sol.residual_m, SolverTol(p, x, z));
    max_iter = std::max(max_iter, sol.iterations);
    if (i % 25 == 0) {
      const Eigen::Vector2d end =
          ShootEnd(p, sol.horizontal_tension_N, sol.vertical_force_bottom_N, x < 0 ? -1.0 : 1.0);
      const double scale = std::max(len, std::hypot(x, z));
      ASSERT_NEAR(end.x(), x, 1e-6 * scale);
      ASSERT_NEAR(end.y(), z, 1e-6 * scale);
    }
  }
  std::printf("near-vertical geometries: max Newton iterations %d\n", max_iter);
  EXPECT_LE(max_iter, 25);
}

// CatenaryShape: first point at the origin, last at the span end, interior points on the
// parametric equations of the brief, evaluated here in their textbook (asinh / sqrt) form.
TEST(CatenaryTest, ShapeFollowsParametricEquations) {
  const CatenaryParams p = ReferenceParams();
  const double len = p.unstretched_length_m, ea = p.axial_stiffness_N;
  const double w = p.weight_per_length_N_per_m;
  for (double sign : {1.0, -1.0}) {
    const double x = sign * 17.0, z = 9.0;
    const CatenarySolution sol = SolveCatenary(p, x, z, nullptr);
    ASSERT_EQ(sol.status, CatenaryStatus::kOk);
    const int n = 27;
    std::vector<Eigen::Vector2d> pts(n);
    CatenaryShape(p, sol, x, n, pts.data());
    EXPECT_EQ(pts[0].x(), 0.0);
    EXPECT_EQ(pts[0].y(), 0.0);
    EXPECT_NEAR(pts[n - 1].x(), x, 2.0 * SolverTol(p, x, z));
    EXPECT_NEAR(pts[n - 1].y(), z, 2.0 * SolverTol(p, x, z));
    const double h = sol.horizontal_tension_N, v = sol.vertical_force_bottom_N;
    for (int i = 1; i < n - 1; ++i) {
      const double s = len * i / (n - 1);
      const double xs = h * s / ea + (h / w) * (std::asinh((v + w * s) / h) - std::asinh(v / h));
      const double zs = (v * s + 0.5 * w * s * s) / ea +
                        (h / w) * (std::sqrt(1.0 + std::pow((v + w * s) / h, 2)) -
                                   std::sqrt(1.0 + std::pow(v / h, 2)));
      // Textbook forms lose ~|V|/H * eps relative to cancellation: 1e-10 * L is ample.
      EXPECT_NEAR(pts[i].x(), sign * xs, 1e-10 * len) << i;
      EXPECT_NEAR(pts[i].y(), zs, 1e-10 * len) << i;
    }
  }
  // n < 2 or null output: nothing written.
  Eigen::Vector2d untouched(7.0, 7.0);
  const CatenarySolution sol = SolveCatenary(p, 17.0, 9.0, nullptr);
  CatenaryShape(p, sol, 17.0, 1, &untouched);
  CatenaryShape(p, sol, 17.0, 5, nullptr);
  EXPECT_EQ(untouched, Eigen::Vector2d(7.0, 7.0));
}

// The vertical folded cable: shape goes down from the bottom end to the fold, then up.
TEST(CatenaryTest, ShapeOfVerticalFoldedCable) {
  const CatenaryParams p = ReferenceParams();
  const CatenarySolution sol = SolveCatenary(p, 0.0, 10.0, nullptr);
  ASSERT_EQ(sol.status, CatenaryStatus::kOk);
  std::vector<Eigen::Vector2d> pts(101);
  CatenaryShape(p, sol, 0.0, 101, pts.data());
  // Inextensible estimate of the fold depth: (L - Z) / 2 = 8.25 m below the bottom end
  // (elastic stretch under < 1 N on EA/L = 1e4 N/m is < 1e-4 m).
  double lowest = 0.0;
  for (const Eigen::Vector2d& q : pts) {
    EXPECT_EQ(q.x(), 0.0);
    lowest = std::min(lowest, q.y());
  }
  EXPECT_NEAR(lowest, -8.25, 0.14);  // grid spacing 0.265 m: the sampled minimum is within half
  EXPECT_NEAR(pts.back().y(), 10.0, 1e-9);
}

// Invalid input: kInvalidInput with zero (finite) forces; CheckCatenaryParams names the field.
TEST(CatenaryTest, InvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Bad {
    CatenaryParams p;
    const char* field;
  };
  const std::vector<Bad> bad = {
      {Params(0.0, 1e5, 1.0), "unstretched_length_m"},
      {Params(-1.0, 1e5, 1.0), "unstretched_length_m"},
      {Params(nan, 1e5, 1.0), "unstretched_length_m"},
      {Params(inf, 1e5, 1.0), "unstretched_length_m"},
      {Params(10.0, 0.0, 1.0), "axial_stiffness_N"},
      {Params(10.0, nan, 1.0), "axial_stiffness_N"},
      {Params(10.0, 1e5, nan), "weight_per_length_N_per_m"},
  };
  for (const Bad& b : bad) {
    std::string msg;
    try {
      CheckCatenaryParams(b.p);
    } catch (const std::invalid_argument& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find(b.field), std::string::npos) << msg;
    CatenaryWarmStart warm;
    const CatenarySolution sol = SolveCatenary(b.p, 5.0, 5.0, &warm);
    EXPECT_EQ(sol.status, CatenaryStatus::kInvalidInput);
    EXPECT_EQ(sol.tension_top_N, 0.0);
    EXPECT_TRUE(sol.force_on_bottom_N.allFinite());
    EXPECT_FALSE(warm.valid);
  }
  EXPECT_NO_THROW(CheckCatenaryParams(ReferenceParams()));
  EXPECT_EQ(SolveCatenary(ReferenceParams(), nan, 1.0, nullptr).status,
            CatenaryStatus::kInvalidInput);
  EXPECT_EQ(SolveCatenary(ReferenceParams(), 1.0, inf, nullptr).status,
            CatenaryStatus::kInvalidInput);
  EXPECT_STRNE(ToString(CatenaryStatus::kOk), ToString(CatenaryStatus::kInvalidInput));
  EXPECT_STRNE(ToString(CatenaryStatus::kOk), ToString(CatenaryStatus::kMaxIterations));
}

// A garbage warm start (wrong by orders of magnitude) must still converge to the cold answer
// (force difference bound 1e-4 N as in WarmStartAfterSmallMove).
TEST(CatenaryTest, BadWarmStartStillConverges) {
  const CatenaryParams p = ReferenceParams();
  for (double h0 : {1e-12, 1e-3, 1e3, 1e9}) {
    for (double v0 : {-1e6, 0.0, 1e6}) {
      CatenaryWarmStart warm{h0, v0, true};
      const CatenarySolution hot = SolveCatenary(p, 20.0, 16.0, &warm);
      const CatenarySolution cold = SolveCatenary(p, 20.0, 16.0, nullptr);
      ASSERT_EQ(hot.status, CatenaryStatus::kOk) << h0 << " " << v0;
      EXPECT_NEAR(hot.horizontal_tension_N, cold.horizontal_tension_N, 1e-4);
      EXPECT_NEAR(hot.vertical_force_bottom_N, cold.vertical_force_bottom_N, 1e-4);
    }
  }
}

}  // namespace
}  // namespace towsim::hydro
