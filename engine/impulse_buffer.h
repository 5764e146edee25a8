// The impulse buffer: the adapters' forces collected during Bullet's action phase and applied
// together, so that every adapter reads the same post-step state.
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <vector>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/host_frame.h"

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
  /// A planar force at the centre of mass and a nose-up moment over a step dt.
  void AddWrench(btRigidBody* body, const Eigen::Vector2d& force_W, double moment_Nm, double dt);
  void updateAction(btCollisionWorld*, btScalar) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  struct Entry {
    btRigidBody* body;
    btVector3 linear;
    btVector3 angular;
  };
  HostFrame frame_;
  std::vector<Entry> entries_;
};

}  // namespace towsim
