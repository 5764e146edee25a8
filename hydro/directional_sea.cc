#include "towsim/hydro/directional_sea.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <utility>

#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

// Intervals of the spreading function's cumulative on [0, π/2] (each one by Simpson's rule).
constexpr int kSpreadIntervals = 4000;

// A direction cosine within 1e-15 of zero is zero: exact axes for headings on multiples of π/2.
double SnapToAxis(double v) { return std::abs(v) < 1e-15 ? 0.0 : v; }

// A uniform double in [0, 1) from the top 53 bits of one 64-bit draw (as irregular_waves.cc).
double UnitDraw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// SplitMix64's finaliser: the seed of the direction shuffle, far from the spectrum's own seed.
std::uint64_t MixSeed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

void CheckSpreading(double s) {
  Require(
      std::isfinite(s) && s >= 0.0 && s <= kMaxSpreading,
      "waves.spreading must be in [0, " + std::to_string(static_cast<int>(kMaxSpreading)) + "]");
}

// cos^(2s) Δ, unnormalised, on |Δ| <= π/2.
double CosPower(double s, double delta) {
  const double c = std::cos(delta);
  return c > 0.0 ? std::pow(c, 2.0 * s) : (s == 0.0 ? 1.0 : 0.0);
}

}  // namespace

double SpreadingDensity(double spreading, double relative_heading_rad) {
  CheckSpreading(spreading);
  const double delta = std::remainder(relative_heading_rad, 2.0 * kPi);
  if (std::abs(delta) > 0.5 * kPi) return 0.0;
  // ∫_{−π/2}^{π/2} cos^(2s) = B(½, s + ½) = √π Γ(s + ½)/Γ(s + 1); lgamma keeps large s finite.
  const double norm =
      std::exp(std::lgamma(spreading + 1.0) - std::lgamma(spreading + 0.5)) / std::sqrt(kPi);
  return norm * CosPower(spreading, delta);
}

std::vector<double> SpreadingDirections(double spreading, int n) {
  CheckSpreading(spreading);
  Require(n >= 1 && n <= kMaxDirections,
          "waves.directions must be in [1, " + std::to_string(kMaxDirections) + "]");
  // The energy E(Δ) = ∫_0^Δ cos^(2s) and its first moment M(Δ) = ∫_0^Δ Δ' cos^(2s) on a grid of
  // [0, π/2], each interval by Simpson's rule. D is even: the bins above the mean are found
  // there, their mirrors below, and a middle bin (odd n) has its centre at the mean.
  const double h = 0.5 * kPi / kSpreadIntervals;
  const auto f = [spreading](double d) { return CosPower(spreading, d); };
  const auto g = [spreading](double d) { return d * CosPower(spreading, d); };
  const auto simpson = [](const auto& fn, double a, double b) {
    return (b - a) / 6.0 * (fn(a) + 4.0 * fn(0.5 * (a + b)) + fn(b));
  };
  std::vector<double> energy(kSpreadIntervals + 1, 0.0), moment(kSpreadIntervals + 1, 0.0);
  for (int i = 0; i < kSpreadIntervals; ++i) {
    energy[i + 1] = energy[i] + simpson(f, i * h, (i + 1) * h);
    moment[i + 1] = moment[i] + simpson(g, i * h, (i + 1) * h);
  }
  const double half = energy.back();
  // The Δ with E(Δ) = target, and M there: linear interpolation in the table, then two Newton
  // steps on the interval's own Simpson integral.
  const auto moment_at = [&](double target) {
    if (target >= half) return moment.back();
    const int i =
        static_cast<int>(std::upper_bound(energy.begin(), energy.end(), target) - energy.begin()) -
        1;
    const double span = energy[i + 1] - energy[i];
    double d = (i + (span > 0.0 ? (target - energy[i]) / span : 0.0)) * h;
    for (int it = 0; it < 2; ++it) {
      const double fd = f(d);
      if (!(fd > 0.0)) break;
      d = std::clamp(d - (energy[i] + simpson(f, i * h, d) - target) / fd, i * h, (i + 1) * h);
    }
    return moment[i] + simpson(g, i * h, d);
  };
  std::vector<double> out(n, 0.0);
  for (int j = (n + 1) / 2; j < n; ++j) {
    // Bin j holds the energies [j, j + 1)/n of the whole from −π/2, i.e. [2j − n, 2j + 2 − n)/n
    // of the upper half; its centre of energy is ΔM/ΔE, ΔE = half · 2/n.
    const double lo = half * (2.0 * j - n) / n, hi = half * (2.0 * j + 2.0 - n) / n;
    const double centre = (moment_at(hi) - moment_at(lo)) / (hi - lo);
    out[j] = centre;
    out[n - 1 - j] = -centre;
  }
  return out;
}

