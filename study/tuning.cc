#include "towsim/study/tuning.h"

#include <cmath>
#include <functional>
#include <nlopt.hpp>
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
    const SceneDef s = WithGains(scene, g);
    std::string error;
    const std::vector<Sample> samples = SimulateSamples(s, &error);
    TuneEvaluation e{g, 0.0, error.empty(), ComputeRunMetrics(s, TimeseriesFromSamples(samples))};
    e.value = e.ok ? e.metrics.Value(settings.objective) : kFailedRun;
    result.history.push_back(e);
    if (settings.on_evaluation) {
      settings.on_evaluation(static_cast<int>(result.history.size()), g, e.value);
    }
    return e.value;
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
  return result;
}

}  // namespace towsim::study
