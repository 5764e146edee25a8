// The shifting weight's drive as a Bullet adapter: the depth sensor (engine/depth_sensor.h)
// reads the vehicle every step, the depth PID (engine/pid.h) or an external caller sets the
// command every control period, and the servo (delay, dead band, acceleration and speed limits)
// turns it into the slider motor's speed.
#pragma once

#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <limits>
#include <string>
#include <vector>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/clock.h"
#include "towsim/engine/depth_sensor.h"
#include "towsim/engine/host_frame.h"
#include "towsim/engine/impulse_buffer.h"
#include "towsim/engine/pid.h"

namespace towsim {

/// What the weight drive needs: the depth PID of eq. (10), its schedule of targets, the sensor
/// and the servo's limits. Plain settings; a scene's controller, sensor and weight give them
/// (sim/model.h). The defaults are the paper's ideal sensor and servo.
struct WeightDriveSettings {
  bool enabled = true;                         ///< false: the weight stays locked at L = 0
  ControllerMode mode = ControllerMode::kPid;  ///< external: SetExternalCommand gives the command
  PidOptions pid;              ///< anti-windup, derivative filter, setpoint ramp (period_s is set
                               ///< from period_s below)
  DepthSensorSettings sensor;  ///< what the controller reads instead of the true depth
  double kp = 0.0;             ///< [m/s per m]
  double ki = 0.0;             ///< [m/s per m], on the running sum of errors
  double kd = 0.0;             ///< [m/s per m], on the change of error per control period
  double period_s = 0.01;      ///< control period: a whole number of the world's fixed steps
  double soft_limit_m = 0.4;   ///< |L| beyond which the command is zeroed unless it points back
  std::vector<ScheduleEntry> schedule;  ///< targets; before the first the weight is held at 0
  double travel_limit_m = 0.4;          ///< hard stops at ±limit
  double max_force_N = 500.0;           ///< slider motor force limit
  double max_speed_mps = 0.2;           ///< commands are clipped to ±this
  /// The servo's speed changes by at most this [m/s²]; infinite: at once (the paper).
  double max_acceleration_mps2 = std::numeric_limits<double>::infinity();
  double dead_band_mps = 0.0;  ///< commands smaller than this in magnitude do not move the weight
  double delay_s = 0.0;        ///< a command reaches the servo this late: a whole number of steps
  // The travel limit is applied to the command; with a delay or an acceleration limit the servo
  // can still carry the weight into its stop, where the slider's hard limit holds it.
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
  /// drive reads the bodies in. Throws std::invalid_argument if fixed_step_s <= 0, or
  /// settings.period_s, settings.delay_s or the sensor's sample period is not a whole multiple
  /// of it (within kBtScalarTolerance relative), or a servo setting is negative.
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
  /// The controller's command of the last control period, within the speed limit and the travel
  /// left [m/s]; the servo then delays it, applies its dead band and acceleration limit.
  double command_mps() const { return command_; }
  /// The speed the servo drives the slider at now [m/s] (the motor's target velocity).
  double servo_speed_mps() const { return servo_speed_; }
  /// The depth the controller reads [m] (the sensor's held reading; NaN before the first step).
  double measured_z_m() const { return sensor_.reading_m(); }
  bool active() const { return active_; }
  /// controller.mode external: the weight speed [m/s] asked for from the next control period on
  /// (limited like the PID's). Ignored in PID mode.
  void SetExternalCommand(double mps) { external_command_ = mps; }
  /// controller.mode external: call before each world step, after the caller has read the last
  /// step's state and set its command. It does what the PID mode does at the end of a step
  /// (the control period's command, then the servo), so a command computed from the state at
  /// the end of step k moves the weight during step k + 1, as the built-in PID's does and
  /// an external controller written as eq. (10) gives the PID's run. No-op in PID mode.
  void PrepareStep();
  const WeightDriveSettings& settings() const { return settings_; }
  /// Target depth in force now; NaN before the schedule starts.
  double target_z_m() const { return target_; }

 private:
  void Control();  // one control period: the command
  void Servo();    // one step: the servo's speed from the command

  btSliderConstraint* slider_;
  btRigidBody* vehicle_;
  btRigidBody* weight_;
  Eigen::Vector2d neutral_B_;
  WeightDriveSettings settings_;
  const SimClock* clock_;
  const ImpulseBuffer* buffer_;
  DepthPid pid_;
  DepthSensor sensor_;
  double fixed_step_s_ = 0.0;
  long steps_per_control_ = 1;
  double control_period_s_ = 0.0;
  bool failed_ = false;
  std::string failure_;
  long step_ = 0;
  bool active_ = false;
  double command_ = 0.0;
  double external_command_ = 0.0;
  bool pending_control_ = false;  // external mode: the last step was a control instant
  bool pending_servo_ = false;    // external mode: a step has ended since the last PrepareStep
  double servo_speed_ = 0.0;
  // The commands on their way to the servo: a ring of delay/step entries (allocated once).
  std::vector<double> delay_line_;
  size_t delay_head_ = 0;
  double target_;
};

}  // namespace towsim
