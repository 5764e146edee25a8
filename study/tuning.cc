#include "towsim/study/tuning.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <nlopt.hpp>
#include <set>
#include <stdexcept>

namespace towsim::study {
namespace {

// The objective of a run that stopped early: worse than any finished run can be.
constexpr double kFailedRun = 1e12;

SceneDef WithGains(SceneDef s, const PidGains& g) {
  s.controller.kp = g.kp;
  s.controller.ki = g.ki;
  s.controller.kd = g.kd;
  return s;
}

// One seed's number, whole and within the scene's seed keys' range.
int ParseSeed(const std::string& t, const std::string& item) {
  const bool digits =
      !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  errno = 0;
  const long long v = digits ? std::strtoll(t.c_str(), nullptr, 10) : -1;
  if (!digits || errno == ERANGE || v > 2147483647LL) {
    throw std::invalid_argument("'" + item + "': a seed is a whole number from 0 to 2147483647");
  }
  return static_cast<int>(v);
}

// A run's value: its objective, or a penalty if it stopped early.
SeedRun RunOne(const SceneDef& s, int seed, Objective objective) {
  std::string error;
  const std::vector<Sample> samples = SimulateSamples(s, &error);
  SeedRun r{seed, 0.0, error.empty(), ComputeRunMetrics(s, TimeseriesFromSamples(samples))};
  r.value = r.ok ? r.metrics.Value(objective) : kFailedRun;
  return r;
}

nlopt::algorithm Algorithm(const std::string& name) {
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  throw std::invalid_argument("unknown algorithm '" + name +
                              "' (choose bobyqa, neldermead or sbplx)");
}

std::string Reason(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED:
      return "budget reached";
    case nlopt::XTOL_REACHED:
      return "gains converged (relative change < 1e-3)";
    case nlopt::FTOL_REACHED:
      return "objective converged (relative change < 1e-4)";
    case nlopt::SUCCESS:
      return "converged";
    case nlopt::STOPVAL_REACHED:
      return "objective reached the stop value";
    case nlopt::MAXTIME_REACHED:
      return "time limit reached";
    default:
      return "stopped (NLopt code " + std::to_string(static_cast<int>(r)) + ")";
  }
}

}  // namespace

bool ParseAggregate(const std::string& s, Aggregate* out) {
  if (s == "mean") {
    *out = Aggregate::kMean;
  } else if (s == "worst") {
    *out = Aggregate::kWorst;
  } else {
    return false;
  }
  return true;
}

std::string ToString(Aggregate a) { return a == Aggregate::kMean ? "mean" : "worst"; }

std::vector<int> ParseSeeds(const std::string& text) {
  std::vector<int> seeds;
  std::set<int> seen;
  size_t begin = 0;
  while (true) {
    const size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    const size_t colon = item.find(':');
    const int first = ParseSeed(item.substr(0, colon), item);
    const int last = colon == std::string::npos ? first : ParseSeed(item.substr(colon + 1), item);
    if (last < first) {
      throw std::invalid_argument("'" + item + "': a range A:B needs A <= B (both included)");
    }
    if (static_cast<long long>(last) - first + 1 >
        static_cast<long long>(kMaxSeeds - seeds.size())) {
      throw std::invalid_argument("'" + text + "': more than " + std::to_string(kMaxSeeds) +
                                  " seeds");
    }
    for (long long v = first; v <= last; ++v) {
      if (!seen.insert(static_cast<int>(v)).second) {
        throw std::invalid_argument("'" + text + "': seed " + std::to_string(v) +
                                    " is listed twice");
      }
      seeds.push_back(static_cast<int>(v));
    }
    if (end == text.size()) break;
    begin = end + 1;
  }
  return seeds;
}

SceneDef WithSeed(SceneDef scene, int seed) {
  scene.waves.seed = seed;
  scene.sensor.depth.seed = seed;
  return scene;
}

bool SeedsMatter(const SceneDef& scene) {
  const bool irregular = scene.waves.enabled && (scene.waves.type == WaveType::kJonswap ||
                                                 scene.waves.type == WaveType::kPiersonMoskowitz);
  return irregular || scene.sensor.depth.noise_std_m > 0.0;
}

SeedRuns RunOverSeeds(const SceneDef& scene, const PidGains& g, const std::vector<int>& seeds,
                      Objective objective) {
  SeedRuns out;
  if (seeds.empty()) return out;
  const SceneDef with_gains = WithGains(scene, g);
  double sum = 0.0;
  out.worst = -INFINITY;
  for (int seed : seeds) {
    out.runs.push_back(RunOne(WithSeed(with_gains, seed), seed, objective));
    const SeedRun& r = out.runs.back();
    sum += r.value;
    out.worst = std::max(out.worst, r.value);
    out.ok = out.ok && r.ok;
  }
  out.mean = sum / static_cast<double>(seeds.size());
  return out;
}

