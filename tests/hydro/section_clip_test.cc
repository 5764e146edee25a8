// Sections cut by a tilted waterline (hydro/section_clip.h) against hand-worked polygons, the
// circular and elliptic segment formulas, and the level cut of hydro/sections.h.
#include "towsim/hydro/section_clip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

// Round-off of a few dozen shoelace terms of O(1) m² on O(1) m sections.
constexpr double kRoundOff = 1e-13;

// The exact part of the ellipse y²/a² + ζ²/b² <= 1 where n_y y + n_ζ ζ <= c: the affine map
// (y, ζ) = (a u, b v) takes it to the unit disc cut by the line n'·w <= c' with n' = (a n_y, b n_ζ)
// normalised; the disc's cap beyond distance d = c' from the centre has area
// acos d − d √(1 − d²) and its centroid at (2/3)(1 − d²)^{3/2} / area along n' (the circular
// segment formulas); the immersed part is the disc less the cap. Areas scale by a b.
struct ExactCut {
  double area_m2 = 0.0;
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
};

ExactCut ExactEllipseCut(double a, double b, double n_y, double n_zeta, double c) {
  const Eigen::Vector2d n(a * n_y, b * n_zeta);
  const double d = std::clamp(c / n.norm(), -1.0, 1.0);
  const double cap = std::acos(d) - d * std::sqrt(1.0 - d * d);
  const double wet = kPi - cap;
  ExactCut e;
  e.area_m2 = wet * a * b;
  if (wet > 0.0) {
    // The disc's first moment is zero, so the wet part's is minus the cap's.
    const Eigen::Vector2d w = -(n.normalized() * (2.0 / 3.0) * std::pow(1.0 - d * d, 1.5)) / wet;
    e.centroid_m = {a * w.x(), b * w.y()};
  }
  return e;
}

// Every field of a cut against hand-worked values, to round-off.
void ExpectCut(const TiltedImmersion& t, const TiltedImmersion& want) {
  EXPECT_NEAR(t.area_m2, want.area_m2, kRoundOff);
  EXPECT_NEAR((t.centroid_m - want.centroid_m).norm(), 0.0, kRoundOff);
  EXPECT_NEAR(t.bottom_zeta_m, want.bottom_zeta_m, kRoundOff);
  EXPECT_NEAR(t.top_zeta_m, want.top_zeta_m, kRoundOff);
  EXPECT_NEAR(t.breadth_y_m, want.breadth_y_m, kRoundOff);
  EXPECT_NEAR(t.height_zeta_m, want.height_zeta_m, kRoundOff);
  EXPECT_NEAR(t.waterline_length_m, want.waterline_length_m, kRoundOff);
  EXPECT_NEAR((t.waterline_start_m - want.waterline_start_m).norm(), 0.0, kRoundOff);
  EXPECT_NEAR((t.waterline_end_m - want.waterline_end_m).norm(), 0.0, kRoundOff);
  EXPECT_EQ(t.fully_submerged, want.fully_submerged);
}

TEST(SectionClip, RectangleCornerCutIsATriangle) {
  // Beam 2, height 1: y in [−1, 1], ζ in [−0.5, 0.5]. The line ζ = y − 1 leaves below it the
  // triangle (0.5, −0.5), (1, −0.5), (1, 0): legs 0.5 and 0.5, area 1/8, centroid at the mean
  // of its corners (5/6, −1/3), waterline from (0.5, −0.5) to (1, 0), of length √0.5.
  const Section s{SectionShape::kRectangle, 2.0, 1.0};
  TiltedImmersion want;
  want.area_m2 = 0.125;
  want.centroid_m = {5.0 / 6.0, -1.0 / 3.0};
  want.bottom_zeta_m = -0.5, want.top_zeta_m = 0.0;
  want.breadth_y_m = 0.5, want.height_zeta_m = 0.5;
  want.waterline_start_m = {0.5, -0.5}, want.waterline_end_m = {1.0, 0.0};
  want.waterline_length_m = std::sqrt(0.5);
  ExpectCut(ImmerseTilted(s, -1.0, 1.0), want);
}

