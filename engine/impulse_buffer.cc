#include "towsim/engine/impulse_buffer.h"

namespace towsim {

void ImpulseBuffer::AddForceAt(btRigidBody* body, const Eigen::Vector2d& f, const btVector3& p_W,
                               double dt) {
  const btVector3 impulse(f.x() * dt, 0.0, f.y() * dt);
  const btVector3 lever = p_W - frame_.ToTowsim(body->getCenterOfMassPosition());
  // Rotations keep cross products: the host's angular impulse is the rotated towsim one.
  entries_.push_back({body, frame_.ToHost(impulse), frame_.ToHost(lever.cross(impulse))});
}

void ImpulseBuffer::AddWrench(btRigidBody* body, const Eigen::Vector2d& f, double moment_Nm,
                              double dt) {
  // Nose-up moments are negative rotations about +y.
  entries_.push_back({body, frame_.ToHost(btVector3(f.x() * dt, 0.0, f.y() * dt)),
                      frame_.ToHost(btVector3(0.0, -moment_Nm * dt, 0.0))});
}

void ImpulseBuffer::updateAction(btCollisionWorld*, btScalar) {
  for (const Entry& e : entries_) {
    e.body->applyCentralImpulse(e.linear);
    e.body->applyTorqueImpulse(e.angular);
  }
  entries_.clear();  // keeps its capacity: no allocation after the first steps
}

}  // namespace towsim
