// towsim's adapters inside a world written as a game developer writes one: y up with forward
// along −z, gravity on for the game's own bodies (a ground and a crate resting on it), a 60 Hz
// frame with Bullet substeps, and a towsim body that is left to Bullet's default activation.
// Each test is one rule a host meets (docs/embedding.md).
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <stdexcept>

#include "towsim/engine/adapters.h"
#include "towsim/hydro/frames.h"

namespace towsim {
namespace {

// Host y up, forward −z: towsim (x, y, z) = host (−z, −x, y).
HostFrame ForwardMinusZ() { return HostFrame(btMatrix3x3(0, 0, -1, -1, 0, 0, 0, 1, 0)); }

constexpr double kSubstep = 1.0 / 240.0;
constexpr double kG = 9.80665;

// The floating box of the tests: 4 × 2 × 1 m, 2 t, in a 0.5 m, 20 m wave, at zero speed.
struct Box {
  hydro::RegularWave waves = [] {
    hydro::RegularWaveSettings ws;
    ws.height_m = 0.5;
    ws.length_m = 20.0;
    return hydro::RegularWave::Create(ws);
  }();
  hydro::StripBody model = [this] {
    hydro::StripBodyDef def;
    def.length_m = 4.0;
    def.beam_m = 2.0;
    def.height_m = 1.0;
    def.strips = 8;
    def.radiation_frequency_radps = waves.frequency_radps();
    return hydro::StripBody::Create(def);
  }();
  double mass = 2000.0;
  double z0 = model.FloatingHeave(mass, 1025.0);
  AddedMassSplit split = [this] {
    hydro::PlanarState s0;
    s0.position_W = {0.0, z0};
    return SplitAddedMass(mass, mass, model.AddedMassAt(s0, 1025.0), true);
  }();
};

// A world of the given frame with the box in it (pitched `pitch_rad` nose up at the start),
// stepped by the host's loop: `frames` frames of `frame_dt` with substeps of kSubstep. With
// `game_bodies` the host also has gravity on, a static ground and a crate resting on it.
// `default_activation`: the box is left to Bullet's deactivation (it may fall asleep).
struct HostWorld {
  HostFrame frame;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape marker{0.1};
  btBoxShape ground_shape{btVector3(50, 1, 50)}, crate_shape{btVector3(0.5, 0.5, 0.5)};
  std::unique_ptr<btRigidBody> box, ground, crate;
  Box b;
  SimClock clock;
  ImpulseBuffer impulses;
  ClockAction clock_action{&clock, kSubstep};
  std::unique_ptr<GravityAction> gravity;
  std::unique_ptr<HydroBodyAction> hydro_action;