std::vector<WaveComponent> DiscretiseDirectionalSpectrum(const DirectionalSpectrumSettings& s) {
  const int nf = s.spectrum.components, nd = s.directions;
  Require(nd >= 1 && nd <= kMaxDirections,
          "waves.directions must be in [1, " + std::to_string(kMaxDirections) + "]");
  CheckSpreading(s.spreading);
  Require(nf >= 1 && static_cast<long>(nf) * nd <= IrregularWave::kMaxComponents,
          "waves.spectrum_components × waves.directions must be in [1, " +
              std::to_string(IrregularWave::kMaxComponents) + "]");
  // N_f N_d equal-energy bins; runs of N_d of them are the N_f bins of the long-crested sea.
  SpectrumSettings fine = s.spectrum;
  fine.components = nf * nd;
  std::vector<WaveComponent> out = DiscretiseSpectrum(fine);
  const std::vector<double> delta = SpreadingDirections(s.spreading, nd);
  std::mt19937_64 rng(MixSeed(s.spectrum.seed));
  std::vector<int> order(nd);
  for (int b = 0; b < nf; ++b) {
    std::iota(order.begin(), order.end(), 0);
    for (int i = nd - 1; i > 0; --i) {  // Fisher–Yates with towsim's own draws
      const int j = std::min(i, static_cast<int>(UnitDraw(rng) * (i + 1)));
      std::swap(order[i], order[j]);
    }
    for (int j = 0; j < nd; ++j) {
      out[b * nd + j].heading_rad = s.spectrum.heading_rad + delta[order[j]];
    }
  }
  return out;
}

DirectionalSea DirectionalSea::Build(const std::vector<WaveComponent>& components,
                                     const std::vector<double>& wave_numbers, double depth_m,
                                     double density_kgpm3, double gravity_mps2,
                                     const Vec3& current_mps) {
  Require(density_kgpm3 > 0.0 && std::isfinite(density_kgpm3), "water density must be > 0");
  Require(gravity_mps2 > 0.0 && std::isfinite(gravity_mps2), "gravity must be > 0");
  Require(depth_m > 0.0, "water depth must be > 0 (or inf for deep water)");
  Require(current_mps.allFinite(), "current.velocity must be finite");
  Require(static_cast<int>(components.size()) <= kMaxComponents,
          "at most " + std::to_string(kMaxComponents) + " wave components");
  Require(components.size() == wave_numbers.size(), "one wave number per component");
  DirectionalSea sea;
  sea.depth_ = depth_m;
  sea.rho_ = density_kgpm3;
  sea.g_ = gravity_mps2;
  sea.current_ = current_mps;
  // Sorted by frequency, hence by wave number: PointAt stops at the first component whose decay
  // has underflowed (the planar IrregularWave's order, so its sea keeps its order here).
  std::vector<int> order(components.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return components[a].omega_radps < components[b].omega_radps;
  });
  const auto n = components.size();
  for (auto* v : {&sea.a_, &sea.omega_, &sea.k_, &sea.dx_, &sea.dy_, &sea.kx_, &sea.ky_,
                  &sea.phase_, &sea.inv_sinh_, &sea.inv_cosh_}) {
    v->reserve(n);
  }
  sea.components_.reserve(n);
  for (int i : order) {
    const WaveComponent& c = components[i];
    const double k = wave_numbers[i];
    const double dx = SnapToAxis(std::cos(c.heading_rad)), dy = SnapToAxis(std::sin(c.heading_rad));
    const bool deep = !std::isfinite(depth_m) || k * depth_m > 20.0;
    sea.components_.push_back(c);
    sea.a_.push_back(c.amplitude_m);
    sea.omega_.push_back(c.omega_radps);
    sea.k_.push_back(k);
    sea.dx_.push_back(dx);
    sea.dy_.push_back(dy);
    sea.kx_.push_back(-k * dx);
    sea.ky_.push_back(-k * dy);
    sea.phase_.push_back(c.phase_rad);
    sea.inv_sinh_.push_back(deep ? 0.0 : 1.0 / std::sinh(k * depth_m));
    sea.inv_cosh_.push_back(deep ? 0.0 : 1.0 / std::cosh(k * depth_m));
  }
  return sea;
}

DirectionalSea DirectionalSea::Create(const std::vector<WaveComponent>& components, double depth_m,
                                      double density_kgpm3, double gravity_mps2,
                                      const Vec3& current_mps) {
  // The planar sea validates the components (with its messages), sorts them and solves their
  // dispersion relations; its headings mean the same here.
  return FromIrregular(IrregularWave::Create(components, depth_m, density_kgpm3, gravity_mps2),
                       current_mps);
}

