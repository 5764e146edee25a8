// The host frame: how a host world's axes map onto towsim's (z up, x the towing direction,
// hydro/frames.h), and the body-state readers that go through it.
#pragma once

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/hydro/frames.h"
#include "towsim/hydro/strip_body.h"

namespace towsim {

/// The host world's axes as towsim sees them. towsim's world is z up with x the towing
/// direction (hydro/frames.h); a host whose world (and whose bodies' local frames) are y up says
/// so once, with HostFrame::YUp(), on the ImpulseBuffer (and the WeightDriveAction) of its
/// world, and keeps its world as it is. Any other orientation: a rotation from host to towsim.
class HostFrame {
 public:
  /// towsim's own frame (the default): nothing is transformed.
  static HostFrame ZUp() { return HostFrame(); }
  /// Host x forward, y up, z to starboard: towsim (x, y, z) = host (x, −z, y).
  static HostFrame YUp();
  /// `host_to_towsim` rotates host-world vectors into towsim's world.
  explicit HostFrame(const btMatrix3x3& host_to_towsim);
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

/// Reads a Bullet body's planar state (x–z plane, pitch nose up) at its centre of mass, in
/// towsim's world.
hydro::PlanarState ReadPlanarState(const btRigidBody& body,
                                   const HostFrame& frame = HostFrame::ZUp());

/// Position in towsim's world of a body-frame point (x_B, z_B) of a body.
btVector3 BodyPointInWorld(const btRigidBody& body, const Eigen::Vector2d& p_B,
                           const HostFrame& frame = HostFrame::ZUp());

}  // namespace towsim
