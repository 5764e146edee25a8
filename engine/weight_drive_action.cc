#include "towsim/engine/weight_drive_action.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "towsim/hydro/require.h"

namespace towsim {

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
      pid_(settings.kp, settings.ki, settings.kd, settings.soft_limit_m),
      fixed_step_s_(fixed_step_s),
      target_(std::numeric_limits<double>::quiet_NaN()) {
  Require(fixed_step_s > 0.0, "WeightDriveAction: the world's fixed step must be > 0 s",
          fixed_step_s);
  const double ratio = settings.period_s / fixed_step_s;
  if (!(ratio >= 1.0 - kBtScalarTolerance) ||
      std::abs(ratio - std::round(ratio)) > kBtScalarTolerance * ratio) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "WeightDriveSettings.period_s: %.9g s is not a whole number of the world's "
                  "fixed step %.9g s (%.9g steps); choose a period of n steps, e.g. %.9g s",
                  settings.period_s, fixed_step_s, ratio,
                  std::max(1.0, std::round(ratio)) * fixed_step_s);
    throw std::invalid_argument(buf);
  }
  steps_per_control_ = std::lround(ratio);
  control_period_s_ = static_cast<double>(steps_per_control_) * fixed_step_s;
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
  if (step % steps_per_control_ != 0) return;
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
  const double z = buffer_->frame().ToTowsim(vehicle_->getCenterOfMassPosition()).z();
  const double v = pid_.Update(z, z_target, WeightPosition());
  command_ = std::clamp(v, -settings_.max_speed_mps, settings_.max_speed_mps);
  // The servo stops at the travel limit instead of running into the hard stop: no faster than
  // reaches the limit by the end of this control period. (The slider's limit stays as a
  // backstop; enforced by impulses alone it let L overshoot by ~0.6 um.)
  const double L = WeightPosition(), limit = settings_.travel_limit_m;
  command_ = std::clamp(command_, std::min(0.0, (-limit - L) / control_period_s_),
                        std::max(0.0, (limit - L) / control_period_s_));
  slider_->setTargetLinMotorVelocity(command_);
}

}  // namespace towsim