TuneResult TuneGains(const SceneDef& scene, const TuneSettings& settings) {
  if (!scene.controller.enabled || scene.controller.schedule.empty()) {
    throw std::invalid_argument("controller: tuning needs an enabled controller with a schedule");
  }
  const PidGains start{scene.controller.kp, scene.controller.ki, scene.controller.kd};
  if (start.kp == 0.0 || start.ki == 0.0 || start.kd == 0.0) {
    throw std::invalid_argument(
        "controller: tuning scales the starting gains, so kp, ki and kd must be nonzero (their "
        "signs set the direction of action)");
  }
  if (settings.budget < 2) throw std::invalid_argument("budget must be at least 2 simulations");
  const nlopt::algorithm algorithm = Algorithm(settings.algorithm);  // throws before any run
  if (!(settings.log_range > 0.0)) throw std::invalid_argument("log_range must be > 0");
  if ((!settings.seeds.empty() || !settings.holdout.empty()) && !SeedsMatter(scene)) {
    throw std::invalid_argument(
        "tuning over seeds: the seed changes nothing in this scene (regular waves or calm water, "
        "and an ideal depth sensor); set waves.type to jonswap or pm (with waves.enabled true), "
        "or sensor.depth.noise_std above 0");
  }
  for (int seed : settings.holdout) {
    // Without --seeds the tuning runs the scene's own seeds: a held-out seed equal to both is
    // the same run.
    const bool own =
        settings.seeds.empty() && scene.waves.seed == seed && scene.sensor.depth.seed == seed;
    if (own ||
        std::find(settings.seeds.begin(), settings.seeds.end(), seed) != settings.seeds.end()) {
      throw std::invalid_argument("tuning over seeds: seed " + std::to_string(seed) +
                                  " is both tuned on and held out; hold out seeds not tuned on");
    }
  }

  TuneResult result;
  result.start = start;
  const auto gains_of = [&](const std::vector<double>& x) {
    return PidGains{start.kp * std::exp(x[0]), start.ki * std::exp(x[1]),
                    start.kd * std::exp(x[2])};
  };
  // Each distinct set of gains is simulated once: the optimiser may ask for a point again.
  const auto evaluate = [&](const PidGains& g) {
    for (const TuneEvaluation& e : result.history) {
      if (e.gains.kp == g.kp && e.gains.ki == g.ki && e.gains.kd == g.kd) return e.value;
    }
    TuneEvaluation e{g, 0.0, true, {}, {}};
    if (settings.seeds.empty()) {
      SeedRun run = RunOne(WithGains(scene, g), 0, settings.objective);
      e.value = run.value;
      e.ok = run.ok;
      e.metrics = std::move(run.metrics);
    } else {
      e.over_seeds = RunOverSeeds(scene, g, settings.seeds, settings.objective);
      e.value = e.over_seeds.Value(settings.aggregate);
      e.ok = e.over_seeds.ok;
      const auto worst =
          std::max_element(e.over_seeds.runs.begin(), e.over_seeds.runs.end(),
                           [](const SeedRun& a, const SeedRun& b) { return a.value < b.value; });
      e.metrics = worst->metrics;
    }
    result.history.push_back(std::move(e));
    if (settings.on_evaluation) {
      settings.on_evaluation(static_cast<int>(result.history.size()), g,
                             result.history.back().value);
    }
    return result.history.back().value;
  };
  evaluate(start);

  nlopt::opt opt(algorithm, 3);
  const double r = settings.log_range;
  opt.set_lower_bounds({-r, -r, -r});
  opt.set_upper_bounds({r, r, r});
  opt.set_initial_step(0.5);         // a factor e^0.5 = 1.65 per gain at first
  opt.set_maxeval(settings.budget);  // repeats of a point are free, so this bounds runs
  opt.set_xtol_rel(1e-3);
  opt.set_ftol_rel(1e-4);
  std::function<double(const std::vector<double>&)> f = [&](const std::vector<double>& x) {
    return evaluate(gains_of(x));
  };
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* data) {
        return (*static_cast<std::function<double(const std::vector<double>&)>*>(data))(x);
      },
      &f);
  std::vector<double> x = {0.0, 0.0, 0.0};
  double best = 0.0;
  nlopt::result res;
  try {
    res = opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    res = nlopt::SUCCESS;  // the best point so far stands
  } catch (const nlopt::forced_stop&) {
    res = nlopt::FORCED_STOP;
  }
  result.stop_reason = Reason(res);
  size_t ib = 0;
  for (size_t i = 1; i < result.history.size(); ++i) {
    if (result.history[i].value < result.history[ib].value) ib = i;
  }
  result.best = result.history[ib].gains;
  result.best_value = result.history[ib].value;
  result.best_metrics = result.history[ib].metrics;
  result.start_value = result.history.front().value;
  result.start_metrics = result.history.front().metrics;
  if (!settings.holdout.empty()) {
    result.start_holdout = RunOverSeeds(scene, result.start, settings.holdout, settings.objective);
    result.best_holdout = RunOverSeeds(scene, result.best, settings.holdout, settings.objective);
    result.holdout_improvement_pct =
        100.0 * (1.0 - result.best_holdout.mean / result.start_holdout.mean);
  }
  return result;
}

}  // namespace towsim::study
