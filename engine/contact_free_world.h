// The contact-free world: a btDiscreteDynamicsWorld that skips collision work while none of
// its bodies can collide.
#pragma once

#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's

namespace towsim {

/// A btDiscreteDynamicsWorld for bodies that never collide (towsim adds every body with
/// collision group and mask 0: its forces all come from the adapters). While that holds — and no
/// body has continuous collision detection or a motion state — a step skips the work whose
/// results nothing reads: the broadphase update and pair search, the predictive contacts (only
/// the hit fractions are reset, as Bullet does) and the predicted interpolation transforms
/// (only read by those two; integrateTransforms sets them to the new pose). Damping is applied
/// as in Bullet. The bodies' motion is therefore Bullet's bit for bit. A world that can collide
/// steps as Bullet's.
class ContactFreeWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  /// True if no collision object can collide and none needs CCD or a motion state.
  bool contact_free() const;
  void performDiscreteCollisionDetection() override;

 protected:
  void predictUnconstraintMotion(btScalar dt) override;
  void createPredictiveContacts(btScalar dt) override;
};

}  // namespace towsim
