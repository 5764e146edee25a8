// A contact-free Bullet world with what it is built from, in construction order: towsim's own
// runs (sim's Simulation and its added-resistance pre-run) and the test fixtures step their
// bodies in one.
#pragma once

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/contact_free_world.h"

namespace towsim {

/// Bullet's default collision configuration with its pools of contact manifolds and collision
/// algorithms cut from 4096 elements each to kContactFreePoolSize. Bullet fills both pools
/// when the configuration is made (its free lists touch every element: about 7 MB in double
/// precision, 3.7 % of a 6-DOF reference run, which makes two worlds), and a contact-free world
/// never draws on them. A world that does collide past the pools allocates from the heap, as
/// Bullet does when its pools run out (tests/engine/joint_solver_test.cc).
inline constexpr int kContactFreePoolSize = 16;
inline btDefaultCollisionConstructionInfo ContactFreeCollisionInfo() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = kContactFreePoolSize;
  info.m_defaultMaxCollisionAlgorithmPoolSize = kContactFreePoolSize;
  return info;
}

/// The configuration, dispatcher, broadphase, solver and world. Declare the bodies, shapes and
/// actions a world steps before it (the world walks its bodies when it is destroyed) or remove
/// them from it first.
template <class Solver = btSequentialImpulseConstraintSolver>
struct ContactFreeBullet {
  btDefaultCollisionConfiguration config{ContactFreeCollisionInfo()};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  Solver solver;
  ContactFreeWorld world{&dispatcher, &broadphase, &solver, &config};
};

}  // namespace towsim
