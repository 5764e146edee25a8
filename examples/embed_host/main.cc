// A game's own Bullet world with towsim inside it: y up, forward −z, gravity on for the game's
// quay and crates, a 60 Hz frame loop with Bullet substeps of 1/200 s. In it, a ship-like box
// sails at 5 kn through head waves, heaving and pitching freely, and tows a submerged vehicle on
// an elastic catenary; a shifting weight on a slider trims the vehicle to the depths of a
// schedule. The bodies and gains are those of the reference scene (scenes/paper_head_waves.yaml).
// Walk-through: docs/embedding.md. Prints a few lines; exits 1 if the physics is off.
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <initializer_list>
#include <memory>
#include <string>

#include "towsim/engine/adapters.h"

using namespace towsim;

namespace {

// The game's axes: y up, forward −z (where an OpenGL-style camera looks). A game body at the
// identity orientation points its bow along −z; towsim's plane is the game's y–z plane.
const btVector3 kUp(0, 1, 0), kForward(0, 0, -1);
// towsim's view of the game's axes (x forward, z up, y = z × x), given once, on the buffer.
const HostFrame kGameFrame = HostFrame::FromAxes(kForward, kUp);
// Bullet's linear and angular factors are per game axis, 1 free and 0 locked (a −1 would reverse
// every impulse along that axis); HostFrame::Factor turns towsim's into the game's: towsim
// bodies move in the plane of up and forward and pitch about the axis across.
const btVector3 kInPlane = kGameFrame.Factor(btVector3(1, 0, 1));
const btVector3 kPitchAxis = kGameFrame.Factor(btVector3(0, 1, 0));
const btVector3 kHeaveOnly = kGameFrame.Factor(btVector3(0, 0, 1));
// g as a btScalar, as the world's gravity is: one g for the world and every adapter, exactly, in
// either precision.
const double kG = btScalar(9.80665);
constexpr double kRho = 1025.0;
constexpr double kSpeed = 2.572;  // 5 kn
// Bullet's fixed substep, as a btScalar: the very value Bullet steps by in either precision.
const btScalar kFrame = btScalar(1.0 / 60.0), kSubstep = btScalar(1.0 / 200.0);
constexpr int kMaxSubsteps = 4;  // 1/60 s is 3.33 substeps; Bullet carries the remainder over

// A point given in towsim's (forward, up) coordinates, in the game's axes. Also a body-local
// point: a game body's local axes are the game's.
btVector3 GamePoint(double forward_m, double up_m) { return kForward * forward_m + kUp * up_m; }

// A towsim body. Bullet's mass and inertia are the split's (dry + added mass), so the world's
// gravity is off for it (GravityAction weighs the dry mass). It moves along `linear` only,
// pitches about the game's x (towsim's y) only, collides with nothing (group and mask 0) and
// starts at the ship's speed. It may keep Bullet's default activation: the ImpulseBuffer wakes
// every body it pushes, so none falls asleep.
btRigidBody* AddTowsimBody(btDiscreteDynamicsWorld& world, std::unique_ptr<btRigidBody>& holder,
                           btCollisionShape* shape, double mass, double inertia,
                           const btVector3& at, const btVector3& linear) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape,
                                                btVector3(inertia, inertia, inertia));
  info.m_startWorldTransform.setOrigin(at);
  holder = std::make_unique<btRigidBody>(info);
  holder->setFlags(holder->getFlags() | BT_DISABLE_WORLD_GRAVITY);
  holder->setLinearFactor(linear);
  holder->setAngularFactor(kPitchAxis);
  holder->setLinearVelocity(kForward * kSpeed);
  world.addRigidBody(holder.get(), 0, 0);
  return holder.get();
}

