#include "engine/simulation.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "engine/bullet_adapters.h"
#include "engine/hull_mesh_io.h"
#include "engine/lumped_cable_action.h"
#include "hydro/catenary.h"
#include "hydro/hull_mesh.h"
#include "hydro/radiation_memory.h"
#include "hydro/sections.h"
#include "hydro/waves.h"

namespace towsim {
namespace {

constexpr double kRadToDeg = 180.0 / hydro::kPi;

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// A body constrained to the x–z plane with pitch about y only.
std::unique_ptr<btRigidBody> MakePlanarBody(btCollisionShape* shape, double mass,
                                            double pitch_inertia, const btVector3& position,
                                            double pitch_rad, const btVector3& linear_factor) {
  const btVector3 inertia(pitch_inertia, pitch_inertia, pitch_inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
  // Nose-up pitch is a negative rotation about +y.
  info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 1, 0), -pitch_rad), position);
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearFactor(linear_factor);
  body->setAngularFactor(btVector3(0, 1, 0));
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setDamping(0, 0);
  return body;
}

}  // namespace

hydro::StripBodyDef WithMeshStrips(hydro::StripBodyDef def, const std::string& key) {
  if (def.shape != hydro::HullShape::kMesh) return def;
  if (def.mesh_path.empty()) {
    throw std::invalid_argument(key + ".mesh: hull.shape mesh needs the hull's mesh file");
  }
  try {
    def.mesh_strips = hydro::StripsFromMesh(LoadHullMesh(def.mesh_path), def.strips);
  } catch (const std::exception& e) {
    throw std::invalid_argument(key + ".mesh: " + e.what());
  }
  return def;
}

struct Simulation::Impl {
  SceneDef scene;
  hydro::Sea waves;
  std::unique_ptr<hydro::StripBody> ship_model, vehicle_model;
  double ship_eq_z = 0.0;
  double encounter = 0.0;
  long step = 0;
  SimClock clock;

  // Bullet world (declaration order = construction order; destroyed in reverse).
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  PlanarJointSolver solver;
  ContactFreeWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape marker{0.05};
  std::unique_ptr<btRigidBody> ship, vehicle, weight;
  std::unique_ptr<btSliderConstraint> slider;

  std::unique_ptr<ClockAction> clock_action;
  std::unique_ptr<GravityAction> ship_gravity, vehicle_gravity, weight_gravity;
  std::unique_ptr<HydroBodyAction> ship_hydro, vehicle_hydro;
  std::unique_ptr<CatenaryCableAction> cable;  // cable.model: catenary
  std::unique_ptr<LumpedCableAction> lumped;   // cable.model: lumped
  std::unique_ptr<WeightDriveAction> drive;
  ImpulseBuffer impulses;
  Eigen::Vector2d weight_neutral_B = Eigen::Vector2d::Zero();
  std::string blowup_advice;  // what a numerical blow-up most likely means, and what to change

  ~Impl() {
    for (btActionInterface* a : std::initializer_list<btActionInterface*>{
             clock_action.get(), ship_gravity.get(), vehicle_gravity.get(), weight_gravity.get(),
             ship_hydro.get(), vehicle_hydro.get(), cable.get(), lumped.get(), drive.get(),
             &impulses}) {
      if (a) world.removeAction(a);
    }
    if (slider) world.removeConstraint(slider.get());
    for (btRigidBody* b : {ship.get(), vehicle.get(), weight.get()}) {
      if (b) world.removeRigidBody(b);
    }
  }
};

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

double EncounterFrequencyOf(const SceneDef& scene) {
  const WavesDef& w = scene.waves;
  if (WavesOff(w)) return 0.0;
  const double U = scene.ship.speed_mps;
  if (IsSpectrum(w)) {
    // The spectral peak's encounter frequency.
    const double wp = 2.0 * hydro::kPi / w.tp_s;
    const double k =
        hydro::WaveNumberFromFrequency(wp, scene.water.depth_m, scene.simulation.gravity_mps2);
    return std::abs(wp - k * U * std::cos(w.heading_rad));
  }
  if (!w.components.empty()) {
    // The largest component's (the regular wave's if it is the largest).
    const hydro::Sea sea = SeaOf(scene);
    const hydro::IrregularWave& iw = sea.irregular();
    int best = 0;
    for (int i = 1; i < iw.size(); ++i) {
      if (iw.components()[i].amplitude_m > iw.components()[best].amplitude_m) best = i;
    }
    const hydro::WaveComponent& c = iw.components()[best];
    return std::abs(c.omega_radps - iw.wave_number_radpm(best) * U * std::cos(c.heading_rad));
  }
  const hydro::RegularWave r = WavesOf(scene);
  return r.amplitude_m() == 0.0 ? 0.0 : r.encounter_frequency_radps(U);
}

