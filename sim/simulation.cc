#include "towsim/sim/simulation.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <utility>
#include <vector>

#include "towsim/engine/adapters.h"
#include "towsim/engine/contact_free_bullet.h"
#include "towsim/hydro/attitude.h"
#include "towsim/hydro/frames.h"

namespace towsim {
namespace {

// 6-DOF: the slider's sweeps stop once no row's velocity error exceeds 1e-9 m/s (or rad/s), the
// square of which is Bullet's least-squares residual threshold. Free bodies' sweeps seldom
// repeat bit for bit (JointSolver's shortcut), and past this they only move round-off: 1e-9 m/s
// for a step of 0.01 s is 1e-11 m of the weight's path, which the joint's error correction
// removes at the next step. The planar model keeps Bullet's default 0 (all iterations): its
// bytes are the reference run's.
constexpr double kSliderResidualSquared = 1e-18;

constexpr double kRadToDeg = 180.0 / hydro::kPi;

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

// A free rigid body (simulation.motion: 6dof) with principal inertia `inertia_B` about its body
// axes, at `position` with pitch θ (nose up) and roll φ (starboard down).
std::unique_ptr<btRigidBody> MakeFreeBody(btCollisionShape* shape, double mass,
                                          const Eigen::Vector3d& inertia_B,
                                          const btVector3& position, double pitch_rad,
                                          double roll_rad = 0.0) {
  btRigidBody::btRigidBodyConstructionInfo info(
      mass, nullptr, shape, btVector3(inertia_B.x(), inertia_B.y(), inertia_B.z()));
  const Eigen::Quaterniond q = hydro::OrientationFromEuler({roll_rad, pitch_rad, 0.0});
  info.m_startWorldTransform = btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), position);
  auto body = std::make_unique<btRigidBody>(info);
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setDamping(0, 0);
  return body;
}

// The cable's pull f on the ship at its towing point: its world x and y force and its moment
// about z at the CG.
Eigen::Vector3d TowPullOn(const btRigidBody& ship, const btVector3& towpoint_B,
                          const Eigen::Vector3d& f) {
  const btVector3 p = BodyPointInTowsim(ship, towpoint_B);
  const btVector3 g = ship.getCenterOfMassPosition();
  const Eigen::Vector3d m = Eigen::Vector3d(p.x() - g.x(), p.y() - g.y(), p.z() - g.z()).cross(f);
  return {f.x(), f.y(), m.z()};
}

// The ship's steady hydrodynamic forces at the start (world x, y and the moment about z at its
// CG): those of its start pose and velocity in the current, without the waves, whose force at
// t = 0 is a snapshot of a first-order force (their mean is fed forward).
Eigen::Vector3d InitialShipDisturbance(const SystemModel& sm, const btRigidBody& ship) {
  SceneDef calm_scene = sm.scene;
  calm_scene.waves.enabled = false;
  const hydro::DirectionalSea calm = Sea3Of(calm_scene);
  hydro::DirectionalSea::Column column;
  const hydro::StripForces3 hydro = sm.ship_hull->Forces(ReadRigidState(ship), calm, 0.0, &column);
  return {hydro.total.force_W.x(), hydro.total.force_W.y(), hydro.total.moment_W.z()};
}

}  // namespace

struct Simulation::Impl {
  std::shared_ptr<const SystemModel> model;
  long step = 0;
  StepStatus failed;  // the first failure, kept
  SimClock clock;

  // Bullet world (declaration order = construction order; destroyed in reverse).
  ContactFreeBullet<JointSolver> bullet;
  ContactFreeWorld& world = bullet.world;
  btSphereShape marker{0.05};
  std::unique_ptr<btRigidBody> ship, vehicle, weight;
  std::unique_ptr<btSliderConstraint> slider;

  std::unique_ptr<ClockAction> clock_action;
  std::unique_ptr<GravityAction> ship_gravity, vehicle_gravity, weight_gravity;
  std::unique_ptr<HydroBodyAction> ship_hydro, vehicle_hydro;     // planar
  std::unique_ptr<HydroBodyAction3> ship_hydro3, vehicle_hydro3;  // 6dof
  std::unique_ptr<TrackAutopilotAction> autopilot;                // 6dof
  std::unique_ptr<CatenaryCableAction> cable;                     // cable.model: catenary
  std::unique_ptr<LumpedCableAction> lumped;                      // cable.model: lumped
  // The lumped cable's nodes in x–z (its 3-D nodes' x and z), filled by LumpedCableNodes_W.
  mutable std::vector<Eigen::Vector2d> lumped_nodes_xz;
  std::unique_ptr<WeightDriveAction> drive;
  ImpulseBuffer impulses;

