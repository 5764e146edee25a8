#include "towsim/hydro/lifting_surface.h"

#include <algorithm>
#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {

double HelmboldLiftSlope(double A, double a0) {
  const double r = a0 / (kPi * A);
  return a0 / (std::sqrt(1.0 + r * r) + r);
}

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
  const double aspect = s.span_m * s.span_m / s.area_m2;
  const double slope = HelmboldLiftSlope(aspect, s.section_lift_slope_per_rad);
  const double alpha_eff = std::clamp(alpha, -s.stall_angle_rad, s.stall_angle_rad);
  const double cl = slope * alpha_eff;
  const double cd = s.zero_lift_drag + cl * cl / (kPi * s.oswald_efficiency * aspect);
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

}  // namespace towsim::hydro
