// Irregular seas and wave headings: spectra against their closed forms, the discretisation's
// statistics, reproducibility and non-repetition, and the summed field against one regular
// wave and against linear theory.
#include "towsim/hydro/irregular_waves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "towsim/hydro/strip_body.h"
#include "towsim/hydro/waves.h"

namespace towsim::hydro {
namespace {

constexpr double kG = 9.80665;
constexpr double kDeep = std::numeric_limits<double>::infinity();

// Simpson's rule of f over [a, b] with n (even) intervals: the test's own quadrature.
template <class F>
double Simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

SpectrumSettings Jonswap(double hs = 2.0, double tp = 8.0, double gamma = 3.3) {
  SpectrumSettings s;
  s.type = SpectrumType::kJonswap;
  s.hs_m = hs;
  s.tp_s = tp;
  s.gamma = gamma;
  return s;
}

TEST(Spectrum, PiersonMoskowitzHasItsClosedFormMoments) {
  // S_PM = 5/16 Hs² ωp⁴ ω⁻⁵ exp(−5/4 (ωp/ω)⁴): m0 = Hs²/16 exactly, and the cumulative energy
  // below ω is m0 exp(−5/4 (ωp/ω)⁴) (substitute u = (ωp/ω)⁴). Simpson over [0.2, 60] ωp with
  // 2e5 intervals is accurate to ~1e-10 of m0; the closed-form tails are added.
  SpectrumSettings s = Jonswap(2.0, 8.0);
  s.type = SpectrumType::kPiersonMoskowitz;
  const Spectrum sp = Spectrum::Create(s);
  const double wp = 2 * kPi / 8.0, m0 = 4.0 / 16.0;
  const double inside = Simpson([&](double w) { return sp.Density(w); }, 0.2 * wp, 60 * wp, 200000);
  const double above = m0 * (1 - std::exp(-1.25 * std::pow(1.0 / 60, 4)));
  EXPECT_NEAR(inside + above, m0, 1e-8 * m0);
  const double below_peak = Simpson([&](double w) { return sp.Density(w); }, 0.2 * wp, wp, 20000);
  EXPECT_NEAR(below_peak, m0 * std::exp(-1.25), 1e-8 * m0);
}

TEST(Spectrum, JonswapIsNormalisedToItsSignificantHeight) {
  // The JONSWAP scale A is computed so that 4 √m0 = Hs exactly; DNV-RP-C205's approximation
  // A = 1 − 0.287 ln γ must agree with it to the ~1-2 % DNV quotes for γ in [1, 7].
  for (double gamma : {1.0, 2.0, 3.3, 7.0}) {
    SCOPED_TRACE("gamma = " + std::to_string(gamma));
    const SpectrumSettings s = Jonswap(3.0, 10.0, gamma);
    const Spectrum sp = Spectrum::Create(s);
    const double wp = 2 * kPi / 10.0;
    const double m0 = Simpson([&](double w) { return sp.Density(w); }, 0.2 * wp, 60 * wp, 200000);
    EXPECT_NEAR(4 * std::sqrt(m0), 3.0, 3.0 * 1e-6);
    // At the peak the enhancement is γ exactly, so S(ωp) / (γ S_PM(ωp)) is the scale A.
    SpectrumSettings pm = s;
    pm.type = SpectrumType::kPiersonMoskowitz;
    const double scale = sp.Density(wp) / (gamma * Spectrum::Create(pm).Density(wp));
    EXPECT_NEAR(scale, 1 - 0.287 * std::log(gamma), 0.02);
    // And the peak is at ωp: the density falls on both sides.
    EXPECT_GT(sp.Density(wp), sp.Density(0.98 * wp));
    EXPECT_GT(sp.Density(wp), sp.Density(1.02 * wp));
  }
}

TEST(Spectrum, DiscretisationKeepsTheEnergyInEqualBins) {
  const SpectrumSettings s = Jonswap();
  const Spectrum sp = Spectrum::Create(s);
  const std::vector<WaveComponent> c = DiscretiseSpectrum(s);
  ASSERT_EQ(c.size(), 64u);
  const double wp = 2 * kPi / s.tp_s;
  double m0 = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    m0 += 0.5 * c[i].amplitude_m * c[i].amplitude_m;
    EXPECT_GE(c[i].omega_radps, 0.5 * wp);
    EXPECT_LE(c[i].omega_radps, 6.0 * wp);
    if (i > 0) {
      EXPECT_GT(c[i].omega_radps, c[i - 1].omega_radps);
    }
    EXPECT_EQ(c[i].heading_rad, kPi);
  }
  EXPECT_NEAR(4 * std::sqrt(m0), s.hs_m, 1e-12);
  // Equal energy: the spectrum's own energy between successive components' frequencies is
  // about m0/n each (each lies somewhere inside its bin, so two neighbours span between 0 and 2
  // bins' worth; on average one). Checked in aggregate: the energy below component i is within
  // one bin of i/n of the band's, by the test's own quadrature.
  const double band = Simpson([&](double w) { return sp.Density(w); }, 0.5 * wp, 6.0 * wp, 20000);
  for (size_t i = 0; i < c.size(); i += 8) {
    const double below =
        Simpson([&](double w) { return sp.Density(w); }, 0.5 * wp, c[i].omega_radps, 4000);
    EXPECT_NEAR(below / band, (i + 0.5) / 64.0, 0.5 / 64.0 + 1e-4) << "component " << i;
  }
}

TEST(Spectrum, SameSeedSameSeaOtherSeedOtherSea) {
  SpectrumSettings s = Jonswap();
  const std::vector<WaveComponent> a = DiscretiseSpectrum(s), b = DiscretiseSpectrum(s);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].omega_radps, b[i].omega_radps);
    EXPECT_EQ(a[i].phase_rad, b[i].phase_rad);
  }
  s.seed = 2;
  const std::vector<WaveComponent> c = DiscretiseSpectrum(s);
  int same = 0;
  for (size_t i = 0; i < a.size(); ++i) same += a[i].phase_rad == c[i].phase_rad;
  EXPECT_EQ(same, 0);
}

