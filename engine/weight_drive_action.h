// The shifting weight's drive as a Bullet adapter: the depth PID (engine/pid.h) sets the
// slider motor's speed every control period, within the servo's limits.
#pragma once

#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <vector>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/clock.h"
#include "towsim/engine/host_frame.h"
#include "towsim/engine/pid.h"

namespace towsim {

/// What the weight drive needs: the depth PID of eq. (10), its schedule of targets, and the
/// servo's limits. Plain settings; a scene's controller and weight give them (sim/model.h).
struct WeightDriveSettings {
  bool enabled = true;        ///< false: the weight stays locked at L = 0
  double kp = 0.0;            ///< [m/s per m]
  double ki = 0.0;            ///< [m/s per m], on the running sum of errors
  double kd = 0.0;            ///< [m/s per m], on the change of error per control period
  double period_s = 0.01;     ///< control period: a whole number of the world's fixed steps
  double soft_limit_m = 0.4;  ///< |L| beyond which the command is zeroed unless it points back
  std::vector<ScheduleEntry> schedule;  ///< targets; before the first the weight is held at 0
  double travel_limit_m = 0.4;          ///< hard stops at ±limit
  double max_force_N = 500.0;           ///< slider motor force limit
  double max_speed_mps = 0.2;           ///< commands are clipped to ±this
};

/// Drives the shifting weight's slider from the depth PID every control period. Before the
/// first schedule entry (or with the controller disabled) the weight is locked at L = 0.
class WeightDriveAction : public btActionInterface {
 public:
  /// The slider's axis must point aft (its linear position is L). `vehicle` is the body whose
  /// origin z is controlled.
  WeightDriveAction(btSliderConstraint* slider, btRigidBody* vehicle, btRigidBody* weight,
                    const Eigen::Vector2d& neutral_B, const WeightDriveSettings& settings,
                    const SimClock* clock, double dt_s, const HostFrame& frame = HostFrame::ZUp());
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// Position L of the weight along −x_B from its neutral point [m], from the body poses.
  double WeightPosition() const;
  double command_mps() const { return command_; }
  bool active() const { return active_; }
  /// Target depth in force now; NaN before the schedule starts.
  double target_z_m() const { return target_; }

 private:
  btSliderConstraint* slider_;
  btRigidBody* vehicle_;
  btRigidBody* weight_;
  Eigen::Vector2d neutral_B_;
  WeightDriveSettings settings_;
  const SimClock* clock_;
  HostFrame frame_;
  DepthPid pid_;
  long steps_per_control_ = 1;
  double control_period_s_ = 0.0;
  long step_ = 0;
  bool active_ = false;
  double command_ = 0.0;
  double target_;
};

}  // namespace towsim