hydro::CatenaryParams CatenaryParamsOf(const SceneDef& scene) {
  hydro::CatenaryParams cp;
  cp.unstretched_length_m = scene.cable.length_m;
  cp.axial_stiffness_N = scene.cable.stiffness_Npm * scene.cable.length_m;
  cp.weight_per_length_N_per_m =
      CableWeightPerLength(scene.cable, scene.water.density_kgpm3, scene.simulation.gravity_mps2);
  return cp;
}

Simulation::Simulation(const SceneDef& scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.scene = scene;
  const double g = scene.simulation.gravity_mps2;
  const double rho = scene.water.density_kgpm3;

  // Waves.
  m.waves = SeaOf(scene);
  m.encounter = EncounterFrequencyOf(scene);

  // Ship: equilibrium draft, then the radiation frequency (encounter, or the natural heave
  // frequency in calm water, or fixed), or the memory term instead (asked for, or in irregular
  // seas, where there is no one encounter frequency).
  hydro::StripBodyDef ship_def = WithMeshStrips(scene.ship.hull, "ship.hull");
  m.ship_model = std::make_unique<hydro::StripBody>(hydro::StripBody::Create(ship_def));
  try {
    m.ship_eq_z = m.ship_model->FloatingHeave(scene.ship.mass_kg, rho);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("ship.mass: the ship hull cannot float " +
                                std::to_string(scene.ship.mass_kg) + " kg");
  }
  hydro::PlanarState ship0;
  ship0.position_W = {0.0, m.ship_eq_z};
  const hydro::AddedMass lewis_am = m.ship_model->AddedMassAt(ship0, rho);
  const bool ship_memory =
      ship_def.radiation_damping &&
      (scene.ship.radiation_frequency == RadiationFrequency::kMemory ||
       (scene.ship.radiation_frequency == RadiationFrequency::kEncounter && IsIrregular(scene)));
  if (ship_memory) {
    ship_def.radiation_frequency_radps = 0.0;  // no constant b33: the memory term radiates
  } else if (scene.ship.radiation_frequency == RadiationFrequency::kFixed) {
    ship_def.radiation_frequency_radps = scene.ship.radiation_frequency_radps;
  } else if (m.encounter > 0.0) {
    ship_def.radiation_frequency_radps = m.encounter;
  } else {
    const double wp_area = ship_def.beam_m * ship_def.length_m;
    ship_def.radiation_frequency_radps =
        std::sqrt(rho * g * wp_area / (scene.ship.mass_kg + lewis_am.a33_kg));
  }
  // The piercing strips' sections solved once at the calm draft (hydro/section_radiation.h):
  // a33 and b33 at that frequency, or a∞ for the memory term; the Bullet mass takes that a33.
  m.ship_model = std::make_unique<hydro::StripBody>(
      hydro::StripBody::Create(ship_def).WithSectionRadiation(m.ship_eq_z, rho, g));
  const hydro::AddedMass ship_am = m.ship_model->AddedMassAt(ship0, rho);

  // Vehicle hull, scaled to its displacement if asked.
  const VehicleDef& vd = scene.vehicle;
  hydro::StripBodyDef veh_def = WithMeshStrips(vd.hull, "vehicle.hull");
  const double target_volume = (vd.mass_in_air_kg - vd.mass_in_water_kg) / rho;
  if (vd.match_displacement && veh_def.shape == hydro::HullShape::kMesh) {
    throw std::invalid_argument(
        "vehicle.match_displacement: scales a parametric hull's beam and height; set it false "
        "for a mesh hull (vehicle.hull.shape: mesh), whose file fixes its volume");
  }
  if (vd.match_displacement) {
    const double v0 = hydro::StripBody::Create(veh_def).Volume();
    const double f = std::sqrt(target_volume / v0);
    veh_def.beam_m *= f;
    veh_def.height_m *= f;
  }
  m.vehicle_model = std::make_unique<hydro::StripBody>(hydro::StripBody::Create(veh_def));

  // Bullet world: no gravity (the adapters apply dry-mass gravity), no contacts.
  m.world.setGravity(btVector3(0, 0, 0));
  m.world.getSolverInfo().m_numIterations = scene.simulation.solver_iterations;
  const double U = scene.ship.speed_mps;

  // Ship body: heave and pitch free, surge at the constant speed U (linear factor 0 in x).
  const double ship_inertia = scene.ship.mass_kg * std::pow(scene.ship.pitch_gyradius_m, 2);
  const AddedMassSplit ship_split =
      SplitAddedMass(scene.ship.mass_kg, ship_inertia, ship_am, false);
  m.ship =
      MakePlanarBody(&m.marker, ship_split.bullet_mass_kg, ship_split.bullet_pitch_inertia_kgm2,
                     btVector3(0, 0, m.ship_eq_z), 0.0, btVector3(0, 0, 1));
  m.ship->setLinearVelocity(btVector3(U, 0, 0));

  // Vehicle: placed so the cable starts just short of taut, behind and below the towing point.
  const double body_mass = vd.mass_in_air_kg - vd.weight.mass_kg;
  const double body_inertia = body_mass * vd.pitch_gyradius_m * vd.pitch_gyradius_m;
  hydro::PlanarState veh0;
  veh0.position_W = {0.0, vd.initial_depth_m};
  veh0.pitch_rad = vd.initial_pitch_rad;
  const hydro::AddedMass veh_am = m.vehicle_model->AddedMassAt(veh0, rho);
  AddedMassSplit veh_split;
  try {
    veh_split = SplitAddedMass(body_mass, body_inertia, veh_am, true);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("vehicle.hull: ") + e.what());
  }
  {
    // What a numerical blow-up most likely means: the stiffest oscillator is the cable's axial
    // spring k on the vehicle's Bullet mass (with added mass); it needs ~50 steps a period.
    const double k = scene.cable.stiffness_Npm, dt = scene.simulation.dt_s;
    const double period = 2.0 * hydro::kPi * std::sqrt(veh_split.bullet_mass_kg / k);
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "the cable's axial spring (cable.stiffness = %.6g N/m on the vehicle's %.4g kg "
                  "with added mass) oscillates with a %.3g s period, which simulation.dt = %.3g s "
                  "resolves with %.0f steps; try simulation.dt <= %.3g s",
                  k, veh_split.bullet_mass_kg, period, dt, period / dt, period / 50.0);
    m.blowup_advice = period / dt < 50.0 ? buf : "try a smaller simulation.dt";
  }
  const Eigen::Vector2d p_s = Eigen::Vector2d(0.0, m.ship_eq_z) + scene.ship.towpoint_B;
  const Eigen::Vector2d attach_W = hydro::BodyToWorld(vd.initial_pitch_rad, vd.attach_B);
  const double chord = vd.initial_chord_ratio * scene.cable.length_m;
  const double dz = p_s.y() - (vd.initial_depth_m + attach_W.y());
  Require(std::abs(dz) < chord,
          "vehicle.initial_depth: the cable (cable.length × vehicle.initial_chord_ratio = " +
              std::to_string(chord) + " m) cannot reach that depth");
  const double x_t = p_s.x() - std::sqrt(chord * chord - dz * dz);
  const btVector3 veh_pos(x_t - attach_W.x(), 0, vd.initial_depth_m);
  m.vehicle =
      MakePlanarBody(&m.marker, veh_split.bullet_mass_kg, veh_split.bullet_pitch_inertia_kgm2,
                     veh_pos, vd.initial_pitch_rad, btVector3(1, 0, 1));
  m.vehicle->setLinearVelocity(btVector3(U, 0, 0));

  // Shifting weight on a slider whose axis points aft (its linear position is L).
  m.weight_neutral_B = {0.0, vd.weight.z_B_m};
  const double wr = 0.1;  // radius of gyration of the weight block itself [m]
  m.weight = MakePlanarBody(&m.marker, vd.weight.mass_kg, vd.weight.mass_kg * wr * wr,
                            BodyPointInWorld(*m.vehicle, m.weight_neutral_B), vd.initial_pitch_rad,
                            btVector3(1, 0, 1));
  m.weight->setLinearVelocity(btVector3(U, 0, 0));
  const btQuaternion aft(btVector3(0, 0, 1), hydro::kPi);
  const btTransform frame_in_vehicle(aft,
                                     btVector3(m.weight_neutral_B.x(), 0, m.weight_neutral_B.y()));
  const btTransform frame_in_weight(aft, btVector3(0, 0, 0));
  m.slider = std::make_unique<btSliderConstraint>(*m.vehicle, *m.weight, frame_in_vehicle,
                                                  frame_in_weight, true);
  m.slider->setLowerAngLimit(0.0);
  m.slider->setUpperAngLimit(0.0);

  for (btRigidBody* b : {m.ship.get(), m.vehicle.get(), m.weight.get()}) {
    m.world.addRigidBody(b, 0, 0);  // group and mask 0: no collisions at all
  }
  m.world.addConstraint(m.slider.get(), true);

  // Adapters, in the order Bullet will call them.
  const hydro::CatenaryParams cp = CatenaryParamsOf(scene);
  m.clock_action = std::make_unique<ClockAction>(&m.clock);
  m.ship_gravity =
      std::make_unique<GravityAction>(m.ship.get(), scene.ship.mass_kg, g, &m.impulses);
  m.vehicle_gravity = std::make_unique<GravityAction>(m.vehicle.get(), body_mass, g, &m.impulses);
  m.weight_gravity =
      std::make_unique<GravityAction>(m.weight.get(), vd.weight.mass_kg, g, &m.impulses);
  m.ship_hydro = std::make_unique<HydroBodyAction>(m.ship.get(), m.ship_model.get(), &m.waves,
                                                   &m.clock, ship_split, &m.impulses);
  if (ship_memory) {
    // One retardation kernel per distinct calm-water section of the level ship at its
    // equilibrium (a box has one), from the 2-D solver's b33(ω) (hydro/section_radiation.h).
    hydro::RetardationKernelSettings ks;
    ks.time_step_s = scene.simulation.dt_s;
    // The tables at half the panels and 24 frequencies (0.5 % in b33, a fifth of the cost:
    // a mesh hull has a table per distinct section; docs/performance.md).
    const hydro::CalmPiercingSections sections =
        m.ship_model->PiercingSectionsAt(m.ship_eq_z, kMemoryTablePanels);
    std::vector<hydro::RetardationKernel> kernels;
    for (const hydro::SectionContour& contour : sections.contours) {
      const hydro::SectionRadiationTable table =
          hydro::SectionRadiationTable::Create(contour, rho, g, {kMemoryTableFrequencies, 0.0});
      kernels.push_back(hydro::RetardationKernel::FromDamping(
          [&table](double w) { return table.At(w).b33; }, ks));
    }
    // A strip dry or fully submerged at rest (a gap in a mesh hull, a bulb) radiates nothing
    // in the linearised memory: the zero kernel.
    const int zero_kernel = static_cast<int>(kernels.size());
    kernels.push_back(hydro::RetardationKernel::FromDamping([](double) { return 0.0; }, ks));
    std::vector<int> strip_kernel;
    for (int k : sections.strip_section) strip_kernel.push_back(k < 0 ? zero_kernel : k);
    m.ship_hydro->UseRadiationMemory(std::move(kernels), strip_kernel);
  }
  m.vehicle_hydro = std::make_unique<HydroBodyAction>(m.vehicle.get(), m.vehicle_model.get(),
                                                      &m.waves, &m.clock, veh_split, &m.impulses);
  btActionInterface* cable_action = nullptr;
  if (scene.cable.model == CableModel::kLumped) {
    m.lumped =
        std::make_unique<LumpedCableAction>(m.ship.get(), scene.ship.towpoint_B, m.vehicle.get(),
                                            vd.attach_B, LumpedCableParamsOf(scene.cable, rho, g),
                                            &m.waves, &m.clock, scene.simulation.dt_s, &m.impulses);
    cable_action = m.lumped.get();
  } else {
    m.cable = std::make_unique<CatenaryCableAction>(m.ship.get(), scene.ship.towpoint_B,
                                                    m.vehicle.get(), vd.attach_B, cp, &m.impulses);
    cable_action = m.cable.get();
  }
  m.drive = std::make_unique<WeightDriveAction>(m.slider.get(), m.vehicle.get(), m.weight.get(),
                                                m.weight_neutral_B, scene.controller, vd.weight,
                                                &m.clock, scene.simulation.dt_s);
  for (btActionInterface* a : std::initializer_list<btActionInterface*>{
           m.clock_action.get(), m.ship_gravity.get(), m.vehicle_gravity.get(),
           m.weight_gravity.get(), m.ship_hydro.get(), m.vehicle_hydro.get(), cable_action,
           m.drive.get(), &m.impulses}) {
    m.world.addAction(a);
  }
  // Forces at t = 0 act over the first step, as every later step's do over the next.
  const double dt = scene.simulation.dt_s;
  for (btActionInterface* a : std::initializer_list<btActionInterface*>{
           m.ship_gravity.get(), m.vehicle_gravity.get(), m.weight_gravity.get(),
           m.ship_hydro.get(), m.vehicle_hydro.get(), cable_action, &m.impulses}) {
    a->updateAction(&m.world, dt);
  }
}

