#include "towsim/hydro/lifting_surface.h"

#include <algorithm>
#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {

double HelmboldLiftSlope(double A, double a0) {
  const double r = a0 / (kPi * A);
  return a0 / (std::sqrt(1.0 + r * r) + r);
}

namespace {

// Lift and drag coefficients at angle of attack α (clamped at stall): C_L = a α_eff with
// Helmbold's slope, C_D = C_D0 + C_L²/(π e A).
struct Coefficients {
  double cl = 0.0, cd = 0.0;
};
Coefficients CoefficientsAt(const LiftingSurfaceDef& s, double alpha) {
  const double aspect = s.span_m * s.span_m / s.area_m2;
  const double slope = HelmboldLiftSlope(aspect, s.section_lift_slope_per_rad);
  const double alpha_eff = std::clamp(alpha, -s.stall_angle_rad, s.stall_angle_rad);
  Coefficients c;
  c.cl = slope * alpha_eff;
  c.cd = s.zero_lift_drag + c.cl * c.cl / (kPi * s.oswald_efficiency * aspect);
  return c;
}

}  // namespace

LiftingSurfaceForce ComputeLiftingSurfaceForce(const LiftingSurfaceDef& s, double pitch_rad,
                                               const Eigen::Vector2d& v_W,
                                               const Eigen::Vector2d& u_fluid_W, double rho) {
  LiftingSurfaceForce out;
  // Velocity of the surface relative to the water, in the body frame.
  const Eigen::Vector2d rel_W = v_W - u_fluid_W;
  const double speed2 = rel_W.squaredNorm();
  if (speed2 < 1e-12) return out;
  const Eigen::Vector2d rel_B = WorldToBody(pitch_rad, rel_W);
  // Flow meets the surface at α = atan2(−w, u) + incidence (α > 0: flow from below).
  const double alpha = std::atan2(-rel_B.y(), rel_B.x()) + s.incidence_rad;
  const auto [cl, cd] = CoefficientsAt(s, alpha);
  const double q_s = 0.5 * rho * speed2 * s.area_m2;
  // Drag along the flow (−rel), lift perpendicular to it: the flow direction d rotated by
  // +90° in the x–z plane, (d_z, −d_x), points up for flow from ahead.
  const Eigen::Vector2d d = -rel_W / std::sqrt(speed2);
  const Eigen::Vector2d l(d.y(), -d.x());
  const Eigen::Vector2d l_oriented = rel_W.dot(BodyToWorld(pitch_rad, {1.0, 0.0})) >= 0.0 ? l : -l;
  out.lift_N = q_s * cl;
  out.drag_N = q_s * cd;
  out.force_W = out.lift_N * l_oriented + out.drag_N * d;
  out.angle_of_attack_rad = alpha;
  return out;
}

LiftingSurfaceForce3 ComputeLiftingSurfaceForce3(const LiftingSurfaceDef& s,
                                                 const Eigen::Matrix3d& R,
                                                 const Eigen::Vector3d& v_W,
                                                 const Eigen::Vector3d& u_fluid_W, double rho,
                                                 double roll_rate) {
  LiftingSurfaceForce3 out;
  const Eigen::Vector3d chord_W = R.col(0);
  const Eigen::Vector3d normal_W =
      s.orientation == SurfaceOrientation::kVertical ? R.col(1) : R.col(2);
  // The relative velocity in the chord–normal plane (its components along the chord and the
  // normal); the spanwise part makes no lift.
  const Eigen::Vector3d rel_W = v_W - u_fluid_W;
  const double rel_c = rel_W.dot(chord_W), rel_n = rel_W.dot(normal_W);
  const double speed2 = rel_c * rel_c + rel_n * rel_n;
  if (speed2 < 1e-12) return out;
  const double alpha = std::atan2(-rel_n, rel_c) + s.incidence_rad;
  const auto [cl, cd] = CoefficientsAt(s, alpha);
  const double q_s = 0.5 * rho * speed2 * s.area_m2;
  // The flow direction d = −rel (in the plane) and, as in the planar function, the lift along d
  // turned by +90° in the plane, (d_n, −d_c) in (chord, normal) components, flipped when the
  // surface moves backward.
  const double speed = std::sqrt(speed2);
  const double d_c = -rel_c / speed, d_n = -rel_n / speed;
  const double sign = rel_c >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d d_W = d_c * chord_W + d_n * normal_W;
  const Eigen::Vector3d l_W = sign * (d_n * chord_W - d_c * normal_W);
  out.lift_N = q_s * cl;
  out.drag_N = q_s * cd;
  out.force_W = out.lift_N * l_W + out.drag_N * d_W;
  out.angle_of_attack_rad = alpha;
  const double aspect = s.span_m * s.span_m / s.area_m2;
  const double slope = HelmboldLiftSlope(aspect, s.section_lift_slope_per_rad);
  out.moment_W =
      -(rho * std::abs(rel_c) * slope * s.area_m2 * s.span_m * s.span_m / 24.0 * roll_rate) *
      chord_W;
  return out;
}

}  // namespace towsim::hydro
