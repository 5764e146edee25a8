// The host frame: how a host world's axes map onto towsim's (z up, x the towing direction,
// hydro/frames.h), and the body-state readers that go through it.
#pragma once

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/hydro/frames.h"
#include "towsim/hydro/rigid_state.h"
#include "towsim/hydro/strip_body.h"

namespace towsim {

/// The host world's axes as towsim sees them. towsim's world is z up with x the towing
/// direction (hydro/frames.h); a host whose world is y up says so once, with HostFrame::YUp(),
/// on the ImpulseBuffer of its world (every adapter of that world reads the frame from there),
/// and keeps its world as it is. Any other orientation: a rotation from host to towsim.
///
/// A host body's local frame follows the host's axes: a body at the identity orientation points
/// its forward (towing) axis along the host's forward axis, ToHost(x). So towsim's body frame
/// of a host body with rotation Q is R Q Rᵀ (R the host-to-towsim rotation), whatever the
/// host's forward axis is.
class HostFrame {
 public:
  /// towsim's own frame (the default): nothing is transformed.
  static HostFrame ZUp() { return HostFrame(); }
  /// Host x forward, y up, z to starboard: towsim (x, y, z) = host (x, −z, y).
  static HostFrame YUp();
  /// `host_to_towsim` rotates host-world vectors into towsim's world. Throws
  /// std::invalid_argument if it is not a rotation.
  explicit HostFrame(const btMatrix3x3& host_to_towsim);
  /// The frame of a host whose forward (towing) direction and up direction are these host-world
  /// unit vectors: towsim's x = forward, z = up, y = z × x. Throws std::invalid_argument unless
  /// they are orthogonal unit vectors.
  static HostFrame FromAxes(const btVector3& forward_host, const btVector3& up_host);
  /// A Bullet linear or angular factor given in towsim's axes, e.g. (1, 0, 1) for motion in the
  /// x–z plane or (0, 1, 0) for pitch only, as the host body's factor: the same axes in the
  /// host's coordinates, each entry 0 or 1 (never −1, which would reverse every impulse along
  /// that axis). Throws std::invalid_argument if the frame's axes are not the host's axes up to
  /// order and sign (a factor is per host axis).
  btVector3 Factor(const btVector3& factor_towsim) const;
  btVector3 ToTowsim(const btVector3& v_host) const { return identity_ ? v_host : r_ * v_host; }
  btVector3 ToHost(const btVector3& v_towsim) const {
    return identity_ ? v_towsim : v_towsim * r_;  // r_ᵀ v: the inverse rotation
  }
  bool identity() const { return identity_; }

 private:
  HostFrame() : r_(btMatrix3x3::getIdentity()), identity_(true) {}
  btMatrix3x3 r_;
  bool identity_;
};

/// Reads a Bullet body's planar state at its centre of mass: position and velocity in towsim's
/// x–z plane (surge and heave), pitch nose up about towsim's y (hydro/frames.h). These are the
/// plane's own coordinates in any host: a host's heave is the returned z whatever axis is up.
hydro::PlanarState ReadPlanarState(const btRigidBody& body,
                                   const HostFrame& frame = HostFrame::ZUp());

/// Reads a Bullet body's full state at its centre of mass in towsim's world (z up,
/// hydro/frames.h): position, the orientation of towsim's body frame (R Q Rᵀ for the host
/// rotation Q), velocity and angular velocity. For a body in the x–z plane with pitch only it
/// is ToRigid(ReadPlanarState(body, frame)) up to round-off.
hydro::RigidState ReadRigidState(const btRigidBody& body,
                                 const HostFrame& frame = HostFrame::ZUp());

/// The body's forward axis x_B in the host's world (unit vector): the host's forward axis
/// ToHost(x) turned by the body's rotation.
btVector3 BodyForwardInHost(const btRigidBody& body, const HostFrame& frame = HostFrame::ZUp());

/// Position in towsim's world (z up, hydro/frames.h) of a point (x_B, y_B, z_B) of towsim's
/// body frame of a body; what the adapters compute with.
btVector3 BodyPointInTowsim(const btRigidBody& body, const btVector3& p_B,
                            const HostFrame& frame = HostFrame::ZUp());
/// A point (x_B, z_B) on the body's centre plane: (x_B, 0, z_B).
btVector3 BodyPointInTowsim(const btRigidBody& body, const Eigen::Vector2d& p_B,
                            const HostFrame& frame = HostFrame::ZUp());

/// The same points in the host's own world: where a host draws or attaches to them.
btVector3 BodyPointInHost(const btRigidBody& body, const btVector3& p_B,
                          const HostFrame& frame = HostFrame::ZUp());
btVector3 BodyPointInHost(const btRigidBody& body, const Eigen::Vector2d& p_B,
                          const HostFrame& frame = HostFrame::ZUp());

/// The body point (x_B, z_B) of the centre plane with its y_B: (x_B, y_B, z_B).
inline btVector3 BodyPoint(const Eigen::Vector2d& xz_B, double y_B = 0.0) {
  return btVector3(xz_B.x(), y_B, xz_B.y());
}

}  // namespace towsim