Simulation::~Simulation() = default;

StepStatus Simulation::Step() {
  Impl& m = *impl_;
  const double dt = m.scene.simulation.dt_s;
  m.world.stepSimulation(dt, 0, dt);
  ++m.step;
  // Keep the clock exact (no accumulation of round-off over 40 000 steps).
  m.clock.t_s = static_cast<double>(m.step) * dt;
  StepStatus st;
  if (m.cable && m.cable->failed()) {
    st.ok = false;
    st.message = m.cable->failure() + "; try a smaller simulation.dt";
    return st;
  }
  if (m.lumped && m.lumped->failed()) {
    st.ok = false;
    st.message = m.lumped->failure() + "; try a smaller simulation.dt";
    return st;
  }
  for (const auto& [name, body] :
       {std::pair{"ship", m.ship.get()}, std::pair{"vehicle", m.vehicle.get()},
        std::pair{"weight", m.weight.get()}}) {
    const btVector3& p = body->getCenterOfMassPosition();
    const btVector3& v = body->getLinearVelocity();
    const bool finite = std::isfinite(p.x()) && std::isfinite(p.z()) && std::isfinite(v.x()) &&
                        std::isfinite(v.z());
    // A blow-up: far from the water (10 km) or faster than anything towed moves (100 m/s).
    if (!finite || std::abs(p.z()) > 1e4 || v.length() > 100.0) {
      st.ok = false;
      char what[160];
      std::snprintf(what, sizeof what, "%s state %s at t = %.2f s", name,
                    !finite                 ? "became non-finite"
                    : std::abs(p.z()) > 1e4 ? "left the domain (|z| > 10 km)"
                                            : "blew up (speed > 100 m/s)",
                    m.clock.t_s);
      st.message = std::string(what) + ": " + m.blowup_advice;
      return st;
    }
  }
  return st;
}

