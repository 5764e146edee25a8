// Runs a scene to completion and writes its results: timeseries.csv (one row per output
// interval, written as it goes), summary.json (per-stage statistics) and scene.yaml (the scene
// as run); with the lumped cable also cable_nodes.csv (its nodes at the same times). An
// interrupted or failed run leaves whole rows and a summary marked incomplete.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "towsim/scene/scene.h"
#include "towsim/sim/model.h"
#include "towsim/sim/sample.h"
#include "towsim/sim/simulation.h"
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

/// cable_nodes.csv's header for a cable of `nodes` nodes: t_s, then x0_m, z0_m, x1_m, z1_m, …
/// up to x{nodes-1}_m, z{nodes-1}_m; with `with_y` (the file of a 6-DOF run) x0_m, y0_m, z0_m,
/// x1_m, y1_m, z1_m, … instead.
std::vector<std::string> CableNodeColumnNames(int nodes, bool with_y = false);

/// The lumped cable's nodes now, as cable_nodes.csv holds them: node 0 at the vehicle's
/// attachment P_t to node N = cable.segments at the towing point P_s; x relative to the towing
/// point (as Sample::vehicle_x_m; node N's is 0), z absolute (world, up, 0 at the calm surface).
/// Empties `out` with the catenary (cable.model: catenary has no nodes). Allocates only when
/// `out` has to grow.
void CableNodesRelativeToTowpoint(const Simulation& sim, std::vector<Eigen::Vector2d>* out);

/// The same nodes in 3-D (Simulation::LumpedCableNodes3_W), as a 6-DOF run's cable_nodes.csv
/// holds them: x and y relative to the towing point (as Sample::vehicle_x_m and vehicle_y_m;
/// node N's are 0), z absolute. In the planar model y is 0 and x and z are the planar
/// overload's, bit for bit.
void CableNodesRelativeToTowpoint(const Simulation& sim, std::vector<Eigen::Vector3d>* out);

/// Runs the scene: timeseries.csv, summary.json, scene.yaml and, with cable.model: lumped,
/// cable_nodes.csv (one row per timeseries.csv row, same times; x and z of each node, and in
/// 6-DOF its y as well, CableNodeColumnNames; a stale one in the folder is removed when the
/// catenary runs). Throws std::runtime_error if the output folder cannot be
/// written, and std::invalid_argument if the scene cannot be built.
RunResult RunScene(const SceneDef& scene, const RunOptions& options);

}  // namespace towsim::study
