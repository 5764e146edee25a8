// Irregular seas: a sum of linear (Airy) components, each with its own amplitude, frequency,
// phase and heading, and the JONSWAP and Pierson–Moskowitz spectra with a seeded, non-repeating
// discretisation into such components.
//
// Frames and signs are those of hydro/waves.h: on the plane y = 0 component i has the phase
// θ_i = ω_i t − k_i cos μ_i · x + φ_i and η = Σ ζ_i cos θ_i. The field is linear superposition;
// above the calm surface it is continued by Wheeler stretching of the total elevation, so the
// total pressure is exactly zero on the instantaneous surface, as for one regular wave.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "towsim/hydro/waves.h"

namespace towsim::hydro {

/// One regular component of an irregular sea.
struct WaveComponent {
  double amplitude_m = 0.0;  ///< ζ_i (>= 0)
  double omega_radps = 0.0;  ///< ω_i (> 0)
  double phase_rad = 0.0;    ///< φ_i
  double heading_rad = kPi;  ///< μ_i from +x: π head seas, 0 following, π/2 beam
};

/// Wave spectrum shapes.
enum class SpectrumType { kJonswap, kPiersonMoskowitz };

/// A sea state and how to discretise it.
struct SpectrumSettings {
  SpectrumType type = SpectrumType::kJonswap;
  double hs_m = 0.0;         ///< significant wave height H_s = 4 √m0 (> 0)
  double tp_s = 0.0;         ///< peak period T_p (> 0)
  double gamma = 3.3;        ///< JONSWAP peak enhancement γ in [1, 20] (1 gives PM)
  int components = 64;       ///< number of components in [1, IrregularWave::kMaxComponents]
  std::uint64_t seed = 1;    ///< seed of the frequencies' jitter and the phases
  double heading_rad = kPi;  ///< long-crested: every component travels at this heading
};

/// The one-sided spectral density S(ω) [m² s] of a sea state. Pierson–Moskowitz (DNV-RP-C205
/// §3.5.5): S_PM = (5/16) H_s² ω_p⁴ ω⁻⁵ exp(−5/4 (ω/ω_p)⁻⁴), whose zeroth moment is H_s²/16
/// exactly. JONSWAP: A · S_PM · γ^exp(−(ω−ω_p)²/(2σ²ω_p²)), σ = 0.07 (ω <= ω_p) or 0.09, where
/// A is computed numerically so that m0 = H_s²/16 exactly (DNV's 1 − 0.287 ln γ approximates it).
class Spectrum {
 public:
  /// Validates the settings (throws std::invalid_argument naming waves.hs, waves.tp, …) and
  /// computes the normalisation once.
  static Spectrum Create(const SpectrumSettings& s);
  double Density(double omega_radps) const;
  double peak_frequency_radps() const { return wp_; }
  const SpectrumSettings& settings() const { return s_; }

 private:
  Spectrum() = default;
  SpectrumSettings s_;
  double wp_ = 0.0;
  double scale_ = 1.0;
};

/// The components of `s`: equal-energy frequency bins over [0.5 ω_p, 6 ω_p] (with PM-type tails,
/// 1e-3 of m0 lies outside, and the amplitudes are scaled so that Σ ζ_i²/2 = H_s²/16), each
/// component at a frequency drawn from the spectrum inside its bin (inverse-transform sampling,
/// so every spectral moment is unbiased) and with a uniform random phase, from
/// a 64-bit Mersenne Twister seeded with `seed` and converted to doubles by towsim itself (no
/// std:: distributions), so the same settings give the same bits on every platform. Because the
/// frequencies are not multiples of one another the sea does not repeat. Sorted by frequency.
/// Throws std::invalid_argument naming the bad field (waves.hs, waves.tp, waves.gamma, …).
std::vector<WaveComponent> DiscretiseSpectrum(const SpectrumSettings& s);

/// An immutable irregular wave field: the sum of its components. Thread-safe to query.
/// Same query interface as RegularWave, so the strip kernels take either.
/// The depth decay of one Airy component at a point, shared by the planar and the 3-D seas:
/// ch = cosh k(z'+h)/sinh kh, sh = sinh k(z'+h)/sinh kh, pc = cosh k(z'+h)/cosh kh,
/// ps = sinh k(z'+h)/cosh kh at the stretched depth z' = zs; a deep component (inv_sinh = 0)
/// decays as e^{k zd} in all four. Returns false when k zd < −40 (e^{−40} = 4e-18): components
/// ordered by increasing k are all gone from there on.
inline bool DepthDecayAt(double k, double zd, double zs, double depth, double inv_sinh,
                         double inv_cosh, double* ch, double* sh, double* pc, double* ps) {
  if (inv_sinh == 0.0) {
    const double kz = k * zd;
    if (kz < -40.0) return false;
    *ch = *sh = *pc = *ps = std::exp(kz);
  } else {
    const double c = std::cosh(k * (zs + depth)), s = std::sinh(k * (zs + depth));
    *ch = c * inv_sinh;
    *sh = s * inv_sinh;
    *pc = c * inv_cosh;
    *ps = s * inv_cosh;
  }
  return true;
}

class IrregularWave {
 public:
  static constexpr int kMaxComponents = 512;

