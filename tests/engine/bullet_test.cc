// Bullet-level tests of the adapters: floating equilibrium, added-mass acceleration, the weight's
// limits and drive direction.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "towsim/engine/adapters.h"
#include "towsim/sim/simulation.h"

namespace towsim {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;

// A bare Bullet world with the settings towsim uses (no gravity, no contacts).
struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape shape{0.05};
  SimClock clock;
  ClockAction clock_action{&clock};
  ImpulseBuffer impulses;
  bool flushing = false;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btActionInterface>> actions;

  World() {
    world.setGravity(btVector3(0, 0, 0));
    world.addAction(&clock_action);
  }
  ~World() {
    for (auto& a : actions) world.removeAction(a.get());
    world.removeAction(&clock_action);
    world.removeAction(&impulses);
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }
  btRigidBody* Body(double mass, double inertia, const btVector3& p, const btVector3& lin) {
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, &shape,
                                                  btVector3(inertia, inertia, inertia));
    info.m_startWorldTransform.setOrigin(p);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* b = bodies.back().get();
    b->setLinearFactor(lin);
    b->setAngularFactor(btVector3(0, 1, 0));
    b->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(b, 0, 0);
    return b;
  }
  template <class A, class... Args>
  A* Add(Args&&... args) {
    actions.push_back(std::make_unique<A>(std::forward<Args>(args)...));
    world.addAction(actions.back().get());
    return static_cast<A*>(actions.back().get());
  }
  void Run(double seconds, double dt) {
    if (!flushing) {
      world.addAction(&impulses);  // last, after every adapter
      flushing = true;
    }
    const long n = std::lround(seconds / dt);
    for (long i = 0; i < n; ++i) world.stepSimulation(dt, 0, dt);
  }
};

