// Strip-theory hydrodynamics of one body (hydro/strip_body.h) as a Bullet adapter, with the
// explicit added-mass remainder and, optionally, the radiation memory.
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
#include "towsim/hydro/radiation_memory.h"
#include "towsim/hydro/sea.h"
#include "towsim/hydro/strip_body.h"

namespace towsim {

/// Strip-theory hydrodynamics on one body, plus the explicit added-mass remainder.
class HydroBodyAction : public btActionInterface {
 public:
  /// `model`, `waves` and `clock` must outlive the action.
  HydroBodyAction(btRigidBody* body, const hydro::StripBody* model, const hydro::RegularWave* waves,
                  const SimClock* clock, const AddedMassSplit& split, ImpulseBuffer* buffer);
  /// The same in any sea (regular, irregular or calm); `sea` must outlive the action.
  HydroBodyAction(btRigidBody* body, const hydro::StripBody* model, const hydro::Sea* sea,
                  const SimClock* clock, const AddedMassSplit& split, ImpulseBuffer* buffer);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// Forces of the last update (for outputs).
  const hydro::StripForces& last_forces() const { return last_; }

  /// Radiates the surface-piercing strips by the Cummins memory term instead of the model's
  /// constant b33 (give the model radiation_frequency_radps = 0): `kernels` as
  /// BuildRadiationKernels makes them (heave only), sampled at the world's fixed step. Each
  /// update convolves the strips' relative velocities up to the previous step (an explicit,
  /// one-step lag; summed over the strips that share a section, BodyMemoryTerm) and records
  /// this step's; the memory force joins last_forces(). Needs the Sea constructor. Throws
  /// std::invalid_argument on a size mismatch or with sway and roll kernels.
  void UseRadiationMemory(RadiationKernels kernels);

 private:
  btRigidBody* body_;
  const hydro::StripBody* model_;
  const hydro::RegularWave* waves_ = nullptr;  // one of waves_ and sea_ is set
  const hydro::Sea* sea_ = nullptr;
  const SimClock* clock_;
  AddedMassSplit split_;
  ImpulseBuffer* buffer_;
  hydro::PlanarState prev_;
  bool has_prev_ = false;
  hydro::StripForces last_;
  std::unique_ptr<BodyMemoryTerm> memory_;  // UseRadiationMemory
};

}  // namespace towsim
