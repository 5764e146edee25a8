// Gravity of a body's dry mass, as an adapter: the world's own gravity stays off, because the
// Bullet mass also holds added mass, which weighs nothing.
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/impulse_buffer.h"

namespace towsim {

/// Applies gravity of a given (dry) mass to a body, whatever its Bullet mass holds (added
/// mass folded into the Bullet mass must not weigh anything).
class GravityAction : public btActionInterface {
 public:
  /// Declares g to the buffer (ImpulseBuffer::DeclareGravity, which throws if another adapter
  /// of the world assumes another g).
  GravityAction(btRigidBody* body, double mass_kg, double g_mps2, ImpulseBuffer* buffer)
      : body_(body), mass_(mass_kg), g_(g_mps2), buffer_(buffer) {
    buffer_->DeclareGravity(g_mps2, "GravityAction");
  }
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  btRigidBody* body_;
  double mass_;
  double g_;
  ImpulseBuffer* buffer_;
};

}  // namespace towsim
