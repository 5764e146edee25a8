// Two-dimensional radiation of a floating cross-section: its added mass and wave damping in
// sway, heave and roll at any frequency, by Frank's close-fit source method (W. Frank, "Oscillation
// of cylinders in or below the free surface of deep fluids", NSRDC Report 2375, 1967) — the
// section coefficients of Salvesen–Tuck–Faltinsen strip theory.
//
// Section plane: y lateral (positive to port), z up, z = 0 the calm waterline, fluid in z < 0,
// deep water. The section is symmetric about y = 0; its immersed port half is given as a
// polyline from the keel on the centreline, (0, z_keel), to the waterline, (B/2, 0).
//
// Time dependence Re{· e^{iωt}}. For a section moving with velocity Re{V_k e^{iωt}} in mode k the
// hydrodynamic force per unit length in mode j is F_j = −(iω a_jk + b_jk) V_k. Modes: 2 sway
// (along y), 3 heave (along z), 4 roll about the waterline point (0, 0), positive by the
// right-hand rule about x (forward): port side up, starboard side down (hydro/frames.h).
//
// Method: constant-strength source panels on the half contour and its mirror image, with the
// free-surface Green function of a pulsating source in deep water,
//   G(P, Q) = ln r + ln r' + 2(γ + ln ν) − 2 Re R(t) + 2πi e^{t̄},
//   t = ν((z + ζ) + i|y − η|),  R(t) = e^t E1(t) + γ + ln t,  ν = ω²/g,
// r = |P − Q|, r' = |P − Q̄| (Q̄ the image of Q above the surface), E1 the exponential integral.
// The ln r and ln r' parts are integrated over each panel in closed form, the rest by
// Gauss–Legendre quadrature. Like every surface source method it fails near the irregular
// frequencies of the interior problem (the first, for a rectangle of beam B and draft T, at
// ν = (π/B) coth(πT/B)); FirstIrregularFrequency() estimates it and the table stops short of it.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <span>
#include <vector>

#include "towsim/hydro/sections.h"

