// A host translation unit that includes its own engine/scene.h beside towsim's headers, and
// steps one towsim adapter in its own world: it builds and links with Bullet and Eigen alone.
#include <btBulletDynamicsCommon.h>

#include <cstdio>

#include "engine/scene.h"  // the host's own
#include "towsim/engine/adapters.h"

int main() {
  static_assert(game::kHostSceneHeader == 1, "the host's engine/scene.h");
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, 0));
  btSphereShape shape(0.5);
  btRigidBody::btRigidBodyConstructionInfo info(2.0, nullptr, &shape, btVector3(1, 1, 1));
  btRigidBody body(info);
  body.setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(&body, 0, 0);
  // Gravity of a 1 kg dry mass on a 2 kg Bullet body: after 1 s it falls at g / 2.
  towsim::ImpulseBuffer impulses;
  towsim::GravityAction gravity(&body, 1.0, 9.80665, &impulses);
  world.addAction(&gravity);
  world.addAction(&impulses);
  for (int i = 0; i < 100; ++i) world.stepSimulation(0.01, 0, 0.01);
  const double vz = body.getLinearVelocity().z();
  world.removeAction(&impulses);
  world.removeAction(&gravity);
  world.removeRigidBody(&body);
  std::printf("package host: v_z after 1 s = %.6f m/s (expected %.6f)\n", vz, -9.80665 / 2.0);
  return vz < -4.9 && vz > -4.91 ? 0 : 1;
}