// Elevation record at x = 0 over [t0, t0 + n dt).
std::vector<double> Record(const IrregularWave& w, double t0, double dt, int n) {
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) r[i] = w.Elevation(0.0, t0 + i * dt);
  return r;
}

double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

TEST(IrregularWave, RecordHasTheSpectrumsStatisticsAndDoesNotRepeat) {
  // A 3-hour record at x = 0: 4·std(η) = Hs, and the mean zero-upcrossing period is
  // T_z = 2π √(m0/m2) of the spectrum (Rice), both from the test's own quadrature of the
  // density over the discretised band. Tolerances: a 3 h record of a Tp = 8 s sea holds
  // ~1300 waves, whose sample standard deviation scatters by ~2 % (the correlation time of a
  // narrow JONSWAP peak is several periods); 4 % for Hs and 3 % for T_z.
  const SpectrumSettings s = Jonswap();
  const Spectrum sp = Spectrum::Create(s);
  const IrregularWave w = IrregularWave::Create(DiscretiseSpectrum(s), kDeep, 1025.0, kG);
  const double dt = 0.25;
  const int n = static_cast<int>(3 * 3600 / dt);
  const std::vector<double> r = Record(w, 0.0, dt, n);
  double var = 0.0;
  int upcrossings = 0;
  for (int i = 0; i < n; ++i) {
    var += r[i] * r[i] / n;
    if (i > 0 && r[i - 1] < 0.0 && r[i] >= 0.0) ++upcrossings;
  }
  EXPECT_NEAR(4 * std::sqrt(var), s.hs_m, 0.04 * s.hs_m);
  const double wp = 2 * kPi / s.tp_s;
  const auto moment = [&](int p) {
    return Simpson([&](double om) { return std::pow(om, p) * sp.Density(om); }, 0.5 * wp, 6 * wp,
                   20000);
  };
  // Rice's T_z of the discretised sea itself (Σ ζ²/2 ω^n), and that of the spectrum: the
  // wide top bins (the last one spans 3.3-6 ωp) weigh on m2 through ω², so the discretised
  // m2 is only close to the spectrum's (measured 2 %).
  const std::vector<WaveComponent>& c = w.components();
  double d0 = 0, d2 = 0;
  for (const WaveComponent& ci : c) {
    d0 += 0.5 * ci.amplitude_m * ci.amplitude_m;
    d2 += 0.5 * ci.amplitude_m * ci.amplitude_m * ci.omega_radps * ci.omega_radps;
  }
  const double tz = 2 * kPi * std::sqrt(d0 / d2);
  std::printf("T_z: counted %.4f s, discretised %.4f s, spectrum %.4f s\n",
              3 * 3600.0 / upcrossings, tz, 2 * kPi * std::sqrt(moment(0) / moment(2)));
  EXPECT_NEAR(3 * 3600.0 / upcrossings, tz, 0.03 * tz);
  EXPECT_NEAR(tz, 2 * kPi * std::sqrt(moment(0) / moment(2)), 0.05 * tz);

  // Non-repetition. Equally spaced frequencies Δω apart repeat after 2π/Δω; this sea's
  // frequencies are jittered inside equal-energy bins, so 10 minutes starting one such period
  // later look nothing like the first 10 minutes. The equal-spacing control shows the
  // measure can tell: it repeats to 1e-9.
  const double dw = (6 - 0.5) * wp / 64;
  const double t_rep = 2 * kPi / dw;
  const int m = static_cast<int>(600 / dt);
  EXPECT_LT(std::abs(Correlation(Record(w, 0.0, dt, m), Record(w, t_rep, dt, m))), 0.3);
  std::vector<WaveComponent> equal = DiscretiseSpectrum(s);
  const double n0 = std::round(0.5 * wp / dw);  // whole multiples of Δω: period 2π/Δω exactly
  for (size_t i = 0; i < equal.size(); ++i) equal[i].omega_radps = (n0 + i) * dw;
  const IrregularWave we = IrregularWave::Create(equal, kDeep, 1025.0, kG);
  EXPECT_NEAR(Correlation(Record(we, 0.0, dt, m), Record(we, t_rep, dt, m)), 1.0, 1e-9);
}

