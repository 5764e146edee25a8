// The added-mass split: which part of a body's added mass goes into its Bullet mass and
// inertia, and which is applied explicitly by its HydroBodyAction.
#pragma once

#include <Eigen/Core>

#include "towsim/hydro/strip_body.h"  // AddedMass, AddedMass6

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

/// The split in six degrees of freedom, by the same rule: Bullet's scalar mass takes the
/// largest translational added mass A_iso = max(A11, A22, A33), its principal inertia (about
/// the body axes, which must be the body's principal axes) the rotational diagonal A44, A55,
/// A66; the rest, R = A − diag(A_iso, A_iso, A_iso, A44, A55, A66) (translational deficits
/// <= 0 and every coupling), is applied explicitly as −R a from the previous step's
/// acceleration a = (u̇, v̇, ẇ, ṗ, q̇, ṙ) in body axes. That lagged iteration converges when the
/// spectral radius of M^{-1/2} R M^{-1/2} (M the Bullet mass matrix) is below 1. The deficits
/// alone always are (A_ii − A_iso > −A_iso > −(m + A_iso)) and converge monotonically, as in
/// the planar split; the couplings, R's off-diagonal part scaled the same way, are checked to
/// have a spectral radius below kMaxCouplingRatio, the planar split's |A35| < √(m I)/2.
struct AddedMassSplit6 {
  double dry_mass_kg = 0.0;
  Eigen::Vector3d dry_inertia_B = Eigen::Vector3d::Zero();     ///< roll, pitch, yaw, about G
  double bullet_mass_kg = 0.0;                                 ///< dry mass + A_iso
  Eigen::Vector3d bullet_inertia_B = Eigen::Vector3d::Zero();  ///< dry + (A44, A55, A66)
  Eigen::Matrix<double, 6, 6> remainder = Eigen::Matrix<double, 6, 6>::Zero();  ///< R
  double explicit_ratio = 0.0;  ///< the spectral radius of the whole scaled remainder
  double coupling_ratio = 0.0;  ///< that of its off-diagonal part
};

/// The largest spectral radius of the scaled explicit couplings SplitAddedMass6 accepts.
inline constexpr double kMaxCouplingRatio = 0.5;

/// Builds the 6-DOF split of the added mass `a` (about the centre of mass, body axes) of a body
/// of dry mass m and principal inertia `dry_inertia_B`. Throws std::invalid_argument if the
/// explicit part would be unstable (the message says which coupling dominates).
AddedMassSplit6 SplitAddedMass6(double dry_mass_kg, const Eigen::Vector3d& dry_inertia_B,
                                const hydro::AddedMass6& a);

}  // namespace towsim
