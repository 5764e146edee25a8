// Strip-theory hydrodynamics of one body in six degrees of freedom (the 3-D kernel,
// StripBody::Forces on a RigidState in a DirectionalSea) as a Bullet adapter, with the explicit
// 6-DOF added-mass remainder (AddedMassSplit6).
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <memory>
#include <vector>

#include "towsim/engine/added_mass_split.h"
#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/clock.h"
#include "towsim/engine/impulse_buffer.h"
#include "towsim/engine/strip_memory.h"
#include "towsim/hydro/directional_sea.h"
#include "towsim/hydro/rigid_state.h"
#include "towsim/hydro/strip_body.h"

namespace towsim {

/// The 3-D strip forces on a free body, plus the explicit added-mass remainder −R a (a the
/// body-axis acceleration of this step, predicted from the last two). The body's Bullet mass and
/// principal inertia must be the split's (bullet_mass_kg, bullet_inertia_B) and its centre of mass
/// the strip model's body origin. The piercing strips radiate by the model's constant
/// coefficients, or by the memory term (UseRadiationMemory): in heave, and with sway and roll
/// kernels in sway and roll.
class HydroBodyAction3 : public btActionInterface {
 public:
  /// `model`, `sea` and `clock` must outlive the action.
  HydroBodyAction3(btRigidBody* body, const hydro::StripBody* model,
                   const hydro::DirectionalSea* sea, const SimClock* clock,
                   const AddedMassSplit6& split, ImpulseBuffer* buffer);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// Forces of the last update (for outputs).
  const hydro::StripForces3& last_forces() const { return last_; }
  /// The whole wrench the last update applied (world axes, moment about the body origin):
  /// last_forces() and the explicit added-mass remainder.
  const hydro::Wrench& last_applied() const { return applied_; }

  /// Radiates the surface-piercing strips by the Cummins memory term, as
  /// HydroBodyAction::UseRadiationMemory does (give the model radiation_frequency_radps = 0): in
  /// heave, and in sway and roll too when `kernels` has their kernels (BuildRadiationKernels
  /// with sway_roll; the model then needs sway_roll_frequency_radps = 0, else it throws on the
  /// first update). Summed over the strips that share a section (BodyMemoryTerm), it joins
  /// last_forces(). Throws std::invalid_argument on a size mismatch.
  void UseRadiationMemory(RadiationKernels kernels);

 private:
  btRigidBody* body_;
  const hydro::StripBody* model_;
  const hydro::DirectionalSea* sea_;
  const SimClock* clock_;
  AddedMassSplit6 split_;
  ImpulseBuffer* buffer_;
  hydro::DirectionalSea::Column column_;  // the sea's workspace, allocated on the first update
  hydro::RigidState prev_;
  bool has_prev_ = false;
  Eigen::Matrix<double, 6, 1> prev_accel_ = Eigen::Matrix<double, 6, 1>::Zero();  // body axes
  bool has_prev_accel_ = false;
  hydro::StripForces3 last_;
  hydro::Wrench applied_;
  std::unique_ptr<BodyMemoryTerm> memory_;  // UseRadiationMemory
};

}  // namespace towsim