TEST(SectionClip, RectangleCutAcrossBothSidesIsATrapezoid) {
  // The same rectangle below ζ = y/4: wet heights H(y) = 1/2 + y/4 over y in [−1, 1] (1/4 at
  // starboard, 3/4 at port). Area ∫H dy = 1; y centroid ∫y H dy = 1/6; ζ centroid
  // ∫(−1/2 + H/2) H dy = −1/2 + (∫H² dy)/2 with ∫H² dy = 1/2 + 1/24, i.e. −11/48; the
  // waterline from (−1, −1/4) to (1, 1/4), of length √4.25.
  const Section s{SectionShape::kRectangle, 2.0, 1.0};
  TiltedImmersion want;
  want.area_m2 = 1.0;
  want.centroid_m = {1.0 / 6.0, -11.0 / 48.0};
  want.bottom_zeta_m = -0.5, want.top_zeta_m = 0.25;
  want.breadth_y_m = 2.0, want.height_zeta_m = 0.75;
  want.waterline_start_m = {-1.0, -0.25}, want.waterline_end_m = {1.0, 0.25};
  want.waterline_length_m = std::sqrt(4.25);
  ExpectCut(ImmerseTilted(s, 0.0, 0.25), want);
  TiltedImmersion closed;
  ASSERT_TRUE(ImmerseRectangleAcrossSides(2.0, 1.0, 0.0, 0.25, &closed));
  ExpectCut(closed, want);
  // The mirrored slope cuts the mirror image, y → −y.
  want.centroid_m.x() = -1.0 / 6.0;
  want.waterline_start_m = {-1.0, 0.25}, want.waterline_end_m = {1.0, -0.25};
  ExpectCut(ImmerseTilted(s, 0.0, -0.25), want);
  ASSERT_TRUE(ImmerseRectangleAcrossSides(2.0, 1.0, 0.0, -0.25, &closed));
  ExpectCut(closed, want);
}

TEST(SectionClip, RectangleClosedFormIsThePolygonClipAcrossBothSides) {
  // The trapezoid's closed form (the 3-D kernel's shortcut for box sections) against the
  // polygon clip, which the hand-worked cuts above verify: the reference ship's 2 × 2.09 m
  // section at 41 offsets × 41 slopes; wherever the line crosses both sides inside the section
  // the two agree to round-off (kRoundOff), and everywhere else the closed form declines.
  const double B = 2.0, D = 2.09;
  const Section s{SectionShape::kRectangle, B, D};
  int taken = 0, declined = 0;
  for (int i = 0; i <= 40; ++i) {
    const double h = -0.55 * D + 1.1 * D * i / 40.0;
    for (int j = 0; j <= 40; ++j) {
      const double slope = -1.5 + 3.0 * j / 40.0;
      TiltedImmersion closed;
      const bool across =
          std::abs(h - 0.5 * slope * B) < 0.5 * D && std::abs(h + 0.5 * slope * B) < 0.5 * D;
      ASSERT_EQ(ImmerseRectangleAcrossSides(B, D, h, slope, &closed), across) << h << " " << slope;
      if (!across) {
        ++declined;
        continue;
      }
      ++taken;
      ExpectCut(closed, ImmerseTilted(s, h, slope));
    }
  }
  EXPECT_GT(taken, 400);
  EXPECT_GT(declined, 400);
}

