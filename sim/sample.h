// One row of a run's outputs, and its columns declared once: timeseries.csv, the in-memory time
// histories (sim/timeseries.h) and the render timeline all walk SampleColumns().
#pragma once

#include <string>
#include <vector>

namespace towsim {

/// One row of outputs (SI; angles in degrees, pitch nose up; z up; L positive aft).
struct Sample {
  double t_s = 0.0;
  double ship_heave_m = 0.0;  ///< ship CG z minus its calm-water equilibrium
  double ship_pitch_deg = 0.0;
  double wave_at_ship_m = 0.0;  ///< incident elevation at the ship's CG x
  double towpoint_z_m = 0.0;    ///< P_s
  double vehicle_x_m = 0.0;     ///< vehicle O_2 x relative to the towing point
  double vehicle_z_m = 0.0;     ///< vehicle O_2 z
  double vehicle_pitch_deg = 0.0;
  double weight_pos_m = 0.0;      ///< L, positive aft
  double weight_moment_Nm = 0.0;  ///< moment of the weight's gravity about O_2, nose up
  double vehicle_lift_N = 0.0;    ///< hydrodynamic (non-pressure) force, world z
  double vehicle_drag_N = 0.0;    ///< hydrodynamic (non-pressure) force, −world x
  double tension_towpoint_N = 0.0;
  double tension_vehicle_N = 0.0;
  double target_z_m = 0.0;          ///< NaN while no target is set
  double weight_command_mps = 0.0;  ///< controller output after the drive's speed limit
  double measured_z_m = 0.0;        ///< the depth the controller reads (sensor.depth)
  // Three dimensions (0 in the planar model, but ship_x_m).
  double ship_x_m = 0.0;          ///< ship CG x, earth-fixed
  double ship_y_m = 0.0;          ///< ship CG y, earth-fixed
  double ship_roll_deg = 0.0;     ///< positive starboard side down
  double ship_yaw_deg = 0.0;      ///< positive to port
  double vehicle_y_m = 0.0;       ///< vehicle O_2 y relative to the towing point
  double vehicle_roll_deg = 0.0;  ///< positive starboard side down
  double vehicle_yaw_deg = 0.0;   ///< positive to port
};

/// A column of timeseries.csv: its name (part of the interface) and the Sample member it holds.
struct SampleColumn {
  const char* name;
  double Sample::*field;
};

/// Every column, in CSV order: one entry per Sample member.
const std::vector<SampleColumn>& SampleColumns();
/// The columns' names, in CSV order.
const std::vector<std::string>& SampleColumnNames();

}  // namespace towsim