DirectionalSea DirectionalSea::Calm(double density_kgpm3, double gravity_mps2,
                                    const Vec3& current_mps) {
  return Build({}, {}, std::numeric_limits<double>::infinity(), density_kgpm3, gravity_mps2,
               current_mps);
}

DirectionalSea DirectionalSea::FromRegular(const RegularWave& wave, const Vec3& current_mps) {
  std::vector<WaveComponent> c;
  std::vector<double> k;
  if (wave.amplitude_m() > 0.0) {
    // RegularWave does not expose φ; its column at x = 0, t = 0 holds cos φ and sin φ exactly,
    // so atan2 gives φ to an ulp (modulo 2π).
    const RegularWave::Column origin = wave.ColumnAt(0.0, 0.0);
    const double phase = std::atan2(origin.sin_theta, origin.cos_theta);
    c.push_back({wave.amplitude_m(), wave.frequency_radps(), phase, wave.heading_rad()});
    k.push_back(wave.wave_number_radpm());
  }
  return Build(c, k, wave.depth_m(), wave.density_kgpm3(), wave.gravity_mps2(), current_mps);
}

DirectionalSea DirectionalSea::FromIrregular(const IrregularWave& wave, const Vec3& current_mps) {
  std::vector<double> k(wave.components().size());
  for (int i = 0; i < wave.size(); ++i) k[i] = wave.wave_number_radpm(i);
  return Build(wave.components(), k, wave.depth_m(), wave.density_kgpm3(), wave.gravity_mps2(),
               current_mps);
}

DirectionalSea DirectionalSea::ShortCrested(const DirectionalSpectrumSettings& s, double depth_m,
                                            double density_kgpm3, double gravity_mps2,
                                            const Vec3& current_mps) {
  return Create(DiscretiseDirectionalSpectrum(s), depth_m, density_kgpm3, gravity_mps2,
                current_mps);
}

double DirectionalSea::significant_height_m() const {
  double m0 = 0.0;
  for (double a : a_) m0 += 0.5 * a * a;
  return 4.0 * std::sqrt(m0);
}

void DirectionalSea::ColumnAt(double x, double y, double t, Column* column) const {
  const auto n = a_.size();
  if (column->cos_theta.size() != n) {
    column->cos_theta.resize(n);
    column->sin_theta.resize(n);
  }
  double eta = 0.0, slope_x = 0.0, slope_y = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double th = Phase(static_cast<int>(i), x, y, t);
    column->cos_theta[i] = std::cos(th);
    column->sin_theta[i] = std::sin(th);
    eta += a_[i] * column->cos_theta[i];
    // η = Σ ζ cos θ with ∂θ/∂x = kx, ∂θ/∂y = ky.
    const double a_sin = a_[i] * column->sin_theta[i];
    slope_x -= a_sin * kx_[i];
    slope_y -= a_sin * ky_[i];
  }
  RampAt(t, &column->ramp, &column->ramp_rate);
  column->eta_m = column->ramp * eta;
  column->slope_x = column->ramp * slope_x;
  column->slope_y = column->ramp * slope_y;
}

template <class CosSin>
DirectionalSea::Point DirectionalSea::Sum(double z, double eta, const CosSin& cos_sin) const {
  Point p;
  p.z_m = z;
  p.wet = !(z > eta);
  if (!p.wet) return p;
  const bool finite = std::isfinite(depth_);
  // Wheeler stretching of the total elevation maps [−h, η] onto [−h, 0]; components that are
  // deep (k h > 20) decay with e^{k(z − η)}: IrregularWave::PointAt's rules, term for term.
  const double zd = z - eta;
  const double zs = finite ? zd * depth_ / (depth_ + eta) : zd;
  const double rg = rho_ * g_;
  double ux = 0, uy = 0, w = 0, ax = 0, ay = 0, az = 0;
  double jxx = 0, jxy = 0, jyy = 0, jzx = 0, jzy = 0, jzz = 0;
  double pd = 0, gx = 0, gy = 0, gz = 0;
  const int n = size();
  for (int i = 0; i < n; ++i) {
    double ch, sh, pc, ps;
    // e^{−40} = 4e-18: this and every shorter component are gone.
    if (!DepthDecayAt(k_[i], zd, zs, depth_, inv_sinh_[i], inv_cosh_[i], &ch, &sh, &pc, &ps)) {
      break;
    }
    double cs, sn;
    cos_sin(i, &cs, &sn);
    const double aw = a_[i] * omega_[i], aw2 = aw * omega_[i];
    const double dx = dx_[i], dy = dy_[i], kx = kx_[i], ky = ky_[i];
    // u_h = d ζω ch cos θ, w = −ζω sh sin θ; θ changes along x_j at k_j = −k d_j.
    ux += dx * aw * ch * cs;
    uy += dy * aw * ch * cs;
    w -= aw * sh * sn;
    ax -= dx * aw2 * ch * sn;
    ay -= dy * aw2 * ch * sn;
    az -= aw2 * sh * cs;
    jxx -= dx * aw * kx * ch * sn;
    jxy -= dx * aw * ky * ch * sn;
    jyy -= dy * aw * ky * ch * sn;
    jzx -= aw * kx * sh * cs;  // ∂w/∂x = ∂u_x/∂z (irrotational)
    jzy -= aw * ky * sh * cs;
    jzz -= aw * k_[i] * ch * sn;  // ∂w/∂z = −(∂u_x/∂x + ∂u_y/∂y)
    const double pa = rg * a_[i];
    pd += pa * pc * cs;
    gx += dx * pa * k_[i] * pc * sn;
    gy += dy * pa * k_[i] * pc * sn;
    gz += pa * k_[i] * ps * cs;
  }
  p.velocity = {ux, uy, w};
  p.acceleration = {ax, ay, az};
  p.velocity_gradient << jxx, jxy, jzx, jxy, jyy, jzy, jzx, jzy, jzz;
  p.dynamic_pressure_Pa = pd;
  p.dynamic_gradient = {gx, gy, gz};
  return p;
}

