#include "towsim/hydro/irregular_waves.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

// The discretisation's band, in multiples of ω_p, and the fine grid of the cumulative spectrum.
constexpr double kBandLow = 0.5, kBandHigh = 6.0;
constexpr int kFineIntervals = 20000;

void CheckSettings(const SpectrumSettings& s) {
  Require(std::isfinite(s.hs_m) && s.hs_m > 0.0, "waves.hs must be > 0");
  Require(std::isfinite(s.tp_s) && s.tp_s > 0.0, "waves.tp must be > 0");
  if (s.type == SpectrumType::kJonswap) {
    Require(std::isfinite(s.gamma) && s.gamma >= 1.0 && s.gamma <= 20.0,
            "waves.gamma must be in [1, 20]");
  }
  Require(s.components >= 1 && s.components <= IrregularWave::kMaxComponents,
          "waves.spectrum_components must be in [1, " +
              std::to_string(IrregularWave::kMaxComponents) + "]");
  Require(std::isfinite(s.heading_rad), "waves.heading must be finite");
}

double PiersonMoskowitz(double hs, double wp, double w) {
  if (w <= 0.0) return 0.0;
  const double r = wp / w;
  const double r4 = r * r * r * r;
  return 5.0 / 16.0 * hs * hs * r4 / w * std::exp(-1.25 * r4);
}

// The spectrum without JONSWAP's normalisation factor A.
double UnscaledDensity(const SpectrumSettings& s, double wp, double w) {
  const double pm = PiersonMoskowitz(s.hs_m, wp, w);
  if (s.type == SpectrumType::kPiersonMoskowitz || s.gamma == 1.0) return pm;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double d = (w - wp) / (sigma * wp);
  return pm * std::pow(s.gamma, std::exp(-0.5 * d * d));
}

// A such that ∫ A·UnscaledDensity dω = H_s²/16. Simpson's rule over [0.2, 40] ω_p; PM's energy
// outside that range is exp(−1.25·5⁴) below and 1.25/40⁴ = 5e-7 above, both of which the same
// tails of S_PM (with which the JONSWAP tails coincide) make up exactly by the closed form.
double JonswapScale(const SpectrumSettings& s, double wp) {
  if (s.type == SpectrumType::kPiersonMoskowitz || s.gamma == 1.0) return 1.0;
  const double lo = 0.2 * wp, hi = 40.0 * wp;
  const int n = 40000;
  const double h = (hi - lo) / n;
  double sum = UnscaledDensity(s, wp, lo) + UnscaledDensity(s, wp, hi);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * UnscaledDensity(s, wp, lo + i * h);
  const double inside = sum * h / 3.0;
  // PM's closed-form cumulative m0(ω) = H_s²/16 · exp(−1.25 (ω_p/ω)⁴) gives the two tails.
  const double m0 = s.hs_m * s.hs_m / 16.0;
  const double below = m0 * std::exp(-1.25 * std::pow(wp / lo, 4));
  const double above = m0 * (1.0 - std::exp(-1.25 * std::pow(wp / hi, 4)));
  return m0 / (inside + below + above);
}

// A uniform double in [0, 1) from the top 53 bits of one 64-bit draw.
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

Spectrum Spectrum::Create(const SpectrumSettings& s) {
  CheckSettings(s);
  Spectrum sp;
  sp.s_ = s;
  sp.wp_ = 2.0 * kPi / s.tp_s;
  sp.scale_ = JonswapScale(s, sp.wp_);
  return sp;
}

double Spectrum::Density(double omega) const { return scale_ * UnscaledDensity(s_, wp_, omega); }