  HostWorld(const HostFrame& f, bool game_bodies, bool default_activation, double pitch_rad = 0)
      : frame(f), impulses(f) {
    world.setGravity(game_bodies ? frame.ToHost(btVector3(0, 0, -kG)) : btVector3(0, 0, 0));
    // The box in the host's axes: its plane and pitch axis are towsim's x–z and y.
    btRigidBody::btRigidBodyConstructionInfo info(
        b.split.bullet_mass_kg, nullptr, &marker,
        btVector3(1, 1, 1) * b.split.bullet_pitch_inertia_kgm2);
    // Nose up is a negative rotation about towsim's +y.
    const btQuaternion q(frame.ToHost(btVector3(0, 1, 0)), -pitch_rad);
    info.m_startWorldTransform = btTransform(q, frame.ToHost(btVector3(0, 0, b.z0)));
    box = std::make_unique<btRigidBody>(info);
    box->setFlags(box->getFlags() | BT_DISABLE_WORLD_GRAVITY);
    box->setLinearFactor(frame.ToHost(btVector3(1, 0, 1)).absolute());
    box->setAngularFactor(frame.ToHost(btVector3(0, 1, 0)).absolute());
    if (!default_activation) box->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(box.get(), 0, 0);
    if (game_bodies) {
      // The game's ground, 30 m below the water (towsim's −z), and a crate resting on it.
      btRigidBody::btRigidBodyConstructionInfo gi(0.0, nullptr, &ground_shape);
      gi.m_startWorldTransform.setOrigin(frame.ToHost(btVector3(0, 0, -31)));
      ground = std::make_unique<btRigidBody>(gi);
      world.addRigidBody(ground.get());
      btVector3 crate_inertia;
      crate_shape.calculateLocalInertia(50.0, crate_inertia);
      btRigidBody::btRigidBodyConstructionInfo ci(50.0, nullptr, &crate_shape, crate_inertia);
      ci.m_startWorldTransform.setOrigin(frame.ToHost(btVector3(10, 0, -29.5)));
      crate = std::make_unique<btRigidBody>(ci);
      world.addRigidBody(crate.get());
    }
    gravity = std::make_unique<GravityAction>(box.get(), b.mass, kG, &impulses);
    hydro_action = std::make_unique<HydroBodyAction>(box.get(), &b.model, &b.waves, &clock, b.split,
                                                     &impulses);
    for (btActionInterface* a : std::initializer_list<btActionInterface*>{
             &clock_action, gravity.get(), hydro_action.get(), &impulses}) {
      world.addAction(a);
    }
    PrimeForces(&world, {gravity.get(), hydro_action.get()}, &impulses, kSubstep);
  }
  ~HostWorld() {
    for (btActionInterface* a : std::initializer_list<btActionInterface*>{
             &clock_action, gravity.get(), hydro_action.get(), &impulses}) {
      world.removeAction(a);
    }
    for (btRigidBody* body : {box.get(), ground.get(), crate.get()}) {
      if (body) world.removeRigidBody(body);
    }
  }
  // The host's frame loop: Bullet substeps at kSubstep.
  void Run(int frames, double frame_dt, int max_substeps) {
    for (int i = 0; i < frames; ++i) world.stepSimulation(frame_dt, max_substeps, kSubstep);
  }
};

TEST(GameHost, ReadsPitchInAForwardMinusZFrame) {
  // A body pitched 5° nose up, built in the host's axes, reads 5° (the host's local forward axis
  // is −z, not x). To round-off: 1e-12 with double Bullet; single Bullet's quaternion holds the
  // rotation to a float epsilon (1.2e-7), which the readers carry: 1e-6.
  const double tol = sizeof(btScalar) == sizeof(double) ? 1e-12 : 1e-6;
  HostWorld w(ForwardMinusZ(), false, false, 5.0 * hydro::kPi / 180.0);
  EXPECT_NEAR(ReadPlanarState(*w.box, w.frame).pitch_rad * 180.0 / hydro::kPi, 5.0, tol);
  // Its forward axis in the host's world is −z turned 5° up toward +y.
  const btVector3 f = BodyForwardInHost(*w.box, w.frame);
  EXPECT_NEAR(f.z(), -std::cos(5.0 * hydro::kPi / 180.0), tol);
  EXPECT_NEAR(f.y(), std::sin(5.0 * hydro::kPi / 180.0), tol);
  // A body point reads in the host's world and in towsim's, one the other's rotation.
  const btVector3 bow_host = BodyPointInHost(*w.box, {2.0, 0.0}, w.frame);
  const btVector3 bow_towsim = BodyPointInTowsim(*w.box, {2.0, 0.0}, w.frame);
  EXPECT_NEAR((w.frame.ToTowsim(bow_host) - bow_towsim).length(), 0.0, tol);
  EXPECT_NEAR(bow_towsim.x(), 2.0 * std::cos(5.0 * hydro::kPi / 180.0), tol);
}

TEST(GameHost, FrameFromTheGamesAxesAndItsBodyFactors) {
  // Built from the game's forward and up vectors, the frame is the forward −z one above.
  const HostFrame f = HostFrame::FromAxes(btVector3(0, 0, -1), btVector3(0, 1, 0));
  for (const btVector3& v : {btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)}) {
    EXPECT_EQ(f.ToTowsim(v), ForwardMinusZ().ToTowsim(v));
  }
  // towsim's plane (x, z) is the game's (z, y); its pitch axis y is the game's x. Never −1.
  EXPECT_EQ(f.Factor(btVector3(1, 0, 1)), btVector3(0, 1, 1));
  EXPECT_EQ(f.Factor(btVector3(0, 1, 0)), btVector3(1, 0, 0));
  EXPECT_THROW(HostFrame::FromAxes(btVector3(1, 0, 0), btVector3(1, 0, 0)), std::invalid_argument);
  // A frame turned off the game's axes has no per-axis factors.
  const HostFrame turned(btMatrix3x3(btQuaternion(btVector3(0, 0, 1), 0.3)));
  EXPECT_THROW(turned.Factor(btVector3(1, 0, 1)), std::invalid_argument);
}

TEST(GameHost, SixtyHertzSubsteppedYUpWorldMovesAsTowsimsOwn) {
  // 20 s of waves on the box at zero speed: in the game's y-up, forward −z world at 60 Hz with 4
  // substeps per frame, with its own gravity, ground and crate, and the box left to Bullet's
  // default activation; and in towsim's own z-up world stepped at the substep directly. The
  // same substeps on permuted axes: only Bullet's rounding in its quaternion update about
  // another axis may differ, far below 1 nm and 1 nrad here. The box pitched, so the pitch
  // mapping is exercised, and did not fall asleep (a sleeping box would have frozen after 2 s).
  HostWorld game(ForwardMinusZ(), true, true), own(HostFrame::ZUp(), false, false);
  game.Run(20 * 60, 1.0 / 60.0, 4);
  own.Run(20 * 240, kSubstep, 0);
  EXPECT_NEAR(game.clock.t_s, 20.0, 1e-9);
  EXPECT_NEAR(own.clock.t_s, 20.0, 1e-9);
  const hydro::PlanarState g = ReadPlanarState(*game.box, game.frame);
  const hydro::PlanarState o = ReadPlanarState(*own.box, own.frame);
  EXPECT_TRUE(game.box->isActive());
  EXPECT_GT(std::abs(o.pitch_rad), 1e-3);
  EXPECT_GT(std::abs(o.velocity_W.y()), 1e-3);
  EXPECT_NEAR(g.position_W.x(), o.position_W.x(), 1e-9);
  EXPECT_NEAR(g.position_W.y(), o.position_W.y(), 1e-9);
  EXPECT_NEAR(g.pitch_rad, o.pitch_rad, 1e-9);
  EXPECT_NEAR(g.velocity_W.y(), o.velocity_W.y(), 1e-9);
  // The game's crate rests on its ground, untouched by towsim: 0.5 m above the ground's top.
  EXPECT_NEAR(game.frame.ToTowsim(game.crate->getCenterOfMassPosition()).z(), -29.5, 0.02);
  EXPECT_FALSE(game.impulses.failed()) << game.impulses.failure();
}

TEST(GameHost, ControllerPeriodMustBeAWholeNumberOfSubsteps) {
  HostWorld w(ForwardMinusZ(), false, false);
  btSliderConstraint slider(*w.box, *w.box, btTransform::getIdentity(), btTransform::getIdentity(),
                            true);
  WeightDriveSettings s;
  s.period_s = 0.01;  // 2.4 substeps of 1/240 s: an error, not a silent 1/120 s
  try {
    WeightDriveAction drive(&slider, w.box.get(), w.box.get(), {0, 0}, s, &w.clock, kSubstep,
                            &w.impulses);
    FAIL() << "a period of 2.4 substeps was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a whole number"), std::string::npos) << e.what();
  }
  s.period_s = 1.0 / 60.0;  // 4 substeps: fine
  WeightDriveAction drive(&slider, w.box.get(), w.box.get(), {0, 0}, s, &w.clock, kSubstep,
                          &w.impulses);
  // Bullet stepping by another length than the drive was built for is reported, not ignored.
  drive.updateAction(&w.world, kSubstep);
  EXPECT_FALSE(drive.failed());
  drive.updateAction(&w.world, 1.0 / 60.0);
  EXPECT_TRUE(drive.failed());
  EXPECT_NE(drive.failure().find("fixed step"), std::string::npos) << drive.failure();
}

