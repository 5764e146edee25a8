// The towed system's model: everything a scene implies, derived once and const while any number
// of worlds step it (MuJoCo's mjModel beside its mjData). The sea, the two hulls' strip models
// and their derived values (the ship's floating heave and section radiation, the vehicle's
// displacement scaling, both added-mass splits, the radiation kernels), the cable's parameters
// and the weight drive's settings. The world (sim/simulation.h) is built from it and holds only
// what changes; the renderer, the RAO study and the reports read it without building a world.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "towsim/engine/added_mass_split.h"
#include "towsim/engine/strip_memory.h"
#include "towsim/engine/weight_drive_action.h"
#include "towsim/hydro/catenary.h"
#include "towsim/hydro/directional_sea.h"
#include "towsim/hydro/lumped_cable.h"
#include "towsim/hydro/radiation_memory.h"
#include "towsim/hydro/sea.h"
#include "towsim/hydro/strip_body.h"
#include "towsim/hydro/waves.h"
#include "towsim/scene/scene.h"

namespace towsim {

/// What one scene implies, derived once. Built by BuildSystemModel; never modified after.
struct SystemModel {
  SceneDef scene;  ///< the scene as given
  hydro::Sea sea;  ///< calm, the regular wave, or the irregular sea
  /// The sea in three dimensions (Sea3Of): the planar sea's components at any (x, y), or the
  /// short-crested sea, with the current. What simulation.motion: 6dof runs in.
  hydro::DirectionalSea sea3 = hydro::DirectionalSea::Calm();
  double wave_ramp_s = 0.0;  ///< the waves' ramp-in time (WaveRampTimeOf), in sea3
  /// |ω − k U cos μ| of the scene's wave (the regular wave's, the spectral peak's or the
  /// largest component's) [rad/s]; 0 in calm water.
  double encounter_frequency_radps = 0.0;

  // Ship: the strip model with its sections solved at the calm draft.
  std::unique_ptr<const hydro::StripBody> ship_hull;
  double ship_equilibrium_z_m = 0.0;  ///< calm-water z of the ship's CG
  double ship_pitch_inertia_kgm2 = 0.0;
  AddedMassSplit ship_split;
  /// Set when the piercing strips radiate by the memory term instead of a constant b33.
  std::unique_ptr<const RadiationKernels> ship_memory;
  /// 6dof: the ship's principal inertia about its CG (roll, pitch, yaw) and its 6-DOF split.
  Eigen::Vector3d ship_inertia_B = Eigen::Vector3d::Zero();
  AddedMassSplit6 ship_split6;
  /// 6dof: the ship's 6 × 6 added mass about its CG at the calm equilibrium.
  hydro::AddedMass6 ship_added_mass6;
  /// 6dof: the ship's hydrodynamic load on its nominal track (x = U t, y = 0, upright at its
  /// calm draft, moving at U along +x), world x and y force [N] and moment about z at the CG
  /// [N m]: in calm water (the current's drag), and with the waves' mean yaw moment in place of
  /// the calm one (the mean over eight encounter periods of a regular wave, over the run's
  /// duration in a spectrum) and, in a regular wave along the course, the mean surge force on
  /// the ship moving in it (its added resistance; in a long-crested irregular sea along the
  /// course the sum of its components', MovingShipMeanSurgeForce in regular waves at up to twelve
  /// of its components' frequencies; not in short-crested seas, nor head and following together);
  /// the rest of their mean surge and sway force is left to the autopilot's estimate, model.cc says
  /// why. The autopilot feeds them forward.
  Eigen::Vector3d ship_calm_load = Eigen::Vector3d::Zero();
  Eigen::Vector3d ship_wave_mean_load = Eigen::Vector3d::Zero();

  // Vehicle: the strip model after displacement matching.
  std::unique_ptr<const hydro::StripBody> vehicle_hull;
  double vehicle_body_mass_kg = 0.0;  ///< in-air mass without the shifting weight
  double vehicle_pitch_inertia_kgm2 = 0.0;
  AddedMassSplit vehicle_split;
  /// 6dof: the vehicle's principal inertia about O_2 (without the weight) and its split.
  Eigen::Vector3d vehicle_inertia_B = Eigen::Vector3d::Zero();
  AddedMassSplit6 vehicle_split6;
  /// Where the vehicle's origin starts (world x, z), the cable just short of taut, and its y
  /// (6-DOF): its attachment straight behind the towing point.
  Eigen::Vector2d vehicle_start_W = Eigen::Vector2d::Zero();
  double vehicle_start_y_m = 0.0;
  Eigen::Vector2d weight_neutral_B = Eigen::Vector2d::Zero();  ///< the weight at L = 0
  WeightDriveSettings drive;