TEST(IrregularWave, OneComponentIsTheRegularWave) {
  // The summed field of one component must be the regular wave of the same ζ, ω, φ and μ:
  // same elevation, kinematics and pressures, in deep and finite depth (a 5 s wave in 12 m,
  // k h = 1.9; and a 1.2 s wave there, k h = 34, which both treat as deep) and at any heading
  // (agreement to rounding: the expressions differ only in the order of products).
  for (const auto& [depth, period] : {std::pair{kDeep, 5.0}, {12.0, 5.0}, {12.0, 1.2}}) {
    for (double heading : {kPi, 0.0, 0.25 * kPi, 0.5 * kPi}) {
      SCOPED_TRACE("depth " + std::to_string(depth) + ", period " + std::to_string(period) +
                   ", heading " + std::to_string(heading));
      RegularWaveSettings rs;
      rs.height_m = 0.8;
      rs.period_s = period;
      rs.depth_m = depth;
      rs.phase_rad = 0.4;
      rs.heading_rad = heading;
      const RegularWave r = RegularWave::Create(rs);
      const IrregularWave w =
          IrregularWave::Create({{0.4, 2 * kPi / period, 0.4, heading}}, depth, 1025.0, kG);
      for (double x : {-7.0, 0.0, 3.3}) {
        for (double t : {0.0, 1.7}) {
          EXPECT_NEAR(w.Elevation(x, t), r.Elevation(x, t), 1e-14);
          for (double z : {-6.0, -0.5, 0.0, 0.3}) {
            const double tol = 1e-12;
            EXPECT_NEAR(w.Velocity(x, z, t).x(), r.Velocity(x, z, t).x(), tol);
            EXPECT_NEAR(w.Velocity(x, z, t).y(), r.Velocity(x, z, t).y(), tol);
            EXPECT_NEAR(w.Acceleration(x, z, t).x(), r.Acceleration(x, z, t).x(), tol);
            EXPECT_NEAR(w.Acceleration(x, z, t).y(), r.Acceleration(x, z, t).y(), tol);
            EXPECT_NEAR(w.TotalPressure(x, z, t), r.TotalPressure(x, z, t), 1e-8);
            EXPECT_NEAR(w.PressureGradient(x, z, t).x(), r.PressureGradient(x, z, t).x(), 1e-8);
            EXPECT_NEAR(w.PressureGradient(x, z, t).y(), r.PressureGradient(x, z, t).y(), 1e-8);
          }
        }
      }
    }
  }
}