TEST(GameHost, OneGravityForEveryAdapter) {
  // The waves assume 9.80665 m/s²; a GravityAction of 9.81 in the same world is refused.
  HostWorld w(HostFrame::ZUp(), false, false);
  EXPECT_THROW(GravityAction(w.box.get(), 1.0, 9.81, &w.impulses), std::invalid_argument);
  // A host world whose own gravity differs from the adapters' is reported at the first step.
  HostWorld moon(HostFrame::ZUp(), false, false);
  moon.world.setGravity(btVector3(0, 0, -1.62));
  ImpulseBuffer fresh;
  GravityAction g(moon.box.get(), 1.0, kG, &fresh);
  fresh.updateAction(&moon.world, kSubstep);
  EXPECT_TRUE(fresh.failed());
  EXPECT_NE(fresh.failure().find("1.62"), std::string::npos) << fresh.failure();
}

TEST(GameHost, TheSplitGivesTheHostTheDryMass) {
  // Bullet's mass holds the heave added mass; a game's own contact response uses the dry mass.
  const Box b;
  EXPECT_EQ(b.split.dry_mass_kg, 2000.0);
  EXPECT_GT(b.split.bullet_mass_kg, 1.5 * b.split.dry_mass_kg);
}

}  // namespace
}  // namespace towsim
