// JointSolver and ContactFreeWorld against Bullet's own solver and world: two copies of a
// vehicle-and-shifting-weight world, planar or free in six degrees of freedom, stepped side by
// side, must stay equal.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "towsim/engine/adapters.h"
#include "towsim/hydro/frames.h"

namespace towsim {
namespace {

// The factors of the bodies' motions (btRigidBody::setLinearFactor, setAngularFactor).
struct Factors {
  btVector3 vehicle_linear, weight_linear, angular;
};
const Factors kPlanar{btVector3(1, 0, 1), btVector3(1, 0, 1), btVector3(0, 1, 0)};
const Factors kFree{btVector3(1, 1, 1), btVector3(1, 1, 1), btVector3(1, 1, 1)};

// A vehicle pitching and heaving under varying forces, and a weight driven along a slider whose
// axis points aft, with hard stops and a motor: the constraint rows of towsim's reference world.
// Free bodies also sway, roll and yaw under forces and moments out of the plane.
template <typename Solver, typename World>
class SliderWorld {
 public:
  explicit SliderWorld(const Factors& f) : out_of_plane_(f.angular.x() != 0.0) {
    world_.setGravity(btVector3(0, 0, 0));
    world_.getSolverInfo().m_numIterations = 50;
    vehicle_ = MakeBody(180.0, 45.0, btVector3(0, 0, -16.0), f.vehicle_linear, f.angular);
    weight_ = MakeBody(15.0, 0.15, btVector3(0, 0, -16.1), f.weight_linear, f.angular);
    // The axis aft: a half turn about z, as Simulation builds it (its rotation has components
    // of 1e-16 out of the plane, so no row is exactly planar).
    const btQuaternion aft(btVector3(0, 0, 1), hydro::kPi);
    slider_ = std::make_unique<btSliderConstraint>(*vehicle_, *weight_,
                                                   btTransform(aft, btVector3(0, 0, -0.1)),
                                                   btTransform(aft, btVector3(0, 0, 0)), true);
    slider_->setLowerAngLimit(0.0);
    slider_->setUpperAngLimit(0.0);
    slider_->setLowerLinLimit(-0.4);
    slider_->setUpperLinLimit(0.4);
    slider_->setPoweredLinMotor(true);
    slider_->setMaxLinMotorForce(200.0);
    world_.addRigidBody(vehicle_.get(), 0, 0);
    world_.addRigidBody(weight_.get(), 0, 0);
    world_.addConstraint(slider_.get(), true);
  }
  ~SliderWorld() {
    world_.removeConstraint(slider_.get());
    world_.removeRigidBody(weight_.get());
    world_.removeRigidBody(vehicle_.get());
  }

  void Step(int i) {
    const double t = 0.01 * i;
    // Forces of the size the adapters apply; the command reverses every 12.6 s, so the weight
    // (0.1 m/s) runs into both stops at 0.4 m (the slider's own position, getLinearPos; a
    // reversal every 6.3 s reached only 0.22 m, which the world x of the weight, mixed with the
    // pitch, had hidden).
    vehicle_->applyCentralForce(btVector3(300.0 * std::sin(t), 0, 150.0 * std::cos(1.7 * t)));
    vehicle_->applyTorque(btVector3(0, 40.0 * std::sin(0.9 * t), 0));
    if (out_of_plane_) {
      vehicle_->applyCentralForce(btVector3(0, 80.0 * std::sin(1.3 * t), 0));
      vehicle_->applyTorque(btVector3(25.0 * std::cos(1.1 * t), 0, 15.0 * std::sin(0.7 * t)));
    }
    weight_->applyCentralForce(btVector3(0, 0, -15.0 * 9.80665));
    slider_->setTargetLinMotorVelocity(std::sin(0.25 * t) > 0 ? 0.1 : -0.1);
    world_.stepSimulation(0.01, 0, 0.01);
  }

  const btRigidBody& vehicle() const { return *vehicle_; }
  const btRigidBody& weight() const { return *weight_; }
  const Solver& solver() const { return solver_; }
  const btSliderConstraint& slider() const { return *slider_; }
  const World& world() const { return world_; }

