// A host whose world is y up (HostFrame::YUp) gets the same motion as towsim's own z-up world.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>

#include "towsim/engine/adapters.h"
#include "towsim/hydro/sea.h"

namespace towsim {
namespace {

// A box floating in waves, towed on a catenary (or the lumped cable) by a kinematic point moving
// at 1 m/s, in a world whose up axis is `up` (z: towsim's own frame, y: a y-up host). Returns
// the box's state in towsim's frame after `steps` steps.
hydro::PlanarState RunTowedBox(bool y_up, int steps, bool lumped = false) {
  const HostFrame frame = y_up ? HostFrame::YUp() : HostFrame::ZUp();
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, 0));
  btSphereShape marker(0.1);
  hydro::RegularWaveSettings ws;
  ws.height_m = 0.5;
  ws.length_m = 20.0;
  const hydro::RegularWave waves = hydro::RegularWave::Create(ws);
  hydro::StripBodyDef def;
  def.length_m = 4.0;
  def.beam_m = 2.0;
  def.height_m = 1.0;
  def.strips = 8;
  def.radiation_frequency_radps = waves.frequency_radps();
  const hydro::StripBody model = hydro::StripBody::Create(def);
  const double mass = 2000.0, z0 = model.FloatingHeave(mass, 1025.0);
  hydro::PlanarState s0;
  s0.position_W = {0.0, z0};
  const AddedMassSplit split = SplitAddedMass(mass, mass, model.AddedMassAt(s0, 1025.0), true);
  // The host builds its bodies in its own axes; towsim's plane is host x-y when y is up.
  const btVector3 plane = frame.ToHost(btVector3(1, 0, 1)).absolute();
  const btVector3 pitch_axis = frame.ToHost(btVector3(0, 1, 0)).absolute();
  btRigidBody::btRigidBodyConstructionInfo info(
      split.bullet_mass_kg, nullptr, &marker, btVector3(1, 1, 1) * split.bullet_pitch_inertia_kgm2);
  info.m_startWorldTransform.setOrigin(frame.ToHost(btVector3(0, 0, z0)));
  btRigidBody box(info);
  box.setLinearFactor(plane);
  box.setAngularFactor(pitch_axis);
  box.setActivationState(DISABLE_DEACTIVATION);
  btRigidBody::btRigidBodyConstructionInfo tug_info(0.0, nullptr, &marker);
  tug_info.m_startWorldTransform.setOrigin(frame.ToHost(btVector3(12, 0, 0.5)));
  btRigidBody tug(tug_info);
  tug.setCollisionFlags(tug.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  world.addRigidBody(&box, 0, 0);
  world.addRigidBody(&tug, 0, 0);
  SimClock clock;
  ImpulseBuffer impulses(frame);
  ClockAction clock_action(&clock);
  GravityAction gravity(&box, mass, 9.80665, &impulses);
  HydroBodyAction hydro_action(&box, &model, &waves, &clock, split, &impulses);
  hydro::CatenaryParams cable{12.5, 1e5, 2.0};
  CatenaryCableAction catenary(&tug, {0, 0}, &box, {2.0, 0.3}, cable, &impulses);
  hydro::LumpedCableParams lp;
  lp.unstretched_length_m = 12.5;
  lp.segments = 10;
  lp.axial_stiffness_N = 1e5;
  lp.mass_per_length_kgpm = 0.2;
  lp.weight_per_length_N_per_m = 2.0;
  lp.diameter_m = 0.01;
  lp.normal_drag_coefficient = 1.2;
  lp.internal_damping_Ns = 50.0;
  const hydro::Sea sea(waves);
  LumpedCableAction lumped_cable(&tug, {0, 0}, &box, {2.0, 0.3}, lp, &sea, &clock, 0.01, &impulses);
  btActionInterface* tow = lumped ? static_cast<btActionInterface*>(&lumped_cable) : &catenary;
  for (btActionInterface* a : std::initializer_list<btActionInterface*>{
           &clock_action, &gravity, &hydro_action, tow, &impulses}) {
    world.addAction(a);
  }
  const btVector3 v_tug = frame.ToHost(btVector3(1, 0, 0));
  for (int i = 0; i < steps; ++i) {
    btTransform tr = tug.getWorldTransform();
    tr.setOrigin(tr.getOrigin() + v_tug * 0.01);
    tug.setWorldTransform(tr);
    tug.setLinearVelocity(v_tug);
    world.stepSimulation(0.01, 0, 0.01);
  }
  EXPECT_FALSE(catenary.failed()) << catenary.failure();
  EXPECT_FALSE(lumped_cable.failed()) << lumped_cable.failure();
  const hydro::PlanarState s = ReadPlanarState(box, frame);
  for (btActionInterface* a : std::initializer_list<btActionInterface*>{
           &clock_action, &gravity, &hydro_action, tow, &impulses}) {
    world.removeAction(a);
  }
  world.removeRigidBody(&box);
  world.removeRigidBody(&tug);
  return s;
}

TEST(HostFrame, AYUpWorldMovesExactlyAsTowsimsOwn) {
  // 20 s of waves and towing: the box surges about 8 m, heaves and pitches. The y-up world
  // does the same arithmetic on permuted axes; what may differ is Bullet's rounding in its
  // quaternion update about another axis, far below 1 nm and 1 nrad here.
  const hydro::PlanarState z = RunTowedBox(false, 2000), y = RunTowedBox(true, 2000);
  EXPECT_GT(z.position_W.x(), 5.0);  // it was towed
  EXPECT_NEAR(y.position_W.x(), z.position_W.x(), 1e-9);
  EXPECT_NEAR(y.position_W.y(), z.position_W.y(), 1e-9);
  EXPECT_NEAR(y.pitch_rad, z.pitch_rad, 1e-9);
  EXPECT_NEAR(y.velocity_W.y(), z.velocity_W.y(), 1e-9);
  EXPECT_NE(z.pitch_rad, 0.0);  // it pitched, so the pitch axis mapping is exercised
}

TEST(HostFrame, TheLumpedCableTowsAYUpWorldAsTowsimsOwn) {
  // The same with the lumped cable, whose nodes move in towsim's plane: its attachment points
  // and their velocities are read through the world's frame (10 s; tolerance as above).
  const hydro::PlanarState z = RunTowedBox(false, 1000, true), y = RunTowedBox(true, 1000, true);
  EXPECT_GT(z.position_W.x(), 2.0);  // it was towed
  EXPECT_NEAR(y.position_W.x(), z.position_W.x(), 1e-9);
  EXPECT_NEAR(y.position_W.y(), z.position_W.y(), 1e-9);
  EXPECT_NEAR(y.pitch_rad, z.pitch_rad, 1e-9);
  EXPECT_NE(z.pitch_rad, 0.0);
}

TEST(HostFrame, RefusesWhatIsNotARotation) {
  EXPECT_THROW(HostFrame(btMatrix3x3(1, 0, 0, 0, 1, 0, 0, 0, -1)), std::invalid_argument);
  EXPECT_THROW(HostFrame(btMatrix3x3(2, 0, 0, 0, 1, 0, 0, 0, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace towsim
