// The Bullet world a test fixture steps its bodies in, as towsim builds its own: no contacts
// (ContactFreeWorld) and Bullet's sequential-impulse solver, the members in construction order.
// A fixture holds one and names its world `world_ = bullet_.world`.
#pragma once

#include <btBulletDynamicsCommon.h>

#include "towsim/engine/contact_free_world.h"

namespace towsim {

struct ContactFreeTestWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  ContactFreeWorld world{&dispatcher, &broadphase, &solver, &config};
};

}  // namespace towsim
