// The depth controller of the reference paper, eq. (10): a discrete PID whose output is the
// shifting weight's velocity. Pure arithmetic; no Bullet.
#pragma once

#include <vector>

namespace towsim {

/// One depth target from time t on.
struct ScheduleEntry {
  double t_s = 0.0;
  double z_m = 0.0;  ///< target z of the vehicle origin (z up: negative below the surface)
};

/// Discrete PID of eq. (10): v_n = Kp e_n + Ki Σ_{i<=n} e_i + Kd (e_n − e_{n−1}), e = z − z_target
/// (z up; with L positive aft the paper's negative gains work as printed). Beyond ±soft_limit
/// the command is zero unless it points back into the safe range. Call Update() once per
/// control period.
class DepthPid {
 public:
  DepthPid(double kp, double ki, double kd, double soft_limit_m)
      : kp_(kp), ki_(ki), kd_(kd), soft_limit_(soft_limit_m) {}

  /// One control period: depth z, target z_target and current weight position L [m]; returns
  /// the commanded weight velocity [m/s] (positive aft). The first call uses e_{−1} = e_0.
  double Update(double z_m, double z_target_m, double weight_pos_m);

  /// Forgets the error history (sum and previous error).
  void Reset();

  double error_sum() const { return error_sum_; }
  double previous_error() const { return prev_error_; }

 private:
  double kp_ = 0.0, ki_ = 0.0, kd_ = 0.0, soft_limit_ = 0.0;
  double error_sum_ = 0.0;
  double prev_error_ = 0.0;
  bool has_prev_ = false;
};

/// The target at time t: the last schedule entry with entry.t <= t. Returns false (no target,
/// control off) before the first entry or for an empty schedule.
bool TargetAt(const std::vector<ScheduleEntry>& schedule, double t_s, double* z_target_m);

}  // namespace towsim