  ~Impl() {
    for (btActionInterface* a : std::initializer_list<btActionInterface*>{
             clock_action.get(), ship_gravity.get(), vehicle_gravity.get(), weight_gravity.get(),
             ship_hydro.get(), vehicle_hydro.get(), ship_hydro3.get(), vehicle_hydro3.get(),
             cable.get(), lumped.get(), autopilot.get(), drive.get(), &impulses}) {
      if (a) world.removeAction(a);
    }
    if (slider) world.removeConstraint(slider.get());
    for (btRigidBody* b : {ship.get(), vehicle.get(), weight.get()}) {
      if (b) world.removeRigidBody(b);
    }
  }
};

Simulation::Simulation(const SceneDef& scene) : Simulation(BuildSystemModel(scene)) {}

Simulation::Simulation(std::shared_ptr<const SystemModel> model) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.model = std::move(model);
  const SystemModel& sm = *m.model;
  const SceneDef& scene = sm.scene;
  const VehicleDef& vd = scene.vehicle;
  const double g = scene.simulation.gravity_mps2;
  const double dt = scene.simulation.dt_s;
  const double U = scene.ship.speed_mps;

  // Bullet world: no gravity (the adapters apply dry-mass gravity), no contacts.
  m.world.setGravity(btVector3(0, 0, 0));
  m.world.getSolverInfo().m_numIterations = scene.simulation.solver_iterations;
  if (scene.simulation.motion == Motion::kSixDof) {
    m.world.getSolverInfo().m_leastSquaresResidualThreshold = kSliderResidualSquared;
  }

  const bool six_dof = scene.simulation.motion == Motion::kSixDof;
  const ShipDef& sd = scene.ship;
  const btVector3 ship_start(0, 0, sm.ship_equilibrium_z_m + sd.initial_heave_m);
  const btVector3 vehicle_start(sm.vehicle_start_W.x(), sm.vehicle_start_y_m,
                                sm.vehicle_start_W.y());
  // The cable's two ends in their bodies' frames (x_B, y_B, z_B).
  const btVector3 towpoint_B = BodyPoint(sd.towpoint_B, sd.towpoint_y_B_m);
  const btVector3 attach_B = BodyPoint(scene.vehicle.attach_B, scene.vehicle.attach_y_B_m);
  const double wr = 0.1;  // radius of gyration of the weight block itself [m]
  if (six_dof) {
    // Free rigid bodies: Bullet's mass and inertia hold the 6-DOF split's implicit added mass.
    m.ship = MakeFreeBody(&m.marker, sm.ship_split6.bullet_mass_kg, sm.ship_split6.bullet_inertia_B,
                          ship_start, sd.initial_pitch_rad, sd.initial_roll_rad);
    m.vehicle =
        MakeFreeBody(&m.marker, sm.vehicle_split6.bullet_mass_kg,
                     sm.vehicle_split6.bullet_inertia_B, vehicle_start, vd.initial_pitch_rad);
    m.weight = MakeFreeBody(
        &m.marker, vd.weight.mass_kg, Eigen::Vector3d::Constant(vd.weight.mass_kg * wr * wr),
        BodyPointInTowsim(*m.vehicle, sm.weight_neutral_B), vd.initial_pitch_rad);
  } else {
    // Ship body: heave and pitch free, surge at the constant speed U (linear factor 0 in x).
    m.ship = MakePlanarBody(&m.marker, sm.ship_split.bullet_mass_kg,
                            sm.ship_split.bullet_pitch_inertia_kgm2, ship_start,
                            sd.initial_pitch_rad, btVector3(0, 0, 1));
    // Vehicle, at its start behind and below the towing point.
    m.vehicle = MakePlanarBody(&m.marker, sm.vehicle_split.bullet_mass_kg,
                               sm.vehicle_split.bullet_pitch_inertia_kgm2, vehicle_start,
                               vd.initial_pitch_rad, btVector3(1, 0, 1));
    // Shifting weight on a slider whose axis points aft (its linear position is L).
    m.weight = MakePlanarBody(&m.marker, vd.weight.mass_kg, vd.weight.mass_kg * wr * wr,
                              BodyPointInTowsim(*m.vehicle, sm.weight_neutral_B),
                              vd.initial_pitch_rad, btVector3(1, 0, 1));
  }
  m.ship->setLinearVelocity(btVector3(U, 0, 0));
  // ship.surge: imposed holds x at the speed U exactly (linear factor 0 along x).
  if (six_dof && scene.ship.surge == SurgeModel::kImposed) {
    m.ship->setLinearFactor(btVector3(0, 1, 1));
  }
  m.vehicle->setLinearVelocity(btVector3(U, 0, 0));
  m.weight->setLinearVelocity(btVector3(U, 0, 0));
  const btQuaternion aft(btVector3(0, 0, 1), hydro::kPi);
  const btTransform frame_in_vehicle(
      aft, btVector3(sm.weight_neutral_B.x(), 0, sm.weight_neutral_B.y()));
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
  m.clock_action = std::make_unique<ClockAction>(&m.clock, dt);
  m.ship_gravity =
      std::make_unique<GravityAction>(m.ship.get(), scene.ship.mass_kg, g, &m.impulses);
  m.vehicle_gravity =
      std::make_unique<GravityAction>(m.vehicle.get(), sm.vehicle_body_mass_kg, g, &m.impulses);
  m.weight_gravity =
      std::make_unique<GravityAction>(m.weight.get(), vd.weight.mass_kg, g, &m.impulses);
  btActionInterface* ship_hydro = nullptr;
  btActionInterface* vehicle_hydro = nullptr;
  if (six_dof) {
    m.ship_hydro3 = std::make_unique<HydroBodyAction3>(m.ship.get(), sm.ship_hull.get(), &sm.sea3,
                                                       &m.clock, sm.ship_split6, &m.impulses);
    if (sm.ship_memory) {
      m.ship_hydro3->UseRadiationMemory(*sm.ship_memory);
    }
    m.vehicle_hydro3 = std::make_unique<HydroBodyAction3>(
        m.vehicle.get(), sm.vehicle_hull.get(), &sm.sea3, &m.clock, sm.vehicle_split6, &m.impulses);
    ship_hydro = m.ship_hydro3.get();
    vehicle_hydro = m.vehicle_hydro3.get();
  } else {
    m.ship_hydro = std::make_unique<HydroBodyAction>(m.ship.get(), sm.ship_hull.get(), &sm.sea,
                                                     &m.clock, sm.ship_split, &m.impulses);
    if (sm.ship_memory) {
      m.ship_hydro->UseRadiationMemory(*sm.ship_memory);
    }
    m.vehicle_hydro = std::make_unique<HydroBodyAction>(
        m.vehicle.get(), sm.vehicle_hull.get(), &sm.sea, &m.clock, sm.vehicle_split, &m.impulses);
    ship_hydro = m.ship_hydro.get();
    vehicle_hydro = m.vehicle_hydro.get();
  }
  btActionInterface* cable_action = nullptr;
  if (scene.cable.model == CableModel::kLumped) {
    m.lumped = std::make_unique<LumpedCableAction>(m.ship.get(), towpoint_B, m.vehicle.get(),
                                                   attach_B, sm.lumped, &sm.sea, &m.clock, dt,
                                                   &m.impulses, six_dof ? &sm.sea3 : nullptr);
    cable_action = m.lumped.get();
  } else {
    m.cable = std::make_unique<CatenaryCableAction>(m.ship.get(), towpoint_B, m.vehicle.get(),
                                                    attach_B, sm.catenary, &m.impulses);
    cable_action = m.cable.get();
  }
  if (six_dof) {
    // The mean track: course +x at U from x = 0, held in surge, sway and yaw.
    const Eigen::Matrix<double, 6, 6>& A = sm.ship_added_mass6.matrix;
    TrackAutopilotSettings ap;
    ap.speed_mps = U;
    ap.time_constant_s = scene.ship.autopilot_time_constant_s;
    ap.heading_time_constant_s = scene.ship.heading_time_constant_s;
    ap.surge_mass_kg = scene.ship.mass_kg + A(0, 0);
    ap.sway_mass_kg = scene.ship.mass_kg + A(1, 1);
    ap.yaw_inertia_kgm2 = sm.ship_inertia_B.z() + A(5, 5);
    ap.initial_disturbance = InitialShipDisturbance(sm, *m.ship);
    ap.calm_load = sm.ship_calm_load;
    ap.wave_mean_load = sm.ship_wave_mean_load;
    ap.wave_ramp_s = sm.wave_ramp_s;
    ap.encounter_frequency_radps = sm.encounter_frequency_radps;
    const btRigidBody* ship = m.ship.get();
    const CatenaryCableAction* cable = m.cable.get();
    const LumpedCableAction* lumped = m.lumped.get();
    const btVector3 towpoint = towpoint_B;
    m.autopilot = std::make_unique<TrackAutopilotAction>(
        m.ship.get(), ap, &m.clock, &m.impulses, [ship, cable, lumped, towpoint] {
          return TowPullOn(
              *ship, towpoint,
              cable ? cable->last_solution3d().force_on_top_N : lumped->state().force_on_top_N);
        });
  }
  m.drive =
      std::make_unique<WeightDriveAction>(m.slider.get(), m.vehicle.get(), m.weight.get(),
                                          sm.weight_neutral_B, sm.drive, &m.clock, dt, &m.impulses);
  for (btActionInterface* a : std::initializer_list<btActionInterface*>{
           m.clock_action.get(), m.ship_gravity.get(), m.vehicle_gravity.get(),
           m.weight_gravity.get(), ship_hydro, vehicle_hydro, cable_action, m.autopilot.get(),
           m.drive.get(), &m.impulses}) {
    if (a) m.world.addAction(a);
  }
  // Forces at t = 0 act over the first step, as every later step's do over the next.
  if (six_dof) {
    PrimeForces(&m.world,
                {m.ship_gravity.get(), m.vehicle_gravity.get(), m.weight_gravity.get(), ship_hydro,
                 vehicle_hydro, cable_action, m.autopilot.get()},
                &m.impulses, dt);
  } else {
    PrimeForces(&m.world,
                {m.ship_gravity.get(), m.vehicle_gravity.get(), m.weight_gravity.get(), ship_hydro,
                 vehicle_hydro, cable_action},
                &m.impulses, dt);
  }
}

