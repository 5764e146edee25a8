// Automatic tuning of the depth PID: a derivative-free optimiser (NLopt) over Kp, Ki,
// Kd, each run a full in-memory simulation of the scene's schedule. The objective is the one
// cases.csv reports (study/metrics.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "towsim/sim/step_loop.h"
#include "towsim/study/metrics.h"

namespace towsim::study {

struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
};

struct TuneSettings {
  Objective objective = Objective::kIae;
  int budget = 60;  ///< simulations, at most
  /// The search runs over ln(K / K_start) for each gain, within ±log_range (e^3 ≈ 20×): the
  /// gains keep their signs, which eq. (10)'s direction of action needs.
  double log_range = 3.0;
  std::string algorithm = "bobyqa";  ///< "bobyqa", "neldermead" or "sbplx" (NLopt, local)
  /// Called after each simulation with its number (from 1), the gains and the objective.
  std::function<void(int, const PidGains&, double)> on_evaluation;
};

struct TuneEvaluation {
  PidGains gains;
  double value = 0.0;
  bool ok = true;  ///< false if the run stopped early (its value is then a penalty)
  RunMetrics metrics;
};

struct TuneResult {
  PidGains start, best;
  double start_value = 0.0, best_value = 0.0;
  RunMetrics start_metrics, best_metrics;
  std::vector<TuneEvaluation> history;  ///< every simulation, in order; the first is the start
  std::string stop_reason;              ///< NLopt's, in words
};

/// Tunes the scene's controller gains for its schedule. Throws std::invalid_argument for a
/// scene without a schedule, a zero starting gain, an unknown algorithm or budget < 2.
TuneResult TuneGains(const SceneDef& scene, const TuneSettings& settings);

}  // namespace towsim::study