Sample Simulation::CurrentSample() const {
  const Impl& m = *impl_;
  Sample s;
  s.t_s = m.clock.t_s;
  const hydro::PlanarState ship = ReadPlanarState(*m.ship);
  const hydro::PlanarState veh = ReadPlanarState(*m.vehicle);
  s.ship_heave_m = ship.position_W.y() - m.ship_eq_z;
  s.ship_pitch_deg = ship.pitch_rad * kRadToDeg;
  s.wave_at_ship_m = m.waves.Elevation(ship.position_W.x(), s.t_s);
  const btVector3 p_s = BodyPointInWorld(*m.ship, m.scene.ship.towpoint_B);
  s.towpoint_z_m = p_s.z();
  s.vehicle_x_m = veh.position_W.x() - p_s.x();
  s.vehicle_z_m = veh.position_W.y();
  s.vehicle_pitch_deg = veh.pitch_rad * kRadToDeg;
  s.weight_pos_m = m.drive->WeightPosition();
  const btVector3 r = m.weight->getCenterOfMassPosition() - m.vehicle->getCenterOfMassPosition();
  s.weight_moment_Nm = hydro::NoseUpMoment(
      {r.x(), r.z()}, {0.0, -m.scene.vehicle.weight.mass_kg * m.scene.simulation.gravity_mps2});
  const Eigen::Vector2d f = m.vehicle_hydro->last_forces().dynamic_force_W;
  s.vehicle_lift_N = f.y();
  s.vehicle_drag_N = -f.x();
  s.tension_towpoint_N =
      m.cable ? m.cable->last_solution().tension_top_N : m.lumped->tension_top_N();
  s.tension_vehicle_N =
      m.cable ? m.cable->last_solution().tension_bottom_N : m.lumped->tension_bottom_N();
  s.target_z_m = m.drive->target_z_m();
  s.weight_command_mps = m.drive->command_mps();
  return s;
}

double Simulation::time_s() const { return impl_->clock.t_s; }
const SceneDef& Simulation::scene() const { return impl_->scene; }
double Simulation::ship_equilibrium_z_m() const { return impl_->ship_eq_z; }
double Simulation::vehicle_volume_m3() const { return impl_->vehicle_model->Volume(); }
double Simulation::encounter_frequency_radps() const { return impl_->encounter; }

}  // namespace towsim
