#include "towsim/sim/step_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace towsim {

StepLoopResult RunSteps(Simulation& sim, const StepLoopOptions& opt,
                        const std::function<void(const Sample&)>& on_sample) {
  const bool at_steps = !opt.sample_steps.empty();
  const long every = std::max(1L, opt.sample_every);
  std::size_t next = 0;  // the next of opt.sample_steps
  // Whether step count i is sampled (consuming the entries of sample_steps it reaches).
  const auto sampled = [&](long i) {
    if (!at_steps) return i % every == 0;
    bool take = false;
    while (next < opt.sample_steps.size() && opt.sample_steps[next] <= i) {
      take = true;
      ++next;
    }
    return take;
  };
  StepLoopResult result;
  if (sampled(0)) on_sample(sim.CurrentSample());
  for (long i = 1; i <= opt.steps; ++i) {
    const StepStatus st = sim.Step();
    if (!st.ok()) {
      result.status = st;
      result.message = sim.FailureMessage(st);
      return result;
    }
    if (sampled(i)) on_sample(sim.CurrentSample());
    if (opt.should_stop && opt.should_stop(sim)) {
      if (i == opt.steps) break;
      char buf[64];
      std::snprintf(buf, sizeof buf, "interrupted at t = %.9g s", sim.time_s());
      result.message = buf;
      return result;
    }
  }
  result.completed = true;
  return result;
}

StepLoopOptions SceneStepLoop(const SceneDef& scene) {
  const double dt = scene.simulation.dt_s;
  StepLoopOptions o;
  o.steps = std::lround(scene.simulation.duration_s / dt);
  o.sample_every = std::max(1L, std::lround(scene.simulation.output_interval_s / dt));
  return o;
}

std::vector<Sample> SimulateSamples(const SceneDef& scene, std::string* error) {
  return SimulateSamples(BuildSystemModel(scene), error);
}

std::vector<Sample> SimulateSamples(std::shared_ptr<const SystemModel> model, std::string* error) {
  Simulation sim(std::move(model));
  const StepLoopOptions loop = SceneStepLoop(sim.scene());
  std::vector<Sample> out;
  out.reserve(static_cast<std::size_t>(loop.steps / loop.sample_every + 2));
  const StepLoopResult r = RunSteps(sim, loop, [&out](const Sample& s) { out.push_back(s); });
  if (error) *error = r.completed ? "" : r.message;
  return out;
}

}  // namespace towsim
