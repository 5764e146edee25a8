#include "towsim/engine/added_mass_split.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

AddedMassSplit6 SplitAddedMass6(double dry_mass, const Eigen::Vector3d& dry_inertia,
                                const hydro::AddedMass6& added) {
  const Eigen::Matrix<double, 6, 6>& A = added.matrix;
  AddedMassSplit6 s;
  s.dry_mass_kg = dry_mass;
  s.dry_inertia_B = dry_inertia;
  const double a_iso = std::max({A(0, 0), A(1, 1), A(2, 2)});
  s.bullet_mass_kg = dry_mass + a_iso;
  s.bullet_inertia_B = dry_inertia + Eigen::Vector3d(A(3, 3), A(4, 4), A(5, 5));
  Eigen::Matrix<double, 6, 1> implicit;
  implicit << a_iso, a_iso, a_iso, A(3, 3), A(4, 4), A(5, 5);
  s.remainder = A;
  s.remainder.diagonal() -= implicit;
  Eigen::Matrix<double, 6, 1> m;
  m << s.bullet_mass_kg, s.bullet_mass_kg, s.bullet_mass_kg, s.bullet_inertia_B;
  const Eigen::Matrix<double, 6, 1> inv_sqrt = m.cwiseSqrt().cwiseInverse();
  const Eigen::Matrix<double, 6, 6> scaled =
      inv_sqrt.asDiagonal() * s.remainder * inv_sqrt.asDiagonal();
  const auto radius = [](const Eigen::Matrix<double, 6, 6>& x) {
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(x, Eigen::EigenvaluesOnly)
        .eigenvalues()
        .cwiseAbs()
        .maxCoeff();
  };
  s.explicit_ratio = radius(scaled);
  Eigen::Matrix<double, 6, 6> couplings = scaled;
  couplings.diagonal().setZero();
  s.coupling_ratio = radius(couplings);
  if (!(s.coupling_ratio < kMaxCouplingRatio)) {
    throw std::invalid_argument(
        "the added mass's couplings are too large for the explicit remainder (ratio " +
        std::to_string(s.coupling_ratio) +
        "); move the body origin (CG) closer to the hull's centre of added mass");
  }
  return s;
}

}  // namespace towsim
