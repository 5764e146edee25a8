// Low-aspect-ratio lifting surfaces (wings, fins): lift from the angle of attack with Helmbold's
// lift slope, induced and profile drag. Works in the body's x–z plane (hydro/frames.h).
#pragma once

#include <Eigen/Core>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {

/// One lifting surface (a wing or a horizontal fin pair), in its body's frame.
struct LiftingSurfaceDef {
  double area_m2 = 0.0;                                ///< planform area S (> 0)
  double span_m = 0.0;                                 ///< span b (> 0); aspect ratio A = b²/S
  Eigen::Vector2d center_B = Eigen::Vector2d::Zero();  ///< aerodynamic centre (x_B, z_B) [m]
  double incidence_rad = 0.0;                     ///< incidence to x_B, positive leading edge up
  double section_lift_slope_per_rad = 2.0 * kPi;  ///< 2-D slope a0 (thin airfoil: 2π)
  double zero_lift_drag = 0.0;                    ///< C_D0 on S
  double oswald_efficiency = 0.9;                 ///< e in C_Di = C_L²/(π e A)
  double stall_angle_rad = 0.35;  ///< |α| beyond which C_L stays at its stall value
};

/// Helmbold's lift slope of a finite wing: a = a0 / (√(1 + (a0/(πA))²) + a0/(πA)) [1/rad].
/// Tends to a0 for A → ∞ and to the slender-wing πA/2 for A → 0.
double HelmboldLiftSlope(double aspect_ratio, double section_slope_per_rad);

/// Lift and drag on one surface.
struct LiftingSurfaceForce {
  Eigen::Vector2d force_W = Eigen::Vector2d::Zero();  ///< lift + drag, world x–z [N]
  double lift_N = 0.0;  ///< component perpendicular to the relative flow (+ upward)
  double drag_N = 0.0;  ///< component along the relative flow (>= 0)
  double angle_of_attack_rad = 0.0;
};

/// Force on a surface whose aerodynamic centre moves at `velocity_W` through water moving at
/// `fluid_velocity_W`, on a body at pitch θ (nose up). Lift is perpendicular to the relative
/// flow in the x–z plane, positive toward +z_B for positive α.
LiftingSurfaceForce ComputeLiftingSurfaceForce(const LiftingSurfaceDef& s, double pitch_rad,
                                               const Eigen::Vector2d& velocity_W,
                                               const Eigen::Vector2d& fluid_velocity_W,
                                               double density_kgpm3);

}  // namespace towsim::hydro
