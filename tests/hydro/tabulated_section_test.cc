// Tabulated sections (SectionShape::kTabulated) against the closed forms of the shapes their
// piecewise-linear breadth represents exactly: rectangles, V-sections and rhombi.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/sections.h"

namespace towsim::hydro {
namespace {

// The tabulated section of height D whose breadth at ζ is breadth(ζ).
template <typename F>
Section Tabulate(double D, F breadth) {
  std::array<double, kTabulatedLevels> b{};
  for (int k = 0; k < kTabulatedLevels; ++k) b[k] = breadth(TabulationLevel(D, k));
  return TabulatedSection(D, b);
}

TEST(TabulatedSection, LevelsSpanTheHeightAndBeamIsTheLargestBreadth) {
  EXPECT_EQ(TabulationLevel(3.0, 0), -1.5);
  EXPECT_EQ(TabulationLevel(3.0, kTabulatedLevels - 1), 1.5);
  EXPECT_DOUBLE_EQ(TabulationLevel(3.0, 1) - TabulationLevel(3.0, 0), 3.0 / (kTabulatedLevels - 1));
  const Section s = Tabulate(2.0, [](double z) { return 1.0 + z * z; });  // largest at ζ = ±1
  EXPECT_EQ(s.shape, SectionShape::kTabulated);
  EXPECT_EQ(s.beam_m, 2.0);
  EXPECT_EQ(s.height_m, 2.0);
}

TEST(TabulatedSection, RejectsNegativeOrNonFiniteInput) {
  std::array<double, kTabulatedLevels> b{};
  EXPECT_THROW(TabulatedSection(-1.0, b), std::invalid_argument);
  EXPECT_THROW(TabulatedSection(std::nan(""), b), std::invalid_argument);
  b[7] = -0.1;
  EXPECT_THROW(TabulatedSection(1.0, b), std::invalid_argument);
  b[7] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(TabulatedSection(1.0, b), std::invalid_argument);
}

TEST(TabulatedSection, BreadthIsPiecewiseLinearBetweenLevels) {
  // Breadth 1 + ζ² tabulated: between levels ζ_k and ζ_{k+1} the chord of the parabola.
  const double D = 2.0;
  const Section s = Tabulate(D, [](double z) { return 1.0 + z * z; });
  const double z0 = TabulationLevel(D, 10), z1 = TabulationLevel(D, 11);
  const double zm = 0.25 * z0 + 0.75 * z1;
  EXPECT_NEAR(BreadthAt(s, zm), 0.25 * (1 + z0 * z0) + 0.75 * (1 + z1 * z1), 1e-15);
  EXPECT_EQ(BreadthAt(s, 1.0 + 1e-9), 0.0);
  EXPECT_EQ(BreadthAt(s, -1.0 - 1e-9), 0.0);
  EXPECT_TRUE(std::isnan(BreadthAt(s, std::numeric_limits<double>::quiet_NaN())));
}

TEST(TabulatedSection, RectangleMatchesRectangleSection) {
  // A tabulated constant breadth is the rectangle: same immersion, area, breadth, Lewis added
  // mass. 1e-12: the tabulated area is a sum of 64 trapezoids, each rounded.
  const double B = 2.5, D = 1.3, rho = 1025.0;
  const Section rect{SectionShape::kRectangle, B, D};
  const Section tab = Tabulate(D, [B](double) { return B; });
  EXPECT_NEAR(SectionArea(tab), SectionArea(rect), 1e-12);
  for (const double h : {-0.7, -0.65, -0.4, -0.01, 0.0, 0.3137, 0.649, 0.65, 2.0}) {
    const ImmersedSection a = Immerse(tab, h), e = Immerse(rect, h);
    EXPECT_NEAR(a.area_m2, e.area_m2, 1e-12) << "h = " << h;
    EXPECT_NEAR(a.centroid_zeta_m, e.centroid_zeta_m, 1e-12) << "h = " << h;
    EXPECT_EQ(a.bottom_zeta_m, e.bottom_zeta_m) << "h = " << h;
    EXPECT_EQ(a.top_zeta_m, e.top_zeta_m) << "h = " << h;
    EXPECT_NEAR(a.waterline_beam_m, e.waterline_beam_m, 1e-12) << "h = " << h;
    EXPECT_EQ(a.draft_m, e.draft_m) << "h = " << h;
    EXPECT_EQ(a.fully_submerged, e.fully_submerged) << "h = " << h;
    EXPECT_NEAR(BreadthAt(tab, h), BreadthAt(rect, h), 1e-12) << "h = " << h;
    // Lewis forms (surface-piercing) and the double-body value (submerged): σ = 1 up to the
    // area's rounding, so equal to ~1e-12 relative.
    const double a33 = HeaveAddedMassPerLength(rect, h, rho);
    EXPECT_NEAR(HeaveAddedMassPerLength(tab, h, rho), a33, 1e-11 * a33) << "h = " << h;
  }
  EXPECT_GT(HeaveAddedMassPerLength(tab, 2.0, rho), 0.0);  // the submerged branch is reached
}

TEST(TabulatedSection, VSectionImmersionIsTheTriangleClosedForm) {
  // Apex at the keel, breadth W (ζ + D/2)/D: at draft d = h + D/2 the wetted triangle has
  // breadth b = W d/D, area b d/2 and centroid 2d/3 above the apex.
  const double W = 3.0, D = 2.0;
  const Section v = Tabulate(D, [=](double z) { return W * (z + 0.5 * D) / D; });
  for (const double h : {-0.9731, -0.5, 0.0123, 0.77}) {  // between levels and on one
    const double d = h + 0.5 * D, b = W * d / D;
    const ImmersedSection im = Immerse(v, h);
    EXPECT_NEAR(im.area_m2, 0.5 * b * d, 1e-14) << "h = " << h;
    EXPECT_NEAR(im.centroid_zeta_m, -0.5 * D + 2.0 * d / 3.0, 1e-14) << "h = " << h;
    EXPECT_NEAR(im.waterline_beam_m, b, 1e-14) << "h = " << h;
    EXPECT_NEAR(im.draft_m, d, 1e-15) << "h = " << h;
  }
  EXPECT_NEAR(SectionArea(v), 0.5 * W * D, 1e-14);
}

TEST(TabulatedSection, RhombusImmersionFollowsBothTriangles) {
  // Rhombus of half-width a and half-height c (breadth 2a(1 − |ζ|/c), kink at the middle
  // level): below h ≤ 0 the triangle a (h + c)²/c; above, the whole 2ac less the dry triangle
  // a (c − h)²/c. Centroids: the lower triangle's at −c/3; the whole rhombus's at 0.
  const double a = 0.8, c = 0.6;
  const Section r = Tabulate(2 * c, [=](double z) { return 2 * a * (1 - std::abs(z) / c); });
  EXPECT_NEAR(Immerse(r, -0.2).area_m2, a * 0.4 * 0.4 / c, 1e-14);
  EXPECT_NEAR(Immerse(r, 0.35).area_m2, 2 * a * c - a * 0.25 * 0.25 / c, 1e-14);
  EXPECT_NEAR(Immerse(r, 0.0).centroid_zeta_m, -c / 3, 1e-14);
  EXPECT_NEAR(Immerse(r, 1.0).centroid_zeta_m, 0.0, 1e-15);
  EXPECT_TRUE(Immerse(r, 1.0).fully_submerged);
  EXPECT_EQ(Immerse(r, 1.0).waterline_beam_m, 0.0);
  EXPECT_NEAR(Immerse(r, 0.35).waterline_beam_m, 2 * a * (1 - 0.35 / c), 1e-14);
  // Submerged: the Lewis double-body value of beam 2a, height 2c, σ = A/(B D) = 1/2.
  EXPECT_NEAR(HeaveAddedMassPerLength(r, 5.0, 1000.0),
              1000.0 * kPi * a * a * LewisHeaveCoefficient(a / c, 0.5), 1e-9);
}

}  // namespace
}  // namespace towsim::hydro