TEST(SectionClip, DrySubmergedAndVerticalLines) {
  const Section s{SectionShape::kRectangle, 2.0, 1.0};
  // Wholly above the line ζ = 3 + y/2 (its lowest point over the section is 2.5): submerged,
  // the whole rectangle, no waterline.
  const TiltedImmersion sub = ImmerseTilted(s, 3.0, 0.5);
  EXPECT_TRUE(sub.fully_submerged);
  EXPECT_NEAR(sub.area_m2, 2.0, kRoundOff);
  EXPECT_NEAR(sub.centroid_m.norm(), 0.0, kRoundOff);
  EXPECT_EQ(sub.waterline_length_m, 0.0);
  // Wholly below ζ = −3 + y/2: dry.
  const TiltedImmersion dry = ImmerseTilted(s, -3.0, 0.5);
  EXPECT_FALSE(dry.fully_submerged);
  EXPECT_EQ(dry.area_m2, 0.0);
  EXPECT_EQ(dry.waterline_length_m, 0.0);
  // A vertical waterline (heel 90°): the part with y <= 0.5 is 1.5 × 1, centroid (−0.25, 0),
  // the waterline the full height 1 of the side at y = 0.5.
  const TiltedImmersion v = ImmerseBelowLine(MakeSectionPolygon(s), 1.0, 0.0, 0.5);
  EXPECT_NEAR(v.area_m2, 1.5, kRoundOff);
  EXPECT_NEAR(v.centroid_m.x(), -0.25, kRoundOff);
  EXPECT_NEAR(v.centroid_m.y(), 0.0, kRoundOff);
  EXPECT_NEAR(v.waterline_length_m, 1.0, kRoundOff);
  EXPECT_NEAR(v.breadth_y_m, 1.5, kRoundOff);
  // Upside down (n pointing down the section): the part above ζ = 0.25 is wet.
  const TiltedImmersion up = ImmerseBelowLine(MakeSectionPolygon(s), 0.0, -1.0, -0.25);
  EXPECT_NEAR(up.area_m2, 0.5, kRoundOff);
  EXPECT_NEAR(up.centroid_m.y(), 0.375, kRoundOff);
  // A section with no beam is an empty polygon: always dry.
  EXPECT_EQ(ImmerseTilted(Section{SectionShape::kEllipse, 0.0, 1.0}, 5.0, 0.0).area_m2, 0.0);
}

TEST(SectionClip, CircleCutThroughItsCentreIsHalfAtAnySlope) {
  // A line through the centre halves the disc: area πR²/2, centroid 4R/(3π) from the centre
  // along the line's downward normal (the half-disc). The polygon is centrally symmetric, so its
  // halves are congruent: the area is half the polygon's π R², to round-off. The centroid
  // carries the polygon's error, within 5.7e-5 R (section_clip.h; a half is far above 5 %).
  const double R = 1.3;
  const SectionPolygon p = MakeSectionPolygon(Section{SectionShape::kEllipse, 2 * R, 2 * R});
  for (double slope_deg = -89.0; slope_deg <= 89.0; slope_deg += 7.0) {
    const double m = std::tan(slope_deg * kPi / 180.0);
    const TiltedImmersion t = ImmerseTilted(p, 0.0, m);
    const Eigen::Vector2d down = -Eigen::Vector2d(-m, 1.0).normalized();
    EXPECT_NEAR(t.area_m2, 0.5 * kPi * R * R, kRoundOff) << slope_deg;
    EXPECT_NEAR((t.centroid_m - 4.0 * R / (3.0 * kPi) * down).norm(), 0.0, 5.7e-5 * R) << slope_deg;
    // The waterline is a diameter, within the polygon's radial error (the scaled polygon's
    // radius is R (1 + π²/(3N²)) at its corners and R (1 − π²/(6N²)) mid-edge: 8e-4 R).
    EXPECT_NEAR(t.waterline_length_m, 2.0 * R, 1.7e-3 * R) << slope_deg;
  }
  // Vertical (heel 90°): the port half.
  const TiltedImmersion v = ImmerseBelowLine(p, -1.0, 0.0, 0.0);
  EXPECT_NEAR(v.area_m2, 0.5 * kPi * R * R, kRoundOff);
  EXPECT_NEAR(v.centroid_m.x(), 4.0 * R / (3.0 * kPi), 5.7e-5 * R);
  EXPECT_NEAR(v.centroid_m.y(), 0.0, kRoundOff);
}