Simulation::~Simulation() = default;

StepStatus Simulation::Step() {
  Impl& m = *impl_;
  if (!m.failed.ok()) return m.failed;
  const double dt = m.model->scene.simulation.dt_s;
  m.drive->PrepareStep();  // controller.mode external: the caller's command for this step
  m.world.stepSimulation(dt, 0, dt);
  ++m.step;
  StepStatus st;
  st.t_s = m.clock.t_s;
  if (m.cable && m.cable->failed()) st.failure = StepFailure::kCableSolve;
  if (m.lumped && m.lumped->failed()) st.failure = StepFailure::kCableNonFinite;
  if (m.drive->failed()) st.failure = StepFailure::kDriveStep;
  for (const auto& [name, body] :
       {std::pair{"ship", m.ship.get()}, std::pair{"vehicle", m.vehicle.get()},
        std::pair{"weight", m.weight.get()}}) {
    if (!st.ok()) break;
    const btVector3& p = body->getCenterOfMassPosition();
    const btVector3& v = body->getLinearVelocity();
    const bool finite = std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()) &&
                        std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
    // A blow-up: far from the water (10 km) or faster than anything towed moves (100 m/s).
    if (!finite) {
      st.failure = StepFailure::kBodyNonFinite;
    } else if (std::abs(p.z()) > 1e4) {
      st.failure = StepFailure::kBodyLeftDomain;
    } else if (v.length() > 100.0) {
      st.failure = StepFailure::kBodyTooFast;
    }
    if (!st.ok()) st.body = name;
  }
  if (!st.ok()) m.failed = st;
  return st;
}

