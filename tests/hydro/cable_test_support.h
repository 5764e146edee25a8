// Test support for the cable kernels' tests (tests/hydro/catenary_test.cc,
// catenary_shooting_test.cc, lumped_cable_test.cc, cable_3d_test.cc): the cables they share, the
// lumped cable's relaxation helpers, and an answer that does not use the lumped model: the
// steady equations of a cable at rest in a uniform current, in three dimensions, integrated by
// RK4 in unstretched arc length and shot onto a given top end (in the x-z plane in
// lumped_cable_test.cc, across the current in cable_3d_test.cc).
//
// Steady equations. Unstretched arc length s from the bottom end (at the origin), T the tension
// force the part above s exerts on the part below, the cable at rest in a uniform current U:
//   dr/ds = (1 + |T|/EA) t,   dT/ds = -f,   t = T/|T|,
//   f = (0, 0, -w) + (1 + |T|/EA) (1/2 rho d) (C_dn |u_n| u_n + C_dt pi |u_t| u_t),
//   u_t = (U.t) t,  u_n = U - u_t,
// the drag per stretched length, hence the factor 1 + strain. The cable must be taut everywhere
// (|T| > 0), as it is under a current.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "towsim/hydro/catenary.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/lumped_cable.h"

namespace towsim::hydro::testing {

/// A catenary's parameters: length [m], EA [N], weight per length [N/m].
inline CatenaryParams Params(double length, double ea, double w) {
  CatenaryParams p;
  p.unstretched_length_m = length;
  p.axial_stiffness_N = ea;
  p.weight_per_length_N_per_m = w;
  return p;
}

/// The reference cable of Yang et al. 2021 as a lumped cable: L = 26.5 m, k = 1e4 N/m
/// (EA = 265 kN), 0.02 kg/m, d = 5 mm, dry weight m0 g, sea water 1025 kg/m^3. Drag, added mass
/// and damping off unless a test sets them.
inline LumpedCableParams ReferenceLumpedCable(int segments) {
  LumpedCableParams p;
  p.unstretched_length_m = 26.5;
  p.segments = segments;
  p.axial_stiffness_N = 265000.0;
  p.mass_per_length_kgpm = 0.02;
  p.weight_per_length_N_per_m = 0.02 * 9.80665;
  p.diameter_m = 0.005;
  p.water_density_kgpm3 = 1025.0;
  return p;
}

/// Advances s with its ends held where they are (at rest) for duration_s at step dt_s; every
/// step must return kOk.
inline void RunFixed(const LumpedCable& cable, LumpedCableState* s, double duration_s,
                     double dt_s) {
  const int n = cable.segments();
  const Eigen::Vector3d a = s->position_W[0], b = s->position_W[n];
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const long steps = std::lround(duration_s / dt_s);
  for (long k = 0; k < steps; ++k) {
    ASSERT_EQ(cable.Advance(dt_s, a, zero, b, zero, nullptr, s), LumpedCableStatus::kOk);
  }
}

/// Largest node speed [m/s].
inline double MaxSpeed(const LumpedCableState& s) {
  double v = 0.0;
  for (const Eigen::Vector3d& u : s.velocity_W) v = std::max(v, u.norm());
  return v;
}

/// Where the integration ends: the top end's position and the tension T(L) there.
struct SteadyCableEnd {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  Eigen::Vector3d t_top = Eigen::Vector3d::Zero();
};

/// Integrates the steady equations from r(0) = 0, T(0) = t0 with `steps` RK4 steps of L/steps
/// under p's weight, drag coefficients, diameter, density and current (the rest of p is unused).
/// If samples is not null it receives sample_count points at s = L k / (sample_count - 1),
/// k = 0 .. sample_count - 1; steps must be a multiple of sample_count - 1.
inline SteadyCableEnd IntegrateSteadyCable(const LumpedCableParams& p, const Eigen::Vector3d& t0,
                                           std::vector<Eigen::Vector3d>* samples = nullptr,
                                           int sample_count = 0, int steps = 4000) {
  const double len = p.unstretched_length_m, ea = p.axial_stiffness_N;
  const double cn = 0.5 * p.water_density_kgpm3 * p.diameter_m * p.normal_drag_coefficient;
  const double ct =
      0.5 * p.water_density_kgpm3 * p.diameter_m * kPi * p.tangential_drag_coefficient;
  using V6 = Eigen::Matrix<double, 6, 1>;  // (r, T)
  auto rhs = [&](const V6& y) {
    const Eigen::Vector3d t = y.tail<3>();
    const double tn = t.norm();
    const Eigen::Vector3d dir = t / tn;
    const double stretch = 1.0 + tn / ea;
    const Eigen::Vector3d& u = p.current_mps;
    const double ut = u.dot(dir);
    const Eigen::Vector3d un = u - ut * dir;
    const Eigen::Vector3d f = Eigen::Vector3d(0.0, 0.0, -p.weight_per_length_N_per_m) +
                              stretch * (cn * un.norm() * un + ct * std::fabs(ut) * ut * dir);
    V6 d;
    d << stretch * dir, -f;
    return d;
  };
  const double ds = len / steps;
  V6 y;
  y << Eigen::Vector3d::Zero(), t0;
  if (samples) samples->assign(1, Eigen::Vector3d::Zero());
  const int every = samples ? steps / (sample_count - 1) : 1;
  for (int k = 0; k < steps; ++k) {
    const V6 k1 = rhs(y), k2 = rhs(y + 0.5 * ds * k1), k3 = rhs(y + 0.5 * ds * k2),
             k4 = rhs(y + ds * k3);
    y += ds / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (samples && (k + 1) % every == 0) samples->push_back(y.head<3>());
  }
  return {y.head<3>(), y.tail<3>()};
}

/// Shooting on T(0) so that r(L) = top (the bottom end at the origin): Newton with a central-
/// difference Jacobian, the step halved until the end miss decreases, continued in the current
/// from 0 (where the weight-only elastic catenary's bottom force, SolveCatenary3d, is the start)
/// to p.current_mps in `stages` stages, each started from the last. Each stage iterates until the
/// miss is below 1e-12 L or cannot be decreased (rounding). Returns T(0), the force the cable
/// exerts on the bottom end.
inline Eigen::Vector3d ShootSteadyCable(const LumpedCableParams& p, const Eigen::Vector3d& top,
                                        int stages = 20) {
  CatenaryParams cp;
  cp.unstretched_length_m = p.unstretched_length_m;
  cp.axial_stiffness_N = p.axial_stiffness_N;
  cp.weight_per_length_N_per_m = p.weight_per_length_N_per_m;
  Eigen::Vector3d t0 = SolveCatenary3d(cp, Eigen::Vector3d::Zero(), top, nullptr).force_on_bottom_N;
  const double tol = 1e-12 * p.unstretched_length_m;
  for (int stage = 1; stage <= stages; ++stage) {
    LumpedCableParams ps = p;
    ps.current_mps = p.current_mps * (static_cast<double>(stage) / stages);
    auto miss = [&](const Eigen::Vector3d& t) -> Eigen::Vector3d {
      return IntegrateSteadyCable(ps, t).r - top;
    };
    Eigen::Vector3d m = miss(t0);
    for (int it = 0; it < 100 && m.norm() >= tol; ++it) {
      Eigen::Matrix3d j;
      const double h = 1e-6 * std::max(1.0, t0.norm());
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d dp = t0, dm = t0;
        dp[c] += h;
        dm[c] -= h;
        j.col(c) = (miss(dp) - miss(dm)) / (2.0 * h);
      }
      const Eigen::Vector3d step = -j.inverse() * m;
      double alpha = 1.0;
      Eigen::Vector3d mn = miss(t0 + step);
      while (alpha > 1e-8 && !(mn.norm() < m.norm())) {
        alpha *= 0.5;
        mn = miss(t0 + alpha * step);
      }
      if (!(mn.norm() < m.norm())) break;  // cannot decrease: at the rounding floor
      t0 += alpha * step;
      m = mn;
    }
  }
  return t0;
}

}  // namespace towsim::hydro::testing
