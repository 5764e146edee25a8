// Attitude in three dimensions, written once (the conventions' text is in hydro/frames.h): the
// orientation of a body is a unit quaternion q (body to world) inside towsim; Euler angles
// appear only at the edges (scene keys, CSV columns, summaries).
//
// Body frame B: x_B forward, y_B to port, z_B up (a level body's axes are the world's).
// - roll φ about x_B, positive starboard side down: a right-handed rotation about +x_B (it
//   takes +y_B, port, toward +z_B);
// - pitch θ about y_B, positive nose up: a LEFT-handed rotation about +y_B, i.e. a rotation of −θ
//   about +y_B (a right-handed one turns x_B toward −z_B, nose down) — as the planar code has it;
// - yaw ψ about z, positive to port (counter-clockwise seen from above): right-handed about +z.
// Sequence: yaw, then pitch, then roll, each about the axes as moved by the ones before
// (intrinsic z–y′–x″, the marine and aerospace order), so
//   R = R_z(ψ) · R_y(−θ) · R_x(φ),   v_W = R v_B.
// For φ = ψ = 0 this is the planar model's BodyToWorld(θ) in the x–z plane.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace towsim::hydro {

/// Roll, pitch and yaw in towsim's conventions (above) [rad].
struct EulerAngles {
  double roll_rad = 0.0;   ///< positive starboard side down
  double pitch_rad = 0.0;  ///< positive nose up
  double yaw_rad = 0.0;    ///< positive to port (counter-clockwise seen from above)
};

/// The orientation (body to world) of the angles: R_z(ψ) R_y(−θ) R_x(φ).
Eigen::Quaterniond OrientationFromEuler(const EulerAngles& angles);

/// The angles of an orientation, roll and yaw in (−π, π], pitch in [−π/2, π/2]. At pitch ±π/2
/// (gimbal lock) roll and yaw are not separate: the roll is returned as 0 and the yaw carries
/// their combination. `q` need not be normalised.
EulerAngles EulerFromOrientation(const Eigen::Quaterniond& q);

}  // namespace towsim::hydro
