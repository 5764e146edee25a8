// The dynamic lumped-mass cable (hydro/lumped_cable.h) as a Bullet adapter: the same two
// attachment points as the catenary adapter, the cable's own nodes sub-stepped inside each world
// step, the end forces applied to the two bodies through the ImpulseBuffer. The water moves
// with the sea (orbital velocity at each node).
//
// The cable is three-dimensional (its ends are the attachment points in towsim's world x, y, z).
// Given the 3-D sea (`sea3`, simulation.motion: 6dof) its water is that sea's and the bodies
// receive the whole end forces; given only the planar sea they receive the x and z (the y part
// is zero there: the bodies and the sea are planar), as the planar model has always applied
// them, so its runs keep their bytes.
//
// Step-order contract (as for every adapter, engine/adapters.h): Bullet calls
// updateAction after it has integrated the bodies; the cable then advances from the previous
// step's time to the clock's time with its ends moving linearly to the bodies' new attachment
// points, and its end forces act over the next step. Called when the clock has not advanced (the
// set-up call at t = 0 that primes the forces), it applies the forces of its current shape without
// moving.
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <string>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/clock.h"
#include "towsim/engine/impulse_buffer.h"
#include "towsim/hydro/directional_sea.h"
#include "towsim/hydro/lumped_cable.h"
#include "towsim/hydro/sea.h"

namespace towsim {

/// A lumped-mass cable between a point on a top body (the towing point) and a point on a bottom
/// body (the vehicle's attachment). Starts on the elastic catenary through the two points
/// (moving with them), so a scene starts as it would with the quasi-static cable.
class LumpedCableAction : public btActionInterface {
 public:
  /// `waves` (or `sea3`, which replaces it when given) and `clock` must outlive the action. Throws
  /// std::invalid_argument (naming the scene key) if the parameters are invalid or the sub-stepping
  /// would need more than 1e7 segment updates per world step of dt_s.
  /// The two points are in their bodies' frames (x_B, y_B, z_B).
  LumpedCableAction(btRigidBody* top_body, const btVector3& top_point_B, btRigidBody* bottom_body,
                    const btVector3& bottom_point_B, const hydro::LumpedCableParams& params,
                    const hydro::Sea* waves, const SimClock* clock, double dt_s,
                    ImpulseBuffer* buffer, const hydro::DirectionalSea* sea3 = nullptr);
  /// Points (x_B, z_B) on the bodies' centre planes.
  LumpedCableAction(btRigidBody* top_body, const Eigen::Vector2d& top_point_B,
                    btRigidBody* bottom_body, const Eigen::Vector2d& bottom_point_B,
                    const hydro::LumpedCableParams& params, const hydro::Sea* waves,
                    const SimClock* clock, double dt_s, ImpulseBuffer* buffer,
                    const hydro::DirectionalSea* sea3 = nullptr);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// |force on the top attachment| and |force on the bottom attachment| [N] of the last update.
  double tension_top_N() const { return state_.force_on_top_N.norm(); }
  double tension_bottom_N() const { return state_.force_on_bottom_N.norm(); }
  /// The nodes, velocities and tensions (world x, y, z; node 0 at the bottom body).
  const hydro::LumpedCableState& state() const { return state_; }
  /// True once the cable state became non-finite; the message says why.
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

 private:
  // The wave's orbital velocity as the cable's water field: the 3-D sea's at the node (six
  // degrees of freedom), or the planar sea's (u, w) at the node's (x, z) with 0 across (y).
  // The current is the cable parameters' own (LumpedCableParams::current_mps).
  struct WaveWater : hydro::WaterVelocityField {
    const hydro::Sea* waves = nullptr;
    const hydro::DirectionalSea* sea3 = nullptr;
    Eigen::Vector3d VelocityAt(const Eigen::Vector3d& p_W, double t_s) const override;
  };

  btRigidBody* top_;
  btVector3 top_B_;
  btRigidBody* bottom_;
  btVector3 bottom_B_;
  hydro::LumpedCable cable_;
  WaveWater water_;
  const SimClock* clock_;
  ImpulseBuffer* buffer_;
  hydro::LumpedCableState state_;
  bool failed_ = false;
  std::string failure_;
};

}  // namespace towsim
