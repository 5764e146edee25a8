// The scene: everything a towsim run is made of, as plain settings structs with SI defaults.
// Loaded from YAML (scene/scene_io.h); immutable while a simulation runs.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "towsim/engine/pid.h"  // ScheduleEntry
#include "towsim/hydro/strip_body.h"

namespace towsim {

/// Which motions the bodies have: planar (surge, heave and pitch in the x–z plane, the ship's
/// surge imposed) or six degrees of freedom (free rigid bodies, the ship's mean track held by a
/// weak autopilot).
enum class Motion { kPlanar, kSixDof };

/// Time stepping and output.
struct SimulationDef {
  Motion motion = Motion::kPlanar;
  double duration_s = 400.0;       ///< simulated time
  double dt_s = 0.01;              ///< fixed internal step of the physics world
  double output_interval_s = 0.1;  ///< one CSV row per interval (a multiple of dt)
  int solver_iterations = 50;      ///< Bullet sequential-impulse iterations per step
  double gravity_mps2 = 9.80665;   ///< magnitude of g (acts along −z)
  double summary_window_s = 50.0;  ///< stage statistics use the last this-many seconds
};

/// Water and the regular head wave (hydro/waves.h).
struct WaterDef {
  double density_kgpm3 = 1025.0;
  double depth_m = std::numeric_limits<double>::infinity();  ///< inf: deep water
};

/// Sea-state model: one regular wave, a JONSWAP or Pierson–Moskowitz spectrum, or calm water.
enum class WaveType { kRegular, kJonswap, kPiersonMoskowitz, kNone };

/// One extra regular component, superposed on the sea of `waves.type`.
/// A number key's "auto" (waves.ramp_time): resolved by the model from the rest of the scene.
inline constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();

struct WaveComponentDef {
  double height_m = 0.0;            ///< crest to trough
  double period_s = 0.0;            ///< wave period (> 0)
  double phase_rad = 0.0;           ///< phase at x = 0, t = 0
  double heading_rad = hydro::kPi;  ///< direction of travel from +x (π: head seas)
};

/// The waves (hydro/waves.h, hydro/irregular_waves.h). Headings are measured from the ship's
/// course +x to the direction the waves travel: 180° head seas, 0° following, 90° beam.
struct WavesDef {
  bool enabled = true;  ///< false: calm water, whatever the type
  WaveType type = WaveType::kRegular;
  double height_m = 0.5;                     ///< regular: crest to trough
  double length_m = 36.0;                    ///< regular: wavelength, or 0 to use the period
  double period_s = 0.0;                     ///< regular: used when length is 0
  double phase_rad = 0.0;                    ///< regular: phase at x = 0, t = 0
  double heading_rad = hydro::kPi;           ///< regular and spectra: direction of travel
  double hs_m = 0.5;                         ///< spectra: significant wave height 4 √m0
  double tp_s = 4.8;                         ///< spectra: peak period
  double gamma = 3.3;                        ///< JONSWAP peak enhancement factor
  int seed = 1;                              ///< spectra: seed of the random frequencies and phases
  int spectrum_components = 64;              ///< spectra: number of components
  std::vector<WaveComponentDef> components;  ///< extra regular components (any type)
  int directions = 1;  ///< spectra: directions per frequency bin (1: long-crested)
  /// 6-DOF: the waves ramp in over this long (0: none); kAuto: WaveRampTimeOf decides.
  double ramp_time_s = kAuto;
  double spreading = 1.0;  ///< spectra: s of the spreading D(θ) ∝ cos^(2s)(θ − θ_mean)
};

/// A uniform, steady current (hydro/directional_sea.h): seen by drag on the hulls, surfaces and
/// cable, not by the pressures.
struct CurrentDef {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< world x, y, z
};

/// Radiation frequency choice for surface-piercing strips.
enum class RadiationFrequency { kEncounter, kFixed, kMemory };

/// How the ship's surge moves in six degrees of freedom: free, its mean speed held by the
/// autopilot (engine/track_autopilot_action.h), or imposed at the speed, as in the planar model.
enum class SurgeModel { kAutopilot, kImposed };

/// The towing ship: free in heave and pitch, moving at a constant speed toward +x.
struct ShipDef {
  double mass_kg = 3867.97;        ///< displacement
  double speed_mps = 2.572;        ///< constant forward speed
  double pitch_gyradius_m = 2.25;  ///< radius of gyration about y through the CG
  double roll_gyradius_m = 0.7;    ///< about x through the CG (6-DOF; 0.35 of the beam)
  double yaw_gyradius_m = 2.25;    ///< about z through the CG (6-DOF)
  /// 6-DOF: time constant of the autopilot that holds the mean track (surge, sway, yaw).
  double autopilot_time_constant_s = 60.0;
  /// 6-DOF: time constant of the autopilot's heading loop, on the wave-filtered heading.
  double heading_time_constant_s = 6.0;
  SurgeModel surge = SurgeModel::kAutopilot;  ///< 6-DOF: free surge or the speed imposed
  hydro::StripBodyDef hull;                   ///< body frame origin = CG
  RadiationFrequency radiation_frequency = RadiationFrequency::kEncounter;
  double radiation_frequency_radps = 0.0;                ///< used when radiation_frequency is fixed
  Eigen::Vector2d towpoint_B = Eigen::Vector2d::Zero();  ///< P_s in the ship's body frame (x, z)
  double towpoint_y_B_m = 0.0;  ///< P_s's y_B (6-DOF; 0: on the centre plane)
  /// The ship's pose at t = 0, from rest: its CG's z above the calm-water equilibrium, its roll
  /// (6-DOF only) and pitch. All 0: floating at rest, upright.
  double initial_heave_m = 0.0;
  double initial_roll_rad = 0.0;
  double initial_pitch_rad = 0.0;
};

/// The internal shifting weight, on a slider along the vehicle's x axis (L positive aft).
struct WeightDef {
  double mass_kg = 15.0;
  double z_B_m = 0.0;           ///< height of its track in the vehicle frame
  double travel_limit_m = 0.4;  ///< hard stops at ±limit
  double max_force_N = 500.0;   ///< drive force limit of the slider motor
  double max_speed_mps = 0.2;   ///< drive speed limit (commands are clipped to it)
  /// The servo's speed changes by at most this; infinite: at once (the paper's servo).
  double max_acceleration_mps2 = std::numeric_limits<double>::infinity();
  double dead_band_mps = 0.0;  ///< commands smaller than this in magnitude leave the weight still
  double delay_s = 0.0;        ///< a command reaches the servo this late (a multiple of dt)
};

/// The towed vehicle: free in surge, heave, pitch. Its body excludes the shifting weight;
/// its frame's origin O_2 is the CG of the vehicle without the weight.
struct VehicleDef {
  double mass_in_air_kg = 194.211;  ///< including the shifting weight
  double mass_in_water_kg = 7.16;   ///< in-air mass minus the displaced water's mass
  bool match_displacement = true;   ///< scale hull beam and height so ρV = in-air − in-water
  double pitch_gyradius_m = 0.5;    ///< of the body without the weight, about O_2
  double roll_gyradius_m = 0.15;    ///< 6-DOF: about x_B through O_2
  double yaw_gyradius_m = 0.5;      ///< 6-DOF: about z_B through O_2
  hydro::StripBodyDef hull;
  Eigen::Vector2d attach_B = Eigen::Vector2d::Zero();  ///< P_t in the vehicle frame (x, z)
  double attach_y_B_m = 0.0;  ///< P_t's y_B (6-DOF; 0: on the centre plane)
  WeightDef weight;
  double initial_depth_m = -15.5;  ///< z of O_2 at t = 0
  double initial_pitch_rad = 0.0;
  double initial_chord_ratio = 0.995;  ///< start with |P_s − P_t| = ratio × cable length
};

/// Cable weight model.
enum class CableWeight { kDry, kSubmerged };

/// Cable model: the paper's quasi-static elastic catenary (hydro/catenary.h) or the dynamic
/// lumped-mass cable with drag and added mass (hydro/lumped_cable.h).
enum class CableModel { kCatenary, kLumped };

/// The towing cable.
struct CableDef {
  double length_m = 26.5;  ///< unstretched length L_r
  double mass_per_length_kgpm = 0.02;
  double diameter_m = 0.005;
  double added_mass_coefficient = 0.2;  ///< normal C_a (Table 1); used by the lumped model only
  double stiffness_Npm = 10000.0;       ///< k; EA = k · L_r
  CableWeight weight = CableWeight::kDry;  ///< dry: m0 g (the paper); submerged: m0 g − ρ g π d²/4
  CableModel model = CableModel::kCatenary;
  int segments = 20;                           ///< lumped: number of segments
  double normal_drag_coefficient = 1.2;        ///< lumped: Morison C_D of the normal flow, on d
  double tangential_drag_coefficient = 0.008;  ///< lumped: C_D of the axial flow, on π d
  double internal_damping_Ns = 50.0;  ///< lumped: Kelvin–Voigt C, axial force EA ε + C dε/dt
};

/// The depth sensor the controller reads (engine/depth_sensor.h). The defaults are ideal: the
/// controller reads the true depth, as in the paper.
struct DepthSensorDef {
  double noise_std_m = 0.0;      ///< white Gaussian noise per reading, standard deviation
  double bias_m = 0.0;           ///< constant offset of the reading (+: reads shallower)
  double resolution_m = 0.0;     ///< readings rounded to multiples of this; 0: exact
  double sample_period_s = 0.0;  ///< a reading every this long, held between; 0: every step
  double lag_s = 0.0;            ///< first-order time constant on the truth; 0: none
  int seed = 1;                  ///< seed of the noise
};

/// The controller's sensors.
struct SensorDef {
  DepthSensorDef depth;
};

/// PID depth controller, paper eq. (10), and the options beyond it (engine/pid.h).
struct ControllerDef {
  bool enabled = true;
  ControllerMode mode = ControllerMode::kPid;  ///< external: a caller commands the weight
  AntiWindup anti_windup = AntiWindup::kNone;
  double anti_windup_gain_ps = 0.1;  ///< back_calculation: rate 1/T_t
  double derivative_filter_s = 0.0;  ///< > 0: derivative on the measurement, filtered
  double setpoint_rate_mps = std::numeric_limits<double>::infinity();  ///< ramp; inf: steps
  double kp = -0.045;                                                  ///< [m/s per m]
  double ki = -0.000015;      ///< [m/s per m], on the running sum of errors
  double kd = -8.5;           ///< [m/s per m], on the change of error per control period
  double period_s = 0.01;     ///< control period
  double soft_limit_m = 0.4;  ///< |L| beyond which the command is zeroed unless it points back
  std::vector<ScheduleEntry> schedule;  ///< targets; before the first the weight is held at 0
};

/// A whole scene.
struct SceneDef {
  std::string name = "scene";
  SimulationDef simulation;
  WaterDef water;
  WavesDef waves;
  CurrentDef current;
  ShipDef ship;
  CableDef cable;
  VehicleDef vehicle;
  SensorDef sensor;
  ControllerDef controller;
};

/// The cable's weight per unstretched length [N/m]: dry m0 g (the paper), or submerged
/// m0 g − ρ g π d²/4, which is negative for a buoyant cable.
double CableWeightPerLength(const CableDef& cable, double water_density_kgpm3, double g_mps2);

/// A rule of the scene broken, with the key it names.
struct SceneProblem {
  std::string key;      ///< e.g. "ship.hull.shape"
  std::string message;  ///< what is wrong and what to set
};
/// The mesh-hull rules, written once (the scene reader and the model builder both apply them):
/// a mesh hull needs its mesh file; a mesh vehicle is not scaled to its displacement (its file
/// fixes its volume).
std::vector<SceneProblem> MeshHullProblems(const SceneDef& scene);
/// The motion rules, written once (reader and model builder): what only the six-degree-of-
/// freedom model has (short-crested seas, a current, vertical fins) needs simulation.motion:
/// 6dof; the autopilot's time constants are at least kMinAutopilotTimeConstant (track) and
/// kMinHeadingTimeConstant (heading).
std::vector<SceneProblem> MotionProblems(const SceneDef& scene);
/// The shortest autopilot time constant accepted: slow enough that the ship moves freely at
/// wave frequencies (issue 16 asks for at least 60 s).
inline constexpr double kMinAutopilotTimeConstant = 60.0;
/// The shortest heading time constant accepted: its wave filter, 6/τ_ψ, is then at most
/// 1.2 rad/s, below the encounter frequencies of the seas a towing ship meets ahead or abeam.
inline constexpr double kMinHeadingTimeConstant = 5.0;

/// Default scene: the paper's Section-5 setup with towsim's default geometry choices.
SceneDef DefaultScene();

/// Steepness H/λ of one regular wave of the scene: the regular wave itself (`waves`) or a
/// component (`waves.components[i]`), λ from the dispersion relation at the water's depth.
struct WaveSteepness {
  std::string key;         ///< scene key of the wave: "waves" or "waves.components[i]"
  double steepness = 0.0;  ///< H / λ
  double length_m = 0.0;   ///< λ
};
/// Linear (Airy) theory breaks down as waves steepen: they break beyond H/λ = 1/7 (Michell
/// 1893), and beyond about 1/20 the second-order (Stokes) terms exceed 10 % of the first-order
/// ones, so the model's linear kinematics lose accuracy.
inline constexpr double kBreakingSteepness = 1.0 / 7.0;
inline constexpr double kSteepWaveSteepness = 1.0 / 20.0;
/// Every regular wave of the scene that is enabled and has a height (none for a calm sea).
std::vector<WaveSteepness> RegularWaveSteepnesses(const SceneDef& scene);
/// Warnings a run of this scene carries (summary.json "warnings", and the CLI's stderr): each
/// regular wave steeper than kSteepWaveSteepness, with its key and steepness; an external
/// controller, which a run without a caller leaves idle.
std::vector<std::string> SceneWarnings(const SceneDef& scene);

}  // namespace towsim
