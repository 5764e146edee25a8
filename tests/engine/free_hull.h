// Test support for the engine tests of free hulls: a box hull with its sections solved at a
// radiation frequency, alone in its own Bullet world as towsim sets bodies up (engine/adapters.h),
// free in six degrees of freedom or held in the x–z plane; and the zero crossings of a record.
// Header-only (inline): more than one test file of an executable includes it.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <vector>

#include "towsim/engine/adapters.h"
#include "towsim/engine/contact_free_bullet.h"
#include "towsim/engine/hydro_body_action_3d.h"
#include "towsim/engine/strip_memory.h"
#include "towsim/hydro/attitude.h"

namespace towsim {

/// A box hull (HullShape::kBox) with no cross-flow drag and no viscous roll damping, its body
/// origin at the CG on the centreline, floating freely in water of density kRho.
struct BoxHull {
  static constexpr double kRho = 1025.0;  ///< the water's density of every FreeHull [kg/m³]
  static constexpr double kG = 9.80665;   ///< gravity of every FreeHull [m/s²]
  double length_m = 0.0, beam_m = 0.0, height_m = 0.0, mass_kg = 0.0;
  double kg_m = 0.0;                                     ///< the CG above the keel
  double roll_gyradius_m = 0.0, pitch_gyradius_m = 0.0;  ///< yaw's is the pitch's
  int strips = 20;

  /// The strip model with its piercing sections solved at the calm draft (the floating heave,
  /// written to `heave_z`), radiating at ω [rad/s].
  hydro::StripBody Model(double omega, double* heave_z) const {
    hydro::StripBodyDef d;
    d.shape = hydro::HullShape::kBox;
    d.length_m = length_m;
    d.beam_m = beam_m;
    d.height_m = height_m;
    d.hull_center_B = {0.0, 0.5 * height_m - kg_m};
    d.strips = strips;
    d.crossflow_drag_coefficient = 0.0;
    d.radiation_frequency_radps = omega;
    const hydro::StripBody bare = hydro::StripBody::Create(d);
    *heave_z = bare.FloatingHeave(mass_kg, kRho);
    return bare.WithSectionRadiation(*heave_z, kRho, kG);
  }
  /// The principal inertia about the CG [kg m²].
  Eigen::Vector3d Inertia() const {
    return mass_kg * Eigen::Vector3d(roll_gyradius_m * roll_gyradius_m,
                                     pitch_gyradius_m * pitch_gyradius_m,
                                     pitch_gyradius_m * pitch_gyradius_m);
  }
  /// T = m/(ρ L B) [m].
  double Draft() const { return mass_kg / (kRho * length_m * beam_m); }
  /// GM_T = KB + BM_T − KG of the box [m].
  double Gm() const {
    const double T = Draft();
    return 0.5 * T + beam_m * beam_m / (12.0 * T) - kg_m;
  }
};

/// How a FreeHull starts and what holds it.
struct FreeHullOptions {
  bool planar = false;                  ///< held in the x–z plane with the planar HydroBodyAction
  bool surge_locked = false;            ///< 6-DOF: x kept at the start's velocity
  hydro::EulerAngles start_attitude{};  ///< at the calm floating heave, x = y = 0
  double start_speed_mps = 0.0;         ///< along x
  /// 6-DOF only: the sea's waves ramped in over this time (DirectionalSea::WithRamp), 0 none.
  double wave_ramp_s = 0.0;
  /// 6-DOF only: > 0 radiates heave, sway and roll by the Cummins memory term
  /// (BuildRadiationKernels, the kernels sampled at this step, which must be Step's dt) instead
  /// of at the radiation frequency; 0 none.
  double memory_time_step_s = 0.0;
};

/// One hull alone in its own Bullet world, as towsim sets bodies up (engine/adapters.h): free in
/// six degrees of freedom with HydroBodyAction3 in the wave's long-crested DirectionalSea, or
/// held in the x–z plane with the planar HydroBodyAction in the wave itself. Bullet's mass and
/// inertia hold the added mass that SplitAddedMass6 (SplitAddedMass) puts there, taken once at
/// the calm equilibrium. Adapters in the documented order: clock, gravity, hydro, impulse
/// buffer. Throws std::invalid_argument for a ramp on a planar hull (the planar adapter reads
/// the RegularWave, which has none).
class FreeHull {
 public:
  FreeHull(const BoxHull& hull, double omega, const hydro::RegularWave& wave,
           const FreeHullOptions& options = {})
      : model_(hull.Model(options.memory_time_step_s > 0.0 ? 0.0 : omega, &heave_z_)),
        wave_(wave),
        sea_(hydro::DirectionalSea::FromRegular(wave).WithRamp(options.wave_ramp_s)) {
    if (options.planar && (options.wave_ramp_s > 0.0 || options.memory_time_step_s > 0.0)) {
      throw std::invalid_argument("FreeHull: a wave ramp or the memory term needs the 6-DOF hull");
    }
    hydro::RigidState eq;
    eq.position_W = {0.0, 0.0, heave_z_};
    world_.setGravity(btVector3(0, 0, 0));
    const Eigen::Vector3d I = hull.Inertia();
    double mass = 0.0;
    btVector3 inertia;
    if (options.planar) {
      planar_split_ = SplitAddedMass(hull.mass_kg, I.y(),
                                     model_.AddedMassAt(hydro::ToPlanar(eq), BoxHull::kRho), false);
      mass = planar_split_.bullet_mass_kg;
      inertia = btVector3(1, 1, 1) * planar_split_.bullet_pitch_inertia_kgm2;
    } else {
      split_ = SplitAddedMass6(hull.mass_kg, I, model_.AddedMass6At(eq, BoxHull::kRho));
      mass = split_.bullet_mass_kg;
      const Eigen::Vector3d& J = split_.bullet_inertia_B;
      inertia = btVector3(J.x(), J.y(), J.z());
    }
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, &shape_, inertia);
    const Eigen::Quaterniond q = hydro::OrientationFromEuler(options.start_attitude);
    info.m_startWorldTransform.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    info.m_startWorldTransform.setOrigin(btVector3(0, 0, heave_z_));
    body_ = std::make_unique<btRigidBody>(info);
    if (options.planar) {
      body_->setLinearFactor(btVector3(0, 0, 1));
      body_->setAngularFactor(btVector3(0, 1, 0));
    } else if (options.surge_locked) {
      body_->setLinearFactor(btVector3(0, 1, 1));
    }
    body_->setActivationState(DISABLE_DEACTIVATION);
    body_->setLinearVelocity(btVector3(options.start_speed_mps, 0, 0));
    world_.addRigidBody(body_.get(), 0, 0);
    gravity_ = std::make_unique<GravityAction>(body_.get(), hull.mass_kg, BoxHull::kG, &impulses_);
    if (options.planar) {
      hydro_ = std::make_unique<HydroBodyAction>(body_.get(), &model_, &wave_, &clock_,
                                                 planar_split_, &impulses_);
    } else {
      hydro3_ = std::make_unique<HydroBodyAction3>(body_.get(), &model_, &sea_, &clock_, split_,
                                                   &impulses_);
      if (options.memory_time_step_s > 0.0) {
        RadiationKernelBuild build;
        build.time_step_s = options.memory_time_step_s;
        build.sway_roll = true;
        hydro3_->UseRadiationMemory(
            BuildRadiationKernels(model_, heave_z_, BoxHull::kRho, BoxHull::kG, build));
      }
    }
    for (btActionInterface* a : Actions()) world_.addAction(a);
  }
  ~FreeHull() {
    for (btActionInterface* a : Actions()) world_.removeAction(a);
    world_.removeRigidBody(body_.get());
  }
  FreeHull(const FreeHull&) = delete;
  FreeHull& operator=(const FreeHull&) = delete;

