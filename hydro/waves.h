// Regular (Airy) waves: elevation, particle kinematics and dynamic pressure.
//
// The field is written in the earth-fixed world frame (hydro/frames.h) on the plane y = 0 in
// which the bodies move. The waves travel in the horizontal direction (cos μ, sin μ), where the
// heading μ is measured from the ship's course +x: μ = 180° head seas (travelling toward −x, the
// paper's case and the default), 0° following, 90° beam. On y = 0 the elevation is
// η(x, t) = ζa cos(ω t − k cos μ · x + φ); the particle velocity's x component is the
// propagation-direction velocity times cos μ, and its y component (sway) is not modelled, since
// the bodies have no sway, roll or yaw. Above the calm surface the linear field is continued by
// Wheeler stretching, so the total pressure is exactly zero on the instantaneous surface.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {

/// Settings of a regular wave. Give the wavelength or the period (one of them > 0).
struct RegularWaveSettings {
  bool enabled = true;    ///< false: calm water (all wave terms zero)
  double height_m = 0.0;  ///< crest-to-trough height H = 2ζa, >= 0
  double length_m = 0.0;  ///< wavelength λ (> 0), or 0 to derive from the period
  double period_s = 0.0;  ///< wave period T (> 0), used only when length_m == 0
  double depth_m = std::numeric_limits<double>::infinity();  ///< water depth h, inf = deep
  double phase_rad = 0.0;                                    ///< phase φ at x = 0, t = 0
  double heading_rad = kPi;  ///< μ from +x: π head seas, 0 following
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
  double heading_rad() const { return heading_; }
  /// Encounter frequency for a body moving at speed U toward +x: |ω − k U cos μ| (ω + k U in
  /// head seas; 0 when a following wave travels with the body).
  double encounter_frequency_radps(double speed_mps) const {
    return std::abs(omega_ - k_ * speed_mps * cos_mu_);
  }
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

  /// The wave on the vertical line x at time t: the phase's cosine and sine and the elevation,
  /// computed once for several queries on that line (the strip kernels ask for five or six).
  struct Column {
    double cos_theta = 1.0;  ///< cos θ, θ = ω t − k cos μ · x + φ
    double sin_theta = 0.0;  ///< sin θ
    double eta_m = 0.0;      ///< Elevation(x, t)
  };
  /// Depth-decay factors at the Wheeler-stretched height of one point (deep water: all e^{kz'}).
  struct Decay {
    double ch = 0.0;  ///< cosh k(z'+h)/sinh kh
    double sh = 0.0;  ///< sinh k(z'+h)/sinh kh
    double pc = 0.0;  ///< cosh k(z'+h)/cosh kh
    double ps = 0.0;  ///< sinh k(z'+h)/cosh kh
  };
  /// One point (x, z) at time t: its column, whether it is in the water (z <= η) and its decay
  /// factors (one exponential, or four hyperbolic functions in finite depth).
  struct Point {
    Column column;
    double z_m = 0.0;
    bool wet = false;  ///< !(z > η)
    Decay decay;
  };
  Column ColumnAt(double x_m, double t_s) const;
  Point PointAt(const Column& column, double z_m) const;
  /// The single-point queries above, on a Point: the same values bit for bit (one cos/sin pair
  /// and one exponential shared between them). The caller supplies the column of the same x, t.
  /// Inline: the strip kernels call them a few times per strip and step.
  Vec2 Velocity(const Point& p) const;
  Vec2 Acceleration(const Point& p) const;
  /// ∂u/∂x: the particle velocity's rate of change along world x at the point [1/s · m/s]
  /// (linear theory; (0, 0) above the surface). With it a point moving at velocity v_x sees the
  /// water's velocity change at Acceleration + v_x · VelocityGradientX.
  Vec2 VelocityGradientX(const Point& p) const;
  double DynamicPressure(const Point& p) const;
  double TotalPressure(const Point& p) const;
  Vec2 PressureGradient(const Point& p) const;

