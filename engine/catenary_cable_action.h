// The quasi-static elastic catenary (hydro/catenary.h) between two bodies, as a Bullet adapter.
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <string>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/impulse_buffer.h"
#include "towsim/hydro/catenary.h"

namespace towsim {

/// A quasi-static elastic catenary between a top point on one body and a bottom point on another,
/// in the vertical plane through the two points at any azimuth (SolveCatenary3d); with both
/// points at y = 0 its forces are the planar SolveCatenary's bit for bit.
class CatenaryCableAction : public btActionInterface {
 public:
  /// The two points in their bodies' frames (x_B, y_B, z_B).
  CatenaryCableAction(btRigidBody* top_body, const btVector3& top_point_B, btRigidBody* bottom_body,
                      const btVector3& bottom_point_B, const hydro::CatenaryParams& params,
                      ImpulseBuffer* buffer);
  /// Points (x_B, z_B) on the bodies' centre planes.
  CatenaryCableAction(btRigidBody* top_body, const Eigen::Vector2d& top_point_B,
                      btRigidBody* bottom_body, const Eigen::Vector2d& bottom_point_B,
                      const hydro::CatenaryParams& params, ImpulseBuffer* buffer);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// Solves for the current body states without applying forces (for initial outputs).
  void Evaluate();
  const hydro::CatenarySolution& last_solution() const { return last_.planar; }
  /// The last solve in world axes: the forces on both ends in 3-D and the cable's plane.
  const hydro::CatenarySolution3d& last_solution3d() const { return last_; }
  /// Span (top − bottom) of the last solve, world x–z.
  const Eigen::Vector2d& last_span() const { return span_; }
  /// True once a solve has failed; the message says why.
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

 private:
  btRigidBody* top_;
  btVector3 top_B_;
  btRigidBody* bottom_;
  btVector3 bottom_B_;
  hydro::CatenaryParams params_;
  ImpulseBuffer* buffer_;
  hydro::CatenaryWarmStart warm_;
  hydro::CatenarySolution3d last_;
  Eigen::Vector2d span_ = Eigen::Vector2d::Zero();
  bool failed_ = false;
  std::string failure_;
};

}  // namespace towsim
