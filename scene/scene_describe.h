// The one list of scene keys. Each Describe() names every field of a settings struct with its
// key, unit and meaning; the reader, the writer and the key reference all walk these lists, so
// a key is declared exactly once. Internal to scene/ (included by scene_io.cc only).
#pragma once

#include <utility>

#include "towsim/scene/scene.h"

namespace towsim::scene_keys {

/// Range checks a numeric key can ask for. All numbers must be finite unless kPositiveOrInf;
/// kNonNegativeOrAuto also takes the word auto, held as kAuto (NaN) until the model resolves it.
enum class Check { kAny, kPositive, kNonNegative, kPositiveOrInf, kNonNegativeOrAuto };

template <class V>
void Describe(V& v, hydro::LiftingSurfaceDef& d) {
  v.Number("area", d.area_m2, "m^2", "planform area S", Check::kPositive);
  v.Number("span", d.span_m, "m", "span b (aspect ratio b^2/S)", Check::kPositive);
  v.Point("position", d.center_B, &d.center_y_B_m, "m",
          "aerodynamic centre [x, z] or [x, y, z] in the body frame (y != 0: 6dof)");
  v.Number("incidence_deg", d.incidence_rad, "deg", "incidence to the body axis, leading edge up",
           Check::kAny);
  v.Number("section_lift_slope", d.section_lift_slope_per_rad, "1/rad",
           "2-D lift slope a0 used in Helmbold's formula", Check::kPositive);
  v.Number("zero_lift_drag", d.zero_lift_drag, "-", "profile drag coefficient C_D0 on S",
           Check::kNonNegative);
  v.Number("oswald_efficiency", d.oswald_efficiency, "-", "span efficiency e of induced drag",
           Check::kPositive);
  v.Number("stall_deg", d.stall_angle_rad, "deg", "|alpha| beyond which C_L stops growing",
           Check::kPositive);
  v.Choice("orientation", d.orientation,
           "horizontal (a wing or tail: lift from the angle of attack) or vertical (a fin: side "
           "force from the sideslip; 6dof only)",
           {std::pair{"horizontal", hydro::SurfaceOrientation::kHorizontal},
            std::pair{"vertical", hydro::SurfaceOrientation::kVertical}});
}

template <class V>
void Describe(V& v, hydro::StripBodyDef& d) {
  v.Choice("shape", d.shape, "hull form of the strips: box, ellipsoid, or mesh (from `mesh`)",
           {std::pair{"box", hydro::HullShape::kBox},
            std::pair{"ellipsoid", hydro::HullShape::kEllipsoid},
            std::pair{"mesh", hydro::HullShape::kMesh}});
  v.Text("mesh", d.mesh_path,
         "shape mesh: closed triangle mesh of the hull in the body frame, metres (OBJ, STL, PLY, "
         "... via assimp); relative to the scene file; length, beam, height, center unused");
  v.Number("length", d.length_m, "m", "hull length along the body x axis", Check::kPositive);
  v.Number("beam", d.beam_m, "m", "largest beam", Check::kPositive);
  v.Number("height", d.height_m, "m", "largest section height", Check::kPositive);
  v.Point("center", d.hull_center_B, nullptr, "m",
          "hull's geometric centre [x, z] in the body frame (on the centre plane: y = 0)");
  v.Integer("strips", d.strips, "number of strips along the hull", 2, 100000);
  v.Number("crossflow_drag_coefficient", d.crossflow_drag_coefficient, "-",
           "C_D of normal (cross) flow on the wetted breadth", Check::kNonNegative);
  v.Number("axial_drag_coefficient", d.axial_drag_coefficient, "-",
           "C_D of axial resistance on axial_reference_area", Check::kNonNegative);
  v.Number("axial_reference_area", d.axial_reference_area_m2, "m^2",
           "reference area of axial drag (0: the largest section)", Check::kNonNegative);
  v.Number("surge_added_mass_coefficient", d.surge_added_mass_coefficient, "-",
           "k1 in A11 = k1 rho V", Check::kNonNegative);
  v.Boolean("radiation_damping", d.radiation_damping,
            "heave radiation damping on surface-piercing strips");
  v.Boolean("diffraction_inertia", d.diffraction_inertia,
            "added mass times the water's acceleration (submerged strips, and piercing ones "
            "with the 2-D sections)");
  v.Boolean("forward_speed_terms", d.forward_speed_terms,
            "Salvesen-Tuck-Faltinsen's forward-speed terms on surface-piercing strips (no "
            "transom terms; not verified at speed)");
  v.Number("surface_added_mass_factor", d.surface_added_mass_factor, "-",
           "scales the lifting surfaces' plate added mass", Check::kNonNegative);
  v.Number("roll_damping_linear", d.roll_damping_linear_Nms, "N m s",
           "6dof: viscous roll damping B1 in -(B1 p + B2 |p| p)", Check::kNonNegative);
  v.Number("roll_damping_quadratic", d.roll_damping_quadratic_Nms2, "N m s^2",
           "6dof: viscous roll damping B2 in -(B1 p + B2 |p| p)", Check::kNonNegative);
  v.List("surfaces", d.surfaces, "lifting surfaces (wings, fins)");
}

template <class V>
void Describe(V& v, SimulationDef& d) {
  v.Choice("motion", d.motion,
           "planar (surge, heave, pitch in the x-z plane; the ship's speed imposed) or 6dof "
           "(free rigid bodies; the ship's mean track held by a weak autopilot)",
           {std::pair{"planar", Motion::kPlanar}, std::pair{"6dof", Motion::kSixDof}});
  v.Number("duration", d.duration_s, "s", "simulated time", Check::kPositive);
  v.Number("dt", d.dt_s, "s", "fixed physics time step", Check::kPositive);
  v.Number("output_interval", d.output_interval_s, "s", "time between CSV rows", Check::kPositive);
  v.Integer("solver_iterations", d.solver_iterations, "Bullet constraint solver iterations", 1,
            10000);
  v.Number("gravity", d.gravity_mps2, "m/s^2", "gravitational acceleration", Check::kPositive);
  v.Number("summary_window", d.summary_window_s, "s",
           "stage statistics use the last this-many seconds of each stage", Check::kPositive);
}

template <class V>
void Describe(V& v, WaterDef& d) {
  v.Number("density", d.density_kgpm3, "kg/m^3", "sea water density", Check::kPositive);
  v.Number("depth", d.depth_m, "m", "water depth (.inf: deep water)", Check::kPositiveOrInf);
}

template <class V>
void Describe(V& v, WaveComponentDef& d) {
  v.Number("height", d.height_m, "m", "crest to trough", Check::kPositive);
  v.Number("period", d.period_s, "s", "wave period", Check::kPositive);
  v.Number("phase_deg", d.phase_rad, "deg", "phase of the crest at x = 0, t = 0", Check::kAny);
  v.Number("heading_deg", d.heading_rad, "deg",
           "direction of travel from the ship's course: 180 head, 0 following, 90 beam",
           Check::kAny);
}

template <class V>
void Describe(V& v, WavesDef& d) {
  v.Boolean("enabled", d.enabled, "false: calm water");
  v.Choice("type", d.type,
           "regular (height, length or period), jonswap or pm (hs, tp, gamma, seed), or none",
           {std::pair{"regular", WaveType::kRegular}, std::pair{"jonswap", WaveType::kJonswap},
            std::pair{"pm", WaveType::kPiersonMoskowitz}, std::pair{"none", WaveType::kNone}});
  v.Number("height", d.height_m, "m", "regular: wave height, crest to trough", Check::kNonNegative);
  v.Number("length", d.length_m, "m", "regular: wavelength (0: derive from period)",
           Check::kNonNegative);
  v.Number("period", d.period_s, "s", "regular: wave period, used when length is 0",
           Check::kNonNegative);
  v.Number("phase_deg", d.phase_rad, "deg", "regular: phase of the crest at x = 0, t = 0",
           Check::kAny);
  v.Number("heading_deg", d.heading_rad, "deg",
           "direction of travel from the ship's course: 180 head, 0 following, 90 beam",
           Check::kAny);
  v.Number("hs", d.hs_m, "m", "jonswap/pm: significant wave height 4 sqrt(m0)", Check::kPositive);
  v.Number("tp", d.tp_s, "s", "jonswap/pm: peak period", Check::kPositive);
  v.Number("gamma", d.gamma, "-", "jonswap: peak enhancement factor, in [1, 20]", Check::kPositive);
  v.Integer("seed", d.seed, "jonswap/pm: seed of the random frequencies and phases", 0, 2147483647);
  v.Integer("spectrum_components", d.spectrum_components,
            "jonswap/pm: number of components (equal-energy bins)", 1, 512);
  v.List("components", d.components,
         "extra regular components [{height, period, phase_deg, heading_deg}] added to the sea");
  v.Integer("directions", d.directions,
            "jonswap/pm: directions per frequency bin (1: long-crested; > 1: short-crested, 6dof "
            "only; at most 512 components in all)",
            1, 512);
  v.Number("ramp_time", d.ramp_time_s, "s",
           "6dof: the waves ramp in over this long from t = 0 (a body started at rest then takes "
           "no drift from the start); 0: none; auto: 6 periods of the (peak) wave in 6dof "
           "seas, except long-crested head or following seas with ship.surge: imposed (0 there, "
           "as in the planar model)",
           Check::kNonNegativeOrAuto);
  v.Number("spreading", d.spreading, "-",
           "jonswap/pm: s of the spreading D(theta) ~ cos^(2s)(theta - heading), |theta - "
           "heading| <= 90 deg",
           Check::kNonNegative);
}

template <class V>
void Describe(V& v, CurrentDef& d) {
  v.Vector("velocity", d.velocity_mps, "m/s",
           "uniform current [x, y, z] in world axes (6dof only; seen by drag, not by pressure)");
}

template <class V>
void Describe(V& v, ShipDef& d) {
  v.Number("mass", d.mass_kg, "kg", "displacement", Check::kPositive);
  v.Number("speed", d.speed_mps, "m/s", "constant forward speed (toward +x)", Check::kNonNegative);
  v.Number("pitch_gyradius", d.pitch_gyradius_m, "m", "pitch radius of gyration about the CG",
           Check::kPositive);
  v.Number("roll_gyradius", d.roll_gyradius_m, "m", "6dof: roll radius of gyration about the CG",
           Check::kPositive);
  v.Number("yaw_gyradius", d.yaw_gyradius_m, "m", "6dof: yaw radius of gyration about the CG",
           Check::kPositive);
  v.Number("autopilot_time_constant", d.autopilot_time_constant_s, "s",
           "6dof: time constant of the autopilot holding the mean track in surge, sway and yaw "
           "(>= 60)",
           Check::kPositive);
  v.Number("heading_time_constant", d.heading_time_constant_s, "s",
           "6dof: time constant of the autopilot's heading loop, which acts on the heading "
           "through a wave filter of 6/tau rad/s (>= 5)",
           Check::kPositive);
  v.Choice(
      "surge", d.surge,
      "6dof: autopilot (surge free, the mean speed held by the autopilot) or imposed (x "
      "moves at the speed exactly, as in the planar model)",
      {std::pair{"autopilot", SurgeModel::kAutopilot}, std::pair{"imposed", SurgeModel::kImposed}});
  v.Number("initial_heave", d.initial_heave_m, "m",
           "z of the CG at t = 0 above its calm-water equilibrium (the ship starts at rest)",
           Check::kAny);
  v.Number("initial_roll_deg", d.initial_roll_rad, "deg",
           "6dof: roll at t = 0, starboard side down", Check::kAny);
  v.Number("initial_pitch_deg", d.initial_pitch_rad, "deg", "pitch at t = 0, nose up", Check::kAny);
  v.Section("hull", d.hull, "strip model of the hull; body origin at the CG");
  v.Choice("radiation_frequency", d.radiation_frequency,
           "radiation damping of the hull: encounter (b33 at the regular wave's encounter "
           "frequency; in irregular seas, which have no one frequency, memory), fixed, or memory "
           "(Cummins convolution of b33(omega); in 6dof also of b22, b24 and b44 in sway and "
           "roll)",
           {std::pair{"encounter", RadiationFrequency::kEncounter},
            std::pair{"fixed", RadiationFrequency::kFixed},
            std::pair{"memory", RadiationFrequency::kMemory}});
  v.Number("radiation_frequency_fixed", d.radiation_frequency_radps, "rad/s",
           "radiation frequency when radiation_frequency is fixed", Check::kNonNegative);
  v.Point("towpoint", d.towpoint_B, &d.towpoint_y_B_m, "m",
          "towing point P_s [x, z] or [x, y, z] in the ship's body frame (y != 0: 6dof)");
}

template <class V>
void Describe(V& v, WeightDef& d) {
  v.Number("mass", d.mass_kg, "kg", "shifting weight mass", Check::kPositive);
  v.Number("z", d.z_B_m, "m", "height of the weight's track in the vehicle frame", Check::kAny);
  v.Number("travel_limit", d.travel_limit_m, "m", "hard stops at +/- this position",
           Check::kPositive);
  v.Number("max_force", d.max_force_N, "N", "drive force limit", Check::kPositive);
  v.Number("max_speed", d.max_speed_mps, "m/s", "drive speed limit", Check::kPositive);
  v.Number("max_acceleration", d.max_acceleration_mps2, "m/s^2",
           "the servo's speed changes by at most this; inf: at once (the paper)",
           Check::kPositiveOrInf);
  v.Number("dead_band", d.dead_band_mps, "m/s",
           "commands smaller than this in magnitude leave the weight still", Check::kNonNegative);
  v.Number("delay", d.delay_s, "s",
           "a command reaches the servo this late (a multiple of simulation.dt)",
           Check::kNonNegative);
}

template <class V>
void Describe(V& v, VehicleDef& d) {
  v.Number("mass_in_air", d.mass_in_air_kg, "kg", "total mass including the shifting weight",
           Check::kPositive);
  v.Number("mass_in_water", d.mass_in_water_kg, "kg", "mass in air minus displaced water",
           Check::kAny);
  v.Boolean("match_displacement", d.match_displacement,
            "scale hull beam and height so that rho V = mass_in_air - mass_in_water");
  v.Number("pitch_gyradius", d.pitch_gyradius_m, "m",
           "pitch radius of gyration of the body without the weight", Check::kPositive);
  v.Number("roll_gyradius", d.roll_gyradius_m, "m",
           "6dof: roll radius of gyration of the body without the weight", Check::kPositive);
  v.Number("yaw_gyradius", d.yaw_gyradius_m, "m",
           "6dof: yaw radius of gyration of the body without the weight", Check::kPositive);
  v.Section("hull", d.hull, "strip model; body origin O_2 = CG without the weight");
  v.Point("attach", d.attach_B, &d.attach_y_B_m, "m",
          "cable attachment P_t [x, z] or [x, y, z] in the vehicle frame (y != 0: 6dof)");
  v.Section("weight", d.weight, "internal shifting weight");
  v.Number("initial_depth", d.initial_depth_m, "m", "z of O_2 at t = 0", Check::kAny);
  v.Number("initial_pitch_deg", d.initial_pitch_rad, "deg", "pitch at t = 0", Check::kAny);
  v.Number("initial_chord_ratio", d.initial_chord_ratio, "-",
           "initial |P_s - P_t| as a fraction of the cable length", Check::kPositive);
}

template <class V>
void Describe(V& v, CableDef& d) {
  v.Number("length", d.length_m, "m", "unstretched length L_r", Check::kPositive);
  v.Number("mass_per_length", d.mass_per_length_kgpm, "kg/m", "m0", Check::kNonNegative);
  v.Number("diameter", d.diameter_m, "m", "outer diameter", Check::kNonNegative);
  v.Number("added_mass_coefficient", d.added_mass_coefficient, "-",
           "normal added-mass coefficient C_a (Table 1); lumped model only", Check::kNonNegative);
  v.Number("stiffness", d.stiffness_Npm, "N/m", "k; the axial stiffness is EA = k L_r",
           Check::kPositive);
  v.Choice("weight", d.weight, "weight per length: dry (m0 g, the paper) or submerged",
           {std::pair{"dry", CableWeight::kDry}, std::pair{"submerged", CableWeight::kSubmerged}});
  v.Choice(
      "model", d.model,
      "catenary (quasi-static, no drag: the paper) or lumped (dynamic lumped-mass, with drag "
      "and added mass)",
      {std::pair{"catenary", CableModel::kCatenary}, std::pair{"lumped", CableModel::kLumped}});
  v.Integer("segments", d.segments, "lumped: number of segments", 1, 1000);
  v.Number("normal_drag_coefficient", d.normal_drag_coefficient, "-",
           "lumped: Morison C_D of the flow normal to the cable, on the diameter",
           Check::kNonNegative);
  v.Number("tangential_drag_coefficient", d.tangential_drag_coefficient, "-",
           "lumped: C_D of the flow along the cable, on the perimeter pi d", Check::kNonNegative);
  v.Number("internal_damping", d.internal_damping_Ns, "N s",
           "lumped: Kelvin-Voigt axial damping C (axial force EA e + C de/dt)",
           Check::kNonNegative);
}

template <class V>
void Describe(V& v, ScheduleEntry& d) {
  v.Number("t", d.t_s, "s", "time from which this target holds", Check::kNonNegative);
  v.Number("z", d.z_m, "m", "target z of the vehicle (negative below the surface)", Check::kAny);
}

template <class V>
void Describe(V& v, DepthSensorDef& d) {
  v.Number("noise_std", d.noise_std_m, "m", "standard deviation of the white noise per reading",
           Check::kNonNegative);
  v.Number("bias", d.bias_m, "m", "constant offset of the reading (+: reads shallower)",
           Check::kAny);
  v.Number("resolution", d.resolution_m, "m", "readings rounded to multiples of this; 0: exact",
           Check::kNonNegative);
  v.Number("sample_period", d.sample_period_s, "s",
           "a new reading every this long, held between (a multiple of simulation.dt); 0: every "
           "step",
           Check::kNonNegative);
  v.Number("lag", d.lag_s, "s", "time constant of the first-order lag; 0: none",
           Check::kNonNegative);
  v.Integer("seed", d.seed, "seed of the noise", 0, 2147483647);
}

template <class V>
void Describe(V& v, SensorDef& d) {
  v.Section("depth", d.depth, "depth sensor the controller reads (defaults: ideal)");
}

template <class V>
void Describe(V& v, ControllerDef& d) {
  v.Boolean("enabled", d.enabled, "false: the weight stays at L = 0");
  v.Choice(
      "mode", d.mode,
      "pid (eq. (10)) or external (a caller commands the weight speed, e.g. from Python)",
      {std::pair{"pid", ControllerMode::kPid}, std::pair{"external", ControllerMode::kExternal}});
  v.Choice("anti_windup", d.anti_windup,
           "none (eq. (10)), clamp (no integration while limited) or back_calculation",
           {std::pair{"none", AntiWindup::kNone}, std::pair{"clamp", AntiWindup::kClamp},
            std::pair{"back_calculation", AntiWindup::kBackCalculation}});
  v.Number("anti_windup_gain", d.anti_windup_gain_ps, "1/s",
           "back_calculation: rate 1/T_t at which the integral follows the limited command",
           Check::kNonNegative);
  v.Number("derivative_filter", d.derivative_filter_s, "s",
           "0: eq. (10)'s derivative on the error; > 0: on the measurement, first-order filtered "
           "with this time constant",
           Check::kNonNegative);
  v.Number("setpoint_rate", d.setpoint_rate_mps, "m/s",
           "the setpoint ramps to each target at this rate; inf: it steps (eq. (10))",
           Check::kPositiveOrInf);
  v.Number("kp", d.kp, "m/s/m", "proportional gain of eq. (10)", Check::kAny);
  v.Number("ki", d.ki, "m/s/m", "gain on the running sum of errors", Check::kAny);
  v.Number("kd", d.kd, "m/s/m", "gain on the change of error per control period", Check::kAny);
  v.Number("period", d.period_s, "s", "control period", Check::kPositive);
  v.Number("soft_limit", d.soft_limit_m, "m", "|L| beyond which commands outward are zeroed",
           Check::kPositive);
  v.List("schedule", d.schedule, "depth targets [{t: s, z: m}], in increasing t");
}

template <class V>
void Describe(V& v, SceneDef& d) {
  v.Text("name", d.name, "scene name, used in outputs");
  v.Section("simulation", d.simulation, "time stepping");
  v.Section("water", d.water, "water properties");
  v.Section("waves", d.waves, "regular or irregular waves");
  v.Section("current", d.current, "uniform current");
  v.Section("ship", d.ship, "towing ship");
  v.Section("cable", d.cable, "towing cable");
  v.Section("vehicle", d.vehicle, "towed vehicle");
  v.Section("sensor", d.sensor, "sensors the controller reads");
  v.Section("controller", d.controller, "PID depth controller");
}

}  // namespace towsim::scene_keys
