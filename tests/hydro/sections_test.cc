// Section geometry and sectional hydrodynamic coefficients against closed forms.
#include "towsim/hydro/sections.h"

#include <gtest/gtest.h>

#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

TEST(Sections, RectangleImmersion) {
  const Section s{SectionShape::kRectangle, 2.0, 1.0};
  const ImmersedSection half = Immerse(s, 0.0);  // waterline through the centre
  EXPECT_DOUBLE_EQ(half.area_m2, 1.0);
  EXPECT_DOUBLE_EQ(half.centroid_zeta_m, -0.25);
  EXPECT_DOUBLE_EQ(half.waterline_beam_m, 2.0);
  EXPECT_FALSE(half.fully_submerged);
  EXPECT_TRUE(Immerse(s, 0.6).fully_submerged);
  EXPECT_DOUBLE_EQ(Immerse(s, 0.6).area_m2, 2.0);
  EXPECT_DOUBLE_EQ(Immerse(s, -0.6).area_m2, 0.0);
}

TEST(Sections, EllipseImmersionMatchesSegmentFormulas) {
  // Circle R = 1 cut at its centre: area π/2, centroid −4R/(3π) (half-disc).
  const Section c{SectionShape::kEllipse, 2.0, 2.0};
  const ImmersedSection h = Immerse(c, 0.0);
  EXPECT_NEAR(h.area_m2, kPi / 2, 1e-12);
  EXPECT_NEAR(h.centroid_zeta_m, -4.0 / (3 * kPi), 1e-12);
  EXPECT_NEAR(h.waterline_beam_m, 2.0, 1e-12);
  // Fully submerged ellipse: area π a b, centroid at the centre.
  const Section e{SectionShape::kEllipse, 3.0, 1.0};
  EXPECT_NEAR(Immerse(e, 5.0).area_m2, kPi * 1.5 * 0.5, 1e-12);
  EXPECT_NEAR(Immerse(e, 5.0).centroid_zeta_m, 0.0, 1e-12);
  // Circular segment below ζ = −R/2: R²(θ − sin θ)/2 with θ = 2 acos(1/2) = 2π/3.
  const double theta = 2 * kPi / 3;
  EXPECT_NEAR(Immerse(c, -0.5).area_m2, 0.5 * (theta - std::sin(theta)), 1e-12);
}

TEST(Sections, LewisCoefficientOfSemicircleIsOne) {
  // Semicircle: H0 = 1, σ = π/4 → a1 = a3 = 0 → C33 = 1, a33 = ρπR²/2.
  EXPECT_NEAR(LewisHeaveCoefficient(1.0, kPi / 4), 1.0, 1e-12);
  const Section c{SectionShape::kEllipse, 2.0, 2.0};
  EXPECT_NEAR(HeaveAddedMassPerLength(c, 0.0, 1025.0), 1025.0 * kPi / 2, 1e-9);
  // Fully submerged circle: ρ π R².
  EXPECT_NEAR(HeaveAddedMassPerLength(c, 10.0, 1025.0), 1025.0 * kPi, 1e-9);
}

TEST(Sections, LewisCoefficientMatchesItsMapParameters) {
  // Independent evaluation from the Lewis map: choose a1, a3, derive H0 and σ from the map's
  // closed forms H0 = (1 + a1 + a3)/(1 − a1 + a3), σ = π/4 (1 − a1² − 3a3²)/((1+a3)² − a1²),
  // and check C33 = ((1+a1)² + 3a3²)/(1+a1+a3)² comes back.
  for (const auto& [a1, a3] : {std::pair{0.2, 0.05}, std::pair{0.4, -0.1}, std::pair{-0.2, 0.1}}) {
    const double H0 = (1 + a1 + a3) / (1 - a1 + a3);
    const double sigma = kPi / 4 * (1 - a1 * a1 - 3 * a3 * a3) / ((1 + a3) * (1 + a3) - a1 * a1);
    const double expected = ((1 + a1) * (1 + a1) + 3 * a3 * a3) / ((1 + a1 + a3) * (1 + a1 + a3));
    bool clamped = true;
    EXPECT_NEAR(LewisHeaveCoefficient(H0, sigma, &clamped), expected, 1e-9)
        << "a1 = " << a1 << ", a3 = " << a3;
    EXPECT_FALSE(clamped);
  }
}

TEST(Sections, RadiationDampingFollowsAmplitudeRatio) {
  // b33 = ρ g² Ā²/ω³ with Ā = 2 sin(kB/2) e^{−kT}: check one hand-computed value.
  const double rho = 1025, g = 9.80665, B = 2.0, T = 0.2, w = 1.757;
  const double k = w * w / g;
  const double A = 2 * std::sin(k * B / 2) * std::exp(-k * T);
  EXPECT_NEAR(HeaveRadiationDampingPerLength(B, T, w, rho, g), rho * g * g * A * A / (w * w * w),
              1e-9);
  EXPECT_EQ(HeaveRadiationDampingPerLength(0.0, T, w, rho, g), 0.0);
}

TEST(Sections, SwayAddedMassIsTheHeaveValueOfTheSectionOnItsSide) {
  // A circle: ρ π R² in sway as in heave (the classic 2-D value). An ellipse of beam B and
  // height D: ρ π (D/2)² in sway (its heave value ρ π (B/2)² with the axes exchanged). A
  // rectangle B × D: the heave value of the D × B rectangle, fully submerged.
  const double rho = 1025.0;
  const Section circle{SectionShape::kEllipse, 0.8, 0.8};
  EXPECT_NEAR(SwayAddedMassPerLength(circle, rho), rho * kPi * 0.16, 1e-12);
  EXPECT_NEAR(SwayAddedMassPerLength(circle, rho), HeaveAddedMassPerLength(circle, 10.0, rho),
              1e-12);
  const Section ellipse{SectionShape::kEllipse, 1.0, 0.4};
  EXPECT_NEAR(SwayAddedMassPerLength(ellipse, rho), rho * kPi * 0.04, 1e-12);
  const Section box{SectionShape::kRectangle, 2.0, 0.5};
  const Section on_side{SectionShape::kRectangle, 0.5, 2.0};
  EXPECT_NEAR(SwayAddedMassPerLength(box, rho), HeaveAddedMassPerLength(on_side, 10.0, rho),
              1e-12 * rho);
}

}  // namespace
}  // namespace towsim::hydro
