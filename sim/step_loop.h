// The one step loop: run, tune, RAO and the render timeline all step a Simulation through it,
// taking samples at the output interval or at given steps, stopping at a failure or when asked.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "towsim/sim/sample.h"
#include "towsim/sim/simulation.h"

namespace towsim {

/// Which steps are sampled and when the loop ends.
struct StepLoopOptions {
  long steps = 0;  ///< steps to run (from the world's current step)
  /// Sample the start and every this many steps; or, if `sample_steps` is not empty, exactly
  /// at those step counts (ascending, from 0 = the start).
  long sample_every = 1;
  std::vector<long> sample_steps;
  /// Called after each step with the world; returning true stops the loop (a completed
  /// false result with message "interrupted at t = … s"). May be empty.
  std::function<bool(const Simulation&)> should_stop;
};

/// How the loop ended.
struct StepLoopResult {
  bool completed = false;  ///< all steps ran
  StepStatus status;       ///< the failure, if a step failed
  std::string message;     ///< why it ended early (the failure in words, or the interruption)
};

/// Steps `sim` per `options`, handing each sample to `on_sample` as it is taken.
StepLoopResult RunSteps(Simulation& sim, const StepLoopOptions& options,
                        const std::function<void(const Sample&)>& on_sample);

/// The scene's own loop: its duration at its output interval (simulation.duration,
/// simulation.output_interval as whole steps of simulation.dt).
StepLoopOptions SceneStepLoop(const SceneDef& scene);

/// Runs the scene in memory and returns its samples at its output interval (all of them up to
/// a failure). `error` (if given) receives why a run stopped early, or is cleared.
std::vector<Sample> SimulateSamples(const SceneDef& scene, std::string* error = nullptr);
/// The same for a model already built.
std::vector<Sample> SimulateSamples(std::shared_ptr<const SystemModel> model,
                                    std::string* error = nullptr);

}  // namespace towsim
