// The cable models in the world: the scene keys that select and tune them, the submerged cable
// weight, and the lumped cable against the catenary where they must agree (drag off, calm water).
#include "towsim/engine/lumped_cable_action.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/simulation.h"

namespace towsim {
namespace {

SceneDef Load(const std::vector<std::string>& sets) {
  std::vector<Override> o;
  for (const std::string& s : sets) o.push_back(ParseOverride(s));
  return LoadSceneFromString("{}", "test.yaml", o);
}

TEST(CableScene, ModelKeysParseWriteAndCheck) {
  const SceneDef def = Load({});
  EXPECT_EQ(def.cable.model, CableModel::kCatenary);  // the paper's cable by default
  const SceneDef s = Load({"cable.model=lumped", "cable.segments=30",
                           "cable.normal_drag_coefficient=1.5", "cable.internal_damping=10"});
  EXPECT_EQ(s.cable.model, CableModel::kLumped);
  EXPECT_EQ(s.cable.segments, 30);
  EXPECT_EQ(s.cable.normal_drag_coefficient, 1.5);
  EXPECT_EQ(s.cable.internal_damping_Ns, 10.0);
  // Written and read back unchanged.
  const std::string yaml = SceneToYaml(s);
  EXPECT_NE(yaml.find("model: lumped"), std::string::npos);
  EXPECT_EQ(SceneToYaml(LoadSceneFromString(yaml, "back.yaml", {})), yaml);
  // Checked like every key, the message naming it.
  for (const std::string& bad : {std::string("cable.model=spline"), std::string("cable.segments=0"),
                                 std::string("cable.tangential_drag_coefficient=-1"),
                                 std::string("cable.internal_damping=-5")}) {
    try {
      Load({bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.substr(0, bad.find('='))), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(Load({"cable.model=lumped", "cable.mass_per_length=0"}), SceneError);
}

// Tension difference between the ends at t = 0 for a weight choice: for the catenary,
// T_top - T_bottom = w (Z - elastic stretch) (hydro/catenary.h), Z the height of the towing point
// over the attachment.
double TensionDifferenceAndHeight(CableWeight weight, double* height_m) {
  SceneDef s = Load({});
  s.cable.weight = weight;
  Simulation sim(s);
  const Sample a = sim.CurrentSample();
  const Eigen::Vector2d attach =
      hydro::BodyToWorld(s.vehicle.initial_pitch_rad, s.vehicle.attach_B);
  *height_m = a.towpoint_z_m - (a.vehicle_z_m + attach.y());
  return a.tension_towpoint_N - a.tension_vehicle_N;
}

// cable.weight: dry is m0 g = 0.196 N/m (the paper), submerged m0 g - rho g pi d^2 / 4 =
// -0.00124 N/m for the reference cable: buoyant, so the vehicle's end then carries more tension
// than the towing point's. Expected difference w Z; the elastic term w (V L + w L^2/2)/EA is
// below w * 3 mm here, hence the tolerance |w| * 0.01 m.
TEST(CableScene, SubmergedWeightMakesTheReferenceCableBuoyant) {
  const double g = 9.80665, rho = 1025.0, d = 0.005;
  const double w_dry = 0.02 * g;
  const double w_wet = w_dry - rho * g * hydro::kPi * d * d / 4.0;
  ASSERT_LT(w_wet, 0.0);
  double z_dry = 0.0, z_wet = 0.0;
  const double dry = TensionDifferenceAndHeight(CableWeight::kDry, &z_dry);
  const double wet = TensionDifferenceAndHeight(CableWeight::kSubmerged, &z_wet);
  EXPECT_NEAR(dry, w_dry * z_dry, w_dry * 0.01);
  EXPECT_NEAR(wet, w_wet * z_wet, std::fabs(w_wet) * 0.01);
  EXPECT_LT(wet, 0.0);
}

// Mean of the last `window` seconds of both tensions in calm water, controller off.
struct Tensions {
  double top = 0.0, bottom = 0.0;
};

Tensions CalmTow(const std::vector<std::string>& sets, double duration, double window) {
  std::vector<std::string> all = {"waves.enabled=false", "controller.enabled=false"};
  all.insert(all.end(), sets.begin(), sets.end());
  Simulation sim(Load(all));
  const double dt = sim.scene().simulation.dt_s;
  const long steps = std::lround(duration / dt), from = std::lround((duration - window) / dt);
  Tensions t;
  for (long i = 0; i < steps; ++i) {
    EXPECT_TRUE(sim.Step().ok());
    if (i >= from) {
      const Sample s = sim.CurrentSample();
      t.top += s.tension_towpoint_N / (steps - from);
      t.bottom += s.tension_vehicle_N / (steps - from);
    }
  }
  return t;
}

// Drag and added mass off, the lumped cable in steady calm-water towing carries what the
// catenary carries: the kernel's static shape converges to the catenary (1.6e-3 relative force
// error at 20 segments, tests/hydro/lumped_cable_test.cc), and the bodies settle to the same
// equilibrium. Tolerance 0.5 %: the static discretisation error plus what is left of the start
// transient after 60 s (the vehicle's surge mode is lightly damped).
TEST(CableScene, LumpedWithoutDragAgreesWithCatenaryInSteadyTow) {
  const Tensions cat = CalmTow({}, 60.0, 10.0);
  const Tensions lum =
      CalmTow({"cable.model=lumped", "cable.normal_drag_coefficient=0",
               "cable.tangential_drag_coefficient=0", "cable.added_mass_coefficient=0"},
              60.0, 10.0);
  std::printf("calm tow, drag off: catenary %.3f / %.3f N, lumped %.3f / %.3f N\n", cat.top,
              cat.bottom, lum.top, lum.bottom);
  EXPECT_NEAR(lum.top, cat.top, 5e-3 * cat.top);
  EXPECT_NEAR(lum.bottom, cat.bottom, 5e-3 * cat.bottom);
}

// The adapter between two bodies towed at 2.572 m/s (5 kn) through calm water, the cable
// straight and taut (chord 1.01 L at 36 deg, tension ~2.6 kN, so its bow under drag is
// ~qL/2T = 0.03 rad). In steady state the forces it puts on the two bodies add up to what the
// water and gravity put on the cable: the weight w L down plus the Morison drag of a straight
// cable of stretched length 1.01 L, 1/2 rho d L_s (C_dn |u_n| u_n + C_dt pi |u_t| u_t) with
// u = (-U, 0) split along the chord. Expected to 1 % (the bow's second-order effect on the
// angle, the 20-segment discretisation; measured 0.2 N of 184 N). Also: the same run gives the same
// bytes.
struct TowedPair {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape shape{0.05};
  SimClock clock;
  ClockAction clock_action{&clock};
  ImpulseBuffer impulses;
  hydro::Sea calm;  // calm water
  std::unique_ptr<btRigidBody> top, bottom;
  std::unique_ptr<LumpedCableAction> cable;

  std::unique_ptr<btRigidBody> Body(const btVector3& p, double u) {
    btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, &shape, btVector3(1, 1, 1));
    info.m_startWorldTransform.setOrigin(p);
    auto b = std::make_unique<btRigidBody>(info);
    b->setLinearFactor(btVector3(0, 0, 0));  // moves at its set velocity whatever the forces
    b->setAngularFactor(btVector3(0, 0, 0));
    b->setActivationState(DISABLE_DEACTIVATION);
    b->setLinearVelocity(btVector3(u, 0, 0));
    world.addRigidBody(b.get(), 0, 0);
    return b;
  }
  // span: from the bottom body to the top body, world (x, y, z).
  TowedPair(const hydro::LumpedCableParams& p, const Eigen::Vector3d& span, double u) {
    world.setGravity(btVector3(0, 0, 0));
    top = Body(btVector3(0, 0, -1), u);
    bottom = Body(btVector3(-span.x(), -span.y(), -1 - span.z()), u);
    cable = std::make_unique<LumpedCableAction>(top.get(), Eigen::Vector2d::Zero(), bottom.get(),
                                                Eigen::Vector2d::Zero(), p, &calm, &clock, 0.01,
                                                &impulses);
    world.addAction(&clock_action);
    world.addAction(cable.get());
    world.addAction(&impulses);
  }
  ~TowedPair() {
    world.removeAction(&impulses);
    world.removeAction(cable.get());
    world.removeAction(&clock_action);
    world.removeRigidBody(top.get());
    world.removeRigidBody(bottom.get());
  }
  void Run(double seconds) {
    for (long i = 0; i < std::lround(seconds / 0.01); ++i) {
      world.stepSimulation(0.01, 0, 0.01);
      ASSERT_FALSE(cable->failed()) << cable->failure();
    }
  }
};

// Weight plus the Morison drag of the straight cable along span (stretched length |span|) in
// the flow (-u, 0, 0) seen from the towed cable.
Eigen::Vector3d StraightCableLoad(const hydro::LumpedCableParams& p, const Eigen::Vector3d& span,
                                  double u) {
  const Eigen::Vector3d dir = span.normalized();
  const Eigen::Vector3d flow(-u, 0.0, 0.0);
  const Eigen::Vector3d u_t = flow.dot(dir) * dir, u_n = flow - u_t;
  const Eigen::Vector3d drag = 0.5 * 1025.0 * p.diameter_m * span.norm() *
                               (p.normal_drag_coefficient * u_n.norm() * u_n +
                                p.tangential_drag_coefficient * hydro::kPi * u_t.norm() * u_t);
  return drag + Eigen::Vector3d(0.0, 0.0, -p.weight_per_length_N_per_m * p.unstretched_length_m);
}

TEST(LumpedCableAction, SteadyTowCarriesWeightAndMorisonDrag) {
  const SceneDef scene = Load({"cable.model=lumped"});
  const hydro::LumpedCableParams p = LumpedCableParamsOf(scene);
  const double len = p.unstretched_length_m, u = 2.572;
  const double theta = 36.0 * hydro::kPi / 180.0;
  const Eigen::Vector3d span = 1.01 * len * Eigen::Vector3d(std::cos(theta), 0.0, std::sin(theta));
  TowedPair a(p, span, u);
  a.Run(20.0);
  const Eigen::Vector3d sum = a.cable->state().force_on_top_N + a.cable->state().force_on_bottom_N;
  const Eigen::Vector3d expected = StraightCableLoad(p, span, u);
  std::printf(
      "steady tow: cable forces sum (%.2f, %.2f) N, straight-cable Morison (%.2f, %.2f) N\n",
      sum.x(), sum.z(), expected.x(), expected.z());
  EXPECT_LT((sum - expected).norm(), 0.01 * expected.norm());
  // Everything is in the x-z plane: the 3-D cable's y stays exactly 0.
  EXPECT_EQ(sum.y(), 0.0);
  for (const Eigen::Vector3d& q : a.cable->state().position_W) EXPECT_EQ(q.y(), 0.0);
  // Bowed by the drag, the cable is longer than the chord: more tension than EA (1.01 - 1).
  EXPECT_GT(a.cable->tension_top_N(), 0.01 * p.axial_stiffness_N);
  // Deterministic: a second run gives the same bits.
  TowedPair b(p, span, u);
  b.Run(20.0);
  EXPECT_EQ(a.cable->state().force_on_top_N, b.cable->state().force_on_top_N);
  EXPECT_EQ(a.cable->state().position_W, b.cable->state().position_W);
}

// The same tow with the vehicle off to one side: the chord turned 30 deg about z (the vehicle
// 30 deg to starboard of the towing direction, seen from the towing point), so the cable starts
// on the catenary in that tilted vertical plane and its normal drag has a y part. The sum of the
// end forces is again the straight cable's weight and 3-D Morison drag, to the same 1 % (the
// bow's second-order effect, the discretisation; measured (-202.02, 107.65, 151.23) N against
// (-201.70, 107.83, 151.49) N, 0.16 %); the ends pull toward each other across the towing
// direction.
TEST(LumpedCableAction, SteadyTowOffToOneSideCarriesTheDragIn3d) {
  const SceneDef scene = Load({"cable.model=lumped"});
  const hydro::LumpedCableParams p = LumpedCableParamsOf(scene);
  const double len = p.unstretched_length_m, u = 2.572;
  const double theta = 36.0 * hydro::kPi / 180.0, psi = 30.0 * hydro::kPi / 180.0;
  const Eigen::Vector3d span = 1.01 * len *
                               Eigen::Vector3d(std::cos(theta) * std::cos(psi),
                                               std::cos(theta) * std::sin(psi), std::sin(theta));
  TowedPair a(p, span, u);
  a.Run(20.0);
  const Eigen::Vector3d sum = a.cable->state().force_on_top_N + a.cable->state().force_on_bottom_N;
  const Eigen::Vector3d expected = StraightCableLoad(p, span, u);
  std::printf(
      "steady tow off to one side: cable forces sum (%.2f, %.2f, %.2f) N, straight-cable "
      "Morison (%.2f, %.2f, %.2f) N\n",
      sum.x(), sum.y(), sum.z(), expected.x(), expected.y(), expected.z());
  EXPECT_LT((sum - expected).norm(), 0.01 * expected.norm());
  EXPECT_GT(std::fabs(expected.y()), 0.1 * expected.norm());  // the drag has a y part
  EXPECT_GT(a.cable->state().force_on_bottom_N.y(), 0.0);     // toward the towing point (+y)
  EXPECT_LT(a.cable->state().force_on_top_N.y(), 0.0);
}

}  // namespace
}  // namespace towsim
