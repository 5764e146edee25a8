// The three-dimensional sea: linear (Airy) components travelling in any horizontal direction,
// evaluated at (x, y, z, t), short-crested seas from a directional spectrum, and a uniform
// current. Additive: the planar seas (hydro/waves.h, hydro/irregular_waves.h, hydro/sea.h) are
// unchanged, and the bodies use them until issue 16 switches them over.
//
// Frames (hydro/frames.h): world x in the towing direction, y to port, z up, z = 0 at the calm
// surface. The heading θ_i of a component is earth-fixed: the direction it travels in, measured
// from +x, counter-clockwise seen from above, so the component travels along d_i = (cos θ_i,
// sin θ_i, 0): 0 travels toward +x (following seas for a ship on course +x), π/2 toward +y (from
// starboard to port), π toward −x (head seas). For a ship on course +x this is the heading μ the
// planar seas use, so a WaveComponent means the same here as there. Component i has the phase
//   θ_i(x, y, t) = ω_i t − k_i (x cos θ_i + y sin θ_i) + φ_i,   η = Σ ζ_i cos θ_i,
// with k_i from the dispersion relation at the water depth (WaveNumberFromFrequency). On y = 0
// this is the planar seas' phase. A heading within 1e-15 of a multiple of π/2 gets exact axes
// (sin π = 1.2e-16 becomes 0), so head and following seas do not vary with y at all.
//
// The field is the planar seas', with the horizontal part along d_i: velocity
// (d_i ζ ω ch cos θ, −ζ ω sh sin θ), acceleration its ∂/∂t, dynamic pressure ρ g ζ pc cos θ,
// where ch, sh, pc, ps are cosh k(z'+h)/sinh kh, sinh k(z'+h)/sinh kh, cosh k(z'+h)/cosh kh,
// sinh k(z'+h)/cosh kh (all e^{k(z−η)} for a component with k h > 20 or in deep water). Above
// the calm surface the field is continued by Wheeler stretching of the total elevation,
// z' = (z − η) h/(h + η), exactly as IrregularWave does: the total pressure −ρ g z + p_d is zero
// on the instantaneous surface, and a point above it (z > η) is dry: no velocity, pressure or
// current. The pressure gradient and the velocity gradient are linear theory's at the stretched
// height (as in the planar seas): ∇p = −ρ g ẑ − ρ ∂u/∂t.
//
// Current: a uniform, steady current U (world m/s, any direction) travels with the sea but does
// not change it: the components' ω are the earth-fixed frequencies, with no Doppler shift of the
// dispersion relation and no refraction. The queries keep the two apart: Velocity is the wave's
// orbital velocity alone, FlowVelocity is U + the orbital velocity (what drag on the hulls,
// surfaces and cable must see, on the relative velocity), and Acceleration, the pressures and
// their gradients are the wave's alone (the Froude–Krylov and diffraction terms do not see a
// uniform steady current). A body moving at v that wants the water's rate along its path adds
// VelocityGradient · v to Acceleration (the planar VelocityGradientX, in 3-D).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/irregular_waves.h"
#include "towsim/hydro/waves.h"