namespace towsim::hydro {

/// Sectional added mass a [kg/m, kg m/m, kg m²/m] and damping b [N s/m², N s/m, N s m] per unit
/// length: sway (2), heave (3), roll about the waterline centre (4) and their coupling (24: sway
/// force per unit roll velocity, equal to the roll moment per unit sway velocity).
struct SectionRadiation {
  double a22 = 0.0, b22 = 0.0;
  double a33 = 0.0, b33 = 0.0;
  double a44 = 0.0, b44 = 0.0;
  double a24 = 0.0, b24 = 0.0;
};

/// The immersed port half of a section as a polyline in the section plane (y >= 0, z <= 0),
/// ordered from the keel on the centreline to the waterline at z = 0, ready for
/// SolveSectionRadiation: each straight piece is already cut into panels.
struct SectionContour {
  std::vector<Eigen::Vector2d> nodes;  ///< panel end points, (y, z) [m]
  double waterline_half_beam_m = 0.0;  ///< y of the last node
  double draft_m = 0.0;                ///< −z of the first node
  double area_m2 = 0.0;                ///< immersed area of the whole section
  /// How it was made, so that RefinedContour can make it again with twice the panels: the
  /// section and waterline of ImmersedHalfContour, or the points of HalfContourFromPoints.
  Section section;
  double waterline_zeta_m = 0.0;
  bool from_section = false;
  std::vector<Eigen::Vector2d> points;
  int panels = 0;
};

/// Panels of a contour: about this many on the half contour (at least 4). The method's error
/// falls like 1/N (0.85 % in a semicircle's a∞ at 40 panels, 0.43 % at 80); the extrapolated
/// solve below combines N and 2N panels and is then within 0.1 %.
inline constexpr int kDefaultSectionPanels = 24;

/// The half contour of `s` below the waterline ζ = h (section coordinates, hydro/sections.h),
/// shifted so that the waterline is z = 0, cut into about `panels` panels: ellipses at equal
/// angles, rectangles and tabulated sections as HalfContourFromPoints of their corners (a
/// tabulated section of constant breadth gives the rectangle's contour exactly). Throws
/// std::invalid_argument unless the section pierces the waterline (0 < h − bottom and h < D/2)
/// or `panels` < 4.
SectionContour ImmersedHalfContour(const Section& s, double waterline_zeta_m,
                                   int panels = kDefaultSectionPanels);

/// The half contour of a polyline given by its points from the keel (on y = 0) to the waterline
/// (on z = 0): repeated points dropped and collinear runs merged, each straight piece gets
/// panels in proportion to its length, spaced by cosines so that they cluster at its corners
/// (the first piece only toward its far end: the keel point on the centreline is no corner).
/// Throws std::invalid_argument if the first point is not on y = 0, the last not on z = 0, a
/// point lies above the waterline or at y < 0, or fewer than 2 points are given.
SectionContour HalfContourFromPoints(std::span<const Eigen::Vector2d> corners,
                                     int panels = kDefaultSectionPanels);

/// Radiation coefficients of the section at frequency ω > 0 in fluid of density ρ > 0 under
/// gravity g > 0; ω = +inf gives the infinite-frequency limit (free surface φ = 0, b = 0).
/// Throws std::invalid_argument for bad arguments or a contour of fewer than 2 panels.
SectionRadiation SolveSectionRadiation(const SectionContour& contour, double omega_radps,
                                       double density_kgpm3, double gravity_mps2);

/// The contour made again with twice the panels (the same spacing rule, so the panels stay
/// clustered at corners and on curves): the second solve of the extrapolation. Where that does
/// not double the panels (a tabulated section whose pieces outnumber the panels gets one each),
/// every panel is cut in two at its midpoint instead.
SectionContour RefinedContour(const SectionContour& contour);

/// The section's coefficients as the strip model takes them: the Richardson extrapolation
/// 2 R(refined) − R(contour) of two solves whose error falls like 1/N (to 0.1 % of the
/// converged value where either alone is within 0.5–2 %: a semicircle, rectangles of B/T
/// 2–10), with
/// - the diagonal damping b22, b33, b44 held at >= 0 (the panel error can make it slightly
///   negative next to the frequencies where a bulbous section's damping vanishes);
/// - within ±5 % of FirstIrregularFrequency, where the method's solution spikes, the linear
///   interpolation between the solves at the band's edges (the estimate is exact for
///   rectangles and 2 % high for a semicircle; higher irregular frequencies, the first of the
///   antisymmetric problem near 1.8 times it for a semicircle, are not bridged).
/// ω = +inf gives the infinite-frequency limit. Throws std::invalid_argument as
/// SolveSectionRadiation.
SectionRadiation ExtrapolatedSectionRadiation(const SectionContour& contour, double omega_radps,
                                              double density_kgpm3, double gravity_mps2);

/// Estimate of the first irregular frequency [rad/s] of the source method for this section: that
/// of the rectangle of the same waterline beam B and mean draft T̄ = area/B,
/// ω² = g (π/B) coth(π T̄/B) (exact for rectangles).
double FirstIrregularFrequency(const SectionContour& contour, double gravity_mps2);

/// The deep-water exponential integral E1(t) of a complex argument, principal branch, with the
/// value just above the cut for t on the negative real axis (Im t = +0): −Ei(|t|) − iπ.
std::complex<double> ExponentialIntegralE1(std::complex<double> t);

/// A section's coefficients over frequency: ExtrapolatedSectionRadiation at `frequencies`
/// equally spaced frequencies on (0, ω_max], ω_max = 0.85 × the first irregular frequency (at
/// most 12 rad/s), and at infinity; linear in between. Below the first frequency ω₀ the added
/// mass holds a(ω₀) and the damping falls linearly, b(ω₀) ω/ω₀ (2-D heave damping vanishes like
/// ρ B² ω as ω → 0). Above ω_max the added mass tends linearly in 1/ω² to a∞ and the damping
/// decays as b(ω_max) (ω_max/ω)^3 e^{−2(ν − ν_max) T̄}, the deep-water decay of the waves a
/// source at the mean draft T̄ = area/B makes: an assumption, since the method cannot give those
/// frequencies (for ship sections they lie far above the wave frequencies). Immutable.
class SectionRadiationTable {
 public:
  struct Settings {
    int frequencies = 32;            ///< >= 2
    double max_frequency_radps = 0;  ///< ω_max; 0: 0.85 × the first irregular frequency, ≤ 12
  };
  /// Solves ExtrapolatedSectionRadiation(contour, …) at each frequency. Throws
  /// std::invalid_argument for bad settings or arguments.
  static SectionRadiationTable Create(const SectionContour& contour, double density_kgpm3,
                                      double gravity_mps2, const Settings& settings);
  static SectionRadiationTable Create(const SectionContour& contour, double density_kgpm3,
                                      double gravity_mps2) {
    return Create(contour, density_kgpm3, gravity_mps2, Settings{});
  }

  /// The tail beyond a last solved frequency ω_max (the class comment's assumption): the
  /// coefficients at ω >= ω_max from those at ω_max and at infinity, for a section of mean
  /// draft T̄ [m].
  static SectionRadiation Tail(const SectionRadiation& at_max, const SectionRadiation& infinite,
                               double max_frequency_radps, double omega_radps, double mean_draft_m,
                               double gravity_mps2);

  /// Coefficients at ω >= 0 (interpolated; ω = inf gives Infinite()).
  SectionRadiation At(double omega_radps) const;
  const SectionRadiation& Infinite() const { return infinite_; }
  double max_frequency_radps() const { return omega_.back(); }
  std::span<const double> frequencies_radps() const { return omega_; }
  std::span<const SectionRadiation> values() const { return values_; }

 private:
  SectionRadiationTable() = default;
  std::vector<double> omega_;
  std::vector<SectionRadiation> values_;
  SectionRadiation infinite_;
  double mean_draft_m_ = 0.0;
  double gravity_ = 9.80665;
};

}  // namespace towsim::hydro
