// Lamb's added-mass coefficients of a prolate spheroid against his table, the integrals that
// define them (by quadrature) and their sphere and slender limits.
#include "towsim/hydro/added_mass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace towsim::hydro {
namespace {

// Lamb's α0 and β0 straight from their definitions (Hydrodynamics §373, semi-axes a = L/2
// along the axis and b = D/2 across it):
//   α0 = a b² ∫0^∞ dλ / ((a²+λ)^{3/2} (b²+λ)),  β0 = a b² ∫0^∞ dλ / ((a²+λ)^{1/2} (b²+λ)²),
// by composite Simpson on λ = b² (1/(1−x)² − 1), x ∈ [0, 1), which makes both integrands
// vanish like (1−x)² at x = 1, so the rule converges as h⁴ (4000 panels: ~1e-12).
void LambIntegralsByQuadrature(double ratio, double* alpha0, double* beta0) {
  const double a = 0.5 * ratio, b = 0.5;
  const auto integrands = [a, b](double x, double* fa, double* fb) {
    if (x >= 1.0) {
      *fa = *fb = 0.0;
      return;
    }
    const double s = 1.0 / (1.0 - x);
    const double lambda = b * b * (s * s - 1.0);
    const double dlambda_dx = 2.0 * b * b * s * s * s;
    const double ra = std::sqrt(a * a + lambda), rb = b * b + lambda;
    *fa = a * b * b * dlambda_dx / (ra * ra * ra * rb);
    *fb = a * b * b * dlambda_dx / (ra * rb * rb);
  };
  const int n = 4000;  // panels (even)
  const double h = 1.0 / n;
  double sa = 0.0, sb = 0.0;
  for (int i = 0; i <= n; ++i) {
    double fa = 0.0, fb = 0.0;
    integrands(i * h, &fa, &fb);
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sa += w * fa;
    sb += w * fb;
  }
  *alpha0 = sa * h / 3.0;
  *beta0 = sb * h / 3.0;
}

TEST(AddedMass, SpheroidMatchesLambsTable) {
  // Lamb's table (Hydrodynamics §373) at L/D = 2: k1 = 0.210, k2 = 0.704, to three decimals.
  // Tolerance: half a unit of the table's last digit. (k' is checked against its defining
  // integrals below rather than against a printed table.)
  const SpheroidAddedMass k = ProlateSpheroidAddedMass(2.0);
  EXPECT_NEAR(k.k1, 0.210, 5e-4);
  EXPECT_NEAR(k.k2, 0.704, 5e-4);
}

TEST(AddedMass, SpheroidMatchesLambsIntegralsByQuadrature) {
  // The closed forms (and, near the sphere, the series) against α0, β0 integrated numerically
  // from their definitions, through Lamb's k1 = α0/(2−α0), k2 = β0/(2−β0) and k'. Tolerance
  // 1e-9: the quadrature is good to ~1e-12, and k' divides by 2e² − (2−e²)(β0−α0) ≈ 1.2 e²,
  // which at L/D = 1.001 (e² = 2e-3) amplifies that error by ~400.
  for (double ratio : {1.001, 1.004, 1.01, 1.1, 1.5, 2.0, 3.0, 7.0, 20.0}) {
    SCOPED_TRACE("L/D = " + std::to_string(ratio));
    double alpha0 = 0.0, beta0 = 0.0;
    LambIntegralsByQuadrature(ratio, &alpha0, &beta0);
    const double e2 = 1.0 - 1.0 / (ratio * ratio);
    const double d = beta0 - alpha0;
    const SpheroidAddedMass k = ProlateSpheroidAddedMass(ratio);
    EXPECT_NEAR(k.k1, alpha0 / (2.0 - alpha0), 1e-9);
    EXPECT_NEAR(k.k2, beta0 / (2.0 - beta0), 1e-9);
    EXPECT_NEAR(k.k_pitch, e2 * e2 * d / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * d)), 1e-9);
  }
}

TEST(AddedMass, SphereIsHalfTheDisplacedMassInEveryDirection) {
  // A sphere's added mass is ρV/2 whatever the direction (Lamb §92), and a rotating sphere
  // moves no fluid: k1 = k2 = 1/2, k' = 0, exactly, without a 0/0.
  const SpheroidAddedMass k = ProlateSpheroidAddedMass(1.0);
  EXPECT_EQ(k.k1, 0.5);
  EXPECT_EQ(k.k2, 0.5);
  EXPECT_EQ(k.k_pitch, 0.0);
}

