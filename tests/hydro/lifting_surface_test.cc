// Lifting surfaces against Helmbold's formula and thin-wing limits.
#include "towsim/hydro/lifting_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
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

TEST(LiftingSurface, ThreeDimensionalForceIsThePlanarOneAndTheFinIsTheWingTurned) {
  // A horizontal surface on a pitched body with no lateral flow: the planar function's force in
  // x and z (the same expressions, 1e-12). A vertical fin on a level body sliding sideways at v:
  // the wing's force at w = v, its z component now along y (the fin is the wing rolled by 90°
  // about x_B, which takes z_B to y_B). A spanwise flow adds nothing (the independence
  // principle the function states).
  LiftingSurfaceDef s;
  s.area_m2 = 0.4;
  s.span_m = 0.8;
  s.zero_lift_drag = 0.02;
  s.incidence_rad = 0.03;
  const double rho = 1025.0;
  for (double pitch : {-0.2, 0.0, 0.15}) {
    for (const Eigen::Vector2d& v : {Eigen::Vector2d(2.5, -0.3), Eigen::Vector2d(-1.0, 0.2)}) {
      const Eigen::Vector2d u(0.1, 0.05);
      const LiftingSurfaceForce f2 = ComputeLiftingSurfaceForce(s, pitch, v, u, rho);
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
      const LiftingSurfaceForce3 f3 =
          ComputeLiftingSurfaceForce3(s, R, {v.x(), 0.0, v.y()}, {u.x(), 0.0, u.y()}, rho);
      EXPECT_NEAR(f3.force_W.x(), f2.force_W.x(), 1e-12 * f2.force_W.norm());
      EXPECT_NEAR(f3.force_W.z(), f2.force_W.y(), 1e-12 * f2.force_W.norm());
      EXPECT_EQ(f3.force_W.y(), 0.0);
      EXPECT_NEAR(f3.lift_N, f2.lift_N, 1e-12 * f2.force_W.norm());
      EXPECT_NEAR(f3.angle_of_attack_rad, f2.angle_of_attack_rad, 1e-15);
      // The fin, sliding at v.y() to port.
      LiftingSurfaceDef fin = s;
      fin.orientation = SurfaceOrientation::kVertical;
      const LiftingSurfaceForce3 wing = ComputeLiftingSurfaceForce3(
          s, Eigen::Matrix3d::Identity(), {v.x(), 0.0, v.y()}, Eigen::Vector3d::Zero(), rho);
      const LiftingSurfaceForce3 side = ComputeLiftingSurfaceForce3(
          fin, Eigen::Matrix3d::Identity(), {v.x(), v.y(), 0.0}, Eigen::Vector3d::Zero(), rho);
      EXPECT_NEAR(side.force_W.x(), wing.force_W.x(), 1e-12 * wing.force_W.norm());
      EXPECT_NEAR(side.force_W.y(), wing.force_W.z(), 1e-12 * wing.force_W.norm());
      EXPECT_EQ(side.force_W.z(), 0.0);
      // Spanwise flow (along y for the wing) changes nothing.
      const LiftingSurfaceForce3 swept = ComputeLiftingSurfaceForce3(
          s, Eigen::Matrix3d::Identity(), {v.x(), 0.7, v.y()}, Eigen::Vector3d::Zero(), rho);
      EXPECT_EQ(swept.force_W, wing.force_W);
    }
  }
}

TEST(LiftingSurface, RollingSpanIsDampedByItsStrips) {
  // A wing (and a fin) rolling at p while moving at V: the strip estimate of the span's roll
  // damping, −(ρ V a S b²/24) p about x_B (Etkin's C_lp = −a/12 of a rectangular wing: each
  // span element at η meets the flow at −p η / V), from a = Helmbold's slope; no moment
  // without roll.
  LiftingSurfaceDef s;
  s.area_m2 = 0.6;
  s.span_m = 1.2;
  const double rho = 1025.0, V = 2.5, p = 0.3;
  const double a = HelmboldLiftSlope(1.2 * 1.2 / 0.6, 2 * kPi);
  for (SurfaceOrientation o : {SurfaceOrientation::kHorizontal, SurfaceOrientation::kVertical}) {
    s.orientation = o;
    const LiftingSurfaceForce3 f = ComputeLiftingSurfaceForce3(
        s, Eigen::Matrix3d::Identity(), {V, 0.0, 0.0}, Eigen::Vector3d::Zero(), rho, p);
    EXPECT_NEAR(f.moment_W.x(), -rho * V * a * 0.6 * 1.44 / 24.0 * p, 1e-9);
    EXPECT_EQ(f.moment_W.y(), 0.0);
    EXPECT_EQ(f.moment_W.z(), 0.0);
    EXPECT_EQ(ComputeLiftingSurfaceForce3(s, Eigen::Matrix3d::Identity(), {V, 0.0, 0.0},
                                          Eigen::Vector3d::Zero(), rho)
                  .moment_W,
              Eigen::Vector3d::Zero());
  }
}

}  // namespace
}  // namespace towsim::hydro
