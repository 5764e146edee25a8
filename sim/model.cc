#include "towsim/sim/model.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "towsim/engine/clock.h"
#include "towsim/engine/contact_free_bullet.h"
#include "towsim/engine/gravity_action.h"
#include "towsim/engine/hydro_body_action_3d.h"
#include "towsim/engine/impulse_buffer.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/hull_mesh.h"
#include "towsim/hydro/require.h"
#include "towsim/hydro/section_radiation.h"
#include "towsim/meshio/hull_mesh_io.h"

namespace towsim {
namespace {

bool WavesOff(const WavesDef& w) { return !w.enabled || w.type == WaveType::kNone; }
bool IsSpectrum(const WavesDef& w) {
  return w.type == WaveType::kJonswap || w.type == WaveType::kPiersonMoskowitz;
}

hydro::SpectrumSettings SpectrumOf(const WavesDef& w) {
  hydro::SpectrumSettings s;
  s.type = w.type == WaveType::kJonswap ? hydro::SpectrumType::kJonswap
                                        : hydro::SpectrumType::kPiersonMoskowitz;
  s.hs_m = w.hs_m;
  s.tp_s = w.tp_s;
  s.gamma = w.gamma;
  s.components = w.spectrum_components;
  s.seed = static_cast<std::uint64_t>(w.seed);
  s.heading_rad = w.heading_rad;
  return s;
}

SceneDef SceneWithoutComponents(SceneDef scene) {
  scene.waves.components.clear();
  return scene;
}

// Whether the ship's piercing strips radiate by the memory term: asked for, or in irregular
// seas, where there is no one encounter frequency.
bool ShipUsesMemory(const SceneDef& scene) {
  return scene.ship.hull.radiation_damping &&
         (scene.ship.radiation_frequency == RadiationFrequency::kMemory ||
          (scene.ship.radiation_frequency == RadiationFrequency::kEncounter && IsIrregular(scene)));
}

// What a numerical blow-up most likely means: the stiffest oscillator is the cable's axial
// spring k on the vehicle's Bullet mass (with added mass); it needs ~50 steps a period.
std::string BlowupAdvice(const SceneDef& scene, double vehicle_bullet_mass_kg) {
  const double k = scene.cable.stiffness_Npm, dt = scene.simulation.dt_s;
  const double period = 2.0 * hydro::kPi * std::sqrt(vehicle_bullet_mass_kg / k);
  if (period / dt >= 50.0) return "try a smaller simulation.dt";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "the cable's axial spring (cable.stiffness = %.6g N/m on the vehicle's %.4g kg "
                "with added mass) oscillates with a %.3g s period, which simulation.dt = %.3g s "
                "resolves with %.0f steps; try simulation.dt <= %.3g s",
                k, vehicle_bullet_mass_kg, period, dt, period / dt, period / 50.0);
  return buf;
}

WeightDriveSettings DriveSettingsOf(const ControllerDef& c, const WeightDef& w,
                                    const DepthSensorDef& sensor) {
  WeightDriveSettings d;
  d.enabled = c.enabled;
  d.mode = c.mode;
  d.pid.anti_windup = c.anti_windup;
  d.pid.anti_windup_gain_ps = c.anti_windup_gain_ps;
  d.pid.derivative_filter_s = c.derivative_filter_s;
  d.pid.setpoint_rate_mps = c.setpoint_rate_mps;
  d.sensor.noise_std_m = sensor.noise_std_m;
  d.sensor.bias_m = sensor.bias_m;
  d.sensor.resolution_m = sensor.resolution_m;
  d.sensor.sample_period_s = sensor.sample_period_s;
  d.sensor.lag_s = sensor.lag_s;
  d.sensor.seed = static_cast<std::uint64_t>(sensor.seed);
  d.kp = c.kp;
  d.ki = c.ki;
  d.kd = c.kd;
  d.period_s = c.period_s;
  d.soft_limit_m = c.soft_limit_m;
  d.schedule = c.schedule;
  d.travel_limit_m = w.travel_limit_m;
  d.max_force_N = w.max_force_N;
  d.max_speed_mps = w.max_speed_mps;
  d.max_acceleration_mps2 = w.max_acceleration_mps2;
  d.dead_band_mps = w.dead_band_mps;
  d.delay_s = w.delay_s;
  return d;
}

// The ship's load on its nominal track at t (world x, y force and the moment about z at the CG):
// the kernel's forces on the ship held upright at its calm draft, at (U t, 0), moving at U.
Eigen::Vector3d TrackLoad(const hydro::StripBody& hull, const hydro::DirectionalSea& sea,
                          double speed_mps, double z_m, double t_s,
                          hydro::DirectionalSea::Column* column) {
  hydro::RigidState st;
  st.position_W = {speed_mps * t_s, 0.0, z_m};
  st.velocity_W = {speed_mps, 0.0, 0.0};
  const hydro::StripForces3 f = hull.Forces(st, sea, t_s, column);
  return {f.total.force_W.x(), f.total.force_W.y(), f.total.moment_W.z()};
}

// The mean surge force [N, world x] on the ship moving at its speed U in a regular wave along its
// course (head or following seas), free in heave and pitch: the calm resistance and the waves'
// added resistance, which comes from its motions, mostly the forces normal to the hull tilted by
// the pitch (the heave added mass's among them, which is why the whole wrench the hydrodynamic
// action applies is averaged, its added-mass remainder included; the kernel's forces alone
// give a third of it). The hull held upright on its track meets next to none of it. Measured in
// a world of its own with the run's ship (its Bullet mass and inertia, the 3-D kernel with the
// run's radiation), held in the x–z plane at U: the wave ramped in over one encounter period,
// two more to settle, the mean over the next two (an integer number of periods: the
// first-order force averages out). For the reference ship -36.35 N, within 0.02 % of the mean
// over 20 periods after 20 (measured). At the run's own step: the mean of products of
// first-order quantities moves with their phase errors, O(ω dt), and at twice the step it is
// 17 % smaller; it is the run's integration whose mean force is to be fed forward. Without it
// the autopilot learnt that force over its 60 s and let the ship fall 9.3 m behind its track
// (tests/sim/six_dof_sim_test.cc, FreeSurgeUnderTheAutopilot…).
constexpr double kRampPeriods = 1.0, kSettlePeriods = 2.0, kMeasurePeriods = 2.0;

// The steps of PeriodicMeanSurgeForce's pre-run at that encounter frequency.
double PreRunSteps(const SystemModel& m, double encounter_radps) {
  return (kRampPeriods + kSettlePeriods + kMeasurePeriods) * 2.0 * hydro::kPi / encounter_radps /
         m.scene.simulation.dt_s;
}

double PeriodicMeanSurgeForce(const SystemModel& m, const hydro::DirectionalSea& waves,
                              double encounter_radps) {
  const double period = 2.0 * hydro::kPi / encounter_radps;
  // Long encounter periods (a following sea nearly at the wave's speed) would make the set-up
  // longer than many runs: past 50 000 steps the estimate learns the force instead.
  if (PreRunSteps(m, encounter_radps) > 50000) return std::nan("");
  return MovingShipMeanSurgeForce(m, waves, kRampPeriods * period, kSettlePeriods * period,
                                  kMeasurePeriods * period);
}

}  // namespace