std::vector<WaveComponent> DiscretiseSpectrum(const SpectrumSettings& s) {
  CheckSettings(s);
  const double wp = 2.0 * kPi / s.tp_s;
  // Cumulative energy on a fine grid of the band (trapezoid rule; only its shape matters, since
  // the bins hold equal shares of it).
  const double lo = kBandLow * wp, hi = kBandHigh * wp;
  const double h = (hi - lo) / kFineIntervals;
  std::vector<double> cumulative(kFineIntervals + 1, 0.0);
  double prev = UnscaledDensity(s, wp, lo);
  for (int i = 1; i <= kFineIntervals; ++i) {
    const double cur = UnscaledDensity(s, wp, lo + i * h);
    cumulative[i] = cumulative[i - 1] + 0.5 * h * (prev + cur);
    prev = cur;
  }
  const double total = cumulative.back();
  // Component m takes the bin of energies [m, m+1)·total/n and sits at the frequency below which
  // the energy is (m + u_m)·total/n, u_m uniform in [0, 1): inverse-transform sampling of the
  // spectrum inside its bin, so every spectral moment is unbiased (a uniform jitter in ω would
  // push the wide top bins' energy upward: +16 % on m2 for 64 components). Linear interpolation
  // in the cumulative table.
  std::mt19937_64 rng(s.seed);
  const int n = s.components;
  const double amplitude = s.hs_m / std::sqrt(8.0 * n);  // ζ = √(2 m0/n), m0 = H_s²/16
  std::vector<WaveComponent> out(n);
  int j = 0;
  for (int m = 0; m < n; ++m) {
    const double target = total * (m + Uniform(rng)) / n;
    while (j + 1 < kFineIntervals && cumulative[j + 1] < target) ++j;
    const double span = cumulative[j + 1] - cumulative[j];
    const double f = span > 0.0 ? (target - cumulative[j]) / span : 0.0;
    out[m].amplitude_m = amplitude;
    out[m].omega_radps = lo + (j + f) * h;
    out[m].phase_rad = 2.0 * kPi * Uniform(rng);
    out[m].heading_rad = s.heading_rad;
  }
  return out;
}

IrregularWave IrregularWave::Create(const std::vector<WaveComponent>& components, double depth_m,
                                    double density_kgpm3, double gravity_mps2) {
  Require(density_kgpm3 > 0.0 && std::isfinite(density_kgpm3), "water density must be > 0");
  Require(gravity_mps2 > 0.0 && std::isfinite(gravity_mps2), "gravity must be > 0");
  Require(depth_m > 0.0, "water depth must be > 0 (or inf for deep water)");
  Require(static_cast<int>(components.size()) <= kMaxComponents,
          "at most " + std::to_string(kMaxComponents) + " wave components");
  for (size_t i = 0; i < components.size(); ++i) {
    const WaveComponent& c = components[i];
    const std::string at = "wave component " + std::to_string(i) + ": ";
    Require(std::isfinite(c.amplitude_m) && c.amplitude_m >= 0.0, at + "amplitude must be >= 0");
    Require(std::isfinite(c.omega_radps) && c.omega_radps > 0.0, at + "frequency must be > 0");
    Require(std::isfinite(c.phase_rad), at + "phase must be finite");
    Require(std::isfinite(c.heading_rad), at + "heading must be finite");
  }
  IrregularWave w;
  w.depth_ = depth_m;
  w.rho_ = density_kgpm3;
  w.g_ = gravity_mps2;
  // Sorted by frequency, hence by wave number: PointAt stops at the first component whose
  // decay has underflowed.
  w.components_ = components;
  std::stable_sort(
      w.components_.begin(), w.components_.end(),
      [](const WaveComponent& a, const WaveComponent& b) { return a.omega_radps < b.omega_radps; });
  for (const WaveComponent& c : w.components_) {
    const double k = WaveNumberFromFrequency(c.omega_radps, depth_m, gravity_mps2);
    const double cos_mu = std::cos(c.heading_rad);
    const bool deep = !std::isfinite(depth_m) || k * depth_m > 20.0;
    w.a_.push_back(c.amplitude_m);
    w.omega_.push_back(c.omega_radps);
    w.k_.push_back(k);
    w.kx_.push_back(-k * cos_mu);
    w.cos_mu_.push_back(cos_mu);
    w.phase_.push_back(c.phase_rad);
    w.inv_sinh_.push_back(deep ? 0.0 : 1.0 / std::sinh(k * depth_m));
    w.inv_cosh_.push_back(deep ? 0.0 : 1.0 / std::cosh(k * depth_m));
  }
  return w;
}

