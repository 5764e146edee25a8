// Automatic tuning of the depth PID: a derivative-free optimiser (NLopt) over Kp, Ki,
// Kd, each run a full in-memory simulation of the scene's schedule. The objective is the one
// cases.csv reports (study/metrics.h): of the scene as it is, or, robustly, its mean or worst
// case over seeds of an irregular sea and a noisy sensor, with held-out seeds to check it on.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "towsim/sim/step_loop.h"
#include "towsim/study/metrics.h"

namespace towsim::study {

struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
};

/// How the objectives over the seeds make one: their mean, or the worst (largest) of them.
enum class Aggregate { kMean, kWorst };
/// "mean", "worst"; false for anything else.
bool ParseAggregate(const std::string& s, Aggregate* out);
std::string ToString(Aggregate a);

/// The most seeds a list may hold (each costs one run per evaluation).
inline constexpr size_t kMaxSeeds = 10000;
/// A list of seeds: "A:B" (A to B inclusive), "a,b,c", or a comma list of both ("1:4,9").
/// Seeds are whole numbers in [0, 2147483647], as the scene's seed keys take, each at most once.
/// Throws std::invalid_argument saying what is wrong with the text.
std::vector<int> ParseSeeds(const std::string& text);

/// The scene with both of its seeds, `waves.seed` and `sensor.depth.seed`, set to `seed`.
SceneDef WithSeed(SceneDef scene, int seed);
/// Whether a scene's seeds change its run: an irregular sea (waves.enabled, waves.type jonswap
/// or pm) or a noisy depth sensor (sensor.depth.noise_std > 0).
bool SeedsMatter(const SceneDef& scene);

struct TuneSettings {
  Objective objective = Objective::kIae;
  /// Sets of gains evaluated, at most (with seeds, each is one simulation per seed).
  int budget = 60;
  /// The search runs over ln(K / K_start) for each gain, within ±log_range (e^3 ≈ 20×): the
  /// gains keep their signs, which eq. (10)'s direction of action needs.
  double log_range = 3.0;
  std::string algorithm = "bobyqa";  ///< "bobyqa", "neldermead" or "sbplx" (NLopt, local)
  /// Robust tuning: each set of gains is run once per seed (WithSeed) and its objective is the
  /// `aggregate` of those runs'. Empty: the scene as it is, one run per set of gains.
  std::vector<int> seeds;
  Aggregate aggregate = Aggregate::kMean;
  /// After tuning, the start and the best gains are run on these seeds, none of which may be
  /// among `seeds`: how the result does on seas it was not tuned on. Empty: none.
  std::vector<int> holdout;
  /// Called after each evaluation with its number (from 1), the gains and the objective.
  std::function<void(int, const PidGains&, double)> on_evaluation;
};

/// One run of a set of gains on one seed.
struct SeedRun {
  int seed = 0;
  double value = 0.0;  ///< the objective (a penalty if the run stopped early)
  bool ok = true;      ///< false if the run stopped early
  RunMetrics metrics;
};

/// A set of gains over a list of seeds.
struct SeedRuns {
  std::vector<SeedRun> runs;  ///< in the list's order
  double mean = 0.0, worst = 0.0;
  bool ok = true;  ///< every run finished
  double Value(Aggregate a) const { return a == Aggregate::kMean ? mean : worst; }
};

/// Runs `scene` with gains `g` once per seed (WithSeed), serially: deterministic.
SeedRuns RunOverSeeds(const SceneDef& scene, const PidGains& g, const std::vector<int>& seeds,
                      Objective objective);

struct TuneEvaluation {
  PidGains gains;
  double value = 0.0;  ///< the objective: of the run, or the aggregate over the seeds
  bool ok = true;      ///< false if a run stopped early (its value is then a penalty)
  /// The run's metrics; with seeds, those of the seed with the largest objective.
  RunMetrics metrics;
  SeedRuns over_seeds;  ///< with seeds: every seed's run; empty otherwise
};

struct TuneResult {
  PidGains start, best;
  double start_value = 0.0, best_value = 0.0;
  RunMetrics start_metrics, best_metrics;
  std::vector<TuneEvaluation> history;  ///< every evaluation, in order; the first is the start
  std::string stop_reason;              ///< NLopt's, in words
  /// With holdout seeds: the start and the best gains on them, and by how much the best lower
  /// the held-out mean, 100 (1 − best/start) % (NaN without holdout seeds).
  SeedRuns start_holdout, best_holdout;
  double holdout_improvement_pct = std::numeric_limits<double>::quiet_NaN();
};

/// Tunes the scene's controller gains for its schedule. Throws std::invalid_argument, before
/// any run, for a scene without a schedule, a zero starting gain, an unknown algorithm,
/// budget < 2, a seed held out that is also tuned on, or seeds for a scene they do not change.
TuneResult TuneGains(const SceneDef& scene, const TuneSettings& settings);

}  // namespace towsim::study
