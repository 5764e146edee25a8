// Low-aspect-ratio lifting surfaces (wings, fins): lift from the angle of attack with Helmbold's
// lift slope, induced and profile drag. Works in the body's x–z plane (hydro/frames.h).
#pragma once

#include <Eigen/Core>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {

/// How a surface lies in its body: horizontal (a wing or a horizontal tail: its normal is z_B,
/// its lift acts in the x_B–z_B plane from the angle of attack) or vertical (a fin: its normal
/// is y_B, its side force acts in the x_B–y_B plane from the sideslip).
enum class SurfaceOrientation { kHorizontal, kVertical };

/// One lifting surface (a wing, a horizontal tail or a vertical fin), in its body's frame.
struct LiftingSurfaceDef {
  double area_m2 = 0.0;                                ///< planform area S (> 0)
  double span_m = 0.0;                                 ///< span b (> 0); aspect ratio A = b²/S
  Eigen::Vector2d center_B = Eigen::Vector2d::Zero();  ///< aerodynamic centre (x_B, z_B) [m]
  double incidence_rad = 0.0;                     ///< incidence to x_B, positive leading edge up
  double section_lift_slope_per_rad = 2.0 * kPi;  ///< 2-D slope a0 (thin airfoil: 2π)
  double zero_lift_drag = 0.0;                    ///< C_D0 on S
  double oswald_efficiency = 0.9;                 ///< e in C_Di = C_L²/(π e A)
  double stall_angle_rad = 0.35;  ///< |α| beyond which C_L stays at its stall value
  SurfaceOrientation orientation = SurfaceOrientation::kHorizontal;
  double center_y_B_m = 0.0;  ///< y_B of the aerodynamic centre (0: on the centre plane) [m]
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

/// Lift and drag on one surface in three dimensions.
struct LiftingSurfaceForce3 {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< lift + drag, world [N]
  /// The span's roll damping about the surface's chord axis x_B through its centre [N m, world].
  Eigen::Vector3d moment_W = Eigen::Vector3d::Zero();
  double lift_N = 0.0;  ///< along the lift direction (toward +normal for positive α)
  double drag_N = 0.0;  ///< along the relative flow (>= 0)
  double angle_of_attack_rad = 0.0;
};

/// The same in three dimensions, on a body whose orientation (body to world) is R: the surface's
/// chord axis is x_B and its normal n is z_B (horizontal) or y_B (vertical). The flow is the
/// relative velocity with its spanwise part (along x_B × n) removed (the independence principle
/// of a wing in sideslip: only the flow in the chord–normal plane makes lift); α = atan2(−v·n,
/// v·x_B) + incidence for the relative velocity v of the surface through the water, lift
/// perpendicular to that flow in the chord–normal plane, drag along it, both on the in-plane
/// dynamic pressure. A level horizontal surface with no lateral flow gives the planar
/// ComputeLiftingSurfaceForce's force (its x and z), and a vertical fin in sideslip β the
/// horizontal surface's force at α = β turned into the x_B–y_B plane.
///
/// Rolling at p about x_B, the span's elements at distance η from the centre meet the flow at an
/// extra angle −p η / V (V the chordwise speed); strip by strip along the span with the finite
/// wing's slope a, their lift makes the damping moment −(ρ V a S b²/24) p about x_B (the strip
/// estimate of the roll-damping derivative C_lp = −a/12 of a rectangular wing; Etkin, Dynamics
/// of Flight, §5.8), for a horizontal surface (span along y_B) and a vertical fin (along z_B)
/// alike. `roll_rate_radps` is p, the body's angular velocity about x_B.
LiftingSurfaceForce3 ComputeLiftingSurfaceForce3(const LiftingSurfaceDef& s,
                                                 const Eigen::Matrix3d& orientation,
                                                 const Eigen::Vector3d& velocity_W,
                                                 const Eigen::Vector3d& fluid_velocity_W,
                                                 double density_kgpm3,
                                                 double roll_rate_radps = 0.0);

}  // namespace towsim::hydro