namespace towsim::hydro {

/// World 3-vector (x, y, z), SI units.
using Vec3 = Eigen::Vector3d;

/// A short-crested sea state: the point spectrum S(ω) and the spreading D(θ) around its mean
/// direction, S(ω, θ) = S(ω) D(θ − θ_mean).
struct DirectionalSpectrumSettings {
  /// The point spectrum. Its `components` is the number of frequency bins N_f, its `heading_rad`
  /// the mean direction θ_mean (earth-fixed, as above), its `seed` seeds the whole sea.
  SpectrumSettings spectrum;
  /// Directions per frequency bin N_d, in [1, kMaxDirections]; 1 is long-crested.
  int directions = 1;
  /// Spreading exponent s >= 0 of D(θ) ∝ cos^(2s)(θ − θ_mean) for |θ − θ_mean| <= π/2, zero
  /// outside (s = 1 is the classic cos²; larger s is narrower; s = 0 spreads evenly over ±90°).
  double spreading = 1.0;
};

/// Most directions per frequency bin, and the largest spreading exponent accepted.
inline constexpr int kMaxDirections = 512;
inline constexpr double kMaxSpreading = 1000.0;

/// The normalised spreading function D(Δ) = Γ(s+1)/(√π Γ(s+½)) cos^(2s) Δ for |Δ| <= π/2 (Δ
/// taken modulo 2π), 0 outside; ∫ D dΔ = 1 because ∫ cos^(2s) over ±π/2 is √π Γ(s+½)/Γ(s+1).
/// Throws std::invalid_argument unless 0 <= s <= kMaxSpreading.
double SpreadingDensity(double spreading, double relative_heading_rad);

/// The n directions (relative to the mean, ascending, exactly antisymmetric: the i-th from each
/// end are ±) that represent D: the centres of energy of n equal-energy bins, i.e. bin j spans
/// ∫_{−π/2}^{Δ} D from j/n to (j + 1)/n and Δ_j = n ∫_bin Δ D dΔ. n = 1 gives {0}. The centre,
/// not the median: a median sits inside its bin's centre of energy wherever D falls (the outer
/// bins), which narrows the discrete sea's spread at first order in the bin width; the centre
/// leaves a second-order error (the measured errors are in docs/hydrodynamics.md). From the
/// cumulative energy and moment of D on a fine grid (each interval by Simpson's rule),
/// inverted by linear interpolation and two Newton steps.
/// Throws std::invalid_argument unless 0 <= s <= kMaxSpreading and 1 <= n <= kMaxDirections.
std::vector<double> SpreadingDirections(double spreading, int n);

/// The components of a short-crested sea, N_f × N_d of them (at most
/// IrregularWave::kMaxComponents = 512), sorted by frequency:
/// - Frequencies: DiscretiseSpectrum of the same spectrum with N_f N_d components, i.e. N_f N_d
///   equal-energy bins, each component at its own frequency drawn from S inside its bin and with
///   its own uniform phase, from the seeded Mersenne Twister (towsim's doubles, no std::
///   distributions, the same bits on every platform). Each run of N_d consecutive bins is one of
///   the N_f equal-energy frequency bins that the long-crested sea of N_f components has, with
///   the same edges, so every frequency bin keeps its m0 exactly.
/// - Directions: equal-energy direction bins of D, each represented by its centre of energy
///   (SpreadingDirections), θ = θ_mean + Δ_j. Each frequency bin gives its N_d components the
///   N_d directions once each, in an order shuffled (Fisher–Yates on a second Mersenne Twister
///   seeded from the seed) so that direction is not tied to the sub-bin frequency.
/// Why: equal energy puts every component's energy where the sea has it (no components near
/// the ±90° edges that carry nothing), all components have the same amplitude √(2 m0/(N_f N_d)),
/// and N_d = 1 gives exactly the long-crested sea of DiscretiseSpectrum(spectrum), bit for bit.
/// Fixed directions (bin centres, not random within their bins) keep N_d = 1 long-crested and
/// the mean direction exact. Distinct frequencies in every direction avoid the double-summation
/// trap: equal frequencies in several directions phase-lock, and the sea's variance would then
/// vary from place to place (a standing pattern) instead of being homogeneous.
/// Throws std::invalid_argument naming the bad field (waves.directions, waves.spreading, …).
std::vector<WaveComponent> DiscretiseDirectionalSpectrum(const DirectionalSpectrumSettings& s);

/// An immutable 3-D wave field and current. Thread-safe to query; no query allocates, except
/// the first ColumnAt into a Column (its storage is then reused).
class DirectionalSea {
 public:
  /// The planar sea's limit: a short-crested sea of 512 components already costs 8 times the
  /// reference run's 64-component sea.
  static constexpr int kMaxComponents = IrregularWave::kMaxComponents;