double IrregularWave::significant_height_m() const {
  double m0 = 0.0;
  for (double a : a_) m0 += 0.5 * a * a;
  return 4.0 * std::sqrt(m0);
}

IrregularWave::Column IrregularWave::ColumnAt(double x, double t) const {
  Column c;
  c.n = size();
  double eta = 0.0;
  for (int i = 0; i < c.n; ++i) {
    const double th = kx_[i] * x + omega_[i] * t + phase_[i];
    c.cos_theta[i] = std::cos(th);
    c.sin_theta[i] = std::sin(th);
    eta += a_[i] * c.cos_theta[i];
  }
  c.eta_m = eta;
  return c;
}

IrregularWave::Point IrregularWave::PointAt(const Column& col, double z) const {
  Point p;
  p.z_m = z;
  p.wet = !(z > col.eta_m);
  if (!p.wet) return p;
  const bool finite = std::isfinite(depth_);
  // Wheeler stretching of the total elevation maps [−h, η] onto [−h, 0]; components that are
  // deep (k h > 20) decay with e^{k(z − η)}, as RegularWave's do.
  const double zd = z - col.eta_m;
  const double zs = finite ? zd * depth_ / (depth_ + col.eta_m) : zd;
  const double rg = rho_ * g_;
  double u = 0, w = 0, ax = 0, az = 0, pd = 0, gx = 0, gz = 0, ux = 0, wx = 0;
  for (int i = 0; i < col.n; ++i) {
    double ch, sh, pc, ps;
    // e^{−40} = 4e-18: this and every shorter component are gone.
    if (!DepthDecayAt(k_[i], zd, zs, depth_, inv_sinh_[i], inv_cosh_[i], &ch, &sh, &pc, &ps)) {
      break;
    }
    const double aw = a_[i] * omega_[i], aw2 = aw * omega_[i];
    const double cs = col.cos_theta[i], sn = col.sin_theta[i];
    u += cos_mu_[i] * aw * ch * cs;
    w -= aw * sh * sn;
    ax -= cos_mu_[i] * aw2 * ch * sn;
    az -= aw2 * sh * cs;
    ux -= cos_mu_[i] * aw * kx_[i] * ch * sn;
    wx -= aw * kx_[i] * sh * cs;
    const double pa = rg * a_[i];
    pd += pa * pc * cs;
    gx += cos_mu_[i] * pa * k_[i] * pc * sn;
    gz += pa * k_[i] * ps * cs;
  }
  p.velocity = {u, w};
  p.acceleration = {ax, az};
  p.velocity_gradient_x = {ux, wx};
  p.dynamic_pressure_Pa = pd;
  p.dynamic_gradient = {gx, gz};
  return p;
}

double IrregularWave::Elevation(double x, double t) const {
  double eta = 0.0;
  for (int i = 0; i < size(); ++i) eta += a_[i] * std::cos(kx_[i] * x + omega_[i] * t + phase_[i]);
  return eta;
}

Vec2 IrregularWave::Velocity(double x, double z, double t) const {
  return Velocity(PointAt(ColumnAt(x, t), z));
}
Vec2 IrregularWave::Acceleration(double x, double z, double t) const {
  return Acceleration(PointAt(ColumnAt(x, t), z));
}
double IrregularWave::DynamicPressure(double x, double z, double t) const {
  return DynamicPressure(PointAt(ColumnAt(x, t), z));
}
double IrregularWave::TotalPressure(double x, double z, double t) const {
  return TotalPressure(PointAt(ColumnAt(x, t), z));
}
Vec2 IrregularWave::PressureGradient(double x, double z, double t) const {
  return PressureGradient(PointAt(ColumnAt(x, t), z));
}

}  // namespace towsim::hydro