int Run() {
  // --- The game's world and towsim's view of its axes ----------------------------------------
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btBoxShape quay_shape(btVector3(5, 1, 10)), crate_shape(btVector3(0.5, 0.5, 0.5));
  btSphereShape marker(0.05);  // towsim bodies need a shape to be in the world; never collide
  // The bodies outlive the world (declared before it), which touches them when it goes.
  std::unique_ptr<btRigidBody> quay, crates[2], ship_body, vehicle_body, weight_body;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(-kUp * kG);  // for the game's bodies; must be the g towsim's adapters use
  const HostFrame& frame = kGameFrame;

  // The game's own bodies: a quay whose top is 1 m above the water, two crates dropped on it.
  btRigidBody::btRigidBodyConstructionInfo quay_info(0.0, nullptr, &quay_shape);
  quay_info.m_startWorldTransform.setOrigin(btVector3(15, 0, 0));
  quay = std::make_unique<btRigidBody>(quay_info);
  world.addRigidBody(quay.get());
  for (int i = 0; i < 2; ++i) {
    btVector3 inertia;
    crate_shape.calculateLocalInertia(20.0, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(20.0, nullptr, &crate_shape, inertia);
    info.m_startWorldTransform.setOrigin(btVector3(13.0 + 3 * i, 1.6, -2.0 * i));
    crates[i] = std::make_unique<btRigidBody>(info);
    world.addRigidBody(crates[i].get());
  }

  // --- The sea and towsim's bodies -----------------------------------------------------------
  hydro::RegularWaveSettings ws;  // head waves, 0.5 m high and 36 m long
  ws.height_m = 0.5;
  ws.length_m = 36.0;
  ws.gravity_mps2 = kG;
  const hydro::RegularWave waves = hydro::RegularWave::Create(ws);

  // The ship: a 9 x 2 x 2.09 m box of 3868 kg, its centre of mass 0.8 m above the keel.
  hydro::StripBodyDef ship_def;
  ship_def.length_m = 9.0;
  ship_def.beam_m = 2.0;
  ship_def.height_m = 2.09;
  ship_def.hull_center_B = {0.0, 0.245};
  ship_def.strips = 36;
  ship_def.radiation_frequency_radps = waves.encounter_frequency_radps(kSpeed);
  const double ship_mass = 3867.97, ship_inertia = ship_mass * 2.25 * 2.25;
  const hydro::StripBody bare_ship = hydro::StripBody::Create(ship_def);
  const double ship_z0 = bare_ship.FloatingHeave(ship_mass, kRho);  // Archimedes, calm water
  // The keel's depth at midship with the centre of mass at height z.
  const auto draft_at = [&](double z) {
    return ship_def.height_m / 2 - ship_def.hull_center_B.y() - z;
  };
  // The piercing sections' a33, b33 and diffraction from the 2-D radiation solver.
  const hydro::StripBody ship_model = bare_ship.WithSectionRadiation(ship_z0, kRho, kG);
  hydro::PlanarState ship0;
  ship0.position_W = {0.0, ship_z0};
  // surge_free = false: the ship's surge is imposed (below), so no surge added mass.
  const AddedMassSplit ship_split =
      SplitAddedMass(ship_mass, ship_inertia, ship_model.AddedMassAt(ship0, kRho), false);
  // The trick for a ship at a given speed that heaves and pitches freely: linear factor 0
  // along the forward axis (and across), with the forward velocity set. No impulse can then
  // change its surge (Bullet multiplies every impulse by the factor); heave and pitch are free.
  btRigidBody* ship =
      AddTowsimBody(world, ship_body, &marker, ship_split.bullet_mass_kg,
                    ship_split.bullet_pitch_inertia_kgm2, GamePoint(0, ship_z0), kHeaveOnly);

  // The vehicle: an ellipsoid with a wing and a tail, with its shifting weight 7.16 kg heavier
  // than the water it displaces.
  hydro::StripBodyDef veh_def;
  veh_def.shape = hydro::HullShape::kEllipsoid;
  veh_def.length_m = 1.971;
  veh_def.beam_m = veh_def.height_m = 0.42;
  veh_def.hull_center_B = {0.0, 0.1};
  veh_def.crossflow_drag_coefficient = 1.2;
  veh_def.axial_drag_coefficient = 0.6;
  veh_def.axial_reference_area_m2 = 0.3;
  veh_def.surge_added_mass_coefficient = 0.06;
  for (const double area : {1.2, 0.1}) {  // the wing, then the tail
    hydro::LiftingSurfaceDef s;
    s.area_m2 = area;
    s.span_m = 1.24;
    s.center_B = {area > 1 ? -0.05 : -0.85, 0.0};
    s.incidence_rad = area > 1 ? -0.3 * hydro::kPi / 180.0 : 0.0;
    s.zero_lift_drag = 0.02;
    s.stall_angle_rad = 20.0 * hydro::kPi / 180.0;
    veh_def.surfaces.push_back(s);
  }
  const hydro::StripBody veh_model = hydro::StripBody::Create(veh_def);
  const double weight_mass = 15.0;  // the shifting weight, a body of its own
  const double veh_mass = kRho * veh_model.Volume() + 7.16 - weight_mass;
  const double veh_inertia = veh_mass * 0.5 * 0.5;
  hydro::PlanarState veh0;
  veh0.position_W = {0.0, -15.5};
  const AddedMassSplit veh_split =
      SplitAddedMass(veh_mass, veh_inertia, veh_model.AddedMassAt(veh0, kRho), true);

  // The tow cable, 26.5 m, k = 10 kN/m, 0.02 kg/m; the vehicle starts 15.5 m down, behind the
  // ship's stern with the cable just short of taut.
  hydro::CatenaryParams cable;
  cable.unstretched_length_m = 26.5;
  cable.axial_stiffness_N = 1e4 * cable.unstretched_length_m;
  cable.weight_per_length_N_per_m = 0.02 * kG;
  const Eigen::Vector2d towpoint_B(-4.5, -0.69), attach_B(0.2, 0.4), neutral_B(0.0, -0.1);
  const double chord = 0.995 * cable.unstretched_length_m;
  const double dz = ship_z0 + towpoint_B.y() - (veh0.position_W.y() + attach_B.y());
  const double veh_x = towpoint_B.x() - std::sqrt(chord * chord - dz * dz) - attach_B.x();
  btRigidBody* vehicle =
      AddTowsimBody(world, vehicle_body, &marker, veh_split.bullet_mass_kg,
                    veh_split.bullet_pitch_inertia_kgm2, GamePoint(veh_x, -15.5), kInPlane);
  btRigidBody* weight =  // its own radius of gyration 0.1 m
      AddTowsimBody(world, weight_body, &marker, weight_mass, weight_mass * 0.1 * 0.1,
                    BodyPointInHost(*vehicle, neutral_B, frame), kInPlane);
  // The weight's slider: its axis (the x of its frames) points aft, along the game's +z.
  const btQuaternion aft = shortestArcQuat(btVector3(1, 0, 0), -kForward);
  btSliderConstraint slider(*vehicle, *weight,
                            btTransform(aft, GamePoint(neutral_B.x(), neutral_B.y())),
                            btTransform(aft, btVector3(0, 0, 0)), true);
  slider.setLowerAngLimit(0.0);
  slider.setUpperAngLimit(0.0);
  world.addConstraint(&slider, true);

  // --- towsim's adapters, in the order Bullet calls them --------------------------------------
  SimClock clock;
  ClockAction clock_action(&clock, kSubstep);  // first: the clock's one writer
  ImpulseBuffer impulses(frame);               // the game's axes, given once; added last
  GravityAction ship_gravity(ship, ship_split.dry_mass_kg, kG, &impulses);
  GravityAction veh_gravity(vehicle, veh_split.dry_mass_kg, kG, &impulses);
  GravityAction weight_gravity(weight, weight_mass, kG, &impulses);
  HydroBodyAction ship_hydro(ship, &ship_model, &waves, &clock, ship_split, &impulses);
  HydroBodyAction veh_hydro(vehicle, &veh_model, &waves, &clock, veh_split, &impulses);
  CatenaryCableAction tow(ship, towpoint_B, vehicle, attach_B, cable, &impulses);
  // The paper's depth PID, eq. (10). Its gains are per control period, so they hold for the
  // paper's 0.01 s: 2 substeps here. (A 1/240 s substep would make it 2.4: the constructor
  // throws, since rounding it to 2 or 3 substeps would change the controller.) The period and
  // the step are btScalars, rounded as Bullet rounds its step, in either precision.
  WeightDriveSettings drive_settings;
  drive_settings.kp = -0.045;
  drive_settings.ki = -0.000015;
  drive_settings.kd = -8.5;
  drive_settings.period_s = btScalar(0.01);
  drive_settings.schedule = {{40.0, -14.5}, {100.0, -17.0}};  // free towing until 40 s
  WeightDriveAction drive(&slider, vehicle, weight, neutral_B, drive_settings, &clock, kSubstep,
                          &impulses);
  const std::initializer_list<btActionInterface*> actions = {
      &clock_action, &ship_gravity, &veh_gravity, &weight_gravity, &ship_hydro,
      &veh_hydro,    &tow,          &drive,       &impulses};
  for (btActionInterface* a : actions) world.addAction(a);
  // towsim owns no Bullet object: the host removes what it added before the world goes.
  const auto remove_all = [&] {
    for (btActionInterface* a : actions) world.removeAction(a);
    world.removeConstraint(&slider);
    for (btRigidBody* b : {quay.get(), crates[0].get(), crates[1].get(), ship, vehicle, weight}) {
      world.removeRigidBody(b);
    }
  };
  // Bullet calls actions after it integrates: prime the forces at t = 0 for the first substep.
  // (Not the clock, which stays at 0, nor the drive, which pushes nothing and counts substeps.)
  PrimeForces(&world, {&ship_gravity, &veh_gravity, &weight_gravity, &ship_hydro, &veh_hydro, &tow},
              &impulses, kSubstep);

  // Bullet's mass of the ship includes its heave added mass. A game's own contact response (the
  // player's boat bumping the ship: the game handles it, towsim's bodies have no contacts) uses
  // the dry mass, dry_mass_kg.
  std::printf("ship: %.0f kg dry (for the game's contacts), %.0f kg in Bullet; calm draft %.4f m\n",
              ship_split.dry_mass_kg, 1 / ship->getInvMass(), draft_at(ship_z0));

  // --- The game's frame loop -----------------------------------------------------------------
  // Means over whole encounter periods before the end, from 20 s on (past the start-up).
  const double Te = 2.0 * hydro::kPi / waves.encounter_frequency_radps(kSpeed);
  const double t_end = 160.0, t_mean = t_end - std::floor((t_end - 20.0) / Te) * Te;
  double draft_sum = 0, pull_sum = 0, lift_sum = 0, tension_sum = 0, depth_sum[2] = {0, 0};
  int n = 0, n_depth[2] = {0, 0};
  std::string failure;
  for (int f = 1; f <= std::lround(t_end * 60) && failure.empty(); ++f) {
    world.stepSimulation(kFrame, kMaxSubsteps, kSubstep);
    // Each adapter's failure flag, once a frame.
    if (impulses.failed()) failure = impulses.failure();
    if (tow.failed()) failure = tow.failure();
    if (drive.failed()) failure = drive.failure();
    // The states in towsim's plane, (forward, up) and pitch nose up, at the last substep.
    const hydro::PlanarState s = ReadPlanarState(*ship, frame);
    const hydro::PlanarState v = ReadPlanarState(*vehicle, frame);
    const btVector3 towpoint = BodyPointInTowsim(*ship, towpoint_B, frame);
    const double t = clock.t_s;
    if (t >= t_mean) {
      draft_sum += draft_at(s.position_W.y());
      pull_sum += -tow.last_solution().force_on_top_N.y();  // the cable's downward pull
      lift_sum += ship_hydro.last_forces().dynamic_force_W.y();
      tension_sum += tow.last_solution().tension_top_N;
      ++n;
    }
    for (int k = 0; k < 2; ++k) {  // the last 10 s before the target changes, and before the end
      const double t_stage_end = k == 0 ? drive_settings.schedule[1].t_s : t_end;
      if (t > t_stage_end - 10 && t <= t_stage_end) depth_sum[k] += v.position_W.y(), ++n_depth[k];
    }
    if (f % (20 * 60) == 0) {
      char target[16] = "none";
      if (!std::isnan(drive.target_z_m()))
        std::snprintf(target, sizeof target, "%+.1f", drive.target_z_m());
      std::printf(
          "t = %5.1f s  ship heave %+.3f m pitch %+5.2f deg  vehicle z %+6.2f m (target %s) "
          "%.1f m aft  L %+.3f m  T %4.0f N\n",
          t, s.position_W.y() - ship_z0, s.pitch_rad * 180 / hydro::kPi, v.position_W.y(), target,
          towpoint.x() - v.position_W.x(), drive.WeightPosition(),
          tow.last_solution().tension_top_N);
    }
  }

  // --- Checks --------------------------------------------------------------------------------
  if (!failure.empty()) {
    std::printf("failed at t = %.2f s: %s\n", clock.t_s, failure.c_str());
    remove_all();
    return 1;
  }
  // Archimedes: the mean draft is that of the dry mass in calm water. (The cable's mean downward
  // pull, 1.4 % of the weight, is mostly carried by the hull's mean dynamic lift at speed.)
  const double draft = draft_sum / n, archimedes = draft_at(ship_z0);
  const bool draft_ok = std::abs(draft / archimedes - 1) < 0.01;
  std::printf(
      "ship mean draft %.4f m, Archimedes %.4f m (%+.2f %%; cable pull %.0f N, lift %.0f N): %s\n",
      draft, archimedes, 100 * (draft / archimedes - 1), pull_sum / n, lift_sum / n,
      draft_ok ? "ok" : "UNEXPECTED");
  // The cable pulls, and the vehicle trails behind and below the towpoint.
  const double tension = tension_sum / n;
  const hydro::PlanarState v = ReadPlanarState(*vehicle, frame);
  const double behind = BodyPointInTowsim(*ship, towpoint_B, frame).x() - v.position_W.x();
  const bool cable_ok = tension > 300 && tension < 2000 && behind > 15 && v.position_W.y() < -10;
  std::printf("cable mean tension %.0f N, vehicle %.1f m behind the towpoint: %s\n", tension,
              behind, cable_ok ? "ok" : "UNEXPECTED");
  // The vehicle reaches each target depth: within 0.3 m on average over the stage's last 10 s.
  bool depth_ok = true;
  for (int k = 0; k < 2; ++k) {
    const double target = drive_settings.schedule[k].z_m, mean = depth_sum[k] / n_depth[k];
    depth_ok = depth_ok && std::abs(mean - target) < 0.3;
    std::printf("depth target %+.1f m: mean %+.3f m over the stage's last 10 s: %s\n", target, mean,
                std::abs(mean - target) < 0.3 ? "ok" : "UNEXPECTED");
  }
  // The game's crates rest on the quay (top at y = 1 m), untouched by towsim.
  const double crate_y[2] = {crates[0]->getCenterOfMassPosition().y(),
                             crates[1]->getCenterOfMassPosition().y()};
  const bool crates_ok = std::abs(crate_y[0] - 1.5) < 0.02 && std::abs(crate_y[1] - 1.5) < 0.02;
  std::printf("crates on the quay at y = %.3f, %.3f m: %s\n", crate_y[0], crate_y[1],
              crates_ok ? "ok" : "UNEXPECTED");
  remove_all();
  return draft_ok && cable_ok && depth_ok && crates_ok ? 0 : 1;
}

}  // namespace

int main() {
  try {
    return Run();
  } catch (const std::exception& e) {  // a setting towsim refuses (std::invalid_argument)
    std::printf("towsim: %s\n", e.what());
    return 1;
  }
}