double MovingShipMeanSurgeForce(const SystemModel& m, const hydro::DirectionalSea& waves,
                                double ramp_s, double settle_s, double measure_s) {
  const SceneDef& scene = m.scene;
  const double dt = scene.simulation.dt_s;
  const double g = scene.simulation.gravity_mps2;
  const long start = std::lround((ramp_s + settle_s) / dt);
  const long n = std::max(1L, std::lround(measure_s / dt));
  const hydro::DirectionalSea sea = waves.WithRamp(ramp_s);
  // The body, its shape and its actions outlive the world, which walks its bodies when it goes.
  btSphereShape shape(0.1);
  const Eigen::Vector3d& J = m.ship_split6.bullet_inertia_B;
  btRigidBody::btRigidBodyConstructionInfo info(m.ship_split6.bullet_mass_kg, nullptr, &shape,
                                                btVector3(J.x(), J.y(), J.z()));
  info.m_startWorldTransform.setOrigin(btVector3(0, 0, m.ship_equilibrium_z_m));
  btRigidBody ship(info);
  ship.setActivationState(DISABLE_DEACTIVATION);
  ship.setLinearFactor(btVector3(0, 0, 1));  // x moves at U, y is held
  ship.setAngularFactor(btVector3(0, 1, 0));
  ship.setLinearVelocity(btVector3(scene.ship.speed_mps, 0, 0));
  SimClock clock;
  ClockAction clock_action(&clock, dt);
  ImpulseBuffer impulses;
  GravityAction gravity(&ship, scene.ship.mass_kg, g, &impulses);
  HydroBodyAction3 hydro(&ship, m.ship_hull.get(), &sea, &clock, m.ship_split6, &impulses);
  if (m.ship_memory) hydro.UseRadiationMemory(*m.ship_memory);
  btActionInterface* actions[] = {&clock_action, &gravity, &hydro, &impulses};
  ContactFreeBullet<> bullet;
  ContactFreeWorld& world = bullet.world;
  world.setGravity(btVector3(0, 0, 0));
  world.addRigidBody(&ship, 0, 0);
  for (btActionInterface* a : actions) world.addAction(a);
  PrimeForces(&world, {&gravity, &hydro}, &impulses, dt);  // as the run's first step has them
  double sum = 0.0;
  for (long i = 0; i < start + n; ++i) {
    world.stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt));
    if (i >= start) sum += hydro.last_applied().force_W.x();
  }
  for (btActionInterface* a : actions) world.removeAction(a);
  world.removeRigidBody(&ship);
  return sum / static_cast<double>(n);  // NaN if the ship alone blew up
}