 private:
  std::unique_ptr<btRigidBody> MakeBody(double mass, double inertia, const btVector3& p,
                                        const btVector3& linear_factor,
                                        const btVector3& angular_factor) {
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, &marker_,
                                                  btVector3(inertia, inertia, inertia));
    info.m_startWorldTransform.setOrigin(p);
    auto body = std::make_unique<btRigidBody>(info);
    body->setLinearFactor(linear_factor);
    body->setAngularFactor(angular_factor);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setLinearVelocity(btVector3(2.5, 0, 0));
    return body;
  }

  bool out_of_plane_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  Solver solver_;
  World world_{&dispatcher_, &broadphase_, &solver_, &config_};
  btSphereShape marker_{0.05};  // bodies need a shape to be in the world; they never collide
  std::unique_ptr<btRigidBody> vehicle_, weight_;
  std::unique_ptr<btSliderConstraint> slider_;
};

// Equal as doubles (== also takes −0 for +0: the planar loop may leave a locked component's
// zero with the other sign, which no arithmetic on it can tell apart).
void ExpectSameState(const btRigidBody& a, const btRigidBody& b, int step) {
  const btTransform& ta = a.getCenterOfMassTransform();
  const btTransform& tb = b.getCenterOfMassTransform();
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(ta.getOrigin()[i], tb.getOrigin()[i]) << "position " << i << " at step " << step;
    ASSERT_EQ(a.getLinearVelocity()[i], b.getLinearVelocity()[i])
        << "velocity " << i << " at step " << step;
    ASSERT_EQ(a.getAngularVelocity()[i], b.getAngularVelocity()[i])
        << "angular velocity " << i << " at step " << step;
    for (int j = 0; j < 3; ++j) {
      ASSERT_EQ(ta.getBasis()[i][j], tb.getBasis()[i][j]) << "basis at step " << step;
    }
  }
}

using BulletWorld = SliderWorld<btSequentialImpulseConstraintSolver, btDiscreteDynamicsWorld>;
using TowsimWorld = SliderWorld<JointSolver, ContactFreeWorld>;

// Steps both worlds 3000 times on the lean loop `path`: equal states at every step; the run
// exercised the motor and both stops (the limit rows), not only a resting slider, and the
// shortcut for sweeps that repeat the previous one exactly.
void ExpectBitForBitOnTheLeanLoop(const Factors& f, JointSolver::Path path) {
  if (sizeof(btScalar) != sizeof(double)) {
    GTEST_SKIP() << "single-precision Bullet: the lean loops are off (engine/joint_solver.cc)";
  }
  BulletWorld bullet(f);
  TowsimWorld lean(f);
  ASSERT_TRUE(lean.world().contact_free());
  double travel_min = 0.0, travel_max = 0.0, roll_max = 0.0;
  for (int i = 0; i < 3000; ++i) {
    bullet.Step(i);
    lean.Step(i);
    ASSERT_EQ(lean.solver().last_path(), path) << "another loop at step " << i;
    ExpectSameState(bullet.vehicle(), lean.vehicle(), i);
    ExpectSameState(bullet.weight(), lean.weight(), i);
    const double travel = lean.slider().getLinearPos();  // along the slider's (aft) axis
    travel_min = std::min(travel_min, travel);
    travel_max = std::max(travel_max, travel);
    roll_max =
        std::max(roll_max, std::abs(static_cast<double>(lean.vehicle().getAngularVelocity().x())));
  }
  EXPECT_LT(travel_min, -0.35);
  EXPECT_GT(travel_max, 0.35);
  EXPECT_GT(lean.solver().repeated_sweeps(), 3000);
  if (f.angular.x() != 0.0) {
    EXPECT_GT(roll_max, 0.01) << "the free world did not roll";
  }
}

TEST(JointSolver, StepsBitForBitLikeBulletsSolverAndWorldInThePlane) {
  ExpectBitForBitOnTheLeanLoop(kPlanar, JointSolver::Path::kPlanar);
}

TEST(JointSolver, StepsBitForBitLikeBulletsSolverAndWorldInSixDegreesOfFreedom) {
  ExpectBitForBitOnTheLeanLoop(kFree, JointSolver::Path::kFree);
}

