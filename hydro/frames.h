// Units and frames used everywhere in towsim, written once.
//
// SI units throughout (m, s, kg, N, rad); degrees appear only at the edges (scene keys ending in
// `_deg`, CSV columns ending in `_deg`).
//
// World frame W: right-handed, earth-fixed, z up, z = 0 at the calm water surface, x in the towing
// direction (the ship moves toward +x), y = z × x to port. The longitudinal plane of the towed
// system is the x–z plane; the hydro kernels work in it.
//
// Body frame B of a body: origin at the body's reference point (its centre of gravity unless a
// scene says otherwise), x_B forward along the body's longitudinal axis, z_B up when the body is
// level. Pitch θ is positive nose (bow) up, so x_B = (cos θ, sin θ) in W's x–z plane. In 3-D
// that is a rotation of −θ about +y (a positive rotation about +y turns x toward −z).
//
// The shifting weight's position L is measured along −x_B from its neutral point: positive aft.
//
// Moments in the x–z plane are reported positive nose up: M = r_x F_z − r_z F_x, i.e. −M_y.
//
// In three dimensions (hydro/attitude.h): y_B to port; roll positive starboard side down (right-
// handed about x_B), pitch positive nose up (as above), yaw positive to port (counter-clockwise
// seen from above); the orientation is a quaternion inside, Euler angles (yaw, then pitch, then
// roll: R = R_z(ψ) R_y(−θ) R_x(φ)) only at the edges.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace towsim::hydro {

/// π, the one definition every layer uses.
inline constexpr double kPi = std::numbers::pi;

/// Planar rigid-body pose and velocity in the world x–z plane. `position_W` is the body
/// origin, `pitch_rad` positive nose up, `velocity_W` of the body origin, `pitch_rate_radps`
/// positive nose up.
struct PlanarState {
  Eigen::Vector2d position_W = Eigen::Vector2d::Zero();
  double pitch_rad = 0.0;
  Eigen::Vector2d velocity_W = Eigen::Vector2d::Zero();
  double pitch_rate_radps = 0.0;
};

/// Force (world x, z components) and nose-up moment about a named point.
struct PlanarWrench {
  Eigen::Vector2d force_W = Eigen::Vector2d::Zero();
  double moment_Nm = 0.0;  ///< positive nose up, about the point the producer names
};

/// Rotates a body-frame vector (x_B, z_B) into the world x–z plane for pitch θ (nose up).
inline Eigen::Vector2d BodyToWorld(double pitch_rad, const Eigen::Vector2d& v_B) {
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  return {c * v_B.x() - s * v_B.y(), s * v_B.x() + c * v_B.y()};
}

/// Inverse of BodyToWorld.
inline Eigen::Vector2d WorldToBody(double pitch_rad, const Eigen::Vector2d& v_W) {
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  return {c * v_W.x() + s * v_W.y(), -s * v_W.x() + c * v_W.y()};
}

/// Nose-up moment of force F applied at offset r (both world x–z components).
inline double NoseUpMoment(const Eigen::Vector2d& r, const Eigen::Vector2d& F) {
  return r.x() * F.y() - r.y() * F.x();
}

/// World velocity of a point at world offset r from a body origin moving with v and nose-up rate q.
inline Eigen::Vector2d PointVelocity(const Eigen::Vector2d& v, double q, const Eigen::Vector2d& r) {
  // ω = −q ŷ, so ω × r in the x–z plane is q · (−r_z, r_x).
  return {v.x() - q * r.y(), v.y() + q * r.x()};
}

}  // namespace towsim::hydro
