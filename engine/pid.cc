#include "towsim/engine/pid.h"

namespace towsim {

double DepthPid::Update(double z, double z_target, double weight_pos) {
  const double e = z - z_target;
  if (!has_prev_) {
    prev_error_ = e;
    has_prev_ = true;
  }
  error_sum_ += e;
  double v = kp_ * e + ki_ * error_sum_ + kd_ * (e - prev_error_);
  prev_error_ = e;
  // Outside the safe range only a command pointing back in is passed on.
  if ((weight_pos >= soft_limit_ && v > 0.0) || (weight_pos <= -soft_limit_ && v < 0.0)) v = 0.0;
  return v;
}

void DepthPid::Reset() {
  error_sum_ = 0.0;
  prev_error_ = 0.0;
  has_prev_ = false;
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
