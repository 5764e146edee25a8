#include "towsim/hydro/attitude.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace towsim::hydro {

Eigen::Quaterniond OrientationFromEuler(const EulerAngles& a) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return Eigen::Quaterniond(AngleAxisd(a.yaw_rad, Vector3d::UnitZ()) *
                            AngleAxisd(-a.pitch_rad, Vector3d::UnitY()) *
                            AngleAxisd(a.roll_rad, Vector3d::UnitX()));
}

EulerAngles EulerFromOrientation(const Eigen::Quaterniond& q_in) {
  const Eigen::Matrix3d R = q_in.normalized().toRotationMatrix();
  // R = R_z(ψ) R_y(β) R_x(φ) with β = −θ: R(2,0) = −sin β = sin θ, R(2,1) = cos β sin φ,
  // R(2,2) = cos β cos φ, R(1,0) = sin ψ cos β, R(0,0) = cos ψ cos β.
  EulerAngles a;
  // atan2 keeps full precision near ±90°, where asin(R(2,0)) loses half the digits.
  const double cos_beta = std::hypot(R(2, 1), R(2, 2));
  a.pitch_rad = std::atan2(R(2, 0), cos_beta);
  if (cos_beta > 1e-12) {
    a.roll_rad = std::atan2(R(2, 1), R(2, 2));
    a.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: only ψ ∓ φ is defined; put it all in the yaw. With φ = 0 and cos β = 0:
    // R(0,1) = −sin ψ, R(1,1) = cos ψ.
    a.roll_rad = 0.0;
    a.yaw_rad = std::atan2(-R(0, 1), R(1, 1));
  }
  // atan2 gives −π for a −0 sine; the range is (−π, π].
  for (double* angle : {&a.roll_rad, &a.yaw_rad}) {
    if (*angle <= -std::numbers::pi) *angle = std::numbers::pi;
  }
  return a;
}

}  // namespace towsim::hydro