namespace {

// The waves' added resistance in a long-crested irregular sea along the course [N, world x]:
// the sum over its components of each one's own (the mean of products of two components of
// different frequencies averages out; Pinkster's superposition of mean drift forces), each read
// off the mean surge force on the moving ship in one regular wave at up to kNodes frequencies,
// of the amplitude of a regular wave of the sea's variance, √2 σ_η, divided by that amplitude
// squared and interpolated linearly in ω. The nodes are the components' own frequencies when
// there are at most kNodes of them, else those of kNodes components evenly spaced in their
// order, which for a spectrum's equal-energy bins (hydro/irregular_waves.h) are quantiles of
// its energy, dense across the peak. NaN (the estimate learns the force then) if the sea is not
// along one direction of the course (head or following, not both), if two components share a
// frequency (their cross term does not average out), if the pre-runs together would take more
// than kMaxPreRunSteps (an encounter frequency near zero in a following sea), or if one blew up.
double SuperposedAddedResistance(const SystemModel& m, const hydro::DirectionalSea& waves,
                                 double calm_surge_N) {
  constexpr int kNodes = 12;
  constexpr double kMaxPreRunSteps = 50000.0;
  const auto& c = waves.components();  // sorted by frequency
  const int n = static_cast<int>(c.size());
  const double U = m.scene.ship.speed_mps, heading = c.front().heading_rad;
  for (int i = 0; i < n; ++i) {
    const bool along = std::abs(std::sin(c[i].heading_rad)) <= 1e-6 &&
                       std::cos(c[i].heading_rad) * std::cos(heading) > 0.0;
    if (!along || (i > 0 && !(c[i].omega_radps > c[i - 1].omega_radps))) return std::nan("");
  }
  const int nodes = std::min(n, kNodes);
  std::vector<double> omega(nodes), encounter(nodes), per_zeta2(nodes);
  double steps = 0.0;
  for (int j = 0; j < nodes; ++j) {
    const int i = nodes > 1 ? static_cast<int>(std::lround(j * (n - 1.0) / (nodes - 1.0))) : 0;
    omega[j] = c[i].omega_radps;
    encounter[j] = std::abs(omega[j] - waves.wave_number_radpm(i) * U * std::cos(heading));
    if (!(encounter[j] > 0.0)) return std::nan("");
    steps += PreRunSteps(m, encounter[j]);
  }
  if (!(steps <= kMaxPreRunSteps)) return std::nan("");
  const double zeta = waves.significant_height_m() / (2.0 * std::sqrt(2.0));
  for (int j = 0; j < nodes; ++j) {
    const hydro::DirectionalSea one = hydro::DirectionalSea::Create(
        {{zeta, omega[j], 0.0, heading}}, waves.depth_m(), waves.density_kgpm3(),
        waves.gravity_mps2(), waves.current_mps());
    per_zeta2[j] = (PeriodicMeanSurgeForce(m, one, encounter[j]) - calm_surge_N) / (zeta * zeta);
    if (!std::isfinite(per_zeta2[j])) return std::nan("");
  }
  double sum = 0.0;
  int j = 0;
  for (const hydro::WaveComponent& ci : c) {
    while (j + 2 < nodes && ci.omega_radps > omega[j + 1]) ++j;
    double r = per_zeta2[j];
    if (nodes > 1) {
      const double u =
          std::clamp((ci.omega_radps - omega[j]) / (omega[j + 1] - omega[j]), 0.0, 1.0);
      r += u * (per_zeta2[j + 1] - per_zeta2[j]);
    }
    sum += r * ci.amplitude_m * ci.amplitude_m;
  }
  return sum;
}

// The ship's calm and mean wave load on its nominal track (SystemModel::ship_calm_load,
// ship_wave_mean_load; of the waves' mean only the yaw moment): the waves' mean is the average
// over eight encounter periods of a
// regular long-crested wave sampled 64 times a period (exact for the harmonics below the 32nd),
// or over the run's duration every 0.25 s in a spectrum or a short-crested sea (its mean drift
// then varies slowly around that, which the autopilot's estimate learns).
void ShipTrackLoads(const SceneDef& scene, const hydro::StripBody& hull, double z_m,
                    double encounter_radps, SystemModel* m) {
  const hydro::DirectionalSea waves = Sea3Of(scene);  // unramped: the mean of the full sea
  SceneDef calm_scene = scene;
  calm_scene.waves.enabled = false;
  const hydro::DirectionalSea calm = Sea3Of(calm_scene);
  const double U = scene.ship.speed_mps;
  hydro::DirectionalSea::Column column;
  m->ship_calm_load = TrackLoad(hull, calm, U, z_m, 0.0, &column);
  if (WavesOff(scene.waves)) {
    m->ship_wave_mean_load = m->ship_calm_load;
    return;
  }
  const bool regular = !IsIrregular(scene) && scene.waves.directions <= 1;
  int samples = 0;
  double dt = 0.0;
  if (regular && encounter_radps > 0.0) {
    samples = 8 * 64;
    dt = 2.0 * hydro::kPi / encounter_radps / 64.0;
  } else {
    dt = 0.25;
    samples = std::max(1, static_cast<int>(scene.simulation.duration_s / dt));
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < samples; ++i) sum += TrackLoad(hull, waves, U, z_m, i * dt, &column);
  // Only the moment: the mean surge and sway force on the hull held on its track is mostly the
  // cross-flow drag of the water's orbital velocity, which a hull that sways with the water
  // (its sway RAO is near 1 in long waves) does not meet. Fed forward, it put the ship 28 m off
  // its line in beam seas with a 0.5 m/s cross current, when it was tried (without it 2.8 m
  // then; 2.46 m at most now, re-measured 2026-12-18 with the reference scene at
  // waves.heading_deg: 90, current.velocity: [0, 0.5, 0]).
  m->ship_wave_mean_load = m->ship_calm_load;
  m->ship_wave_mean_load.z() = sum.z() / samples;
  // The surge force, in a regular wave along the course: that of the ship moving in it
  // (MovingShipMeanSurgeForce). The hull held on its track meets next to none of it. (In seas
  // off the course the ship would need its sway and yaw free, and the autopilot, to move as in
  // the run; there the estimate learns it, as in short-crested seas. In a long-crested
  // irregular sea along the course it is the sum of the components': SuperposedAddedResistance.)
  if (regular && encounter_radps > 0.0 && std::abs(std::sin(scene.waves.heading_rad)) <= 1e-6) {
    // NaN (a pre-run too long, or blown up: the run will say why): the estimate learns it.
    const double surge = PeriodicMeanSurgeForce(*m, waves, encounter_radps);
    if (std::isfinite(surge)) m->ship_wave_mean_load.x() = surge;
  } else if (!regular && scene.waves.directions <= 1 && !waves.components().empty() &&
             scene.ship.surge == SurgeModel::kAutopilot) {
    // A long-crested irregular sea along the course: the sum of its components' own (with the
    // speed imposed the surge force is not needed).
    const double added = SuperposedAddedResistance(*m, waves, m->ship_calm_load.x());
    if (std::isfinite(added)) m->ship_wave_mean_load.x() = m->ship_calm_load.x() + added;
  }
}

}  // namespace