std::string Simulation::FailureMessage(const StepStatus& st) const {
  const Impl& m = *impl_;
  switch (st.failure) {
    case StepFailure::kNone:
      return "";
    case StepFailure::kCableSolve:
      return m.cable->failure() + "; try a smaller simulation.dt";
    case StepFailure::kCableNonFinite:
      return m.lumped->failure() + "; try a smaller simulation.dt";
    case StepFailure::kDriveStep:
      return m.drive->failure();
    case StepFailure::kBodyNonFinite:
    case StepFailure::kBodyLeftDomain:
    case StepFailure::kBodyTooFast:
      break;
  }
  const char* what = st.failure == StepFailure::kBodyNonFinite    ? "became non-finite"
                     : st.failure == StepFailure::kBodyLeftDomain ? "left the domain (|z| > 10 km)"
                                                                  : "blew up (speed > 100 m/s)";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s state %s at t = %.2f s", st.body, what, st.t_s);
  return std::string(buf) + ": " + m.model->blowup_advice;
}

Sample Simulation::CurrentSample() const {
  const Impl& m = *impl_;
  const SceneDef& scene = m.model->scene;
  Sample s;
  s.t_s = m.clock.t_s;
  const btVector3 p_s =
      BodyPointInTowsim(*m.ship, BodyPoint(scene.ship.towpoint_B, scene.ship.towpoint_y_B_m));
  s.towpoint_z_m = p_s.z();
  s.weight_pos_m = m.drive->WeightPosition();
  const btVector3 r = m.weight->getCenterOfMassPosition() - m.vehicle->getCenterOfMassPosition();
  const double weight_N = scene.vehicle.weight.mass_kg * scene.simulation.gravity_mps2;
  if (m.ship_hydro3) {
    // Six degrees of freedom: attitudes as Euler angles (hydro/attitude.h), positions in 3-D.
    const hydro::RigidState ship = ReadRigidState(*m.ship);
    const hydro::RigidState veh = ReadRigidState(*m.vehicle);
    const hydro::EulerAngles a_ship = hydro::EulerFromOrientation(ship.orientation);
    const hydro::EulerAngles a_veh = hydro::EulerFromOrientation(veh.orientation);
    s.ship_heave_m = ship.position_W.z() - m.model->ship_equilibrium_z_m;
    s.ship_pitch_deg = a_ship.pitch_rad * kRadToDeg;
    s.wave_at_ship_m = m.model->sea3.Elevation(ship.position_W.x(), ship.position_W.y(), s.t_s);
    s.vehicle_x_m = veh.position_W.x() - p_s.x();
    s.vehicle_z_m = veh.position_W.z();
    s.vehicle_pitch_deg = a_veh.pitch_rad * kRadToDeg;
    // The weight's gravity about O_2, nose up: about −y_B.
    const Eigen::Vector3d m_w =
        Eigen::Vector3d(r.x(), r.y(), r.z()).cross(Eigen::Vector3d(0.0, 0.0, -weight_N));
    s.weight_moment_Nm = -m_w.dot(veh.orientation * Eigen::Vector3d::UnitY());
    const Eigen::Vector3d f = m.vehicle_hydro3->last_forces().dynamic_force_W;
    s.vehicle_lift_N = f.z();
    s.vehicle_drag_N = -f.x();
    s.ship_x_m = ship.position_W.x();
    s.ship_y_m = ship.position_W.y();
    s.ship_roll_deg = a_ship.roll_rad * kRadToDeg;
    s.ship_yaw_deg = a_ship.yaw_rad * kRadToDeg;
    s.vehicle_y_m = veh.position_W.y() - p_s.y();
    s.vehicle_roll_deg = a_veh.roll_rad * kRadToDeg;
    s.vehicle_yaw_deg = a_veh.yaw_rad * kRadToDeg;
  } else {
    const hydro::PlanarState ship = ReadPlanarState(*m.ship);
    const hydro::PlanarState veh = ReadPlanarState(*m.vehicle);
    s.ship_heave_m = ship.position_W.y() - m.model->ship_equilibrium_z_m;
    s.ship_pitch_deg = ship.pitch_rad * kRadToDeg;
    s.wave_at_ship_m = m.model->sea.Elevation(ship.position_W.x(), s.t_s);
    s.vehicle_x_m = veh.position_W.x() - p_s.x();
    s.vehicle_z_m = veh.position_W.y();
    s.vehicle_pitch_deg = veh.pitch_rad * kRadToDeg;
    s.weight_moment_Nm = hydro::NoseUpMoment({r.x(), r.z()}, {0.0, -weight_N});
    const Eigen::Vector2d f = m.vehicle_hydro->last_forces().dynamic_force_W;
    s.vehicle_lift_N = f.y();
    s.vehicle_drag_N = -f.x();
    s.ship_x_m = ship.position_W.x();
  }
  s.tension_towpoint_N =
      m.cable ? m.cable->last_solution().tension_top_N : m.lumped->tension_top_N();
  s.tension_vehicle_N =
      m.cable ? m.cable->last_solution().tension_bottom_N : m.lumped->tension_bottom_N();
  s.target_z_m = m.drive->target_z_m();
  s.weight_command_mps = m.drive->command_mps();
  s.measured_z_m = m.drive->measured_z_m();
  return s;
}