 private:
  RegularWave() = default;
  // Finite-depth decay factors with Wheeler stretching (the deep-water case is inline).
  Decay FiniteDepthDecay(double z_m, double eta_m) const;

  double amplitude_ = 0.0;
  double k_ = 0.0;
  double omega_ = 0.0;
  double phase_ = 0.0;
  double heading_ = kPi;
  double cos_mu_ = -1.0;  // cos μ
  double kx_ = 0.0;       // −k cos μ: the phase's rate along x (k in head seas)
  double depth_ = std::numeric_limits<double>::infinity();
  double rho_ = 1025.0;
  double g_ = 9.80665;
  bool deep_ = true;  // infinite depth or k h > 20: decay e^{k z'}
};

inline RegularWave::Column RegularWave::ColumnAt(double x, double t) const {
  Column c;
  if (amplitude_ == 0.0) return c;
  const double th = kx_ * x + omega_ * t + phase_;
  c.cos_theta = std::cos(th);
  c.sin_theta = std::sin(th);
  c.eta_m = amplitude_ * c.cos_theta;
  return c;
}

inline RegularWave::Point RegularWave::PointAt(const Column& column, double z) const {
  Point p;
  p.column = column;
  p.z_m = z;
  p.wet = !(z > column.eta_m);
  if (amplitude_ == 0.0 || !p.wet) return p;
  if (deep_) {
    const double e = std::exp(k_ * (z - column.eta_m));
    p.decay = {e, e, e, e};
  } else {
    p.decay = FiniteDepthDecay(z, column.eta_m);
  }
  return p;
}

inline Vec2 RegularWave::Velocity(const Point& p) const {
  if (amplitude_ == 0.0 || !p.wet) return Vec2::Zero();
  // Potential φ = −(gζa/ω)·pc·sin θ; the propagation-direction velocity ζa ω ch cos θ, times cos μ.
  return {cos_mu_ * amplitude_ * omega_ * p.decay.ch * p.column.cos_theta,
          -amplitude_ * omega_ * p.decay.sh * p.column.sin_theta};
}

inline Vec2 RegularWave::Acceleration(const Point& p) const {
  if (amplitude_ == 0.0 || !p.wet) return Vec2::Zero();
  const double w2 = omega_ * omega_;
  return {-cos_mu_ * amplitude_ * w2 * p.decay.ch * p.column.sin_theta,
          -amplitude_ * w2 * p.decay.sh * p.column.cos_theta};
}

inline Vec2 RegularWave::VelocityGradientX(const Point& p) const {
  if (amplitude_ == 0.0 || !p.wet) return Vec2::Zero();
  // θ changes along x at kx_ = −k cos μ; u ∝ cos θ, w ∝ sin θ.
  const double aw = amplitude_ * omega_ * kx_;
  return {-cos_mu_ * aw * p.decay.ch * p.column.sin_theta, -aw * p.decay.sh * p.column.cos_theta};
}

inline double RegularWave::DynamicPressure(const Point& p) const {
  if (amplitude_ == 0.0 || !p.wet) return 0.0;
  return rho_ * g_ * amplitude_ * p.decay.pc * p.column.cos_theta;
}

inline double RegularWave::TotalPressure(const Point& p) const {
  if (!p.wet) return 0.0;
  return -rho_ * g_ * p.z_m + DynamicPressure(p);
}

inline Vec2 RegularWave::PressureGradient(const Point& p) const {
  if (amplitude_ == 0.0) return p.wet ? Vec2(0.0, -rho_ * g_) : Vec2::Zero();
  if (!p.wet) return Vec2::Zero();
  // Linear theory: ∇p = −ρ g ẑ − ρ ∂u/∂t (Euler's equation without the convective term), with
  // the pressure decay written consistently in the p-factors (cosh/cosh, sinh/cosh).
  const double a = rho_ * g_ * amplitude_ * k_;
  return {cos_mu_ * a * p.decay.pc * p.column.sin_theta,
          -rho_ * g_ + a * p.decay.ps * p.column.cos_theta};
}

}  // namespace towsim::hydro