  // Cable: the parameters of whichever model the scene runs (EA = k L_r, worked out once).
  hydro::CatenaryParams catenary;
  hydro::LumpedCableParams lumped;

  /// What a numerical blow-up most likely means for this scene, and what to change.
  std::string blowup_advice;
};

/// Builds the model of a scene. Throws std::invalid_argument (the message names the scene key)
/// when the scene describes something that cannot be built: a ship that cannot float, a mesh
/// file that cannot be read, a cable that cannot reach the vehicle's depth, bad wave settings.
std::shared_ptr<const SystemModel> BuildSystemModel(const SceneDef& scene);

/// Whether the scene's sea is irregular: a spectrum, or extra components (and waves on).
bool IsIrregular(const SceneDef& scene);
/// The scene's regular wave (calm if waves are off). Throws std::invalid_argument on bad
/// wave settings, and if the sea is irregular (IsIrregular).
hydro::RegularWave WavesOf(const SceneDef& scene);
/// The scene's sea: calm, the regular wave, or the irregular sea of a spectrum and/or extra
/// components. Throws std::invalid_argument on bad wave settings.
hydro::Sea SeaOf(const SceneDef& scene);
/// The scene's sea in three dimensions with its current (SystemModel's sea3): calm, the long-
/// crested sea of SeaOf (its components, at any y), or for a spectrum with waves.directions > 1
/// the short-crested sea of waves.spreading (hydro/directional_sea.h) with any extra
/// components. Throws std::invalid_argument on bad wave settings.
hydro::DirectionalSea Sea3Of(const SceneDef& scene);
/// Encounter frequency of the scene's wave at the ship's speed and heading (SystemModel's
/// encounter_frequency_radps), without building the rest of the model.
double EncounterFrequencyOf(const SceneDef& scene);

/// The mean surge force [N, world x] on the model's 6-DOF ship moving at its speed U along +x in
/// `waves`, free in heave and pitch and held in the x–z plane (y and the course held): the
/// waves ramped in over `ramp_s`, `settle_s` more, then the mean of the ship's whole
/// hydrodynamic wrench along x over `measure_s`. The calm resistance and the waves' added
/// resistance, which the autopilot feeds forward (ship_wave_mean_load); NaN if the ship alone
/// blew up. Needs the ship's 6-DOF model (simulation.motion: 6dof).
double MovingShipMeanSurgeForce(const SystemModel& m, const hydro::DirectionalSea& waves,
                                double ramp_s, double settle_s, double measure_s);

/// waves.ramp_time: auto's multiple of the (peak) wave period.
inline constexpr double kAutoRampPeriods = 6.0;
/// The ramp-in time the scene's waves get [s] (SystemModel::wave_ramp_s): waves.ramp_time when
/// given; auto: kAutoRampPeriods periods of the (peak or largest) wave in a 6-DOF sea off the
/// course or short-crested, where a body started at rest would otherwise drift and turn from
/// the start (docs/six-dof.md), and in head or following long-crested seas with the ship's
/// surge free (ship.surge: autopilot), where it would start with its wave-frequency surge's
/// velocity as a mean; 0 in calm water, head or following long-crested seas with the ship's
/// speed imposed, and the planar model.
double WaveRampTimeOf(const SceneDef& scene);

/// `def` with its mesh strips loaded when it is a mesh hull (`hull.shape: mesh`): the hull's
/// file read (meshio::LoadHullMesh) and sliced into def.strips strips; other hulls unchanged.
/// Throws std::invalid_argument naming `key` (e.g. "ship.hull") and the file.
hydro::StripBodyDef WithMeshStrips(hydro::StripBodyDef def, const std::string& key);

/// The scene's quasi-static cable: L_r, EA = k L_r and the weight per length (dry m0 g, or
/// submerged m0 g − ρ g π d²/4, which may be negative: a buoyant cable).
hydro::CatenaryParams CatenaryParamsOf(const SceneDef& scene);
/// The scene's lumped cable: the catenary's L_r, EA and weight, with the segments, drag, added
/// mass and damping of the cable section and the water's density.
hydro::LumpedCableParams LumpedCableParamsOf(const SceneDef& scene);

}  // namespace towsim
