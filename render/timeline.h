// The states a render shows and when: samples (and the lumped cable's nodes) read back from a
// run's timeseries.csv (and cable_nodes.csv) or made by running the scene, the frame times of an
// image sequence, and the four instants of the paper's Figure 13. No GL.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "towsim/render/scene_builder.h"
#include "towsim/scene/scene.h"
#include "towsim/sim/simulation.h"
#include "towsim/study/runner.h"

namespace towsim::render {

/// Reads a timeseries.csv written by `towsim run` (columns by name, sim/sample.h). Throws
/// std::runtime_error "PATH:LINE: ..." if the file cannot be read, a column is missing or a
/// value is not a number, or there are no rows.
std::vector<Sample> ReadRunSamples(const std::string& path);

/// The sample at time t, linear between the two rows around it (rows ascending in t; t clamped
/// to their range). The target is taken from the earlier row (it changes in steps).
Sample InterpolateSample(const std::vector<Sample>& rows, double t_s);

/// One row of cable_nodes.csv: the lumped cable's nodes at t_s, node 0 at the vehicle's
/// attachment to node N at the towing point, x and y relative to the towing point and z absolute
/// (study::CableNodesRelativeToTowpoint). y is 0 where the file has no y columns.
struct CableNodesRow {
  double t_s = 0.0;
  std::vector<Eigen::Vector3d> nodes;
};

/// Reads a cable_nodes.csv written by `towsim run` (study/runner.h) in either layout: the
/// planar t_s,x0_m,z0_m,…,xN_m,zN_m or the 6-DOF t_s,x0_m,y0_m,z0_m,…,xN_m,yN_m,zN_m (N >= 1).
/// `with_y`, if given, tells which (true: the file has y). Throws std::runtime_error
/// "PATH:LINE: ..." if the file cannot be read, the header is neither, a row has another
/// number of fields or a value that is not a finite number, the times do not increase, or there
/// are no rows.
std::vector<CableNodesRow> ReadCableNodes(const std::string& path, bool* with_y = nullptr);

/// The nodes at time t, linear between the two rows around it (rows ascending in t; t clamped
/// to their range), as InterpolateSample does for the samples.
std::vector<Eigen::Vector3d> InterpolateCableNodes(const std::vector<CableNodesRow>& rows,
                                                   double t_s);

/// What one picture shows: the sample and, with the lumped cable, its nodes (as in
/// CableNodesRow; empty with the catenary).
struct FrameState {
  Sample sample;
  std::vector<Eigen::Vector3d> cable_nodes;
  /// Whether the nodes have their own y (false: a 6-DOF run's cable_nodes.csv without y
  /// columns, written by an older towsim; SystemView::PoseOf then puts them on the vertical
  /// plane through the cable's ends).
  bool cable_nodes_have_y = true;
};

/// Runs the scene and returns its state at each time (ascending, within the duration), taken at
/// the step nearest to it. Throws std::runtime_error with the simulation's message if the run
/// stops on numerical trouble before the last time, or "... interrupted at t = ..." if
/// `should_stop` (polled after every step; may be empty) returns true.
std::vector<FrameState> SimulateStatesAt(const SceneDef& scene, const std::vector<double>& times_s,
                                         const std::function<bool()>& should_stop = {});

/// SimulateStatesAt's samples alone.
std::vector<Sample> SimulateAt(const SceneDef& scene, const std::vector<double>& times_s);

/// t0, t0 + 1/fps, … up to t1 (inclusive within 1e-9 s).
std::vector<double> FrameTimes(double t0_s, double t1_s, double fps);

/// The paper's Figure-13 instants in the last whole encounter cycle of `stage`: the ship's CG
/// at the wave trough, a quarter cycle later between trough and crest (surface rising), on the
/// crest, and between crest and trough. With x_ship = U t the wave phase at the ship is
/// ω_e t + φ (ω_e = ω + kU), the trough at phase π. Throws std::invalid_argument if the scene
/// has no waves or the stage is shorter than one encounter period.
std::array<double, 4> Figure13Times(const SystemView& view, const Stage& stage);

/// The stage `towsim render --at` names: "free", "I", "II", "III" (or "1", "2", "3"). Throws
/// std::invalid_argument listing the scene's stages if there is no such stage.
Stage FindStage(const SceneDef& scene, const std::string& name);

}  // namespace towsim::render
