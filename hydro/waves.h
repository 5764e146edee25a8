// Regular (Airy) head waves: elevation, particle kinematics and dynamic pressure.
//
// The field is written in the earth-fixed world frame (hydro/frames.h): waves travel along −x
// (head waves for a ship moving toward +x), η(x, t) = ζa cos(k x + ω t + φ). Above the calm
// surface the linear field is continued by Wheeler stretching, so the total pressure is exactly
// zero on the instantaneous surface.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace towsim::hydro {

/// Settings of a regular wave. Give the wavelength or the period (one of them > 0).
struct RegularWaveSettings {
  bool enabled = true;    ///< false: calm water (all wave terms zero)
  double height_m = 0.0;  ///< crest-to-trough height H = 2ζa, >= 0
  double length_m = 0.0;  ///< wavelength λ (> 0), or 0 to derive from the period
  double period_s = 0.0;  ///< wave period T (> 0), used only when length_m == 0
  double depth_m = std::numeric_limits<double>::infinity();  ///< water depth h, inf = deep
  double phase_rad = 0.0;                                    ///< phase φ at x = 0, t = 0
  double gravity_mps2 = 9.80665;
  double density_kgpm3 = 1025.0;
};

/// Particle velocity or acceleration (world x, z components).
using Vec2 = Eigen::Vector2d;

/// Solves the linear dispersion relation ω² = g k tanh(k h) for k given ω (h = inf: deep water).
/// Throws std::invalid_argument for ω <= 0 or h <= 0.
double WaveNumberFromFrequency(double omega_radps, double depth_m, double gravity_mps2);

/// ω from k by the dispersion relation.
double FrequencyFromWaveNumber(double k_radpm, double depth_m, double gravity_mps2);

/// An immutable regular wave field. Thread-safe to query.
class RegularWave {
 public:
  /// Validates the settings and solves the dispersion relation. Throws std::invalid_argument
  /// naming the bad field.
  static RegularWave Create(const RegularWaveSettings& s);

  /// Calm water (no waves) with the given fluid constants.
  static RegularWave Calm(double density_kgpm3 = 1025.0, double gravity_mps2 = 9.80665);

  double amplitude_m() const { return amplitude_; }
  double wave_number_radpm() const { return k_; }
  double frequency_radps() const { return omega_; }
  double period_s() const;
  double length_m() const;
  double phase_speed_mps() const;
  /// Encounter frequency for a body moving at speed U toward +x (into the waves): ω + k U.
  double encounter_frequency_radps(double speed_mps) const { return omega_ + k_ * speed_mps; }
  double density_kgpm3() const { return rho_; }
  double gravity_mps2() const { return g_; }
  double depth_m() const { return depth_; }

  /// Surface elevation η at world x and time t [m].
  double Elevation(double x_m, double t_s) const;
  /// Particle velocity (u, w) at (x, z) and time t; (0, 0) above the surface.
  Vec2 Velocity(double x_m, double z_m, double t_s) const;
  /// Particle acceleration (∂u/∂t, ∂w/∂t) at (x, z) and time t; (0, 0) above the surface.
  Vec2 Acceleration(double x_m, double z_m, double t_s) const;
  /// Dynamic (wave) pressure p_d [Pa]; the total pressure is −ρ g z + p_d, 0 above the surface.
  double DynamicPressure(double x_m, double z_m, double t_s) const;
  /// Total pressure −ρ g z + p_d [Pa] relative to the atmosphere, clamped at 0 above the surface.
  double TotalPressure(double x_m, double z_m, double t_s) const;
  /// Gradient of the total pressure (∂p/∂x, ∂p/∂z) [Pa/m] below the surface; (0, 0) above it.
  Vec2 PressureGradient(double x_m, double z_m, double t_s) const;

 private:
  RegularWave() = default;
  // Depth-decay factors cosh/sinh terms at the stretched height; returns false above the surface.
  struct Decay {
    double ch = 0.0;  // cosh k(z'+h)/sinh kh   (deep: e^{kz'})
    double sh = 0.0;  // sinh k(z'+h)/sinh kh   (deep: e^{kz'})
    double pc = 0.0;  // cosh k(z'+h)/cosh kh   (deep: e^{kz'})
    double ps = 0.0;  // sinh k(z'+h)/cosh kh   (deep: e^{kz'})
  };
  bool DecayAt(double z_m, double eta_m, Decay* d) const;

  double amplitude_ = 0.0;
  double k_ = 0.0;
  double omega_ = 0.0;
  double phase_ = 0.0;
  double depth_ = std::numeric_limits<double>::infinity();
  double rho_ = 1025.0;
  double g_ = 9.80665;
};

}  // namespace towsim::hydro