TEST(SectionClip, CircularSegmentsAtOtherOffsets) {
  // The segment below a line at distance d from the centre (d < 0: below it), area
  // R² (π − acos(d/R) + (d/R)√(1 − (d/R)²)) and centroid −(2/3)(R² − d²)^{3/2}/area along the
  // line's upward normal (ExactEllipseCut with a = b = R). Tolerances: the polygon's stated
  // error — 8.6e-5 relative in area and 5.7e-5 R in the centroid once 5 % is immersed.
  const double R = 0.8;
  const SectionPolygon p = MakeSectionPolygon(Section{SectionShape::kEllipse, 2 * R, 2 * R});
  for (double d : {-0.6, -0.45, -0.2, 0.1, 0.35, 0.6, 0.75}) {
    for (double slope : {0.0, 0.3, -1.0, 4.0}) {
      // ζ = h + m y at distance d from the centre along n = (−m, 1)/√(1 + m²): h = d √(1 + m²).
      const double h = d * std::sqrt(1.0 + slope * slope);
      const TiltedImmersion t = ImmerseTilted(p, h, slope);
      const ExactCut e = ExactEllipseCut(R, R, -slope, 1.0, h);
      ASSERT_GT(e.area_m2, 0.05 * kPi * R * R);
      EXPECT_NEAR(t.area_m2 / e.area_m2, 1.0, 8.6e-5) << d << " " << slope;
      EXPECT_NEAR((t.centroid_m - e.centroid_m).norm(), 0.0, 5.7e-5 * R * std::sqrt(2.0))
          << d << " " << slope;
      // The chord 2√(R² − d²); a radial error ε R (ε <= 8.03e-4, above) moves it by about
      // 2 ε R² / √(R² − d²).
      const double chord = 2.0 * std::sqrt(R * R - d * d);
      EXPECT_NEAR(t.waterline_length_m, chord, 4.0 * 8.1e-4 * R * R / chord);
    }
  }
}

TEST(SectionClip, EllipsePolygonErrorIsAsStated) {
  // The figures in section_clip.h's comment, measured here over 2001 offsets across the whole
  // section × 37 slopes from 0° to 90° (the other quadrants are mirror images of these), on a
  // circle and on ellipses three times wider and three times taller: the largest errors
  // against the exact elliptic segment (ExactEllipseCut). The bounds are the stated figures,
  // rounded up in their last digit.
  for (const auto& [a, b] : {std::pair{1.0, 1.0}, std::pair{3.0, 1.0}, std::pair{0.5, 1.5}}) {
    const SectionPolygon p = MakeSectionPolygon(Section{SectionShape::kEllipse, 2 * a, 2 * b});
    const double full = kPi * a * b;
    EXPECT_NEAR(p.area_m2 / full, 1.0, kRoundOff);  // scaled to the ellipse's area
    double area_all = 0, area_5 = 0, centroid_5 = 0, area_1 = 0, centroid_1 = 0;
    for (int i = 0; i <= 36; ++i) {
      const double angle = 0.5 * kPi * i / 36.0;
      const double n_y = -std::sin(angle), n_zeta = std::cos(angle);
      const double reach = std::hypot(a * n_y, b * n_zeta);  // the ellipse's extent along n
      for (int k = 0; k <= 2000; ++k) {
        const double c = reach * (-1.0 + 2.0 * k / 2000.0);
        const TiltedImmersion t = ImmerseBelowLine(p, n_y, n_zeta, c);
        const ExactCut e = ExactEllipseCut(a, b, n_y, n_zeta, c);
        const double da = std::abs(t.area_m2 - e.area_m2);
        const double dc = std::max(std::abs(t.centroid_m.x() - e.centroid_m.x()) / a,
                                   std::abs(t.centroid_m.y() - e.centroid_m.y()) / b);
        area_all = std::max(area_all, da / full);
        if (e.area_m2 >= 0.05 * full) {
          area_5 = std::max(area_5, da / e.area_m2);
          centroid_5 = std::max(centroid_5, dc);
        }
        if (e.area_m2 >= 0.01 * full) {
          area_1 = std::max(area_1, da / e.area_m2);
          centroid_1 = std::max(centroid_1, dc);
        }
      }
    }
    EXPECT_LT(area_all, 4.9e-6) << a << " x " << b;
    EXPECT_LT(area_5, 8.7e-5) << a << " x " << b;
    EXPECT_LT(centroid_5, 5.8e-5) << a << " x " << b;
    EXPECT_LT(area_1, 4.8e-4) << a << " x " << b;
    EXPECT_LT(centroid_1, 1.5e-4) << a << " x " << b;
  }
}

