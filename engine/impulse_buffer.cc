#include "towsim/engine/impulse_buffer.h"

#include <BulletDynamics/Dynamics/btDynamicsWorld.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace towsim {

void ImpulseBuffer::AddForceAt(btRigidBody* body, const Eigen::Vector2d& f, const btVector3& p_W,
                               double dt) {
  const btVector3 impulse(f.x() * dt, 0.0, f.y() * dt);
  const btVector3 lever = p_W - frame_.ToTowsim(body->getCenterOfMassPosition());
  // Rotations keep cross products: the host's angular impulse is the rotated towsim one.
  entries_.push_back({body, frame_.ToHost(impulse), frame_.ToHost(lever.cross(impulse))});
}

void ImpulseBuffer::AddForceAt(btRigidBody* body, const Eigen::Vector3d& f, const btVector3& p_W,
                               double dt) {
  const btVector3 impulse(f.x() * dt, f.y() * dt, f.z() * dt);
  const btVector3 lever = p_W - frame_.ToTowsim(body->getCenterOfMassPosition());
  entries_.push_back({body, frame_.ToHost(impulse), frame_.ToHost(lever.cross(impulse))});
}

void ImpulseBuffer::AddWrench(btRigidBody* body, const Eigen::Vector2d& f, double moment_Nm,
                              double dt) {
  // Nose-up moments are negative rotations about +y.
  entries_.push_back({body, frame_.ToHost(btVector3(f.x() * dt, 0.0, f.y() * dt)),
                      frame_.ToHost(btVector3(0.0, -moment_Nm * dt, 0.0))});
}

void ImpulseBuffer::AddWrench(btRigidBody* body, const hydro::Wrench& w, double dt) {
  const btVector3 f(w.force_W.x(), w.force_W.y(), w.force_W.z());
  const btVector3 m(w.moment_W.x(), w.moment_W.y(), w.moment_W.z());
  entries_.push_back({body, frame_.ToHost(f * dt), frame_.ToHost(m * dt)});
}

void ImpulseBuffer::DeclareGravity(double g, const char* who) {
  if (g_mps2_ == 0.0) {
    g_mps2_ = g;
    g_who_ = who;
    return;
  }
  if (std::abs(g - g_mps2_) > kBtScalarTolerance * std::abs(g_mps2_)) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s assumes g = %.9g m/s², but %s assumes %.9g m/s²", who, g,
                  g_who_.c_str(), g_mps2_);
    throw std::invalid_argument(buf);
  }
}

void ImpulseBuffer::updateAction(btCollisionWorld* world, btScalar) {
  if (!world_checked_) {
    world_checked_ = true;
    // A host may keep its world's gravity on for its own bodies (towsim's have
    // BT_DISABLE_WORLD_GRAVITY or zero gravity); it must then be the adapters' g.
    const auto* dynamics = dynamic_cast<const btDynamicsWorld*>(world);
    const double g_world = dynamics ? dynamics->getGravity().length() : 0.0;
    if (g_world > 0.0 && g_mps2_ > 0.0 &&
        std::abs(g_world - g_mps2_) > kBtScalarTolerance * g_mps2_) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "the world's gravity is %.9g m/s², but %s assumes %.9g m/s²",
                    g_world, g_who_.c_str(), g_mps2_);
      failed_ = true;
      failure_ = buf;
    }
  }
  for (const Entry& e : entries_) {
    // Impulses do not wake a body: keep every body the adapters push awake, or Bullet puts a
    // slow one (a box floating at zero speed) to sleep after 2 s and it freezes in the waves.
    // (activate() leaves DISABLE_DEACTIVATION and DISABLE_SIMULATION bodies as they are.)
    e.body->activate();
    e.body->applyCentralImpulse(e.linear);
    e.body->applyTorqueImpulse(e.angular);
  }
  entries_.clear();  // keeps its capacity: no allocation after the first steps
}

void PrimeForces(btCollisionWorld* world, std::initializer_list<btActionInterface*> adapters,
                 ImpulseBuffer* buffer, double fixed_step_s) {
  for (btActionInterface* a : adapters) a->updateAction(world, fixed_step_s);
  buffer->updateAction(world, fixed_step_s);
}

}  // namespace towsim
