// Runs a scene to completion and writes its results: timeseries.csv (one row per output
// interval, written as it goes), summary.json (per-stage statistics) and scene.yaml (the scene
// as run). An interrupted or failed run leaves whole rows and a summary marked incomplete.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/scene.h"
#include "engine/simulation.h"

namespace towsim {

/// The CSV header, in column order (names are part of the interface).
const std::vector<std::string>& TimeseriesColumns();

/// The Sample member behind each column of TimeseriesColumns(), in the same order.
const std::vector<double Sample::*>& TimeseriesFields();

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

/// summary.json for the samples so far. `complete` false marks a run that stopped early.
std::string SummaryJson(const SceneDef& scene, const Simulation& sim,
                        const std::vector<Sample>& samples, bool complete,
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

}  // namespace towsim
