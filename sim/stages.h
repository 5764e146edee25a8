// The control stages of a scene's schedule, and the window each stage's statistics use.
#pragma once

#include <string>
#include <vector>

#include "towsim/scene/scene.h"

namespace towsim {

/// A control stage and the window its statistics use.
struct Stage {
  std::string name;  ///< "free", "stage_1", …
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double window_start_s = 0.0;  ///< statistics over [window_start, t_end]
  bool has_target = false;
  double target_z_m = 0.0;
};

/// Stages of a scene: free towing until the first schedule entry, then one per entry.
std::vector<Stage> StagesOf(const SceneDef& scene);

}  // namespace towsim
