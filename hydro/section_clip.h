// A strip's section cut by a tilted straight waterline: the immersed part of a section below the
// line ζ = h + m y (or, in general, the half-plane n_y y + n_ζ ζ <= c), for hydrostatics at any
// heel and trim. Sections are in the body's y_B–z_B plane, coordinates (y, ζ) from the section
// centre, y to port, ζ up (hydro/sections.h). Where hydro/sections.h's Immerse cuts a section by
// a level waterline ζ = h, this cuts it by any straight line.
//
// A section becomes a polygon once (SectionPolygon, MakeSectionPolygon), counter-clockwise in
// (y, ζ); the polygon is clipped by the half-plane (Sutherland–Hodgman against one line, which is
// exact for area and first moments of any simple polygon, convex or not: the pieces it joins are
// joined along the line itself, with no area) and its area and centroid follow from the shoelace
// sums. No allocation: fixed-size arrays throughout.
//
// - kRectangle: its four corners. Exact.
// - kTabulated: the breadth table, breadth/2 either side of y = 0 at each of the kTabulatedLevels
//   levels: up the port side, down the starboard side (2 kTabulatedLevels vertices, less those
//   on a straight run of a side, which add nothing: a tabulated box has 4). Exact for the
//   piecewise-linear breadth Immerse integrates.
// - kEllipse: a regular kEllipsePolygonVertices-gon (vertices at angles 2πk/N, so at the keel,
//   the deck and both sides), scaled about the centre so that its area is π a b. Its error,
//   measured against the exact segment of the ellipse cut by the same line (the test
//   SectionClip.EllipsePolygonErrorIsAsStated: 2001 offsets × 37 slopes from 0° to 90°, on a
//   circle and 3:1 ellipses): the immersed area within 4.9e-6 of the whole area π a b at every
//   cut; once 5 % of the section is immersed, within 8.6e-5 of the immersed area and the
//   centroid within 5.7e-5 of the semi-axis (y against a, ζ against b); once 1 % is immersed,
//   4.7e-4 and 1.5e-4. Thinner slivers at the keel come from the polygon's corner instead of
//   the curve and their relative error grows as they thin. The errors fall like N⁻³ (area) and
//   N⁻² … N⁻³ (centroid): 32 vertices gave 3.9e-5, 7.7e-4 and 4e-4 at the 5 % cut, 128 gave
//   6.0e-7, 1.1e-5 and 7e-6; 64 keeps every figure below 1e-4 at half the cost of 128.
#pragma once

#include <Eigen/Core>
#include <array>

#include "towsim/hydro/sections.h"

namespace towsim::hydro {

/// Vertices of the polygon that stands for an elliptic section.
inline constexpr int kEllipsePolygonVertices = 64;

/// The most vertices any section polygon has: a tabulated section's 2 kTabulatedLevels.
inline constexpr int kSectionPolygonMaxVertices = 2 * kTabulatedLevels;
static_assert(kEllipsePolygonVertices <= kSectionPolygonMaxVertices);

/// A section as a polygon in its (y, ζ) coordinates, counter-clockwise (port side going up),
/// with its whole area and centroid. A plain value of fixed size: no heap allocation. Build one
/// with MakeSectionPolygon, once per section.
struct SectionPolygon {
  int vertex_count = 0;
  std::array<double, kSectionPolygonMaxVertices> y_m{};
  std::array<double, kSectionPolygonMaxVertices> zeta_m{};
  double area_m2 = 0.0;                                  ///< the whole polygon's area
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();  ///< the whole polygon's (y, ζ) centroid
};

/// The polygon of a section (see the header comment): empty (no vertices) when the section has
/// no beam or no height.
SectionPolygon MakeSectionPolygon(const Section& s);

/// The immersed part of a section below a straight waterline.
struct TiltedImmersion {
  double area_m2 = 0.0;  ///< immersed area
  /// (y, ζ) of the immersed area's centroid; (0, 0) when dry.
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
  double bottom_zeta_m = 0.0;  ///< lowest wetted ζ (the lowest vertex when dry)
  double top_zeta_m = 0.0;     ///< highest wetted ζ (the lowest vertex when dry)
  /// The immersed part's extent in y: the breadth that flow along z_B meets.
  double breadth_y_m = 0.0;
  /// The immersed part's extent in ζ, top − bottom: the height that flow along y_B meets.
  double height_zeta_m = 0.0;
  /// The waterline's end points in (y, ζ), the first at the smaller y (starboard) when the line
  /// is not vertical; both zero when dry or fully submerged. On a non-convex section whose
  /// waterline crosses the hull more than twice these are the outermost crossings.
  Eigen::Vector2d waterline_start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d waterline_end_m = Eigen::Vector2d::Zero();
  /// Length of the waterline inside the section (on a non-convex section, the sum of its
  /// pieces); 0 when dry or fully submerged.
  double waterline_length_m = 0.0;
  bool fully_submerged = false;  ///< every vertex on or below the line
};

/// The part of `p` below the line ζ = h + m y (m = `slope`: dζ/dy of the waterline in the
/// section). With slope 0 it is Immerse(s, h) of the section the polygon was made from: area and
/// centroid to round-off for rectangles and tabulated sections, to the ellipse error above.
TiltedImmersion ImmerseTilted(const SectionPolygon& p, double h, double slope);
/// The same for a section, its polygon made on the stack (no heap allocation).
TiltedImmersion ImmerseTilted(const Section& s, double h, double slope);

/// A rectangle of beam B and height D below ζ = h + m y when the line crosses both sides strictly
/// between the bottom and the top (the cut of a box hull at a heel and wave slope under
/// atan(D/B)): the trapezoid in closed form, with d̄ = h + D/2 the wet depth on the centreline,
/// area B d̄, centroid (m B²/(12 d̄), −D/2 + d̄/2 + m² B²/(24 d̄)), the waterline from
/// (−B/2, h − m B/2) to (B/2, h + m B/2). What ImmerseTilted gives for the rectangle's polygon,
/// to round-off, at a fifth of its cost. False, and `out` untouched, for any other cut.
bool ImmerseRectangleAcrossSides(double beam_m, double height_m, double h, double slope,
                                 TiltedImmersion* out);

/// The part of `p` where n_y y + n_ζ ζ <= c: the general form, for any heel up to and past 90°
/// (the line ζ = h + m y is n = (−m, 1), c = h). (n_y, n_ζ) need not be a unit vector but must
/// not be zero (if it is, the result is that of c >= 0: fully submerged, or dry for c < 0).
TiltedImmersion ImmerseBelowLine(const SectionPolygon& p, double n_y, double n_zeta, double c);

}  // namespace towsim::hydro
