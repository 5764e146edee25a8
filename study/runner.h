// Runs a scene to completion and writes its results: timeseries.csv (one row per output
// interval, written as it goes), summary.json (per-stage statistics) and scene.yaml (the scene
// as run). An interrupted or failed run leaves whole rows and a summary marked incomplete.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "towsim/scene/scene.h"
#include "towsim/sim/model.h"
#include "towsim/sim/sample.h"
#include "towsim/sim/stages.h"

namespace towsim::study {

/// summary.json for the samples so far. `complete` false marks a run that stopped early.
std::string SummaryJson(const SystemModel& model, const std::vector<Sample>& samples, bool complete,
                        const std::string& message);

struct RunOptions {
  std::string out_dir;  ///< created if missing
  /// Called now and then with (simulated time, duration); may be empty.
  std::function<void(double, double)> progress;
  /// Polled between steps; returning true stops the run early (results kept, marked).
  std::function<bool()> should_stop;
};

struct RunResult {
  bool completed = false;
  std::string message;  ///< why it stopped early
  long rows = 0;
};

/// Runs the scene. Throws std::runtime_error if the output folder cannot be written, and
/// std::invalid_argument if the scene cannot be built.
RunResult RunScene(const SceneDef& scene, const RunOptions& options);

}  // namespace towsim::study