TEST(AddedMass, SpheroidIsSmoothThroughTheSphere) {
  // Expanding the series by hand: with e² = 1 − (D/L)², k1 = 1/2 − 3e²/10 + O(e⁴),
  // k2 = 1/2 + 3e²/20 + O(e⁴), k' = e⁴/6 + O(e⁶). For L/D = 1 + δ from 1e-12 up to 1e-3 the
  // coefficients must follow these leading terms with an error of the next order (tolerance
  // e⁴ for k1, k2 and e⁶ for k', the dropped terms' size with their coefficients below 1),
  // whichever branch (series or closed form) the function takes at that e.
  for (double delta : {1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 5e-3, 1e-2}) {
    SCOPED_TRACE("L/D = 1 + " + std::to_string(delta));
    const double ratio = 1.0 + delta;
    const double e2 = 1.0 - 1.0 / (ratio * ratio);
    const SpheroidAddedMass k = ProlateSpheroidAddedMass(ratio);
    EXPECT_NEAR(k.k1, 0.5 - 0.3 * e2, e2 * e2 + 1e-15);
    EXPECT_NEAR(k.k2, 0.5 + 0.15 * e2, e2 * e2 + 1e-15);
    EXPECT_NEAR(k.k_pitch, e2 * e2 / 6.0, e2 * e2 * e2 + 1e-30);
  }
  // Monotone across the switch between series and closed form (e = 0.1 there, L/D ≈ 1.005):
  // k1 falls, k2 and k' rise, on a fine grid straddling it.
  SpheroidAddedMass prev = ProlateSpheroidAddedMass(1.0);
  for (int i = 1; i <= 200; ++i) {
    const SpheroidAddedMass k = ProlateSpheroidAddedMass(1.0 + 5e-5 * i);
    EXPECT_LT(k.k1, prev.k1);
    EXPECT_GT(k.k2, prev.k2);
    EXPECT_GT(k.k_pitch, prev.k_pitch);
    prev = k;
  }
}

TEST(AddedMass, SlenderSpheroidTendsToTheStripLimit) {
  // For L/D = r → ∞: 1 − e² = 1/r², atanh e → ln(2r), so α0 → 2(ln(2r) − 1)/r² and
  // k1 ≈ α0/2 → 0, k2 = (1 − α0/2)/(1 + α0/2) → 1 − α0 (β0 = 1 − α0/2 since α0 + 2β0 = 2):
  // the slender body's cross-flow is 2-D, k2 = 1 (strip theory's ρπr² per length), and
  // k' → 1. Relative tolerance 1e-3 on k1 and 1 − k2: the dropped terms are O(α0) ≈ 1.3e-5 and
  // O(1/(r² ln r)) relative at r = 1000.
  const double r = 1000.0;
  const double alpha0 = 2.0 * (std::log(2.0 * r) - 1.0) / (r * r);
  const SpheroidAddedMass k = ProlateSpheroidAddedMass(r);
  EXPECT_NEAR(k.k1, 0.5 * alpha0, 1e-3 * 0.5 * alpha0);
  EXPECT_NEAR(1.0 - k.k2, alpha0, 1e-3 * alpha0);
  EXPECT_NEAR(k.k_pitch, 1.0, 1e-4);
  // So slender that e² rounds to 1: still finite, k1 of order ln(2r)/r² ≈ 3e-23, k2 = k' = 1.
  const SpheroidAddedMass needle = ProlateSpheroidAddedMass(1e12);
  EXPECT_GT(needle.k1, 0.0);
  EXPECT_LT(needle.k1, 1e-22);
  EXPECT_DOUBLE_EQ(needle.k2, 1.0);
  EXPECT_DOUBLE_EQ(needle.k_pitch, 1.0);
}

TEST(AddedMass, SpheroidRefusesOblateAndNonFiniteRatios) {
  EXPECT_THROW(ProlateSpheroidAddedMass(0.999), std::invalid_argument);
  EXPECT_THROW(ProlateSpheroidAddedMass(0.0), std::invalid_argument);
  EXPECT_THROW(ProlateSpheroidAddedMass(-2.0), std::invalid_argument);
  EXPECT_THROW(ProlateSpheroidAddedMass(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(ProlateSpheroidAddedMass(std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace towsim::hydro