bool IsIrregular(const SceneDef& scene) {
  const WavesDef& w = scene.waves;
  return !WavesOff(w) && (IsSpectrum(w) || !w.components.empty());
}

hydro::RegularWave WavesOf(const SceneDef& scene) {
  if (IsIrregular(scene)) {
    throw std::invalid_argument(
        "waves.type: this needs one regular wave (waves.type: regular, no waves.components)");
  }
  hydro::RegularWaveSettings ws;
  ws.enabled = !WavesOff(scene.waves);
  ws.height_m = scene.waves.height_m;
  ws.length_m = scene.waves.length_m;
  ws.period_s = scene.waves.period_s;
  ws.depth_m = scene.water.depth_m;
  ws.phase_rad = scene.waves.phase_rad;
  ws.heading_rad = scene.waves.heading_rad;
  ws.gravity_mps2 = scene.simulation.gravity_mps2;
  ws.density_kgpm3 = scene.water.density_kgpm3;
  return hydro::RegularWave::Create(ws);
}

hydro::Sea SeaOf(const SceneDef& scene) {
  if (!IsIrregular(scene)) return hydro::Sea(WavesOf(scene));
  const WavesDef& w = scene.waves;
  const double rho = scene.water.density_kgpm3, g = scene.simulation.gravity_mps2;
  std::vector<hydro::WaveComponent> all;
  if (IsSpectrum(w)) {
    all = hydro::DiscretiseSpectrum(SpectrumOf(w));
  } else {
    // The regular wave of height/length/period, as one component among the extra ones.
    const hydro::RegularWave r = WavesOf(SceneWithoutComponents(scene));
    if (r.amplitude_m() > 0.0) {
      all.push_back({r.amplitude_m(), r.frequency_radps(), w.phase_rad, w.heading_rad});
    }
  }
  for (const WaveComponentDef& c : w.components) {
    all.push_back({0.5 * c.height_m, 2.0 * hydro::kPi / c.period_s, c.phase_rad, c.heading_rad});
  }
  return hydro::Sea(hydro::IrregularWave::Create(all, scene.water.depth_m, rho, g));
}