  /// Validates the components (ζ >= 0, ω > 0, finite phases and headings, at most
  /// kMaxComponents), the fluid and the current, and solves each one's dispersion relation in
  /// water of depth h (inf: deep), as IrregularWave::Create does (it does, and sorts them by
  /// frequency). Throws std::invalid_argument naming the bad component.
  static DirectionalSea Create(const std::vector<WaveComponent>& components, double depth_m,
                               double density_kgpm3, double gravity_mps2,
                               const Vec3& current_mps = Vec3::Zero());
  /// Calm water with a current.
  static DirectionalSea Calm(double density_kgpm3 = 1025.0, double gravity_mps2 = 9.80665,
                             const Vec3& current_mps = Vec3::Zero());
  /// The long-crested sea of a planar regular wave (calm if it is): its own k (also when it was
  /// given by wavelength), ω, ζ, φ and heading; the same numbers on y = 0.
  static DirectionalSea FromRegular(const RegularWave& wave,
                                    const Vec3& current_mps = Vec3::Zero());
  /// The long-crested sea of a planar irregular sea: its components and wave numbers, in its
  /// order; the same numbers on y = 0.
  static DirectionalSea FromIrregular(const IrregularWave& wave,
                                      const Vec3& current_mps = Vec3::Zero());
  /// Create(DiscretiseDirectionalSpectrum(s), …).
  static DirectionalSea ShortCrested(const DirectionalSpectrumSettings& s, double depth_m,
                                     double density_kgpm3, double gravity_mps2,
                                     const Vec3& current_mps = Vec3::Zero());

  const std::vector<WaveComponent>& components() const { return components_; }
  int size() const { return static_cast<int>(components_.size()); }
  double wave_number_radpm(int i) const { return k_[i]; }
  double density_kgpm3() const { return rho_; }
  double gravity_mps2() const { return g_; }
  double depth_m() const { return depth_; }
  const Vec3& current_mps() const { return current_; }
  /// This sea with its waves ramped in over the first `ramp_s` seconds: every wave quantity
  /// times r(t) = ½ (1 − cos(π t / T)) for t < T, 1 after (the acceleration gains ṙ times the
  /// velocity, so it stays the velocity's rate). A body started at rest in waves then meets
  /// them gradually: the modes without restoring (surge, sway, yaw) do not inherit a drift
  /// from the start. 0: no ramp (the default). The current is not ramped.
  DirectionalSea WithRamp(double ramp_s) const;
  double ramp_s() const { return ramp_s_; }
  /// r(t) of a ramp of `ramp_s` seconds (WithRamp): 1 without one (0) and after it.
  static double RampFactor(double t_s, double ramp_s);
  /// 4 √(Σ ζ_i²/2): the significant height of the discretised sea.
  double significant_height_m() const;

  /// The wave on the vertical line (x, y) at time t: every component's cos θ_i and sin θ_i and
  /// the total elevation. Keep one per line of queries and refill it.
  struct Column {
    double eta_m = 0.0;
    /// The surface's slope on the line, ∂η/∂x and ∂η/∂y (from the same phases) [-].
    double slope_x = 0.0, slope_y = 0.0;
    double ramp = 1.0, ramp_rate = 0.0;  ///< r(t) and ṙ(t) of WithRamp
    std::vector<double> cos_theta;
    std::vector<double> sin_theta;
  };
  /// Everything one point asks of the sea, summed over the components at once.
  struct Point {
    double z_m = 0.0;
    bool wet = false;                  ///< !(z > η)
    Vec3 velocity = Vec3::Zero();      ///< orbital velocity u (no current)
    Vec3 acceleration = Vec3::Zero();  ///< ∂u/∂t
    Eigen::Matrix3d velocity_gradient = Eigen::Matrix3d::Zero();  ///< (i, j): ∂u_i/∂x_j
    double dynamic_pressure_Pa = 0.0;                             ///< p_d
    Vec3 dynamic_gradient = Vec3::Zero();  ///< ∇p_d (without the hydrostatic −ρ g ẑ)
  };
  /// Fills `column` for the line (x, y) at time t; allocates only when `column` is new.
  void ColumnAt(double x_m, double y_m, double t_s, Column* column) const;
  /// The point at height z on the column's line (the column of the same t).
  Point PointAt(const Column& column, double z_m) const;
  /// The point (x, y, z) at t without a column (each phase's cosine is computed twice).
  Point PointAt(double x_m, double y_m, double z_m, double t_s) const;

