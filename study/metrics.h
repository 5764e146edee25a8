// Control-performance metrics of a run, per stage and overall: what `towsim sweep` writes to
// cases.csv and what `towsim tune` minimises, computed by one set of functions so the two agree.
#pragma once

#include <string>
#include <vector>

#include "towsim/sim/timeseries.h"
#include "towsim/study/runner.h"

namespace towsim::study {

/// The objectives `towsim tune` offers (all on the depth error e = z − z_target).
enum class Objective {
  kIae,     ///< ∫ |e| dt over the controlled stages [m s]
  kItae,    ///< ∫ (t − t_stage) |e| dt, time measured from each stage's start [m s²]
  kMaxDev,  ///< the largest max |e|/|z_target| of the stages' summary windows [%]
};
/// "iae", "itae", "max-dev"; false for anything else.
bool ParseObjective(const std::string& s, Objective* out);
std::string ToString(Objective o);

struct StageMetrics {
  std::string name;  ///< "stage_1", …
  double target_z_m = 0.0;
  double max_deviation_pct = 0.0;  ///< over the stage's summary window (as summary.json)
  /// Time from the stage's start until |e| stays within settling_band of |z_target| for the
  /// rest of the stage; NaN if it never settles.
  double settling_s = 0.0;
  /// How far the depth goes past the target, in the direction of the step [m]; 0 if it never
  /// passes it. The step's direction is from the depth at the stage's start to the target.
  double overshoot_m = 0.0;
  double weight_travel_m = 0.0;   ///< max L − min L over the stage
  double weight_max_abs_m = 0.0;  ///< max |L| over the stage
  double weight_at_stop_s = 0.0;  ///< time with the weight within 1 mm of its stops
  double tension_mean_N = 0.0;    ///< towing-point tension, mean over the summary window
  double tension_max_N = 0.0;     ///< towing-point tension, max over the stage
};

struct RunMetrics {
  std::vector<StageMetrics> stages;  ///< controlled stages only, in schedule order
  double iae = 0.0, itae = 0.0, max_deviation_pct = 0.0;
  double Value(Objective o) const;
};

struct MetricsSettings {
  double settling_band = 0.02;  ///< the paper's 2% criterion
};

/// Metrics of `ts` (a run of `scene`, possibly stopped early: stages not reached are left out,
/// a stage cut short is measured up to the last sample).
RunMetrics ComputeRunMetrics(const SceneDef& scene, const Timeseries& ts,
                             const MetricsSettings& settings = {});

/// Column names and values of a RunMetrics row, for cases.csv (same order).
std::vector<std::string> MetricColumns(const SceneDef& scene);
std::vector<double> MetricValues(const RunMetrics& m, size_t n_stages);

}  // namespace towsim::study