hydro::DirectionalSea Sea3Of(const SceneDef& scene) {
  const WavesDef& w = scene.waves;
  const double rho = scene.water.density_kgpm3, g = scene.simulation.gravity_mps2;
  const Eigen::Vector3d& current = scene.current.velocity_mps;
  if (IsSpectrum(w) && !WavesOff(w) && w.directions > 1) {
    hydro::DirectionalSpectrumSettings ds;
    ds.spectrum = SpectrumOf(w);
    ds.directions = w.directions;
    ds.spreading = w.spreading;
    std::vector<hydro::WaveComponent> all = hydro::DiscretiseDirectionalSpectrum(ds);
    for (const WaveComponentDef& c : w.components) {
      all.push_back({0.5 * c.height_m, 2.0 * hydro::kPi / c.period_s, c.phase_rad, c.heading_rad});
    }
    return hydro::DirectionalSea::Create(all, scene.water.depth_m, rho, g, current);
  }
  const hydro::Sea sea = SeaOf(scene);
  return sea.is_irregular() ? hydro::DirectionalSea::FromIrregular(sea.irregular(), current)
                            : hydro::DirectionalSea::FromRegular(sea.regular(), current);
}

namespace {

// The sea's one wave (frequency, wave number, heading): the spectral peak, the largest component
// (the regular wave's if it is the largest), or the regular wave; frequency 0 in calm water.
struct DominantWave {
  double omega_radps = 0.0, k_radpm = 0.0, heading_rad = 0.0;
};
DominantWave DominantWaveOf(const SceneDef& scene) {
  const WavesDef& w = scene.waves;
  if (WavesOff(w)) return {};
  if (IsSpectrum(w)) {
    const double wp = 2.0 * hydro::kPi / w.tp_s;
    return {wp,
            hydro::WaveNumberFromFrequency(wp, scene.water.depth_m, scene.simulation.gravity_mps2),
            w.heading_rad};
  }
  if (!w.components.empty()) {
    const hydro::Sea sea = SeaOf(scene);
    const hydro::IrregularWave& iw = sea.irregular();
    int best = 0;
    for (int i = 1; i < iw.size(); ++i) {
      if (iw.components()[i].amplitude_m > iw.components()[best].amplitude_m) best = i;
    }
    const hydro::WaveComponent& c = iw.components()[best];
    return {c.omega_radps, iw.wave_number_radpm(best), c.heading_rad};
  }
  const hydro::RegularWave r = WavesOf(scene);
  if (r.amplitude_m() == 0.0) return {};
  return {r.frequency_radps(), r.wave_number_radpm(), r.heading_rad()};
}

}  // namespace

