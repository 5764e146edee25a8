// A host's own Bullet world with towsim inside it: a box floating in regular waves, and a
// submerged body towed on an elastic catenary from a point moving at 2 m/s. Walk-through in
// docs/embedding.md. Prints a few lines; exits 1 if the physics is off.
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>

#include "towsim/engine/adapters.h"

using namespace towsim;

// A body held in towsim's x-z plane (pitch about y), its own gravity off: GravityAction
// applies the dry weight, since the Bullet mass also holds added mass.
btRigidBody* PlanarBody(btDiscreteDynamicsWorld& world, btCollisionShape* shape, double mass,
                        double inertia, const btVector3& at) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape,
                                                btVector3(inertia, inertia, inertia));
  info.m_startWorldTransform.setOrigin(at);
  auto* body = new btRigidBody(info);
  body->setFlags(body->getFlags() | BT_DISABLE_WORLD_GRAVITY);
  body->setLinearFactor(btVector3(1, 0, 1));
  body->setAngularFactor(btVector3(0, 1, 0));
  body->setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(body, 0, 0);  // no collision groups: towsim bodies need no contacts
  return body;
}

int main() {
  // The host's world, z up as towsim expects (hydro/frames.h). Other bodies may use gravity.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.80665));
  btSphereShape marker(0.1);
  const double rho = 1025.0, g = 9.80665;

  // Water and waves: 0.5 m high, 20 m long, travelling toward -x.
  hydro::RegularWaveSettings ws;
  ws.height_m = 0.5;
  ws.length_m = 20.0;
  const hydro::RegularWave waves = hydro::RegularWave::Create(ws);
  const hydro::RegularWave calm = hydro::RegularWave::Calm();

  // 1. A 4 x 2 x 1 m box of 2000 kg: Archimedes' draft 2000 / (1025 * 8) = 0.244 m.
  hydro::StripBodyDef box_def;
  box_def.length_m = 4.0;
  box_def.beam_m = 2.0;
  box_def.height_m = 1.0;
  box_def.strips = 16;
  box_def.radiation_frequency_radps = waves.frequency_radps();
  const double box_mass = 2000.0, box_inertia = box_mass * 1.0;
  const hydro::StripBody box_shape = hydro::StripBody::Create(box_def);
  const double box_z0 = box_shape.FloatingHeave(box_mass, rho);  // calm-water equilibrium
  // Its sections' added mass, damping and diffraction from the 2-D radiation solver, at the
  // wave's frequency and the calm draft (without this, the approximate Lewis/Tasai sections).
  const hydro::StripBody box_model =
      box_shape.WithSectionRadiation(box_z0, rho, waves.gravity_mps2());
  hydro::PlanarState s0;
  s0.position_W = {0.0, box_z0};
  const AddedMassSplit box_split =
      SplitAddedMass(box_mass, box_inertia, box_model.AddedMassAt(s0, rho), true);
  btRigidBody* box = PlanarBody(world, &marker, box_split.bullet_mass_kg,
                                box_split.bullet_pitch_inertia_kgm2, btVector3(0, 0, box_z0));

  // 2. A towed body: a 2 m ellipsoid 50 kg heavier than the water it displaces, with a drogue
  // (C_D 1 on 0.5 m²: 1 kN at 2 m/s) and a tail fin that keeps it pointing into the flow. The
  // cable should settle about atan(490 N / 1025 N) = 26 deg below the horizontal.
  hydro::StripBodyDef fish_def;
  fish_def.shape = hydro::HullShape::kEllipsoid;
  fish_def.length_m = 2.0;
  fish_def.beam_m = fish_def.height_m = 0.4;
  fish_def.axial_drag_coefficient = 1.0;
  fish_def.axial_reference_area_m2 = 0.5;
  fish_def.surfaces.push_back({});
  fish_def.surfaces[0].area_m2 = 0.2;
  fish_def.surfaces[0].span_m = 0.6;
  fish_def.surfaces[0].center_B = {-0.9, 0.0};
  const hydro::StripBody fish_model = hydro::StripBody::Create(fish_def);
  const double fish_mass = rho * fish_model.Volume() + 50.0, fish_inertia = fish_mass * 0.25;
  s0.position_W = {-18.0, -9.0};
  const AddedMassSplit fish_split =
      SplitAddedMass(fish_mass, fish_inertia, fish_model.AddedMassAt(s0, rho), true);
  btRigidBody* fish = PlanarBody(world, &marker, fish_split.bullet_mass_kg,
                                 fish_split.bullet_pitch_inertia_kgm2, btVector3(-18, 0, -9));
  // The tow point: a kinematic body the host moves at 2 m/s, 1 m below the surface.
  btRigidBody* tug = PlanarBody(world, &marker, 0.0, 0.0, btVector3(0, 0, -1));
  tug->setCollisionFlags(tug->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  const btVector3 tug_velocity(2.0, 0, 0);
  fish->setLinearVelocity(tug_velocity);
  hydro::CatenaryParams cable;
  cable.unstretched_length_m = 20.0;
  cable.axial_stiffness_N = 2e5;
  cable.weight_per_length_N_per_m = 1.0;

  // towsim's actions: the clock first, the impulse buffer last (docs/embedding.md).
  SimClock clock;
  ImpulseBuffer impulses;
  ClockAction clock_action(&clock);
  GravityAction box_gravity(box, box_mass, g, &impulses),
      fish_gravity(fish, fish_mass, g, &impulses);
  HydroBodyAction box_hydro(box, &box_model, &waves, &clock, box_split, &impulses);
  HydroBodyAction fish_hydro(fish, &fish_model, &calm, &clock, fish_split, &impulses);
  CatenaryCableAction tow(tug, {0, 0}, fish, {0.5, 0.0}, cable, &impulses);
  for (btActionInterface* a : std::initializer_list<btActionInterface*>{
           &clock_action, &box_gravity, &fish_gravity, &box_hydro, &fish_hydro, &tow, &impulses}) {
    world.addAction(a);
  }

  // The host's loop: fixed 0.01 s steps, the kinematic tug moved by the host before each.
  const double dt = 0.01;
  double box_z_sum = 0.0;
  int n = 0;
  for (int i = 1; i <= 6000; ++i) {
    btTransform tr = tug->getWorldTransform();
    tr.setOrigin(tr.getOrigin() + tug_velocity * dt);
    tug->getMotionState() ? tug->getMotionState()->setWorldTransform(tr)
                          : tug->setWorldTransform(tr);
    tug->setLinearVelocity(tug_velocity);
    world.stepSimulation(dt, 0, dt);
    if (tow.failed()) return std::printf("cable: %s\n", tow.failure().c_str()), 1;
    if (i > 3000) box_z_sum += box->getCenterOfMassPosition().z(), ++n;
    if (i % 1500 == 0) {
      const btVector3 f = fish->getCenterOfMassPosition() - tug->getCenterOfMassPosition();
      std::printf("t = %5.1f s  box z = %+.3f m  fish behind %.2f m, below %.2f m  T = %.0f N\n",
                  clock.t_s, box->getCenterOfMassPosition().z(), -f.x(), -f.z(),
                  tow.last_solution().tension_top_N);
    }
  }
  // Checks: the box heaves about its calm draft; the fish trails behind and below, cable taut.
  const double box_mean = box_z_sum / n;
  const btVector3 f = fish->getCenterOfMassPosition() - tug->getCenterOfMassPosition();
  const bool ok = std::abs(box_mean - box_z0) < 0.05 && f.x() < -5 && f.z() < -1 &&
                  tow.last_solution().tension_top_N > 10;
  std::printf("box mean z %.3f m (calm equilibrium %.3f m); %s\n", box_mean, box_z0,
              ok ? "ok" : "UNEXPECTED");
  for (btActionInterface* a : std::initializer_list<btActionInterface*>{
           &clock_action, &box_gravity, &fish_gravity, &box_hydro, &fish_hydro, &tow, &impulses}) {
    world.removeAction(a);
  }
  for (btRigidBody* b : {box, fish, tug}) world.removeRigidBody(b), delete b;
  return ok ? 0 : 1;
}