  Vec3 Velocity(const Point& p) const { return p.velocity; }
  /// Current + orbital velocity in the water, zero above the surface.
  Vec3 FlowVelocity(const Point& p) const {
    return p.wet ? Vec3(current_ + p.velocity) : Vec3(Vec3::Zero());
  }
  Vec3 Acceleration(const Point& p) const { return p.acceleration; }
  Eigen::Matrix3d VelocityGradient(const Point& p) const { return p.velocity_gradient; }
  double DynamicPressure(const Point& p) const { return p.dynamic_pressure_Pa; }
  /// −ρ g z + p_d in the water, 0 above the surface [Pa].
  double TotalPressure(const Point& p) const {
    return p.wet ? -rho_ * g_ * p.z_m + p.dynamic_pressure_Pa : 0.0;
  }
  /// ∇(−ρ g z + p_d) in the water, zero above the surface [Pa/m].
  Vec3 PressureGradient(const Point& p) const {
    if (!p.wet) return Vec3::Zero();
    return p.dynamic_gradient - Vec3(0.0, 0.0, rho_ * g_);
  }

  double Elevation(double x_m, double y_m, double t_s) const;
  Vec3 Velocity(double x_m, double y_m, double z_m, double t_s) const;
  Vec3 FlowVelocity(double x_m, double y_m, double z_m, double t_s) const;
  Vec3 Acceleration(double x_m, double y_m, double z_m, double t_s) const;
  double DynamicPressure(double x_m, double y_m, double z_m, double t_s) const;
  double TotalPressure(double x_m, double y_m, double z_m, double t_s) const;
  Vec3 PressureGradient(double x_m, double y_m, double z_m, double t_s) const;

 private:
  DirectionalSea() = default;
  static DirectionalSea Build(const std::vector<WaveComponent>& components,
                              const std::vector<double>& wave_numbers, double depth_m,
                              double density_kgpm3, double gravity_mps2, const Vec3& current_mps);
  // The phase of component i at (x, y, t).
  double Phase(int i, double x, double y, double t) const {
    return kx_[i] * x + ky_[i] * y + omega_[i] * t + phase_[i];
  }
  // The sum over the components at height z under a surface at eta, component i's cos θ_i and
  // sin θ_i from cos_sin(i, &c, &s).
  template <class CosSin>
  Point Sum(double z, double eta, const CosSin& cos_sin) const;

  std::vector<WaveComponent> components_;
  // Per component, structure of arrays: ζ, ω, k, the direction (dx, dy) = (cos θ, sin θ), the
  // phase's rates along x and y (−k dx, −k dy), φ, and for finite depth 1/sinh k h and
  // 1/cosh k h (0 where k h > 20: deep).
  std::vector<double> a_, omega_, k_, dx_, dy_, kx_, ky_, phase_, inv_sinh_, inv_cosh_;
  double depth_ = std::numeric_limits<double>::infinity();
  double rho_ = 1025.0;
  double g_ = 9.80665;
  Vec3 current_ = Vec3::Zero();
  double ramp_s_ = 0.0;
  // r(t) and ṙ(t) of the ramp.
  void RampAt(double t, double* r, double* r_dot) const;
  // A point's wave quantities times the ramp.
  static void Ramp(double r, double r_dot, Point* p);
};

}  // namespace towsim::hydro
