#include "towsim/engine/weight_drive_action.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "towsim/hydro/require.h"

namespace towsim {

namespace {

// The whole number of fixed steps in `seconds` (>= `min_steps`); throws naming the setting.
long WholeSteps(double seconds, double fixed_step_s, long min_steps, const char* what) {
  const double ratio = seconds / fixed_step_s;
  if (!(ratio >= static_cast<double>(min_steps) - kBtScalarTolerance) ||
      std::abs(ratio - std::round(ratio)) > kBtScalarTolerance * std::max(1.0, ratio)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: %.9g s is not a whole number of the world's fixed step %.9g s (%.9g "
                  "steps); choose n steps, e.g. %.9g s",
                  what, seconds, fixed_step_s, ratio,
                  std::max(static_cast<double>(min_steps), std::round(ratio)) * fixed_step_s);
    throw std::invalid_argument(buf);
  }
  return std::lround(ratio);
}

// The PID's options with the drive's control period.
PidOptions WithPeriod(PidOptions options, double period_s) {
  options.period_s = period_s;
  return options;
}

}  // namespace

WeightDriveAction::WeightDriveAction(btSliderConstraint* slider, btRigidBody* vehicle,
                                     btRigidBody* weight, const Eigen::Vector2d& neutral_B,
                                     const WeightDriveSettings& settings, const SimClock* clock,
                                     double fixed_step_s, const ImpulseBuffer* world_buffer)
    : slider_(slider),
      vehicle_(vehicle),
      weight_(weight),
      neutral_B_(neutral_B),
      settings_(settings),
      clock_(clock),
      buffer_(world_buffer),
      pid_(settings.kp, settings.ki, settings.kd, settings.soft_limit_m,
           WithPeriod(settings.pid, settings.period_s)),
      sensor_(settings.sensor, fixed_step_s > 0.0 ? fixed_step_s : 1.0),
      fixed_step_s_(fixed_step_s),
      target_(std::numeric_limits<double>::quiet_NaN()) {
  Require(fixed_step_s > 0.0, "WeightDriveAction: the world's fixed step must be > 0 s",
          fixed_step_s);
  steps_per_control_ =
      WholeSteps(settings.period_s, fixed_step_s, 1, "WeightDriveSettings.period_s");
  control_period_s_ = static_cast<double>(steps_per_control_) * fixed_step_s;
  const long delay_steps =
      WholeSteps(settings.delay_s, fixed_step_s, 0, "WeightDriveSettings.delay_s");
  delay_line_.assign(static_cast<size_t>(delay_steps), 0.0);
  Require(settings.max_acceleration_mps2 > 0.0,
          "WeightDriveSettings.max_acceleration_mps2 must be > 0 (infinite: no limit)",
          settings.max_acceleration_mps2);
  Require(settings.dead_band_mps >= 0.0 && std::isfinite(settings.dead_band_mps),
          "WeightDriveSettings.dead_band_mps must be finite and >= 0", settings.dead_band_mps);
  // The sensor's first reading is at t = 0, settled at the vehicle's depth; later ones at every
  // sample period from there.
  sensor_.Update(buffer_->frame().ToTowsim(vehicle_->getCenterOfMassPosition()).z());
  // Held at L = 0 until control starts.
  slider_->setLowerLinLimit(0.0);
  slider_->setUpperLinLimit(0.0);
  slider_->setPoweredLinMotor(true);
  slider_->setTargetLinMotorVelocity(0.0);
  slider_->setMaxLinMotorForce(settings.max_force_N);
}

double WeightDriveAction::WeightPosition() const {
  // In the host's world: a rotation keeps the dot product.
  const HostFrame& frame = buffer_->frame();
  const btVector3 neutral = BodyPointInHost(*vehicle_, neutral_B_, frame);
  const btVector3 aft = -BodyForwardInHost(*vehicle_, frame);
  return (weight_->getCenterOfMassPosition() - neutral).dot(aft);
}