// A tabulated section of height D with breadth b(ζ_k) at its levels.
Section Tabulate(double D, double (*breadth)(double)) {
  std::array<double, kTabulatedLevels> b{};
  int k = 0;
  std::ranges::generate(b, [&] { return breadth(TabulationLevel(D, k++)); });
  return TabulatedSection(D, b);
}

TEST(SectionClip, TabulatedRectangleEqualsTheRectangle) {
  // A tabulated section of constant breadth is the rectangle (its polygon has extra vertices
  // along the sides, on the rectangle's edges): every cut agrees to round-off.
  const Section rect{SectionShape::kRectangle, 2.0, 2.09};
  const Section tab = Tabulate(2.09, [](double) { return 2.0; });
  EXPECT_EQ(MakeSectionPolygon(tab).vertex_count, 4);  // the sides' straight runs dropped
  for (double h : {-1.2, -0.9, -0.3, 0.0, 0.4, 1.0, 1.5}) {
    for (double m : {0.0, 0.2, -0.7, 3.0, -12.0}) {
      const TiltedImmersion r = ImmerseTilted(rect, h, m), t = ImmerseTilted(tab, h, m);
      EXPECT_NEAR(t.area_m2, r.area_m2, kRoundOff) << h << " " << m;
      EXPECT_NEAR((t.centroid_m - r.centroid_m).norm(), 0.0, kRoundOff) << h << " " << m;
      EXPECT_NEAR(t.waterline_length_m, r.waterline_length_m, kRoundOff) << h << " " << m;
      EXPECT_NEAR(t.top_zeta_m, r.top_zeta_m, kRoundOff);
      EXPECT_NEAR(t.bottom_zeta_m, r.bottom_zeta_m, kRoundOff);
      EXPECT_NEAR(t.breadth_y_m, r.breadth_y_m, kRoundOff);
      EXPECT_EQ(t.fully_submerged, r.fully_submerged);
    }
  }
}

TEST(SectionClip, LevelCutEqualsImmerse) {
  // With slope 0 the cut is hydro/sections.h's Immerse: rectangles and tabulated sections to
  // round-off (both exact for their shapes), ellipses within the polygon's stated error (area
  // 4.9e-6 of π a b, centroid 1.5e-4 b once 1 % is immersed; the keel and deck sit 8e-4 b
  // beyond the ellipse's, the polygon's corner radius).
  const Section rect{SectionShape::kRectangle, 2.0, 2.09};
  // A flared, non-convex hull section: a bulb at the keel, a waist, a flare to the deck.
  const Section tab = Tabulate(1.6, [](double z) {
    return 1.2 + 0.5 * std::sin(3.0 * z) + 0.3 * z + (z < -0.6 ? 0.4 * (z + 0.8) : 0.0);
  });
  // A wedge on a zero-breadth keel (breadth 0 below ζ = −0.3): straight sides, a needle below.
  const Section wedge = Tabulate(1.6, [](double z) { return std::max(0.0, 1.5 * (z + 0.3)); });
  const Section ell{SectionShape::kEllipse, 0.42, 0.6};
  for (const Section* s : {&rect, &tab, &wedge, &ell}) {
    const bool exact = s->shape != SectionShape::kEllipse;
    const double D = s->height_m;
    const double full = SectionArea(*s);
    for (int k = -2; k <= 42; ++k) {
      const double h = -0.5 * D + D * k / 40.0;  // from below the keel to above the deck
      const ImmersedSection lev = Immerse(*s, h);
      const TiltedImmersion t = ImmerseTilted(*s, h, 0.0);
      EXPECT_NEAR(t.area_m2, lev.area_m2, exact ? kRoundOff : 4.9e-6 * full) << k;
      // The polygon's keel and deck are its corners, 8.03e-4 b beyond the ellipse's: whether a
      // line there is dry or above the deck differs inside that band, which the ellipse's
      // levels k = 0 and 40 are on.
      if (!exact && (k == 0 || k == 40)) continue;
      EXPECT_EQ(t.fully_submerged, lev.fully_submerged) << k;
      if (lev.area_m2 <= 0.0) {
        EXPECT_EQ(t.area_m2, 0.0) << k;
        continue;
      }
      if (exact || lev.area_m2 >= 0.01 * full) {
        EXPECT_NEAR(t.centroid_m.y(), lev.centroid_zeta_m, exact ? kRoundOff : 1.5e-4 * 0.5 * D)
            << k;
        EXPECT_NEAR(t.centroid_m.x(), 0.0, kRoundOff) << k;  // symmetric sections
      }
      EXPECT_NEAR(t.bottom_zeta_m, lev.bottom_zeta_m, exact ? kRoundOff : 8.1e-4 * 0.5 * D);
      EXPECT_NEAR(t.top_zeta_m, lev.top_zeta_m, exact ? kRoundOff : 8.1e-4 * 0.5 * D);
      if (lev.fully_submerged) continue;
      // The ellipse's chord at u = h/b is B √(1 − u²); a radial error ε b moves it by about
      // B ε / √(1 − u²), with ε <= 8.03e-4 (the polygon's corners).
      const double u = h / (0.5 * D);
      const double chord_tol = s->beam_m * 8.1e-4 / std::sqrt(1.0 - u * u);
      EXPECT_NEAR(t.waterline_length_m, lev.waterline_beam_m, exact ? kRoundOff : chord_tol) << k;
    }
  }
}

