#include "towsim/hydro/waves.h"

#include <cmath>
#include <stdexcept>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

bool IsDeep(double depth_m, double k) { return !std::isfinite(depth_m) || k * depth_m > 20.0; }

}  // namespace

double FrequencyFromWaveNumber(double k, double depth_m, double g) {
  if (IsDeep(depth_m, k)) return std::sqrt(g * k);
  return std::sqrt(g * k * std::tanh(k * depth_m));
}

double WaveNumberFromFrequency(double omega, double depth_m, double g) {
  Require(omega > 0.0 && std::isfinite(omega), "wave frequency must be > 0");
  Require(depth_m > 0.0, "water depth must be > 0");
  const double k_deep = omega * omega / g;
  if (!std::isfinite(depth_m) || k_deep * depth_m > 20.0) return k_deep;
  // Newton on f(k) = g k tanh(kh) − ω², started from the shallow/deep blend (monotone in k).
  double k = std::max(k_deep, omega / std::sqrt(g * depth_m));
  for (int i = 0; i < 100; ++i) {
    const double th = std::tanh(k * depth_m);
    const double f = g * k * th - omega * omega;
    const double df = g * th + g * k * depth_m * (1.0 - th * th);
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

RegularWave RegularWave::Calm(double density_kgpm3, double gravity_mps2) {
  RegularWave w;
  w.rho_ = density_kgpm3;
  w.g_ = gravity_mps2;
  return w;
}

RegularWave RegularWave::Create(const RegularWaveSettings& s) {
  Require(std::isfinite(s.height_m) && s.height_m >= 0.0, "waves.height must be >= 0");
  Require(s.density_kgpm3 > 0.0 && std::isfinite(s.density_kgpm3), "water density must be > 0");
  Require(s.gravity_mps2 > 0.0 && std::isfinite(s.gravity_mps2), "gravity must be > 0");
  Require(s.depth_m > 0.0, "waves.depth must be > 0 (or inf for deep water)");
  Require(std::isfinite(s.phase_rad), "waves.phase must be finite");
  Require(std::isfinite(s.heading_rad), "waves.heading must be finite");
  RegularWave w = Calm(s.density_kgpm3, s.gravity_mps2);
  w.depth_ = s.depth_m;
  if (!s.enabled || s.height_m == 0.0) return w;
  // Wavelength given: k = 2π/λ; else period given: solve the dispersion relation.
  if (s.length_m > 0.0) {
    Require(std::isfinite(s.length_m), "waves.length must be finite");
    w.k_ = 2.0 * kPi / s.length_m;
    w.omega_ = FrequencyFromWaveNumber(w.k_, s.depth_m, s.gravity_mps2);
  } else {
    Require(s.period_s > 0.0 && std::isfinite(s.period_s),
            "waves: give length (> 0) or period (> 0)");
    w.omega_ = 2.0 * kPi / s.period_s;
    w.k_ = WaveNumberFromFrequency(w.omega_, s.depth_m, s.gravity_mps2);
  }
  w.amplitude_ = 0.5 * s.height_m;
  w.phase_ = s.phase_rad;
  w.heading_ = s.heading_rad;
  // cos π rounds to −1 exactly, so head seas keep kx_ = k and the same bits as before headings.
  w.cos_mu_ = std::cos(s.heading_rad);
  w.kx_ = -w.k_ * w.cos_mu_;
  w.deep_ = IsDeep(w.depth_, w.k_);
  return w;
}

double RegularWave::period_s() const { return omega_ > 0.0 ? 2.0 * kPi / omega_ : 0.0; }
double RegularWave::length_m() const { return k_ > 0.0 ? 2.0 * kPi / k_ : 0.0; }
double RegularWave::phase_speed_mps() const { return k_ > 0.0 ? omega_ / k_ : 0.0; }

double RegularWave::Elevation(double x, double t) const {
  if (amplitude_ == 0.0) return 0.0;
  return amplitude_ * std::cos(kx_ * x + omega_ * t + phase_);
}

RegularWave::Decay RegularWave::FiniteDepthDecay(double z, double eta) const {
  // Wheeler stretching maps [−h, η] onto [−h, 0].
  const double h = depth_;
  const double zs = (z - eta) * h / (h + eta);
  const double c = std::cosh(k_ * (zs + h)), s = std::sinh(k_ * (zs + h));
  const double sh = std::sinh(k_ * h), ch = std::cosh(k_ * h);
  return {c / sh, s / sh, c / ch, s / ch};
}

Vec2 RegularWave::Velocity(double x, double z, double t) const {
  return Velocity(PointAt(ColumnAt(x, t), z));
}

Vec2 RegularWave::Acceleration(double x, double z, double t) const {
  return Acceleration(PointAt(ColumnAt(x, t), z));
}

double RegularWave::DynamicPressure(double x, double z, double t) const {
  return DynamicPressure(PointAt(ColumnAt(x, t), z));
}

double RegularWave::TotalPressure(double x, double z, double t) const {
  return TotalPressure(PointAt(ColumnAt(x, t), z));
}

Vec2 RegularWave::PressureGradient(double x, double z, double t) const {
  return PressureGradient(PointAt(ColumnAt(x, t), z));
}

}  // namespace towsim::hydro
