#include "towsim/engine/pid.h"

#include <algorithm>
#include <cmath>

namespace towsim {

double DepthPid::Update(double z, double z_target, double weight_pos, double lo, double hi) {
  // Outside the safe range only a command pointing back in is passed on.
  if (weight_pos >= soft_limit_) hi = std::min(hi, 0.0);
  if (weight_pos <= -soft_limit_) lo = std::max(lo, 0.0);
  const double T = options_.period_s;
  const bool first = !has_prev_;
  // The setpoint: the target, or a ramp toward it from the depth at the start.
  if (std::isinf(options_.setpoint_rate_mps)) {
    setpoint_ = z_target;
  } else {
    if (first) setpoint_ = z;
    const double step = options_.setpoint_rate_mps * T;
    setpoint_ += std::clamp(z_target - setpoint_, -step, step);
  }
  const double e = z - setpoint_;
  if (first) {
    prev_error_ = e;
    filtered_z_ = z;
    has_prev_ = true;
  }
  double derivative = e - prev_error_;
  if (options_.derivative_filter_s > 0.0) {
    const double previous = filtered_z_;
    filtered_z_ += -std::expm1(-T / options_.derivative_filter_s) * (z - filtered_z_);
    derivative = filtered_z_ - previous;
  }
  prev_error_ = e;

  double u = 0.0;
  switch (options_.anti_windup) {
    case AntiWindup::kNone: {
      error_sum_ += e;
      u = std::clamp(kp_ * e + ki_ * error_sum_ + kd_ * derivative, lo, hi);
      break;
    }
    case AntiWindup::kClamp: {
      // Integrate unless the command is already limited and this error would push it further
      // past the limit (conditional integration).
      const double v0 = kp_ * e + ki_ * error_sum_ + kd_ * derivative;
      const double u0 = std::clamp(v0, lo, hi);
      if (u0 == v0 || ki_ * e * (v0 - u0) <= 0.0) error_sum_ += e;
      u = std::clamp(kp_ * e + ki_ * error_sum_ + kd_ * derivative, lo, hi);
      break;
    }
    case AntiWindup::kBackCalculation: {
      integral_ += ki_ * e + options_.anti_windup_gain_ps * T * last_excess_;
      error_sum_ += e;
      const double v = kp_ * e + integral_ + kd_ * derivative;
      u = std::clamp(v, lo, hi);
      last_excess_ = u - v;
      break;
    }
  }
  return u;
}

void DepthPid::Reset() {
  error_sum_ = 0.0;
  prev_error_ = 0.0;
  has_prev_ = false;
  integral_ = 0.0;
  last_excess_ = 0.0;
  filtered_z_ = 0.0;
  setpoint_ = 0.0;
}

bool TargetAt(const std::vector<ScheduleEntry>& schedule, double t, double* z_target) {
  bool found = false;
  for (const ScheduleEntry& e : schedule) {
    if (e.t_s <= t + 1e-9) {
      *z_target = e.z_m;
      found = true;
    }
  }
  return found;
}

}  // namespace towsim