DirectionalSea DirectionalSea::WithRamp(double ramp_s) const {
  Require(std::isfinite(ramp_s) && ramp_s >= 0.0, "waves.ramp_time must be >= 0");
  DirectionalSea sea = *this;
  sea.ramp_s_ = ramp_s;
  return sea;
}

double DirectionalSea::RampFactor(double t_s, double ramp_s) {
  if (!(ramp_s > 0.0) || t_s >= ramp_s) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * std::max(t_s, 0.0) / ramp_s));
}

void DirectionalSea::RampAt(double t, double* r, double* r_dot) const {
  *r = RampFactor(t, ramp_s_);
  *r_dot = (ramp_s_ > 0.0 && t < ramp_s_)
               ? 0.5 * kPi / ramp_s_ * std::sin(kPi * std::max(t, 0.0) / ramp_s_)
               : 0.0;
}

void DirectionalSea::Ramp(double r, double r_dot, Point* p) {
  // In place: a Point is 19 doubles, and copying it in and out cost 2 % of a 6-DOF run (perf).
  if (r == 1.0 && r_dot == 0.0) return;
  // The elevation is already ramped (Sum's wetness and stretching used it).
  p->acceleration = r * p->acceleration + r_dot * p->velocity;
  p->velocity *= r;
  p->velocity_gradient *= r;
  p->dynamic_pressure_Pa *= r;
  p->dynamic_gradient *= r;
}

DirectionalSea::Point DirectionalSea::PointAt(const Column& column, double z) const {
  Point p = Sum(z, column.eta_m, [&column](int i, double* c, double* s) {
    *c = column.cos_theta[i];
    *s = column.sin_theta[i];
  });
  Ramp(column.ramp, column.ramp_rate, &p);
  return p;
}

DirectionalSea::Point DirectionalSea::PointAt(double x, double y, double z, double t) const {
  double r = 1.0, r_dot = 0.0;
  RampAt(t, &r, &r_dot);
  Point p = Sum(z, Elevation(x, y, t), [&](int i, double* c, double* s) {
    const double th = Phase(i, x, y, t);
    *c = std::cos(th);
    *s = std::sin(th);
  });
  Ramp(r, r_dot, &p);
  return p;
}

double DirectionalSea::Elevation(double x, double y, double t) const {
  double eta = 0.0;
  for (int i = 0; i < size(); ++i) eta += a_[i] * std::cos(Phase(i, x, y, t));
  double r = 1.0, r_dot = 0.0;
  RampAt(t, &r, &r_dot);
  return r * eta;
}

Vec3 DirectionalSea::Velocity(double x, double y, double z, double t) const {
  return Velocity(PointAt(x, y, z, t));
}
Vec3 DirectionalSea::FlowVelocity(double x, double y, double z, double t) const {
  return FlowVelocity(PointAt(x, y, z, t));
}
Vec3 DirectionalSea::Acceleration(double x, double y, double z, double t) const {
  return Acceleration(PointAt(x, y, z, t));
}
double DirectionalSea::DynamicPressure(double x, double y, double z, double t) const {
  return DynamicPressure(PointAt(x, y, z, t));
}
double DirectionalSea::TotalPressure(double x, double y, double z, double t) const {
  return TotalPressure(PointAt(x, y, z, t));
}
Vec3 DirectionalSea::PressureGradient(double x, double y, double z, double t) const {
  return PressureGradient(PointAt(x, y, z, t));
}

}  // namespace towsim::hydro