TEST(SectionClip, NonConvexSectionAgainstIntegration) {
  // An hourglass section (breadth 0.6 + 1.4 ζ²: 2 at keel and deck, 0.6 at the waist) under the
  // steep line ζ = −5 + 10 y (y = 0.5 + ζ/10), wet on its port side. The line runs inside the
  // hull where 0.5 + ζ/10 <= 0.3 + 0.7 ζ², i.e. below ζ = −0.468 and above ζ = 0.611: the wet
  // part is two lobes and the waterline two pieces. Expected: the wet area and moments
  // integrated row by row in ζ — in each of 200000 rows, the part of [−b/2, b/2] right of the
  // line, in closed form — and the waterline's inside length summed over 200000 samples along
  // it: midpoint errors ~1e-9 m² (the rows) and ~1e-5 m (the samples at the four ends);
  // tolerances 1e-7 m², m³ and 1e-4 m.
  const double D = 2.0;
  const Section s = Tabulate(D, [](double z) { return 0.6 + 1.4 * z * z; });
  const double h = -5.0, m = 10.0;
  const TiltedImmersion t = ImmerseTilted(s, h, m);
  const int rows = 200000;
  const double dz = D / rows;
  double area = 0, my = 0, mz = 0, length = 0;
  for (int i = 0; i < rows; ++i) {
    const double z = -0.5 * D + (i + 0.5) * dz, half = 0.5 * BreadthAt(s, z);
    // Wet where ζ <= h + m y, i.e. y >= (ζ − h)/m: the waterline's own y at this ζ.
    const double y_line = (z - h) / m;
    const double lo = std::max(-half, y_line), hi = half;
    if (std::abs(y_line) <= half) length += dz * std::sqrt(1.0 + 1.0 / (m * m));
    if (hi <= lo) continue;
    const double w = (hi - lo) * dz;
    area += w;
    my += 0.5 * (lo + hi) * w;
    mz += z * w;
  }
  EXPECT_NEAR(t.area_m2, area, 1e-7);
  EXPECT_NEAR(t.area_m2 * t.centroid_m.x(), my, 1e-7);
  EXPECT_NEAR(t.area_m2 * t.centroid_m.y(), mz, 1e-7);
  EXPECT_NEAR(t.waterline_length_m, length, 1e-4);
  // The end points are the outermost crossings, on the keel and the deck: (0.4, −1), (0.6, 1).
  EXPECT_NEAR((t.waterline_start_m - Eigen::Vector2d(0.4, -1.0)).norm(), 0.0, kRoundOff);
  EXPECT_NEAR((t.waterline_end_m - Eigen::Vector2d(0.6, 1.0)).norm(), 0.0, kRoundOff);
  EXPECT_NEAR(t.bottom_zeta_m, -1.0, kRoundOff);
  EXPECT_NEAR(t.top_zeta_m, 1.0, kRoundOff);
}

}  // namespace
}  // namespace towsim::hydro
