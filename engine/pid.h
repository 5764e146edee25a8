// The depth controller of the reference paper, eq. (10): a discrete PID whose output is the
// shifting weight's velocity, with optional anti-windup, a filtered derivative on the
// measurement and a setpoint ramp (all off by default: eq. (10) as printed). Pure arithmetic;
// no Bullet.
#pragma once

#include <limits>
#include <vector>

namespace towsim {

/// One depth target from time t on.
struct ScheduleEntry {
  double t_s = 0.0;
  double z_m = 0.0;  ///< target z of the vehicle origin (z up: negative below the surface)
};

/// Who commands the weight: the PID of eq. (10), or a caller (`controller.mode: external`, e.g. a
/// Python controller through Simulation::SetWeightCommand) within the same servo limits.
enum class ControllerMode { kPid, kExternal };

/// What keeps the integral from winding up while the command is limited (the weight on its
/// stop, the speed limit): nothing (eq. (10)); conditional integration (the error is not added
/// while adding it would drive the command further past its limit); or back-calculation (the
/// integral term is pulled toward the limited command at anti_windup_gain_ps).
enum class AntiWindup { kNone, kClamp, kBackCalculation };

/// The options beyond eq. (10). The defaults are eq. (10) exactly.
struct PidOptions {
  AntiWindup anti_windup = AntiWindup::kNone;
  /// Back-calculation rate 1/T_t [1/s]: each period the integral term moves by
  /// gain · period · (limited − unlimited command). Åström & Hägglund suggest T_t ≈ √(T_i T_d).
  double anti_windup_gain_ps = 0.1;
  /// 0: the derivative term of eq. (10), Kd (e_n − e_{n−1}). > 0: Kd times the change per period
  /// of the measured z passed through a first-order filter of this time constant [s] (derivative
  /// on the measurement: no kick when the target steps).
  double derivative_filter_s = 0.0;
  /// The setpoint moves toward the scheduled target at no more than this [m/s]; infinite: it
  /// steps (eq. (10)). The ramp starts from the measured depth when control starts.
  double setpoint_rate_mps = std::numeric_limits<double>::infinity();
  double period_s = 0.01;  ///< the control period (for the filter, the ramp, back-calculation)
};

/// Discrete PID of eq. (10): v_n = Kp e_n + Ki Σ_{i<=n} e_i + Kd (e_n − e_{n−1}), e = z − z_target
/// (z up; with L positive aft the paper's negative gains work as printed). Beyond ±soft_limit
/// the command is zero unless it points back into the safe range. Call Update() once per
/// control period.
class DepthPid {
 public:
  DepthPid(double kp, double ki, double kd, double soft_limit_m, const PidOptions& options = {})
      : kp_(kp), ki_(ki), kd_(kd), soft_limit_(soft_limit_m), options_(options) {}

  /// One control period: measured depth z, target z_target and current weight position L [m];
  /// returns the commanded weight velocity [m/s] (positive aft), within [lo, hi] (what the servo
  /// can do this period: its speed limit, the travel left to the stops; lo <= 0 <= hi) and the
  /// soft limit's rule. The first call uses e_{−1} = e_0. Anti-windup acts on these limits.
  double Update(double z_m, double z_target_m, double weight_pos_m,
                double lo_mps = -std::numeric_limits<double>::infinity(),
                double hi_mps = std::numeric_limits<double>::infinity());

  /// Forgets the error history (sum, previous error, filter and ramp).
  void Reset();

  double error_sum() const { return error_sum_; }
  double previous_error() const { return prev_error_; }
  /// The integral term now [m/s]: Ki Σ e, or the back-calculated integral.
  double integral_mps() const {
    return options_.anti_windup == AntiWindup::kBackCalculation ? integral_ : ki_ * error_sum_;
  }
  /// The setpoint the error was taken from in the last Update (the ramped target).
  double setpoint_m() const { return setpoint_; }

 private:
  double kp_ = 0.0, ki_ = 0.0, kd_ = 0.0, soft_limit_ = 0.0;
  PidOptions options_;
  double error_sum_ = 0.0;
  double prev_error_ = 0.0;
  bool has_prev_ = false;
  double integral_ = 0.0;     // back-calculation's integral term [m/s]
  double last_excess_ = 0.0;  // back-calculation: limited − unlimited, last period
  double filtered_z_ = 0.0;   // derivative on the measurement: filtered z
  double setpoint_ = 0.0;     // the (ramped) setpoint
};

/// The target at time t: the last schedule entry with entry.t <= t. Returns false (no target,
/// control off) before the first entry or for an empty schedule.
bool TargetAt(const std::vector<ScheduleEntry>& schedule, double t_s, double* z_target_m);

}  // namespace towsim