// A constant force on a body's centre, for the added-mass test.
class ConstantForce : public btActionInterface {
 public:
  ConstantForce(btRigidBody* b, btVector3 f, ImpulseBuffer* buf) : b_(b), f_(f), buf_(buf) {}
  void updateAction(btCollisionWorld*, btScalar dt) override {
    buf_->AddWrench(b_, {f_.x(), f_.z()}, 0.0, dt);
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  btRigidBody* b_;
  btVector3 f_;
  ImpulseBuffer* buf_;
};

TEST(BulletAdapters, FloatingBoxSettlesAtArchimedesDraftAndLevelTrim) {
  // Box 6 × 2 × 1 m of 3000 kg: draft m/(ρ L B) = 0.2439 m, centre at D/2 − T above the water.
  hydro::StripBodyDef d;
  d.length_m = 6.0;
  d.beam_m = 2.0;
  d.height_m = 1.0;
  d.strips = 24;
  d.crossflow_drag_coefficient = 1.0;
  const double mass = 3000.0, inertia = mass * 1.5 * 1.5;
  // Radiation damping at the box's natural heave frequency, √(ρ g A_wp/(m + A33)).
  const hydro::StripBody probe = hydro::StripBody::Create(d);
  const double z_eq = 0.5 - mass / (kRho * 12.0);
  hydro::PlanarState eq;
  eq.position_W = {0, z_eq};
  const hydro::AddedMass am = probe.AddedMassAt(eq, kRho);
  d.radiation_frequency_radps = std::sqrt(kRho * kG * 12.0 / (mass + am.a33_kg));
  const hydro::StripBody box = hydro::StripBody::Create(d);
  const AddedMassSplit split = SplitAddedMass(mass, inertia, am, false);
  const hydro::RegularWave calm = hydro::RegularWave::Calm(kRho, kG);

  World w;
  btRigidBody* b = w.Body(split.bullet_mass_kg, split.bullet_pitch_inertia_kgm2,
                          btVector3(0, 0, z_eq + 0.2), btVector3(0, 0, 1));
  b->getWorldTransform().setRotation(btQuaternion(btVector3(0, 1, 0), 0.05));  // 2.9° trim
  w.Add<GravityAction>(b, mass, kG, &w.impulses);
  w.Add<HydroBodyAction>(b, &box, &calm, &w.clock, split, &w.impulses);
  w.Run(120.0, 0.01);
  const hydro::PlanarState s = ReadPlanarState(*b);
  // Radiation damping decays the heave by e^{−ζωt}; after 120 s (≈ 60 periods) the residual is
  // far below the 1 mm asked for here.
  EXPECT_NEAR(s.position_W.y(), z_eq, 1e-3);
  EXPECT_NEAR(s.pitch_rad, 0.0, 1e-3);
  EXPECT_NEAR(box.FloatingHeave(mass, kRho), z_eq, 1e-9);
}

TEST(BulletAdapters, SubmergedBodyAcceleratesAtForceOverMassPlusAddedMass) {
  // A neutrally buoyant flat ellipsoid (B = 1 m, D = 0.1 m, L = 2 m: A33 ≈ 10× its mass, A11
  // from k1) under a constant force, no drag: a = F/(m + A) in heave and in surge. The surge
  // case exercises the explicit remainder A11 − A33 < 0, which must converge, not oscillate.
  hydro::StripBodyDef d;
  d.shape = hydro::HullShape::kEllipsoid;
  d.length_m = 2.0;
  d.beam_m = 1.0;
  d.height_m = 0.1;
  d.strips = 40;
  d.crossflow_drag_coefficient = 0.0;
  d.surge_added_mass_coefficient = 0.05;
  d.diffraction_inertia = false;
  const hydro::StripBody body = hydro::StripBody::Create(d);
  const double mass = kRho * body.Volume();
  hydro::PlanarState s0;
  s0.position_W = {0, -50};
  const hydro::AddedMass am = body.AddedMassAt(s0, kRho);
  ASSERT_GT(am.a33_kg, 5 * mass);
  const AddedMassSplit split = SplitAddedMass(mass, mass * 0.25, am, true);
  const hydro::RegularWave calm = hydro::RegularWave::Calm(kRho, kG);
  const double F = 100.0, T = 2.0;
  for (int axis : {0, 2}) {
    World w;
    btRigidBody* b = w.Body(split.bullet_mass_kg, split.bullet_pitch_inertia_kgm2,
                            btVector3(0, 0, -50), btVector3(1, 0, 1));
    w.Add<GravityAction>(b, mass, kG, &w.impulses);
    w.Add<HydroBodyAction>(b, &body, &calm, &w.clock, split, &w.impulses);
    btVector3 f(0, 0, 0);
    f[axis] = F;
    w.Add<ConstantForce>(b, f, &w.impulses);
    w.Run(T, 0.001);
    const double expected_a = F / (mass + (axis == 0 ? am.a11_kg : am.a33_kg));
    const double v = b->getLinearVelocity()[axis];
    // Velocity after T: a T. The lagged remainder delays the surge response by about
    // dt/(1 − r) (r = |ΔA|/m_bullet < 1), i.e. a few ms of the 2 s: 1 % covers it.
    EXPECT_NEAR(v, expected_a * T, 0.01 * expected_a * T) << "axis " << axis;
  }
}

SceneDef ShortScene() {
  SceneDef s = DefaultScene();
  s.simulation.duration_s = 30.0;
  s.controller.schedule = {{2.0, -5.0}};  // far above: drives the weight to its aft stop
  s.controller.kp = -1.0;
  s.vehicle.weight.max_speed_mps = 1.0;
  return s;
}

TEST(BulletAdapters, WeightStaysWithinItsLimitsAndMovesAftOnPositiveCommand) {
  Simulation sim(ShortScene());
  double max_abs = 0.0, first_cmd = 0.0, first_pos = 0.0, last_moment = 0.0;
  for (int i = 0; i < 3000; ++i) {
    ASSERT_TRUE(sim.Step().ok());
    const Sample s = sim.CurrentSample();
    max_abs = std::max(max_abs, std::abs(s.weight_pos_m));
    if (s.t_s > 2.0 && s.t_s < 2.2 && first_cmd == 0.0) {
      first_cmd = s.weight_command_mps;
    }
    if (std::abs(s.t_s - 2.5) < 1e-9) first_pos = s.weight_pos_m;
    if (s.t_s < 2.0) {
      // Held by the slider's locked limits to its solver error: 1 um in double precision. In
      // single precision the bodies' positions (~5 m from the origin by t = 2 s) resolve only
      // 5 m * 2^-24 = 0.3 um each, and L is a difference of rotated positions: 10 um.
      ASSERT_NEAR(s.weight_pos_m, 0.0, sizeof(btScalar) == sizeof(double) ? 1e-6 : 1e-5)
          << "held at 0 before control";
    }
    last_moment = s.weight_moment_Nm;
  }
  // Vehicle far below the target → e < 0 → v > 0 → weight aft (L > 0) → nose-up moment.
  EXPECT_GT(first_cmd, 0.0);
  EXPECT_GT(first_pos, 0.0);
  EXPECT_GT(last_moment, 0.0);
  // Bullet enforces the hard stop with impulses and error reduction; overshoot is a fraction
  // of a millimetre at dt = 0.01 s and 1 m/s drive speed.
  EXPECT_LE(max_abs, 0.4 + 1e-3);
  EXPECT_GT(max_abs, 0.39);
}

}  // namespace
}  // namespace towsim
