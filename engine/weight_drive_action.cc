#include "towsim/engine/weight_drive_action.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace towsim {

WeightDriveAction::WeightDriveAction(btSliderConstraint* slider, btRigidBody* vehicle,
                                     btRigidBody* weight, const Eigen::Vector2d& neutral_B,
                                     const WeightDriveSettings& settings, const SimClock* clock,
                                     double dt_s, const HostFrame& frame)
    : slider_(slider),
      vehicle_(vehicle),
      weight_(weight),
      neutral_B_(neutral_B),
      settings_(settings),
      clock_(clock),
      frame_(frame),
      pid_(settings.kp, settings.ki, settings.kd, settings.soft_limit_m),
      target_(std::numeric_limits<double>::quiet_NaN()) {
  steps_per_control_ = std::max(1L, std::lround(settings.period_s / dt_s));
  control_period_s_ = static_cast<double>(steps_per_control_) * dt_s;
  // Held at L = 0 until control starts.
  slider_->setLowerLinLimit(0.0);
  slider_->setUpperLinLimit(0.0);
  slider_->setPoweredLinMotor(true);
  slider_->setTargetLinMotorVelocity(0.0);
  slider_->setMaxLinMotorForce(settings.max_force_N);
}

double WeightDriveAction::WeightPosition() const {
  // In the host's world: a rotation keeps the dot product.
  const btVector3 neutral = frame_.ToHost(BodyPointInWorld(*vehicle_, neutral_B_, frame_));
  const btVector3 aft = -vehicle_->getCenterOfMassTransform().getBasis().getColumn(0);
  return (weight_->getCenterOfMassPosition() - neutral).dot(aft);
}

void WeightDriveAction::updateAction(btCollisionWorld*, btScalar) {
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
  const double z = frame_.ToTowsim(vehicle_->getCenterOfMassPosition()).z();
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