  /// Validates the components (ζ >= 0, ω > 0, finite phases and headings, at most
  /// kMaxComponents) and solves each one's dispersion relation in water of depth h.
  /// Throws std::invalid_argument naming the bad component.
  static IrregularWave Create(const std::vector<WaveComponent>& components, double depth_m,
                              double density_kgpm3, double gravity_mps2);

  const std::vector<WaveComponent>& components() const { return components_; }
  int size() const { return static_cast<int>(components_.size()); }
  double density_kgpm3() const { return rho_; }
  double gravity_mps2() const { return g_; }
  double depth_m() const { return depth_; }
  /// 4 √(Σ ζ_i²/2): the significant height of the discretised sea.
  double significant_height_m() const;
  /// Wave number of component i.
  double wave_number_radpm(int i) const { return k_[i]; }

  /// The wave on the vertical line x at time t: every component's cos θ_i and sin θ_i and the
  /// total elevation.
  struct Column {
    int n = 0;
    double eta_m = 0.0;
    std::array<double, kMaxComponents> cos_theta;
    std::array<double, kMaxComponents> sin_theta;
  };
  /// Everything the strip kernels ask of one point, summed over the components at once.
  struct Point {
    double z_m = 0.0;
    bool wet = false;
    Vec2 velocity = Vec2::Zero();
    Vec2 acceleration = Vec2::Zero();
    Vec2 velocity_gradient_x = Vec2::Zero();  ///< ∂u/∂x (see RegularWave::VelocityGradientX)
    double dynamic_pressure_Pa = 0.0;
    Vec2 dynamic_gradient = Vec2::Zero();  ///< ∇p_d (without the hydrostatic −ρ g ẑ)
  };
  Column ColumnAt(double x_m, double t_s) const;
  Point PointAt(const Column& column, double z_m) const;

  Vec2 Velocity(const Point& p) const { return p.velocity; }
  Vec2 Acceleration(const Point& p) const { return p.acceleration; }
  Vec2 VelocityGradientX(const Point& p) const { return p.velocity_gradient_x; }
  double DynamicPressure(const Point& p) const { return p.dynamic_pressure_Pa; }
  double TotalPressure(const Point& p) const {
    return p.wet ? -rho_ * g_ * p.z_m + p.dynamic_pressure_Pa : 0.0;
  }
  Vec2 PressureGradient(const Point& p) const {
    if (!p.wet) return Vec2::Zero();
    return {p.dynamic_gradient.x(), -rho_ * g_ + p.dynamic_gradient.y()};
  }

  double Elevation(double x_m, double t_s) const;
  Vec2 Velocity(double x_m, double z_m, double t_s) const;
  Vec2 Acceleration(double x_m, double z_m, double t_s) const;
  double DynamicPressure(double x_m, double z_m, double t_s) const;
  double TotalPressure(double x_m, double z_m, double t_s) const;
  Vec2 PressureGradient(double x_m, double z_m, double t_s) const;

 private:
  IrregularWave() = default;

  std::vector<WaveComponent> components_;
  // Per component, structure of arrays: ζ, ω, k, −k cos μ, cos μ, φ, and for finite depth
  // 1/sinh k h and 1/cosh k h (0 where k h > 20: deep).
  std::vector<double> a_, omega_, k_, kx_, cos_mu_, phase_, inv_sinh_, inv_cosh_;
  double depth_ = std::numeric_limits<double>::infinity();
  double rho_ = 1025.0;
  double g_ = 9.80665;
};

}  // namespace towsim::hydro