double EncounterFrequencyOf(const SceneDef& scene) {
  const DominantWave d = DominantWaveOf(scene);
  if (d.omega_radps == 0.0) return 0.0;
  return std::abs(d.omega_radps - d.k_radpm * scene.ship.speed_mps * std::cos(d.heading_rad));
}

double WaveRampTimeOf(const SceneDef& scene) {
  const WavesDef& w = scene.waves;
  if (!std::isnan(w.ramp_time_s)) return w.ramp_time_s;
  if (scene.simulation.motion != Motion::kSixDof) return 0.0;
  const DominantWave d = DominantWaveOf(scene);
  if (d.omega_radps == 0.0) return 0.0;
  // Head or following long-crested seas are symmetric about the course: nothing starts a drift
  // across it. With the ship's speed imposed the run then keeps the planar model's start (and
  // its stage means). With its surge free (ship.surge: autopilot, the default) the ship started
  // at U in full waves would take a drift from the start along it: its wave-frequency surge has
  // a velocity of its own at t = 0 (about -0.2 m/s for the reference ship), so its mean speed
  // starts 0.2 m/s fast and the 60 s track loop brings it back only by running slow through the
  // free stage (1.5 % slow over 50-100 s, the tension's mean 3.7 % low there). Ramped in, the
  // surge builds up with the waves and no drift starts (measured 0.32 % slow over 50-100 s;
  // tests/sim/six_dof_sim_test.cc).
  bool symmetric = w.directions <= 1 && std::abs(std::sin(w.heading_rad)) <= 1e-6;
  for (const WaveComponentDef& c : w.components) {
    symmetric = symmetric && std::abs(std::sin(c.heading_rad)) <= 1e-6;
  }
  if (symmetric && scene.ship.surge == SurgeModel::kImposed) return 0.0;
  return kAutoRampPeriods * 2.0 * hydro::kPi / d.omega_radps;
}

hydro::StripBodyDef WithMeshStrips(hydro::StripBodyDef def, const std::string& key) {
  if (def.shape != hydro::HullShape::kMesh) return def;
  Require(!def.mesh_path.empty(),
          key + ".shape: mesh needs " + key + ".mesh, the hull's mesh file");
  try {
    def.mesh_strips = hydro::StripsFromMesh(meshio::LoadHullMesh(def.mesh_path), def.strips);
  } catch (const std::exception& e) {
    throw std::invalid_argument(key + ".mesh: " + e.what());
  }
  return def;
}

hydro::CatenaryParams CatenaryParamsOf(const SceneDef& scene) {
  hydro::CatenaryParams cp;
  cp.unstretched_length_m = scene.cable.length_m;
  cp.axial_stiffness_N = scene.cable.stiffness_Npm * scene.cable.length_m;
  cp.weight_per_length_N_per_m =
      CableWeightPerLength(scene.cable, scene.water.density_kgpm3, scene.simulation.gravity_mps2);
  return cp;
}

hydro::LumpedCableParams LumpedCableParamsOf(const SceneDef& scene) {
  const CableDef& c = scene.cable;
  const hydro::CatenaryParams cp = CatenaryParamsOf(scene);
  hydro::LumpedCableParams p;
  p.unstretched_length_m = cp.unstretched_length_m;
  p.segments = c.segments;
  p.axial_stiffness_N = cp.axial_stiffness_N;
  p.mass_per_length_kgpm = c.mass_per_length_kgpm;
  p.weight_per_length_N_per_m = cp.weight_per_length_N_per_m;
  p.diameter_m = c.diameter_m;
  p.water_density_kgpm3 = scene.water.density_kgpm3;
  p.normal_drag_coefficient = c.normal_drag_coefficient;
  p.tangential_drag_coefficient = c.tangential_drag_coefficient;
  p.added_mass_coefficient = c.added_mass_coefficient;
  p.internal_damping_Ns = c.internal_damping_Ns;
  p.current_mps = scene.current.velocity_mps;  // 0 in the planar model, which refuses a current
  return p;
}

