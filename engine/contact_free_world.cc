#include "towsim/engine/contact_free_world.h"

namespace towsim {

bool ContactFreeWorld::contact_free() const {
  if (m_debugDrawer) return false;
  for (int i = 0; i < m_collisionObjects.size(); ++i) {
    const btCollisionObject* o = m_collisionObjects[i];
    const btBroadphaseProxy* proxy = o->getBroadphaseHandle();
    if (!proxy || proxy->m_collisionFilterGroup != 0 || proxy->m_collisionFilterMask != 0) {
      return false;
    }
    if (o->getCcdSquareMotionThreshold() != 0.0) return false;
    const btRigidBody* body = btRigidBody::upcast(o);
    if (body && body->getMotionState()) return false;
  }
  return true;
}

void ContactFreeWorld::performDiscreteCollisionDetection() {
  // No pair can form, so there is nothing to find and nobody reads the AABBs.
  if (!contact_free()) btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
}

void ContactFreeWorld::predictUnconstraintMotion(btScalar dt) {
  if (!contact_free()) {
    btDiscreteDynamicsWorld::predictUnconstraintMotion(dt);
    return;
  }
  // Bullet's loop without predictIntegratedTransform into the interpolation transform.
  for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
    btRigidBody* body = m_nonStaticRigidBodies[i];
    if (!body->isStaticOrKinematicObject()) body->applyDamping(dt);
  }
}

void ContactFreeWorld::createPredictiveContacts(btScalar dt) {
  if (!contact_free()) {
    btDiscreteDynamicsWorld::createPredictiveContacts(dt);
    return;
  }
  // Without CCD, Bullet's createPredictiveContactsInternal only resets the hit fractions.
  releasePredictiveContacts();
  for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
    m_nonStaticRigidBodies[i]->setHitFraction(1.f);
  }
}

}  // namespace towsim