BodyState Simulation::StateOf(Body body) const {
  const Impl& m = *impl_;
  const btRigidBody& b = body == Body::kShip      ? *m.ship
                         : body == Body::kVehicle ? *m.vehicle
                                                  : *m.weight;
  const auto v3 = [](const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
  const btQuaternion q = b.getOrientation();
  BodyState s;
  s.position_m = v3(b.getCenterOfMassPosition());
  s.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  s.velocity_mps = v3(b.getLinearVelocity());
  s.angular_velocity_radps = v3(b.getAngularVelocity());
  return s;
}

void Simulation::Kick(Body body, const Eigen::Vector3d& dv_mps, const Eigen::Vector3d& dw_radps) {
  Impl& m = *impl_;
  const btVector3 dv(dv_mps.x(), dv_mps.y(), dv_mps.z());
  const btVector3 dw(dw_radps.x(), dw_radps.y(), dw_radps.z());
  // Through each body's linear and angular factors: the planar model's bodies stay planar.
  const auto kick = [](btRigidBody& b, const btVector3& v, const btVector3& w) {
    b.setLinearVelocity(b.getLinearVelocity() + v * b.getLinearFactor());
    b.setAngularVelocity(b.getAngularVelocity() + w * b.getAngularFactor());
  };
  btRigidBody& b = body == Body::kShip ? *m.ship : body == Body::kVehicle ? *m.vehicle : *m.weight;
  kick(b, dv, dw);
  if (body == Body::kVehicle) {
    const btVector3 r = m.weight->getCenterOfMassPosition() - m.vehicle->getCenterOfMassPosition();
    kick(*m.weight, dv + dw.cross(r), dw);
  }
}

CableEndForces Simulation::CableForces() const {
  const Impl& m = *impl_;
  CableEndForces f;
  if (m.cable) {
    f.on_ship_N = m.cable->last_solution3d().force_on_top_N;
    f.on_vehicle_N = m.cable->last_solution3d().force_on_bottom_N;
  } else {
    f.on_ship_N = m.lumped->state().force_on_top_N;
    f.on_vehicle_N = m.lumped->state().force_on_bottom_N;
  }
  return f;
}

void Simulation::SetWeightCommand(double mps) {
  if (impl_->model->drive.mode != ControllerMode::kExternal) {
    throw std::logic_error(
        "Simulation::SetWeightCommand: the scene's controller.mode is pid; set controller.mode: "
        "external to command the weight");
  }
  impl_->drive->SetExternalCommand(mps);
}

double Simulation::time_s() const { return impl_->clock.t_s; }

std::span<const Eigen::Vector2d> Simulation::LumpedCableNodes_W() const {
  if (!impl_->lumped) return {};
  // The interface is planar: x and z of the 3-D nodes (sized once, then overwritten in place).
  const std::vector<Eigen::Vector3d>& nodes = impl_->lumped->state().position_W;
  std::vector<Eigen::Vector2d>& xz = impl_->lumped_nodes_xz;
  xz.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) xz[i] = {nodes[i].x(), nodes[i].z()};
  return xz;
}

std::span<const Eigen::Vector3d> Simulation::LumpedCableNodes3_W() const {
  if (!impl_->lumped) return {};
  return impl_->lumped->state().position_W;
}

const SystemModel& Simulation::model() const { return *impl_->model; }

}  // namespace towsim
