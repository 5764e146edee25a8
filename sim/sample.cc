#include "towsim/sim/sample.h"

namespace towsim {

const std::vector<SampleColumn>& SampleColumns() {
  static const std::vector<SampleColumn> columns = {
      {"t_s", &Sample::t_s},
      {"ship_heave_m", &Sample::ship_heave_m},
      {"ship_pitch_deg", &Sample::ship_pitch_deg},
      {"wave_at_ship_m", &Sample::wave_at_ship_m},
      {"towpoint_z_m", &Sample::towpoint_z_m},
      {"vehicle_x_m", &Sample::vehicle_x_m},
      {"vehicle_z_m", &Sample::vehicle_z_m},
      {"vehicle_pitch_deg", &Sample::vehicle_pitch_deg},
      {"weight_pos_m", &Sample::weight_pos_m},
      {"weight_moment_Nm", &Sample::weight_moment_Nm},
      {"vehicle_lift_N", &Sample::vehicle_lift_N},
      {"vehicle_drag_N", &Sample::vehicle_drag_N},
      {"tension_towpoint_N", &Sample::tension_towpoint_N},
      {"tension_vehicle_N", &Sample::tension_vehicle_N},
      {"target_z_m", &Sample::target_z_m},
      {"weight_command_mps", &Sample::weight_command_mps},
      {"measured_z_m", &Sample::measured_z_m},
      {"ship_x_m", &Sample::ship_x_m},
      {"ship_y_m", &Sample::ship_y_m},
      {"ship_roll_deg", &Sample::ship_roll_deg},
      {"ship_yaw_deg", &Sample::ship_yaw_deg},
      {"vehicle_y_m", &Sample::vehicle_y_m},
      {"vehicle_roll_deg", &Sample::vehicle_roll_deg},
      {"vehicle_yaw_deg", &Sample::vehicle_yaw_deg},
  };
  static_assert(sizeof(Sample) == 24 * sizeof(double), "a Sample member without a column");
  return columns;
}

const std::vector<std::string>& SampleColumnNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const SampleColumn& c : SampleColumns()) n.emplace_back(c.name);
    return n;
  }();
  return names;
}

}  // namespace towsim