TEST(IrregularWave, SummedFieldSatisfiesLinearTheory) {
  // Two components in deep water. The elevation superposes exactly; on the surface the
  // vertical particle velocity is ∂η/∂t (kinematic condition; with Wheeler stretching every
  // component's decay is 1 there) and the total pressure is zero (dynamic condition);
  // below, the acceleration is ∂u/∂t. Central differences with h = 1e-5 s are accurate to
  // ~1e-10 (truncation) and ~1e-11 (rounding) here.
  const std::vector<WaveComponent> c = {{0.3, 1.1, 0.2, kPi}, {0.2, 1.9, 1.0, 0.3 * kPi}};
  const IrregularWave w = IrregularWave::Create(c, kDeep, 1025.0, kG);
  const IrregularWave a = IrregularWave::Create({c[0]}, kDeep, 1025.0, kG);
  const IrregularWave b = IrregularWave::Create({c[1]}, kDeep, 1025.0, kG);
  const double h = 1e-5;
  for (double x : {-4.0, 2.5}) {
    for (double t : {0.3, 5.1}) {
      EXPECT_NEAR(w.Elevation(x, t), a.Elevation(x, t) + b.Elevation(x, t), 1e-15);
      const double eta = w.Elevation(x, t);
      const double deta_dt = (w.Elevation(x, t + h) - w.Elevation(x, t - h)) / (2 * h);
      EXPECT_NEAR(w.Velocity(x, eta, t).y(), deta_dt, 1e-8);
      EXPECT_NEAR(w.TotalPressure(x, eta, t), 0.0, 1e-9);
      // The acceleration is the linear ∂u/∂t at fixed stretched depth: with Wheeler
      // stretching u = cos μ ζ ω e^{k(z − η)} cos θ, so at fixed z the time derivative also
      // carries −k η̇ u, which the identity below accounts for (one component, where η is
      // that component's own).
      const double z = -3.0;
      const double du_a = (a.Velocity(x, z, t + h).x() - a.Velocity(x, z, t - h).x()) / (2 * h);
      const double stretch_a =
          a.wave_number_radpm(0) * (a.Elevation(x, t + h) - a.Elevation(x, t - h)) / (2 * h);
      EXPECT_NEAR(du_a, a.Acceleration(x, z, t).x() - stretch_a * a.Velocity(x, z, t).x(), 1e-8);
    }
  }
}

TEST(Waves, HeadingsTurnTheWave) {
  // Following seas (μ = 0) travel toward +x: the crest at x = 0, t = 0 is at x = c t later;
  // beam seas (μ = 90°) do not vary along x and meet a moving ship at their own frequency;
  // the encounter frequency is |ω − k U cos μ|.
  RegularWaveSettings s;
  s.height_m = 0.5;
  s.length_m = 36.0;
  s.heading_rad = 0.0;
  const RegularWave f = RegularWave::Create(s);
  const double t = 1.3;
  EXPECT_NEAR(f.Elevation(f.phase_speed_mps() * t, t), 0.25, 1e-12);
  const double U = 2.572, k = f.wave_number_radpm(), w = f.frequency_radps();
  EXPECT_NEAR(f.encounter_frequency_radps(U), w - k * U, 1e-12);
  // Horizontal particle velocity under a following crest points along +x.
  EXPECT_GT(f.Velocity(0.0, -1.0, 0.0).x(), 0.0);
  s.heading_rad = 0.5 * kPi;
  const RegularWave beam = RegularWave::Create(s);
  EXPECT_NEAR(beam.Elevation(0.0, t), beam.Elevation(17.0, t), 1e-12);
  EXPECT_NEAR(beam.encounter_frequency_radps(U), w, 1e-12);
  EXPECT_NEAR(beam.Velocity(0.0, -1.0, 0.3).x(), 0.0, 1e-12);
  EXPECT_NEAR(beam.PressureGradient(3.0, -1.0, 0.3).x(), 0.0, 1e-9);
  // Oblique (μ = 135°): the phase varies along x at k cos 45°.
  s.heading_rad = 0.75 * kPi;
  const RegularWave ob = RegularWave::Create(s);
  const double lx = 36.0 / std::cos(0.25 * kPi);  // the apparent wavelength along x
  EXPECT_NEAR(ob.Elevation(0.0, t), ob.Elevation(lx, t), 1e-12);
}

