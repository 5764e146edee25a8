#include "towsim/sim/stages.h"

#include <algorithm>

namespace towsim {

std::vector<Stage> StagesOf(const SceneDef& scene) {
  const double T = scene.simulation.duration_s;
  const double W = scene.simulation.summary_window_s;
  std::vector<Stage> stages;
  const auto add = [&](std::string name, double t0, double t1, bool has, double z) {
    if (t1 <= t0) return;
    Stage s{std::move(name), t0, t1, std::max(t0, t1 - W), has, z};
    stages.push_back(s);
  };
  const auto& sched = scene.controller.schedule;
  if (!scene.controller.enabled || sched.empty()) {
    add("free", 0.0, T, false, 0.0);
    return stages;
  }
  add("free", 0.0, std::min(T, sched.front().t_s), false, 0.0);
  for (size_t i = 0; i < sched.size(); ++i) {
    const double t1 = i + 1 < sched.size() ? sched[i + 1].t_s : T;
    add("stage_" + std::to_string(i + 1), sched[i].t_s, std::min(t1, T), true, sched[i].z_m);
  }
  return stages;
}

}  // namespace towsim
