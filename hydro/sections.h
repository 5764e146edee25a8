// Two-dimensional cross-sections of a strip body: immersed geometry below a horizontal
// waterline, sectional added mass (Lewis forms, submerged ellipses) and heave radiation damping.
//
// A section lies in the body's y–z plane. Its local vertical coordinate ζ is measured from the
// section's centre (positive up); the section spans ζ ∈ [−D/2, D/2] and has beam B.
#pragma once

#include <array>

namespace towsim::hydro {

/// Section shape: a rectangle or an ellipse of beam B and height D, or a breadth tabulated at
/// kTabulatedLevels equally spaced levels (a section sliced from a hull mesh).
enum class SectionShape { kRectangle, kEllipse, kTabulated };

/// Number of levels of a kTabulated section, ζ_k = −D/2 + k D/(kTabulatedLevels − 1). 65 levels
/// (64 intervals) keep the trapezoid error of a round section's area at 0.2 % (its breadth grows
/// like √ζ from the keel, so the error falls only like (D/64)^{3/2}); 33 levels would give 0.6 %.
inline constexpr int kTabulatedLevels = 65;

/// A section: shape, beam B and height D [m] (both >= 0). For kTabulated, `breadth_m[k]` is the
/// breadth at level ζ_k (piecewise-linear in between) and `beam_m` the largest of them; the other
/// shapes leave `breadth_m` zero. A plain value: no heap allocation.
struct Section {
  SectionShape shape = SectionShape::kRectangle;
  double beam_m = 0.0;
  double height_m = 0.0;
  std::array<double, kTabulatedLevels> breadth_m{};
};

/// ζ [m] of tabulation level k ∈ [0, kTabulatedLevels) of a section of height D: −D/2 at k = 0,
/// +D/2 at the last level (exactly).
double TabulationLevel(double height_m, int k);

/// The kTabulated section of height D with breadths `breadth_m` at the levels ζ_k; beam_m is the
/// largest breadth. Throws std::invalid_argument if D or a breadth is negative or not finite.
Section TabulatedSection(double height_m, const std::array<double, kTabulatedLevels>& breadth_m);

/// Geometry of the part of a section below the local waterline ζ = h (section coordinates).
struct ImmersedSection {
  double area_m2 = 0.0;           ///< immersed area
  double centroid_zeta_m = 0.0;   ///< ζ of the immersed area's centroid (0 if dry)
  double bottom_zeta_m = 0.0;     ///< lowest wetted ζ (−D/2)
  double top_zeta_m = 0.0;        ///< highest wetted ζ: min(h, D/2)
  double waterline_beam_m = 0.0;  ///< breadth at the waterline (0 if dry or fully submerged)
  double draft_m = 0.0;           ///< wetted height top − bottom
  bool fully_submerged = false;   ///< h >= D/2
};

/// Immersed geometry below the waterline ζ = h. Exact for rectangles, ellipses and the
/// piecewise-linear breadth of tabulated sections (a sum of trapezoids).
ImmersedSection Immerse(const Section& s, double waterline_zeta_m);

/// Full-section area [m²].
double SectionArea(const Section& s);

/// Breadth of the section at height ζ (0 outside [−D/2, D/2]).
double BreadthAt(const Section& s, double zeta_m);

/// Lewis-form heave added-mass coefficient C33 for a surface-piercing section with half-beam to
/// draft ratio H0 = B/(2T) and area coefficient σ = A/(B T): a33 = C33 · ρ π B² / 8 (the
/// infinite-frequency value of the conformal Lewis map; C33 = 1 for a semicircle). The Lewis
/// parameters are clamped into the range where the map has no loops; `clamped` reports it.
double LewisHeaveCoefficient(double half_beam_to_draft, double area_coefficient,
                             bool* clamped = nullptr);

/// Sectional heave added mass [kg/m] of a section immersed to waterline h, in fluid of density
/// ρ: surface-piercing sections use the Lewis form of (waterline beam, draft, area); fully
/// submerged ones the 2-D double-body value — ellipse ρ π (B/2)², rectangle and tabulated
/// sections by the Lewis double-body approximation ρ π (B/2)² · C33(B/D, σ = A/(B D)) with the
/// section's own beam, height and area (σ = 1 for the rectangle) — and for a circle of radius R
/// the ellipse gives ρ π R² (submerged) and ρ π R²/2 (floating at its centre).
double HeaveAddedMassPerLength(const Section& s, double waterline_zeta_m, double density_kgpm3);

/// Sectional sway added mass [kg/m] of a fully submerged section in fluid of density ρ: the
/// double-body value of HeaveAddedMassPerLength with the section turned on its side (beam and
/// height exchanged): ellipse ρ π (D/2)², rectangle and tabulated sections ρ π (D/2)² ·
/// C33(D/B, σ = A/(B D)). A circle gives ρ π R², as in heave.
double SwayAddedMassPerLength(const Section& s, double density_kgpm3);

/// Heave radiation damping [N s/m per m] of a surface-piercing section of waterline beam B and
/// draft T at frequency ω, b33 = ρ g² Ā² / ω³, with the wave amplitude ratio approximated as
/// Ā = 2 sin(k B/2) e^{−k T}, k = ω²/g (Journée & Massie, Offshore Hydromechanics §6.3, the
/// low-frequency approximation of Tasai's ratio). Zero for dry or fully submerged sections.
double HeaveRadiationDampingPerLength(double waterline_beam_m, double draft_m, double omega_radps,
                                      double density_kgpm3, double gravity_mps2);

/// HeaveRadiationDampingPerLength for many sections of one waterline beam B at one frequency
/// (the strips of a box hull): the beam's factor 2 sin(k B/2) is computed once, and
/// PerLength(T) equals HeaveRadiationDampingPerLength(B, T, ω, ρ, g) bit for bit.
class HeaveRadiationDamping {
 public:
  HeaveRadiationDamping(double waterline_beam_m, double omega_radps, double density_kgpm3,
                        double gravity_mps2);
  double waterline_beam_m() const { return beam_; }
  /// Damping [N s/m per m] at draft T; 0 for T <= 0, B <= 0 or ω <= 0.
  double PerLength(double draft_m) const;
  /// Damping at waterline beam B' and draft T: PerLength(T) when B' is this beam, else
  /// HeaveRadiationDampingPerLength(B', T, ω, ρ, g).
  double PerLengthAt(double waterline_beam_m, double draft_m) const;

 private:
  double beam_ = 0.0;
  double omega_ = 0.0;
  double rho_ = 0.0;
  double g_ = 0.0;
  bool valid_ = false;     // B > 0 and ω > 0
  double k_ = 0.0;         // ω²/g
  double beam_sin_ = 0.0;  // 2 sin(min(k B/2, π/2))
};

}  // namespace towsim::hydro