void WeightDriveAction::updateAction(btCollisionWorld*, btScalar dt) {
  if (failed_) return;
  if (std::abs(dt - fixed_step_s_) > kBtScalarTolerance * fixed_step_s_) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "WeightDriveAction: the world stepped %.9g s, but the drive was built for a "
                  "fixed step of %.9g s; step the world with that fixedTimeStep",
                  static_cast<double>(dt), fixed_step_s_);
    failed_ = true;
    failure_ = buf;
    return;
  }
  const long step = step_++;
  // The sensor reads the vehicle every step (its lag and sample-and-hold run on the world's
  // step); the controller reads the sensor.
  sensor_.Update(buffer_->frame().ToTowsim(vehicle_->getCenterOfMassPosition()).z());
  if (settings_.mode == ControllerMode::kPid) {
    if (step % steps_per_control_ == 0) Control();
    if (active_) Servo();
  } else {
    // The caller reads this step's state and answers between steps: PrepareStep acts on it.
    // The target in force is known now, and reported as the PID mode reports it.
    pending_control_ = step % steps_per_control_ == 0;
    pending_servo_ = true;
    double z_target = 0.0;
    if (pending_control_ && settings_.enabled &&
        TargetAt(settings_.schedule, clock_->t_s, &z_target)) {
      target_ = z_target;
    }
  }
}

void WeightDriveAction::PrepareStep() {
  if (settings_.mode != ControllerMode::kExternal || !pending_servo_) return;
  if (pending_control_) Control();
  if (active_) Servo();
  pending_control_ = pending_servo_ = false;
}

void WeightDriveAction::Control() {
  double z_target = 0.0;
  const bool has_target = settings_.enabled && TargetAt(settings_.schedule, clock_->t_s, &z_target);
  if (!has_target) return;
  if (!active_) {
    // Control starts: release the weight within its hard stops.
    active_ = true;
    slider_->setLowerLinLimit(-settings_.travel_limit_m);
    slider_->setUpperLinLimit(settings_.travel_limit_m);
  }
  target_ = z_target;
  // What the servo can do this period: its speed limit, and no faster than reaches a travel
  // limit by the end of the period, so it stops at the limit instead of running into the hard
  // stop. (The slider's limit stays as a backstop; enforced by impulses alone it let L overshoot
  // by ~0.6 um.)
  const double L = WeightPosition(), limit = settings_.travel_limit_m;
  const double lo =
      std::max(-settings_.max_speed_mps, std::min(0.0, (-limit - L) / control_period_s_));
  const double hi =
      std::min(settings_.max_speed_mps, std::max(0.0, (limit - L) / control_period_s_));
  if (settings_.mode == ControllerMode::kPid) {
    command_ = pid_.Update(sensor_.reading_m(), z_target, L, lo, hi);
  } else {
    // The caller's command, limited as the PID's is (the soft limit's rule included).
    double c = std::clamp(std::isfinite(external_command_) ? external_command_ : 0.0, lo, hi);
    if ((L >= settings_.soft_limit_m && c > 0.0) || (L <= -settings_.soft_limit_m && c < 0.0)) {
      c = 0.0;
    }
    command_ = c;
  }
}

void WeightDriveAction::Servo() {
  double c = command_;
  if (!delay_line_.empty()) {
    // The command issued delay_line_.size() steps ago comes out; this step's goes in.
    std::swap(c, delay_line_[delay_head_]);
    delay_head_ = (delay_head_ + 1) % delay_line_.size();
  }
  if (std::abs(c) < settings_.dead_band_mps) c = 0.0;
  if (std::isinf(settings_.max_acceleration_mps2)) {
    servo_speed_ = c;
  } else {
    const double dv = settings_.max_acceleration_mps2 * fixed_step_s_;
    servo_speed_ += std::clamp(c - servo_speed_, -dv, dv);
  }
  slider_->setTargetLinMotorVelocity(servo_speed_);
}

}  // namespace towsim