TEST(JointSolver, UsesBulletsLoopWhenTheBodiesAreNeitherPlanarNorFree) {
  // Vehicle free in y but turning only in pitch: the planar loop's dropped components would not
  // be zero, and the free loop's unit factors do not hold.
  const Factors mixed{btVector3(1, 1, 1), btVector3(1, 0, 1), btVector3(0, 1, 0)};
  BulletWorld bullet(mixed);
  TowsimWorld lean(mixed);
  for (int i = 0; i < 300; ++i) {
    bullet.Step(i);
    lean.Step(i);
    ASSERT_EQ(lean.solver().last_path(), JointSolver::Path::kBullet);
    ExpectSameState(bullet.vehicle(), lean.vehicle(), i);
  }
}

TEST(ContactFreeWorld, StepsLikeBulletOnceABodyCanCollide) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  ContactFreeWorld world(&dispatcher, &broadphase, &solver, &config);
  btSphereShape sphere(0.5);
  btRigidBody quiet(1.0, nullptr, &sphere, btVector3(1, 1, 1));
  btRigidBody colliding(1.0, nullptr, &sphere, btVector3(1, 1, 1));
  world.addRigidBody(&quiet, 0, 0);
  EXPECT_TRUE(world.contact_free());
  world.addRigidBody(&colliding);  // Bullet's default group and mask
  EXPECT_FALSE(world.contact_free());
  world.removeRigidBody(&colliding);
  world.removeRigidBody(&quiet);
}

// A world that collides past ContactFreeCollisionInfo's small pools (40 spheres dropped on a
// ground box: 40 contact manifolds and their algorithms against 16 pooled) draws the rest from
// the heap, as Bullet does when its pools run out, and the spheres come to rest on the ground.
// A smoke test of that fallback: pool or heap only changes where a manifold lives, so beside
// Bullet's default configuration (4096 pooled) the bodies move bit for bit.
TEST(ContactFreeWorld, ItsSmallPoolsCollideLikeBulletsDefaultConfiguration) {
  constexpr int kSpheres = 40;
  static_assert(kSpheres > kContactFreePoolSize);
  struct Scene {
    explicit Scene(const btDefaultCollisionConstructionInfo& info)
        : config(info), world(&dispatcher, &broadphase, &solver, &config) {
      world.setGravity(btVector3(0, 0, -9.81));
      ground.setFriction(0.5);
      world.addRigidBody(&ground);
      for (int i = 0; i < kSpheres; ++i) {
        btRigidBody::btRigidBodyConstructionInfo ci(1.0, nullptr, &sphere,
                                                    btVector3(0.1, 0.1, 0.1));
        ci.m_startWorldTransform.setOrigin(btVector3(2.0 * i, 0, 1.1 + 0.01 * i));
        balls.push_back(std::make_unique<btRigidBody>(ci));
        world.addRigidBody(balls.back().get());
      }
    }
    ~Scene() {
      for (auto& b : balls) world.removeRigidBody(b.get());
      world.removeRigidBody(&ground);
    }
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    ContactFreeWorld world;
    btBoxShape ground_shape{btVector3(100, 10, 0.5)};
    btRigidBody ground{0.0, nullptr, &ground_shape};
    btSphereShape sphere{0.5};
    std::vector<std::unique_ptr<btRigidBody>> balls;
  };
  Scene small(ContactFreeCollisionInfo()), bullet{btDefaultCollisionConstructionInfo()};
  for (int step = 0; step < 200; ++step) {
    small.world.stepSimulation(0.01, 0, 0.01);
    bullet.world.stepSimulation(0.01, 0, 0.01);
  }
  EXPECT_EQ(small.dispatcher.getNumManifolds(), kSpheres);
  for (int i = 0; i < kSpheres; ++i) {
    const btVector3& p = small.balls[i]->getCenterOfMassPosition();
    const btVector3& q = bullet.balls[i]->getCenterOfMassPosition();
    EXPECT_EQ(p.x(), q.x()) << i;
    EXPECT_EQ(p.z(), q.z()) << i;
    // Resting on the ground's top (z = 0.5) at its radius, 1 mm allowed for the penetration
    // the contact solver leaves (measured below 1e-6 m after 2 s).
    EXPECT_NEAR(p.z(), 1.0, 1e-3) << i;
    if (i == 0) std::printf("[measured] sphere 0 rests at z = %.6f m\n", p.z());
  }
}

}  // namespace
}  // namespace towsim
