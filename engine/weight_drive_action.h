// The shifting weight's drive as a Bullet adapter: the depth PID (engine/pid.h) sets the
// slider motor's speed every control period, within the servo's limits.
#pragma once

#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <string>
#include <vector>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/clock.h"
#include "towsim/engine/host_frame.h"
#include "towsim/engine/impulse_buffer.h"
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
///
/// The control period is a whole number of the world's fixed step: eq. (10)'s gains are per
/// period, so a period rounded to the step would change the controller (at a 60 Hz step a
/// 0.01 s period would become 1/60 s). The step is the fixed substep the world is stepped with
/// (`fixedTimeStep` of btDiscreteDynamicsWorld::stepSimulation); every update checks that Bullet
/// stepped by it.
class WeightDriveAction : public btActionInterface {
 public:
  /// The slider's axis must point aft (its linear position is L). `vehicle` is the body whose
  /// origin z is controlled. `world_buffer` is the world's ImpulseBuffer, whose host frame the
  /// drive reads the bodies in. Throws std::invalid_argument if fixed_step_s <= 0 or
  /// settings.period_s is not a whole multiple of it (within kBtScalarTolerance relative).
  WeightDriveAction(btSliderConstraint* slider, btRigidBody* vehicle, btRigidBody* weight,
                    const Eigen::Vector2d& neutral_B, const WeightDriveSettings& settings,
                    const SimClock* clock, double fixed_step_s, const ImpulseBuffer* world_buffer);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// True once Bullet stepped by another length than the fixed step the drive was built for;
  /// the drive then holds its last command. The message says both lengths.
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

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
  const ImpulseBuffer* buffer_;
  DepthPid pid_;
  double fixed_step_s_ = 0.0;
  long steps_per_control_ = 1;
  double control_period_s_ = 0.0;
  bool failed_ = false;
  std::string failure_;
  long step_ = 0;
  bool active_ = false;
  double command_ = 0.0;
  double target_;
};

}  // namespace towsim
