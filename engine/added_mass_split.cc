#include "towsim/engine/added_mass_split.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace towsim {

AddedMassSplit SplitAddedMass(double dry_mass, double dry_inertia, const hydro::AddedMass& a,
                              bool surge_free) {
  AddedMassSplit s;
  s.dry_mass_kg = dry_mass;
  s.dry_pitch_inertia_kgm2 = dry_inertia;
  const double a_iso = surge_free ? std::max(a.a11_kg, a.a33_kg) : a.a33_kg;
  s.bullet_mass_kg = dry_mass + a_iso;
  s.bullet_pitch_inertia_kgm2 = dry_inertia + a.a55_kgm2;
  s.surge_remainder_kg = surge_free ? a.a11_kg - a_iso : 0.0;
  s.heave_remainder_kg = a.a33_kg - a_iso;
  s.coupling_kgm = a.a35_kgm;
  if (std::abs(s.coupling_kgm) >= 0.5 * std::sqrt(s.bullet_mass_kg * s.bullet_pitch_inertia_kgm2)) {
    throw std::invalid_argument(
        "heave-pitch added-mass coupling A35 is too large for the explicit remainder; move the "
        "body origin (CG) closer to the hull's centre of added mass");
  }
  return s;
}

}  // namespace towsim
