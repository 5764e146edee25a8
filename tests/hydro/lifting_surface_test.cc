// Lifting surfaces against Helmbold's formula and thin-wing limits.
#include "towsim/hydro/lifting_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

TEST(LiftingSurface, HelmboldLimits) {
  const double a0 = 2 * kPi;
  // Large aspect ratio → a0; small → slender-wing πA/2.
  EXPECT_NEAR(HelmboldLiftSlope(1e6, a0), a0, 1e-4);
  EXPECT_NEAR(HelmboldLiftSlope(1e-4, a0), kPi * 1e-4 / 2, 1e-9);
  // The notes' vehicle planform, A = 0.63: a = 2π/(√(1+3.175²) + 3.175) = 0.966 /rad.
  const double A = 1.24 * 1.24 / (1.971 * 1.24);
  const double r = a0 / (kPi * A);
  EXPECT_NEAR(HelmboldLiftSlope(A, a0), a0 / (std::sqrt(1 + r * r) + r), 1e-15);
  EXPECT_NEAR(HelmboldLiftSlope(A, a0), 0.966, 2e-3);
}

TEST(LiftingSurface, LiftAndDragInLevelFlow) {
  LiftingSurfaceDef s;
  s.area_m2 = 1.0;
  s.span_m = 2.0;
  s.zero_lift_drag = 0.01;
  s.oswald_efficiency = 1.0;
  const double rho = 1000, U = 2.0, alpha = 0.05;
  // Body pitched nose up by α moving horizontally at U: angle of attack α, lift up.
  const LiftingSurfaceForce f = ComputeLiftingSurfaceForce(s, alpha, {U, 0.0}, {0.0, 0.0}, rho);
  const double a = HelmboldLiftSlope(4.0, 2 * kPi);
  const double q = 0.5 * rho * U * U;
  EXPECT_NEAR(f.angle_of_attack_rad, alpha, 1e-12);
  EXPECT_NEAR(f.lift_N, q * a * alpha, 1e-9);
  EXPECT_NEAR(f.drag_N, q * (0.01 + a * a * alpha * alpha / (kPi * 4.0)), 1e-9);
  // Flow from ahead: lift along +z, drag along −x.
  EXPECT_NEAR(f.force_W.y(), f.lift_N, 1e-9);
  EXPECT_NEAR(f.force_W.x(), -f.drag_N, 1e-9);
  // A body sinking at w sees flow from below: positive α = atan(w/U) even at zero pitch.
  const LiftingSurfaceForce g = ComputeLiftingSurfaceForce(s, 0.0, {U, -0.1}, {0, 0}, rho);
  EXPECT_NEAR(g.angle_of_attack_rad, std::atan2(0.1, U), 1e-12);
  // Incidence adds to the angle of attack; stall caps it.
  s.incidence_rad = 0.02;
  EXPECT_NEAR(ComputeLiftingSurfaceForce(s, 0.0, {U, 0}, {0, 0}, rho).angle_of_attack_rad, 0.02,
              1e-12);
  s.stall_angle_rad = 0.1;
  const LiftingSurfaceForce st = ComputeLiftingSurfaceForce(s, 0.5, {U, 0}, {0, 0}, rho);
  EXPECT_NEAR(st.lift_N, q * a * 0.1, 1e-9);
}

}  // namespace
}  // namespace towsim::hydro
