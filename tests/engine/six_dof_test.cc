// A free hull in six degrees of freedom through Bullet (HydroBodyAction3, SplitAddedMass6)
// against closed forms and the planar world: the box barge's roll free decay period, a level
// hull that stays level, and head-sea heave and pitch equal to the planar adapter's.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "free_hull.h"

namespace towsim {
namespace {

constexpr double kRho = BoxHull::kRho, kG = BoxHull::kG;
constexpr double kDeg = hydro::kPi / 180.0;
// What stays zero by symmetry stays at round-off of the states: double-precision Bullet keeps
// it below 1e-12 here; single-precision Bullet rounds the states to ε = 1.2e-7 of their size
// (angles of a few degrees, positions of metres), so 1e-5 there.
constexpr double kZeroBySymmetry = TOWSIM_BULLET_DOUBLE ? 1e-9 : 1e-5;

// The roll natural frequency of the box with A44(ω) about the CG from its own sections:
// ω = √(ρ g ∇ GM_T / (I44 + A44(ω))), iterated to a fixed point; A44 the (p, p) entry of the
// 6 × 6 added mass about the CG (the solver's a44 about the waterline moved to the CG with its
// a22 and a24). Also A22 and A24 there, for the coupled estimate.
struct RollNatural {
  double omega_radps = 0.0, a44 = 0.0, a22 = 0.0, a24 = 0.0;
};
RollNatural RollNaturalFrequency(const BoxHull& hull) {
  const double c44 = kRho * kG * (hull.mass_kg / kRho) * hull.Gm();
  RollNatural r;
  r.omega_radps = std::sqrt(c44 / hull.Inertia().x());
  for (int i = 0; i < 30; ++i) {
    double z = 0.0;
    const hydro::StripBody m = hull.Model(r.omega_radps, &z);
    hydro::RigidState eq;
    eq.position_W = {0.0, 0.0, z};
    const Eigen::Matrix<double, 6, 6> A = m.AddedMass6At(eq, kRho).matrix;
    r.a44 = A(3, 3);
    r.a22 = A(1, 1);
    r.a24 = A(1, 3);
    r.omega_radps = std::sqrt(c44 / (hull.Inertia().x() + r.a44));
  }
  return r;
}

TEST(SixDof, BoxBargeRollFreeDecayPeriodIsTheClosedForm) {
  // A box barge heeled 4° in calm water and released, free in six degrees of freedom, its
  // sections radiating at the roll natural frequency. Expected (the closed form):
  // T = 2π √((I44 + A44)/(ρ g ∇ GM_T)), A44 the roll added inertia about the CG at that
  // frequency (RollNaturalFrequency). Within 3 %: what moves the measured period is the
  // sway–roll coupling (the free sway, pushed by the roll through A24, shortens the period to
  // T √(1 − A24²/((m + A22)(I44 + A44))), printed), the damping (a damped period is longer by
  // 1/√(1 − ζ²)), and the explicit remainder's one-step lag.
  const BoxHull barges[] = {
      // The reference ship's box (scenes/paper_head_waves.yaml), roll gyradius 0.35 B.
      {9.0, 2.0, 2.09, 3867.97, 0.8, 0.35 * 2.0, 2.25, 36},
      // A deeper barge: 10 × 4 × 2 m at T = 1 m, its CG at the waterline.
      {10.0, 4.0, 2.0, kRho * 40.0, 1.0, 0.35 * 4.0, 2.5, 20},
  };
  for (const BoxHull& hull : barges) {
    const RollNatural rn = RollNaturalFrequency(hull);
    const double I44 = hull.Inertia().x();
    const double expected = 2.0 * hydro::kPi / rn.omega_radps;
    const double coupled =
        expected * std::sqrt(1.0 - rn.a24 * rn.a24 / ((hull.mass_kg + rn.a22) * (I44 + rn.a44)));
    FreeHull h(hull, rn.omega_radps, hydro::RegularWave::Calm(kRho, kG),
               {.start_attitude = {4.0 * kDeg, 0.0, 0.0}});
    const double dt = expected / 200.0;
    std::vector<double> roll;
    for (int i = 0; i < 1600; ++i) {
      h.Step(dt);
      roll.push_back(h.attitude().roll_rad);
    }
    const std::vector<double> up = UpCrossings(roll, dt);
    ASSERT_GE(up.size(), 4u);
    const double measured = (up[3] - up[0]) / 3.0;
    std::printf(
        "[measured] %.0f m box: roll period %.4f s, closed form %.4f s (%+.2f %%), with sway "
        "coupling %.4f s; A44 %.4g kg m2 = %.2f I44, explicit ratio %.3f (couplings %.3f)\n",
        hull.length_m, measured, expected, 100.0 * (measured / expected - 1.0), coupled, rn.a44,
        rn.a44 / I44, h.split().explicit_ratio, h.split().coupling_ratio);
    EXPECT_NEAR(measured, expected, 0.03 * expected) << hull.length_m;
  }
}

TEST(SixDof, LevelHullStaysLevelAndOnItsCentrePlane) {
  // Free in six degrees of freedom at its calm equilibrium: nothing lateral is excited (the
  // hull's forces are symmetric), so sway, roll and yaw stay at round-off and the heave at its
  // equilibrium (the floating heave's bisection ends at 1e-12 m).
  const BoxHull ship{9.0, 2.0, 2.09, 3867.97, 0.8, 0.7, 2.25, 36};
  FreeHull h(ship, 1.757, hydro::RegularWave::Calm(kRho, kG));
  for (int i = 0; i < 2000; ++i) h.Step(0.01);
  const hydro::RigidState s = h.state();
  const hydro::EulerAngles a = h.attitude();
  EXPECT_LT(std::abs(s.position_W.y()), kZeroBySymmetry);
  EXPECT_LT(std::abs(a.roll_rad), kZeroBySymmetry);
  EXPECT_LT(std::abs(a.yaw_rad), kZeroBySymmetry);
  EXPECT_LT(std::abs(a.pitch_rad), kZeroBySymmetry);
  EXPECT_LT(std::abs(s.position_W.z() - h.heave_z()), 1e-6 + 10 * kZeroBySymmetry);
}

TEST(SixDof, HeadSeaHeaveAndPitchAreThePlanarAdaptersAndNothingLateralMoves) {
  // The reference ship at 5 kn in the reference wave (H 0.5 m, λ 36 m, head seas), surge held
  // at its speed: free in six degrees of freedom through HydroBodyAction3 it heaves and pitches
  // as the planar HydroBodyAction makes it, and sways, rolls and yaws not at all (the sea is the
  // same on both sides of the centre plane). The amplitudes over the last ten encounter periods
  // agree within 1 % (measured: 0.2 % in heave, 0.3 % in pitch): the 3-D kernel's sections are
  // normal to x_B where the planar kernel's are vertical, and at the ship's 2.5° of pitch
  // 1/cos θ − 1 = 1e-3 of a section's immersion below its centre (0.6–1.1 m) is 2–4 % of the
  // 0.21 m draft at the ends; its box Froude–Krylov differs by (k T)²/24 = 6e-5; the split is
  // the same in heave and pitch. Lateral motion: round-off of mirrored sums (kZeroBySymmetry).
  const BoxHull ship{9.0, 2.0, 2.09, 3867.97, 0.8, 0.7, 2.25, 36};
  hydro::RegularWaveSettings ws;
  ws.height_m = 0.5;
  ws.length_m = 36.0;
  const hydro::RegularWave wave = hydro::RegularWave::Create(ws);
  const double U = 2.572, we = wave.encounter_frequency_radps(U), dt = 0.01;
  FreeHull planar(ship, we, wave, {.planar = true, .surge_locked = true, .start_speed_mps = U});
  FreeHull six(ship, we, wave, {.surge_locked = true, .start_speed_mps = U});
  const int n = static_cast<int>(std::lround(30.0 * 2.0 * hydro::kPi / we / dt));
  const int tail = static_cast<int>(std::lround(10.0 * 2.0 * hydro::kPi / we / dt));
  double heave2[2] = {0, 0}, pitch2[2] = {0, 0}, lateral = 0.0;
  for (int i = 0; i < n; ++i) {
    planar.Step(dt);
    six.Step(dt);
    const hydro::RigidState p = planar.state(), s = six.state();
    const hydro::EulerAngles ap = planar.attitude(), as = six.attitude();
    lateral = std::max(
        {lateral, std::abs(s.position_W.y()), std::abs(as.roll_rad), std::abs(as.yaw_rad)});
    if (i < n - tail) continue;
    heave2[0] = std::max(heave2[0], std::abs(p.position_W.z() - planar.heave_z()));
    heave2[1] = std::max(heave2[1], std::abs(s.position_W.z() - six.heave_z()));
    pitch2[0] = std::max(pitch2[0], std::abs(ap.pitch_rad));
    pitch2[1] = std::max(pitch2[1], std::abs(as.pitch_rad));
  }
  std::printf("[measured] heave amplitude planar %.5f m, 6-DOF %.5f m; pitch %.4f, %.4f deg\n",
              heave2[0], heave2[1], pitch2[0] / kDeg, pitch2[1] / kDeg);
  EXPECT_NEAR(heave2[1], heave2[0], 0.01 * heave2[0]);
  EXPECT_NEAR(pitch2[1], pitch2[0], 0.01 * pitch2[0]);
  EXPECT_LT(lateral, kZeroBySymmetry);
}

}  // namespace
}  // namespace towsim
