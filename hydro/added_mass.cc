#include "towsim/hydro/added_mass.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace towsim::hydro {
namespace {

// Below this eccentricity α0 and β0 come from their series: the closed forms subtract terms
// that agree to O(e²) (atanh e − e ≈ e³/3), losing about log10(1/e²) digits; at e = 0.1 the
// series' first omitted term, e^24 ≈ 1e-24, is far below the rounding of either.
constexpr double kSeriesBelowEccentricity = 0.1;
constexpr int kSeriesTerms = 12;

}  // namespace

SpheroidAddedMass ProlateSpheroidAddedMass(double ratio) {
  if (!std::isfinite(ratio) || ratio < 1.0) {
    throw std::invalid_argument("spheroid length-to-diameter ratio must be finite and >= 1, got " +
                                std::to_string(ratio));
  }
  const double d_over_l = 1.0 / ratio;
  // 1 − e² = (D/L)² exactly; e² itself rounds to 1 for very slender bodies.
  const double one_minus_e2 = d_over_l * d_over_l;
  const double e2 = 1.0 - one_minus_e2;  // eccentricity squared
  const double e = std::sqrt(e2);
  SpheroidAddedMass k;
  double beta_minus_alpha = 0.0;
  if (e < kSeriesBelowEccentricity) {
    // α0 = 2/3 − a, a = Σ_{n>=1} 4 e^{2n}/((2n+1)(2n+3)); β0 = 2/3 + a/2 (α0 + 2β0 = 2); both
    // from atanh e = Σ e^{2n+1}/(2n+1), so β0 − α0 = 3a/2. Then k1 = (2 − 3a)/(4 + 3a) and
    // k2 = (4 + 3a)/(8 − 3a): exactly 1/2 at the sphere, where 2/3 would round.
    double a = 0.0, e2n = 1.0;
    for (int n = 1; n <= kSeriesTerms; ++n) {
      e2n *= e2;
      a += 4.0 * e2n / ((2.0 * n + 1.0) * (2.0 * n + 3.0));
    }
    k.k1 = (2.0 - 3.0 * a) / (4.0 + 3.0 * a);
    k.k2 = (4.0 + 3.0 * a) / (8.0 - 3.0 * a);
    beta_minus_alpha = 1.5 * a;
  } else {
    // Lamb's closed forms, with ½ ln((1+e)/(1−e)) = ln((1+e)/√(1−e²)) (finite as e → 1).
    const double at = std::log((1.0 + e) / d_over_l);
    const double e3 = e2 * e;
    const double alpha0 = 2.0 * one_minus_e2 / e3 * (at - e);
    const double beta0 = 1.0 / e2 - one_minus_e2 / e3 * at;
    k.k1 = alpha0 / (2.0 - alpha0);
    k.k2 = beta0 / (2.0 - beta0);
    beta_minus_alpha = beta0 - alpha0;
  }
  // k' = e⁴(β0−α0)/((2−e²)(2e² − (2−e²)(β0−α0))); the sphere's 0/0 is the limit 0 (k' ≈ e⁴/6).
  if (e2 > 0.0) {
    const double two_minus_e2 = 2.0 - e2;
    k.k_pitch =
        e2 * e2 * beta_minus_alpha / (two_minus_e2 * (2.0 * e2 - two_minus_e2 * beta_minus_alpha));
  }
  return k;
}

}  // namespace towsim::hydro
