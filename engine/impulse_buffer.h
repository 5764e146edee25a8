// The impulse buffer: the adapters' forces collected during Bullet's action phase and applied
// together, so that every adapter reads the same post-step state.
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/host_frame.h"
#include "towsim/hydro/rigid_state.h"

namespace towsim {

/// Collects the adapters' impulses during Bullet's action phase and applies them when its own
/// updateAction runs. Add it to the world after every adapter that uses it.
class ImpulseBuffer : public btActionInterface {
 public:
  /// The adapters that use this buffer read and push their bodies in `frame`'s host world.
  explicit ImpulseBuffer(const HostFrame& frame = HostFrame::ZUp()) : frame_(frame) {}
  const HostFrame& frame() const { return frame_; }
  /// A planar force (world x, z) at world point p over a step dt.
  void AddForceAt(btRigidBody* body, const Eigen::Vector2d& force_W, const btVector3& p_W,
                  double dt);
  /// A force (towsim's world axes) at world point p over a step dt.
  void AddForceAt(btRigidBody* body, const Eigen::Vector3d& force_W, const btVector3& p_W,
                  double dt);
  /// A planar force at the centre of mass and a nose-up moment over a step dt.
  void AddWrench(btRigidBody* body, const Eigen::Vector2d& force_W, double moment_Nm, double dt);
  /// A force at the centre of mass and a moment about it (towsim's world axes) over a step dt.
  void AddWrench(btRigidBody* body, const hydro::Wrench& wrench, double dt);
  void updateAction(btCollisionWorld* world, btScalar) override;
  void debugDraw(btIDebugDraw*) override {}

  /// One gravity for every adapter of the world: each adapter that assumes a g (GravityAction's
  /// weight, HydroBodyAction's sea) declares it here when it is built. Throws
  /// std::invalid_argument naming both if it differs from one declared before (by more than
  /// kBtScalarTolerance relative). The world's own gravity, if the host left it on for its other
  /// bodies, is checked against it at the first update (failed() then).
  void DeclareGravity(double g_mps2, const char* who);
  /// True once the world's gravity turned out to differ from the adapters'; the message says
  /// both. The forces are applied all the same.
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

 private:
  struct Entry {
    btRigidBody* body;
    btVector3 linear;
    btVector3 angular;
  };
  HostFrame frame_;
  std::vector<Entry> entries_;
  double g_mps2_ = 0.0;  // declared by the adapters; 0 until one does
  std::string g_who_;
  bool world_checked_ = false;
  bool failed_ = false;
  std::string failure_;
};

/// Primes the adapters' forces before the first step: calls each adapter's updateAction with
/// the world's fixed step, then the buffer's, so that the forces at t = 0 act over the first
/// step as every later step's do over the next (Bullet calls actions only after integrating).
/// Pass every adapter that applies forces: not the ClockAction (the clock must stay at t = 0),
/// nor the WeightDriveAction (it counts steps to its control instants).
void PrimeForces(btCollisionWorld* world, std::initializer_list<btActionInterface*> adapters,
                 ImpulseBuffer* buffer, double fixed_step_s);

}  // namespace towsim
