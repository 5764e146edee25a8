// The added-mass split: which part of a body's added mass goes into its Bullet mass and
// inertia, and which is applied explicitly by its HydroBodyAction.
#pragma once

#include "towsim/hydro/strip_body.h"  // AddedMass

namespace towsim {

/// How a body's added mass is split between Bullet's mass and explicit forces. Bullet has a
/// scalar mass and applying −A·a from the previous step's acceleration is unstable once A
/// exceeds the body's mass. So the largest translational added mass A_iso and the pitch added
/// inertia go into the Bullet mass and inertia (implicit, always stable); what is left — the
/// surge deficit A11 − A_iso (<= 0) and the heave–pitch coupling A35 — is applied explicitly
/// from the previous step's acceleration. With ΔA <= 0 that lagged term converges
/// monotonically (ratio |ΔA|/m_bullet < 1), and the coupling is checked to stay below the
/// Bullet inertia (|A35| < √(m I)/2).
///
/// So a host's collisions meet the Bullet mass, heavier than the body: a game's own contact
/// response should use dry_mass_kg.
struct AddedMassSplit {
  double dry_mass_kg = 0.0;                ///< the body's own mass, as given
  double dry_pitch_inertia_kgm2 = 0.0;     ///< its own pitch inertia, as given
  double bullet_mass_kg = 0.0;             ///< dry mass + A_iso
  double bullet_pitch_inertia_kgm2 = 0.0;  ///< dry inertia + A55
  double surge_remainder_kg = 0.0;         ///< A11 − A_iso (<= 0)
  double heave_remainder_kg = 0.0;         ///< A33 − A_iso (<= 0)
  double coupling_kgm = 0.0;               ///< A35
};

/// Builds the split; throws std::invalid_argument if the explicit coupling would be unstable.
AddedMassSplit SplitAddedMass(double dry_mass_kg, double dry_pitch_inertia_kgm2,
                              const hydro::AddedMass& a, bool surge_free);

}  // namespace towsim