std::shared_ptr<const SystemModel> BuildSystemModel(const SceneDef& scene) {
  // The rules a scene from code (not through the scene reader) may still break.
  for (const SceneProblem& p : MeshHullProblems(scene)) {
    throw std::invalid_argument(p.key + ": " + p.message);
  }
  for (const SceneProblem& p : MotionProblems(scene)) {
    throw std::invalid_argument(p.key + ": " + p.message);
  }
  auto m = std::make_shared<SystemModel>();
  m->scene = scene;
  const double g = scene.simulation.gravity_mps2;
  const double rho = scene.water.density_kgpm3;

  // Sea.
  m->sea = SeaOf(scene);
  m->wave_ramp_s = WaveRampTimeOf(scene);
  m->sea3 = Sea3Of(scene).WithRamp(m->wave_ramp_s);
  m->encounter_frequency_radps = EncounterFrequencyOf(scene);
  const bool six_dof = scene.simulation.motion == Motion::kSixDof;

  // Ship: equilibrium draft, then the radiation frequency (encounter, or the natural heave
  // frequency in calm water, or fixed), or the memory term instead.
  hydro::StripBodyDef ship_def = WithMeshStrips(scene.ship.hull, "ship.hull");
  const hydro::StripBody bare_ship = hydro::StripBody::Create(ship_def);
  try {
    m->ship_equilibrium_z_m = bare_ship.FloatingHeave(scene.ship.mass_kg, rho);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("ship.mass: the ship hull cannot float " +
                                std::to_string(scene.ship.mass_kg) + " kg");
  }
  hydro::PlanarState ship0;
  ship0.position_W = {0.0, m->ship_equilibrium_z_m};
  const bool memory = ShipUsesMemory(scene);
  double constant_frequency = 0.0;  // of the constant coefficients
  if (scene.ship.radiation_frequency == RadiationFrequency::kFixed) {
    constant_frequency = scene.ship.radiation_frequency_radps;
  } else if (m->encounter_frequency_radps > 0.0) {
    constant_frequency = m->encounter_frequency_radps;
  } else {
    const double a33 = bare_ship.AddedMassAt(ship0, rho).a33_kg;
    const double wp_area = ship_def.beam_m * ship_def.length_m;
    constant_frequency = std::sqrt(rho * g * wp_area / (scene.ship.mass_kg + a33));
  }
  if (memory) {
    // No constant b33 (nor b22, b24, b44 in 6-DOF): the memory term radiates.
    ship_def.radiation_frequency_radps = 0.0;
  } else {
    ship_def.radiation_frequency_radps = constant_frequency;
  }
  // The piercing strips' sections solved once at the calm draft (hydro/section_radiation.h):
  // a33 and b33 at that frequency, or a∞ for the memory term; the Bullet mass takes that a33.
  m->ship_hull = std::make_unique<const hydro::StripBody>(
      hydro::StripBody::Create(ship_def).WithSectionRadiation(m->ship_equilibrium_z_m, rho, g));
  m->ship_pitch_inertia_kgm2 = scene.ship.mass_kg * std::pow(scene.ship.pitch_gyradius_m, 2);
  m->ship_split = SplitAddedMass(scene.ship.mass_kg, m->ship_pitch_inertia_kgm2,
                                 m->ship_hull->AddedMassAt(ship0, rho), false);
  if (memory) {
    // One kernel per distinct calm-water section of the level ship at its equilibrium (a box
    // has one), in heave and, in 6-DOF, in sway and roll.
    RadiationKernelBuild build;
    build.time_step_s = scene.simulation.dt_s;
    build.sway_roll = six_dof;
    m->ship_memory = std::make_unique<const RadiationKernels>(
        BuildRadiationKernels(*m->ship_hull, m->ship_equilibrium_z_m, rho, g, build));
  }
  if (six_dof) {
    const ShipDef& sd = scene.ship;
    m->ship_inertia_B = sd.mass_kg * Eigen::Vector3d(sd.roll_gyradius_m * sd.roll_gyradius_m,
                                                     sd.pitch_gyradius_m * sd.pitch_gyradius_m,
                                                     sd.yaw_gyradius_m * sd.yaw_gyradius_m);
    m->ship_added_mass6 = m->ship_hull->AddedMass6At(hydro::ToRigid(ship0), rho);
    try {
      m->ship_split6 = SplitAddedMass6(sd.mass_kg, m->ship_inertia_B, m->ship_added_mass6);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("ship.hull: ") + e.what());
    }
    ShipTrackLoads(scene, *m->ship_hull, m->ship_equilibrium_z_m, m->encounter_frequency_radps,
                   m.get());
  }

  // Vehicle hull, scaled to its displacement if asked.
  const VehicleDef& vd = scene.vehicle;
  hydro::StripBodyDef veh_def = WithMeshStrips(vd.hull, "vehicle.hull");
  if (vd.match_displacement) {
    const double target_volume = (vd.mass_in_air_kg - vd.mass_in_water_kg) / rho;
    const double f = std::sqrt(target_volume / hydro::StripBody::Create(veh_def).Volume());
    veh_def.beam_m *= f;
    veh_def.height_m *= f;
  }
  m->vehicle_hull = std::make_unique<const hydro::StripBody>(hydro::StripBody::Create(veh_def));
  m->vehicle_body_mass_kg = vd.mass_in_air_kg - vd.weight.mass_kg;
  m->vehicle_pitch_inertia_kgm2 =
      m->vehicle_body_mass_kg * vd.pitch_gyradius_m * vd.pitch_gyradius_m;
  hydro::PlanarState veh0;
  veh0.position_W = {0.0, vd.initial_depth_m};
  veh0.pitch_rad = vd.initial_pitch_rad;
  try {
    m->vehicle_split = SplitAddedMass(m->vehicle_body_mass_kg, m->vehicle_pitch_inertia_kgm2,
                                      m->vehicle_hull->AddedMassAt(veh0, rho), true);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("vehicle.hull: ") + e.what());
  }
  if (six_dof) {
    const double mb = m->vehicle_body_mass_kg;
    m->vehicle_inertia_B = mb * Eigen::Vector3d(vd.roll_gyradius_m * vd.roll_gyradius_m,
                                                vd.pitch_gyradius_m * vd.pitch_gyradius_m,
                                                vd.yaw_gyradius_m * vd.yaw_gyradius_m);
    try {
      m->vehicle_split6 = SplitAddedMass6(mb, m->vehicle_inertia_B,
                                          m->vehicle_hull->AddedMass6At(hydro::ToRigid(veh0), rho));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("vehicle.hull: ") + e.what());
    }
  }
  m->blowup_advice = BlowupAdvice(scene, m->vehicle_split.bullet_mass_kg);

  // Vehicle start: the cable just short of taut, behind and below the towing point.
  // (at the ship's start pose in the x–z plane: its heave and pitch; a start roll moves the
  // towing point sideways by its height times sin φ, which the cable takes up at once)
  const Eigen::Vector2d p_s =
      Eigen::Vector2d(0.0, m->ship_equilibrium_z_m + scene.ship.initial_heave_m) +
      hydro::BodyToWorld(scene.ship.initial_pitch_rad, scene.ship.towpoint_B);
  const Eigen::Vector2d attach_W = hydro::BodyToWorld(vd.initial_pitch_rad, vd.attach_B);
  const double chord = vd.initial_chord_ratio * scene.cable.length_m;
  const double dz = p_s.y() - (vd.initial_depth_m + attach_W.y());
  if (!(std::abs(dz) < chord)) {
    throw std::invalid_argument(
        "vehicle.initial_depth: the cable (cable.length × vehicle.initial_chord_ratio = " +
        std::to_string(chord) + " m) cannot reach that depth");
  }
  const double x_t = p_s.x() - std::sqrt(chord * chord - dz * dz);
  m->vehicle_start_W = {x_t - attach_W.x(), vd.initial_depth_m};
  m->vehicle_start_y_m = scene.ship.towpoint_y_B_m - vd.attach_y_B_m;
  m->weight_neutral_B = {0.0, vd.weight.z_B_m};
  m->drive = DriveSettingsOf(scene.controller, vd.weight, scene.sensor.depth);

  // Cable.
  m->catenary = CatenaryParamsOf(scene);
  m->lumped = LumpedCableParamsOf(scene);
  return m;
}

}  // namespace towsim
