// A rigid body's pose and velocity in three dimensions, and a wrench: the state the 3-D kernels
// take and the forces they return (conventions in hydro/frames.h and hydro/attitude.h). The
// planar PlanarState / PlanarWrench are the special case y = 0, roll = yaw = 0; ToRigid and
// ToPlanar convert between the two without loss in that case.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {

/// Pose and velocity of a body origin Bo in the world W. `orientation` takes body-frame vectors
/// to world ones (v_W = R v_B, hydro/attitude.h); `angular_velocity_W` is ω in world components
/// (right-handed: a nose-up pitch rate q on a level body is ω = (0, −q, 0)).
struct RigidState {
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_W = Eigen::Vector3d::Zero();
};

/// A force and a moment in world components, the moment right-handed about a point the producer
/// names (for the kernels, the body origin). The planar nose-up moment is −moment_W.y().
struct Wrench {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_W = Eigen::Vector3d::Zero();

  Wrench& operator+=(const Wrench& o) {
    force_W += o.force_W;
    moment_W += o.moment_W;
    return *this;
  }
};

/// Velocity of the point at world offset r from the origin of a body in state s: v + ω × r.
inline Eigen::Vector3d PointVelocity(const RigidState& s, const Eigen::Vector3d& r_W) {
  return s.velocity_W + s.angular_velocity_W.cross(r_W);
}

/// The 3-D state of a planar one: y = 0, roll = yaw = 0, ω = (0, −q, 0).
inline RigidState ToRigid(const PlanarState& p) {
  RigidState s;
  s.position_W = {p.position_W.x(), 0.0, p.position_W.y()};
  // A rotation of −θ about +y (hydro/frames.h).
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-p.pitch_rad, Eigen::Vector3d::UnitY()));
  s.velocity_W = {p.velocity_W.x(), 0.0, p.velocity_W.y()};
  s.angular_velocity_W = {0.0, -p.pitch_rate_radps, 0.0};
  return s;
}

/// The planar part of a 3-D state: x–z position and velocity, the pitch of x_B's elevation
/// (atan2 of its z over its horizontal length) and the nose-up rate −ω_y. Exact for states
/// with y = 0 and no roll or yaw; elsewhere a projection.
inline PlanarState ToPlanar(const RigidState& s) {
  PlanarState p;
  p.position_W = {s.position_W.x(), s.position_W.z()};
  p.velocity_W = {s.velocity_W.x(), s.velocity_W.z()};
  const Eigen::Vector3d x_B = s.orientation * Eigen::Vector3d::UnitX();
  p.pitch_rad = std::atan2(x_B.z(), std::hypot(x_B.x(), x_B.y()));
  p.pitch_rate_radps = -s.angular_velocity_W.y();
  return p;
}

}  // namespace towsim::hydro
