// The towed system as a Bullet world: ship, vehicle and shifting weight as constrained rigid
// bodies, with towsim's hydro, cable and controller adapters. Built from a SceneDef; stepped at
// the scene's fixed time step. Bullet stays behind a pimpl so this header is cheap to include.
#pragma once

#include <memory>
#include <string>

#include "engine/scene.h"
#include "hydro/catenary.h"
#include "hydro/sea.h"
#include "hydro/waves.h"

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
};

/// What a stopped step reports.
struct StepStatus {
  bool ok = true;
  std::string message;  ///< what went wrong and which setting to change
};

/// Whether the scene's sea is irregular: a spectrum, or extra components (and waves on).
bool IsIrregular(const SceneDef& scene);
/// The scene's regular wave (calm if waves are off). Throws std::invalid_argument on bad
/// wave settings, and if the sea is irregular (IsIrregular).
hydro::RegularWave WavesOf(const SceneDef& scene);

/// The memory term's section tables (SectionRadiationTable) are built from contours of this
/// many panels (and twice as many) at this many frequencies.
inline constexpr int kMemoryTablePanels = 12;
inline constexpr int kMemoryTableFrequencies = 24;

/// `def` with its mesh strips loaded when it is a mesh hull (`hull.shape: mesh`): the hull's
/// file read (LoadHullMesh) and sliced into def.strips strips; other hulls unchanged. Throws
/// std::invalid_argument naming `key` (e.g. "ship.hull") and the file.
hydro::StripBodyDef WithMeshStrips(hydro::StripBodyDef def, const std::string& key);
/// The scene's sea: calm, the regular wave, or the irregular sea of a spectrum and/or extra
/// components. Throws std::invalid_argument on bad wave settings.
hydro::Sea SeaOf(const SceneDef& scene);
/// Encounter frequency of the scene's wave at the ship's speed and heading, |ω − k U cos μ|
/// [rad/s]: the regular wave's, the spectral peak's, or the largest component's; 0 in calm
/// water.
double EncounterFrequencyOf(const SceneDef& scene);
/// The scene's quasi-static cable: L_r, EA = k L_r and the weight per length (dry m0 g, or
/// submerged m0 g − ρ g π d²/4, which may be negative: a buoyant cable).
hydro::CatenaryParams CatenaryParamsOf(const SceneDef& scene);

class Simulation {
 public:
  /// Builds the world. Throws std::invalid_argument (message names the scene key) when the scene
  /// describes something that cannot be built (e.g. a ship that cannot float).
  explicit Simulation(const SceneDef& scene);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one fixed step. Returns a failed status (and stays at that time) if the cable
  /// solve fails or a body state becomes non-finite.
  StepStatus Step();
  /// Current outputs.
  Sample CurrentSample() const;
  double time_s() const;
  const SceneDef& scene() const;
  /// Calm-water equilibrium z of the ship's CG.
  double ship_equilibrium_z_m() const;
  /// Vehicle hull volume after displacement matching [m³].
  double vehicle_volume_m3() const;
  /// Encounter frequency of the regular wave at the ship's speed (0 in calm water).
  double encounter_frequency_radps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace towsim