TEST(IrregularWave, StripForcesInOneComponentMatchTheRegularWave) {
  // The strip kernel is one template for both field types: a box in a one-component sea must
  // feel what it feels in the equal regular wave (to the rounding of the summed field).
  StripBodyDef d;
  d.length_m = 9.0;
  d.beam_m = 2.0;
  d.height_m = 2.0;
  d.strips = 30;
  d.radiation_frequency_radps = 2.0;
  RegularWaveSettings rs;
  rs.height_m = 0.5;
  rs.length_m = 20.0;
  rs.heading_rad = 0.8 * kPi;
  const RegularWave r = RegularWave::Create(rs);
  const IrregularWave w =
      IrregularWave::Create({{0.25, r.frequency_radps(), 0.0, rs.heading_rad}}, kDeep, 1025.0, kG);
  const StripBody body = StripBody::Create(d);
  PlanarState s;
  s.position_W = {1.0, -0.3};
  s.pitch_rad = 0.02;
  s.velocity_W = {2.5, 0.1};
  for (double t : {0.0, 0.9, 2.2}) {
    const StripForces fr = body.Forces(s, r, t), fw = body.Forces(s, w, t);
    EXPECT_NEAR(fw.total.force_W.x(), fr.total.force_W.x(), 1e-7 * fr.total.force_W.norm());
    EXPECT_NEAR(fw.total.force_W.y(), fr.total.force_W.y(), 1e-7 * fr.total.force_W.norm());
    EXPECT_NEAR(fw.total.moment_Nm, fr.total.moment_Nm, 1e-7 * fr.total.force_W.norm() * 9.0);
  }
  // The memory exchange needs one entry per strip in each span it is given.
  std::vector<double> mu(30, 0.0), w_rel(29, 0.0);
  StripRadiationIO io;
  io.force_per_length = mu;
  io.relative_velocity = w_rel;
  EXPECT_THROW(body.Forces(s, Sea(w), 0.0, &io), std::invalid_argument);
  w_rel.resize(30);
  io.relative_velocity = w_rel;
  EXPECT_NO_THROW(body.Forces(s, Sea(w), 0.0, &io));
}

TEST(IrregularWave, RejectsBadSettings) {
  SpectrumSettings s = Jonswap();
  s.hs_m = 0.0;
  EXPECT_THROW(DiscretiseSpectrum(s), std::invalid_argument);
  s = Jonswap();
  s.tp_s = -1.0;
  EXPECT_THROW(DiscretiseSpectrum(s), std::invalid_argument);
  s = Jonswap();
  s.gamma = 0.5;
  EXPECT_THROW(DiscretiseSpectrum(s), std::invalid_argument);
  s = Jonswap();
  s.components = IrregularWave::kMaxComponents + 1;
  EXPECT_THROW(DiscretiseSpectrum(s), std::invalid_argument);
  EXPECT_THROW(IrregularWave::Create({{0.1, 0.0, 0.0, kPi}}, kDeep, 1025.0, kG),
               std::invalid_argument);
  EXPECT_THROW(IrregularWave::Create({{-0.1, 1.0, 0.0, kPi}}, kDeep, 1025.0, kG),
               std::invalid_argument);
}

}  // namespace
}  // namespace towsim::hydro