  const hydro::StripBody& model() const { return model_; }
  const AddedMassSplit6& split() const { return split_; }
  /// The calm floating heave of the body origin [m].
  double heave_z() const { return heave_z_; }
  /// The simulated time at the end of the last step [s].
  double time_s() const { return clock_.t_s; }
  hydro::RigidState state() const { return ReadRigidState(*body_); }
  hydro::EulerAngles attitude() const { return hydro::EulerFromOrientation(state().orientation); }
  /// One Bullet step of dt [s], no substeps.
  void Step(double dt) { world_.stepSimulation(dt, 0, dt); }

 private:
  std::vector<btActionInterface*> Actions() {
    return {&clock_action_, gravity_.get(),
            hydro_ ? static_cast<btActionInterface*>(hydro_.get()) : hydro3_.get(), &impulses_};
  }
  double heave_z_ = 0.0;
  hydro::StripBody model_;
  hydro::RegularWave wave_;
  hydro::DirectionalSea sea_;
  AddedMassSplit planar_split_;
  AddedMassSplit6 split_;
  ContactFreeBullet<> bullet_;
  ContactFreeWorld& world_ = bullet_.world;
  btSphereShape shape_{0.1};
  std::unique_ptr<btRigidBody> body_;
  SimClock clock_;
  ClockAction clock_action_{&clock_};
  ImpulseBuffer impulses_;
  std::unique_ptr<GravityAction> gravity_;
  std::unique_ptr<HydroBodyAction> hydro_;
  std::unique_ptr<HydroBodyAction3> hydro3_;
};

/// Times of the upward zero crossings of x sampled every dt, linearly interpolated [s].
inline std::vector<double> UpCrossings(const std::vector<double>& x, double dt) {
  std::vector<double> t;
  for (size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < 0.0 && x[i] >= 0.0) t.push_back(dt * (i - 1 + x[i - 1] / (x[i - 1] - x[i])));
  }
  return t;
}

}  // namespace towsim
