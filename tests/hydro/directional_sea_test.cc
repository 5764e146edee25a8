// The 3-D sea (hydro/directional_sea.h): long-crested seas against the planar classes they are
// built from, on y = 0 and turned about z; the spreading function and the short-crested
// discretisation against closed forms and the test's own quadrature; linear theory at points;
// the current; determinism. The measured errors are printed ("[measured]") for the docs.
#include "towsim/hydro/directional_sea.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include "towsim/hydro/irregular_waves.h"
#include "towsim/hydro/waves.h"

namespace towsim::hydro {
namespace {

constexpr double kG = 9.80665;
constexpr double kRho = 1025.0;
constexpr double kDeep = std::numeric_limits<double>::infinity();

// Composite 5-point Gauss–Legendre quadrature of f over [a, b] in `panels` panels (exact for
// degree 9 per panel): the test's own rule, unlike the code's trapezoid and Simpson tables.
template <class F>
double GaussLegendre(F f, double a, double b, int panels) {
  static constexpr double node[3] = {0.0, 0.538469310105683091, 0.906179845938663993};
  static constexpr double weight[3] = {0.568888888888888889, 0.478628670499366468,
                                       0.236926885056189088};
  const double width = (b - a) / panels;
  double total = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * width, half = 0.5 * width;
    double panel = weight[0] * f(mid);
    for (int q = 1; q < 3; ++q) {
      panel += weight[q] * (f(mid - half * node[q]) + f(mid + half * node[q]));
    }
    total += panel * half;
  }
  return total;
}

SpectrumSettings Jonswap(double hs, double tp, int components, double heading_rad) {
  SpectrumSettings s;
  s.type = SpectrumType::kJonswap;
  s.hs_m = hs;
  s.tp_s = tp;
  s.gamma = 3.3;
  s.components = components;
  s.heading_rad = heading_rad;
  s.seed = 11;
  return s;
}

// Every query at one point, in world 3-vectors (a planar sea's y components are zero).
struct Sample {
  double eta = 0.0;
  bool wet = false;
  Vec3 u = Vec3::Zero(), a = Vec3::Zero(), grad = Vec3::Zero();
  Vec3 dudx = Vec3::Zero();  // ∂u/∂x, the column the planar VelocityGradientX gives
  double pd = 0.0, pt = 0.0;
};

template <class Planar>
Sample PlanarAt(const Planar& w, double x, double z, double t) {
  const auto p = w.PointAt(w.ColumnAt(x, t), z);
  const auto to3 = [](const Vec2& v) { return Vec3(v.x(), 0.0, v.y()); };
  Sample s;
  s.eta = w.Elevation(x, t);
  s.wet = z <= s.eta;
  s.u = to3(w.Velocity(p));
  s.a = to3(w.Acceleration(p));
  s.dudx = to3(w.VelocityGradientX(p));
  s.grad = to3(w.PressureGradient(p));
  s.pd = w.DynamicPressure(p);
  s.pt = w.TotalPressure(p);
  return s;
}

Sample SpatialAt(const DirectionalSea& sea, double x, double y, double z, double t) {
  DirectionalSea::Column c;
  sea.ColumnAt(x, y, t, &c);
  const DirectionalSea::Point p = sea.PointAt(c, z);
  Sample s;
  s.eta = sea.Elevation(x, y, t);
  s.wet = p.wet;
  s.u = sea.Velocity(p);
  s.a = sea.Acceleration(p);
  s.dudx = sea.VelocityGradient(p).col(0);
  s.grad = sea.PressureGradient(p);
  s.pd = sea.DynamicPressure(p);
  s.pt = sea.TotalPressure(p);
  return s;
}

// The field's scales, to turn differences into relative errors: Σζ, Σζω, Σζω², Σζωk, Σζk.
struct Scales {
  double eta = 0, u = 0, a = 0, du = 0, zk = 0;
};
Scales ScalesOf(const DirectionalSea& sea) {
  Scales s;
  for (int i = 0; i < sea.size(); ++i) {
    const WaveComponent& c = sea.components()[i];
    s.eta += c.amplitude_m;
    s.u += c.amplitude_m * c.omega_radps;
    s.a += c.amplitude_m * c.omega_radps * c.omega_radps;
    s.du += c.amplitude_m * c.omega_radps * sea.wave_number_radpm(i);
    s.zk += c.amplitude_m * sea.wave_number_radpm(i);
  }
  return s;
}

// The largest relative difference between two samples, the expected one's vectors turned by R
// (the planar sea turned about z onto the 3-D sea's heading), the 3-D one's vectors seen through
// `mask` (on y = 0 the planar seas leave out the y components); z is the point's height.
double Difference(const Sample& got, const Sample& want, const Eigen::Matrix3d& R,
                  const Eigen::Matrix3d& mask, const Scales& sc, double z) {
  EXPECT_EQ(got.wet, want.wet);
  const double rg = kRho * kG;
  double e = std::abs(got.eta - want.eta) / sc.eta;
  e = std::max(e, (mask * got.u - R * want.u).norm() / sc.u);
  e = std::max(e, (mask * got.a - R * want.a).norm() / sc.a);
  e = std::max(e, (mask * got.grad - R * want.grad).norm() / (rg * (sc.zk + 1.0)));
  e = std::max(e, std::abs(got.pd - want.pd) / (rg * sc.eta));
  e = std::max(e, std::abs(got.pt - want.pt) / (rg * (sc.eta + std::abs(z))));
  return e;
}

// Points on and off the line, in the water, near the surface and above it.
const double kXs[] = {-63.1, 0.0, 17.9};
const double kTs[] = {0.0, 13.37};

// The planar sea and the 3-D one built from it agree on y = 0 for every query.
template <class Planar>
double CompareOnTheLine(const Planar& planar, const DirectionalSea& sea, double heading) {
  const Scales sc = ScalesOf(sea);
  double worst = 0.0;
  for (double x : kXs) {
    for (double t : kTs) {
      const double eta = planar.Elevation(x, t);
      for (double z : {-40.0, -6.5, -0.3, eta - 1e-3, eta + 0.2}) {
        const Sample want = PlanarAt(planar, x, z, t);
        const Sample got = SpatialAt(sea, x, 0.0, z, t);
        const Eigen::Matrix3d xz = Vec3(1.0, 0.0, 1.0).asDiagonal();
        worst = std::max(worst, Difference(got, want, Eigen::Matrix3d::Identity(), xz, sc, z));
        worst = std::max(worst, (xz * got.dudx - want.dudx).norm() / sc.du);
        // The y components the planar sea leaves out: the horizontal velocity, acceleration and
        // pressure gradient of a long-crested sea lie along its heading (cos θ, sin θ).
        const double c = std::cos(heading), s = std::sin(heading);
        worst = std::max(worst, std::abs(got.u.x() * s - got.u.y() * c) / sc.u);
        worst = std::max(worst, std::abs(got.a.x() * s - got.a.y() * c) / sc.a);
      }
    }
  }
  return worst;
}

TEST(DirectionalSea, LongCrestedEqualsThePlanarSeasOnYZero) {
  // Source of the expected values: RegularWave and IrregularWave themselves, which the 3-D sea
  // must reproduce on the plane y = 0 where they are defined (same phase, same Wheeler
  // stretching, same deep-water rule). Headings: head, following, beam, oblique; deep and 30 m.
  double worst = 0.0;
  for (double depth : {kDeep, 30.0}) {
    for (double heading : {kPi, 0.0, 0.5 * kPi, 2.3}) {
      SCOPED_TRACE("depth " + std::to_string(depth) + ", heading " + std::to_string(heading));
      RegularWaveSettings rs;
      rs.height_m = 2.4;
      rs.period_s = 7.5;
      rs.depth_m = depth;
      rs.phase_rad = -2.1;  // negative, to check that the phase is recovered with its sign
      rs.heading_rad = heading;
      const RegularWave regular = RegularWave::Create(rs);
      worst =
          std::max(worst, CompareOnTheLine(regular, DirectionalSea::FromRegular(regular), heading));
      rs.period_s = 0.0;
      rs.length_m = 61.0;  // given by wavelength: k = 2π/λ exactly, which the 3-D sea keeps
      const RegularWave by_length = RegularWave::Create(rs);
      worst = std::max(
          worst, CompareOnTheLine(by_length, DirectionalSea::FromRegular(by_length), heading));
      const IrregularWave irregular = IrregularWave::Create(
          DiscretiseSpectrum(Jonswap(3.0, 9.0, 48, heading)), depth, kRho, kG);
      worst = std::max(
          worst, CompareOnTheLine(irregular, DirectionalSea::FromIrregular(irregular), heading));
    }
  }
  std::printf("[measured] long-crested vs planar on y = 0: max relative difference %.3g\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(DirectionalSea, HeadAndFollowingSeasDoNotVaryAcrossTheBeam) {
  // sin π and sin 0 are snapped to zero, so the phase has no y term at all: bit-for-bit equal
  // values at any y.
  for (double heading : {kPi, 0.0, -kPi, 2.0 * kPi}) {
    const IrregularWave planar =
        IrregularWave::Create(DiscretiseSpectrum(Jonswap(2.0, 8.0, 32, heading)), 50.0, kRho, kG);
    const DirectionalSea sea = DirectionalSea::FromIrregular(planar);
    for (double y : {-31.0, 7.25, 400.0}) {
      for (double z : {-12.0, -0.5, 0.4}) {
        const DirectionalSea::Point p0 = sea.PointAt(4.0, 0.0, z, 3.0);
        const DirectionalSea::Point py = sea.PointAt(4.0, y, z, 3.0);
        EXPECT_EQ(sea.Elevation(4.0, y, 3.0), sea.Elevation(4.0, 0.0, 3.0));
        EXPECT_EQ(py.velocity, p0.velocity);
        EXPECT_EQ(py.acceleration, p0.acceleration);
        EXPECT_EQ(py.dynamic_pressure_Pa, p0.dynamic_pressure_Pa);
        EXPECT_EQ(py.dynamic_gradient, p0.dynamic_gradient);
        EXPECT_EQ(py.velocity.y(), 0.0);
        EXPECT_EQ(py.dynamic_gradient.y(), 0.0);
      }
    }
  }
}

TEST(DirectionalSea, TurnedSeaIsThePlanarSeaAlongItsHeading) {
  // Rotational covariance of the Airy field: a sea whose components all travel at θ0 + β equals
  // the planar sea of heading θ0 turned by β about z, u_3D(P) = R_β u_planar(R_β^T P). With the
  // heading convention (θ from +x, counter-clockwise seen from above, z up) a beam sea
  // θ = π/2 travels toward +y, so it is the following planar sea (θ0 = 0, β = +π/2) with x
  // replaced by +y, and the head planar sea (θ0 = π, β = −π/2) with x replaced by −y, its x
  // velocity becoming −(y velocity). β = 37° checks an oblique turn.
  struct Turn {
    double planar_heading, beta;
  };
  double worst = 0.0;
  for (const Turn turn :
       {Turn{0.0, 0.5 * kPi}, Turn{kPi, -0.5 * kPi}, Turn{0.0, 37.0 * kPi / 180}}) {
    for (double depth : {kDeep, 25.0}) {
      SCOPED_TRACE("beta " + std::to_string(turn.beta) + ", depth " + std::to_string(depth));
      std::vector<WaveComponent> c = DiscretiseSpectrum(Jonswap(2.5, 8.5, 24, turn.planar_heading));
      const IrregularWave planar = IrregularWave::Create(c, depth, kRho, kG);
      for (WaveComponent& w : c) w.heading_rad += turn.beta;
      const DirectionalSea sea = DirectionalSea::Create(c, depth, kRho, kG);
      const Scales sc = ScalesOf(sea);
      const Eigen::Matrix3d R = Eigen::AngleAxisd(turn.beta, Vec3::UnitZ()).toRotationMatrix();
      const Vec3 along = R * Vec3::UnitX();
      for (double x : {-20.0, 3.0}) {
        for (double y : {-44.0, 0.0, 12.5}) {
          for (double t : kTs) {
            const Vec3 q = R.transpose() * Vec3(x, y, 0.0);  // planar x coordinate q.x()
            const double eta = planar.Elevation(q.x(), t);
            EXPECT_NEAR(sea.Elevation(x, y, t), eta, 1e-12 * sc.eta);
            for (double z : {-18.0, -1.0, eta - 1e-3, eta + 0.3}) {
              const Sample want = PlanarAt(planar, q.x(), z, t);
              const Sample got = SpatialAt(sea, x, y, z, t);
              worst = std::max(worst, Difference(got, want, R, Eigen::Matrix3d::Identity(), sc, z));
              // The derivative along the planar axis: J_3D · along = R · (∂u/∂x)_planar.
              DirectionalSea::Column col;
              sea.ColumnAt(x, y, t, &col);
              const Vec3 d = sea.VelocityGradient(sea.PointAt(col, z)) * along;
              worst = std::max(worst, (d - R * want.dudx).norm() / sc.du);
            }
          }
        }
      }
    }
  }
  std::printf("[measured] turned long-crested sea vs planar: max relative difference %.3g\n",
              worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(Spreading, DensityIntegratesToOneAndHasItsClosedForms) {
  // ∫ D over ±π/2 by the test's own quadrature (Gauss–Legendre, 400 panels: the integrand's
  // endpoint zero of order 2s costs accuracy only for s < 1, 1e-10 at s = 0.5).
  for (double s : {0.0, 0.5, 1.0, 2.0, 7.3, 50.0, 800.0}) {
    SCOPED_TRACE("s = " + std::to_string(s));
    const double total =
        GaussLegendre([&](double d) { return SpreadingDensity(s, d); }, -0.5 * kPi, 0.5 * kPi, 400);
    EXPECT_NEAR(total, 1.0, 1e-10);
    EXPECT_EQ(SpreadingDensity(s, 0.5 * kPi + 1e-9), 0.0);
    EXPECT_EQ(SpreadingDensity(s, -2.0), 0.0);
    // Periodic in Δ: 2π later is the same direction.
    EXPECT_NEAR(SpreadingDensity(s, 0.3 + 2 * kPi), SpreadingDensity(s, 0.3), 1e-12);
  }
  // Closed forms: ∫cos² = π/2, ∫cos⁴ = 3π/8 over ±π/2, so D = (2/π) cos² and (8/3π) cos⁴; s = 0
  // is uniform, 1/π.
  for (double d : {-1.2, 0.0, 0.4, 1.5}) {
    EXPECT_NEAR(SpreadingDensity(1.0, d), 2.0 / kPi * std::pow(std::cos(d), 2), 1e-14);
    EXPECT_NEAR(SpreadingDensity(2.0, d), 8.0 / (3.0 * kPi) * std::pow(std::cos(d), 4), 1e-14);
    EXPECT_NEAR(SpreadingDensity(0.0, d), 1.0 / kPi, 1e-15);
  }
  EXPECT_THROW(SpreadingDensity(-0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(SpreadingDensity(kMaxSpreading * 2, 0.0), std::invalid_argument);
}

// The closed-form cumulative of D for s = 1 and s = 2 from −π/2 (∫cos² = Δ/2 + sin 2Δ/4,
// ∫cos⁴ = 3Δ/8 + sin 2Δ/4 + sin 4Δ/32, each over its total π/2 or 3π/8).
double CumulativeCos2(double d) { return 0.5 + (d + 0.5 * std::sin(2 * d)) / kPi; }
double CumulativeCos4(double d) {
  return 0.5 + (3 * d / 8 + std::sin(2 * d) / 4 + std::sin(4 * d) / 32) / (3 * kPi / 8);
}

// The Δ in [−π/2, π/2] where a cumulative F reaches `target`, by bisection.
template <class F>
double Invert(F cumulative, double target) {
  double lo = -0.5 * kPi, hi = 0.5 * kPi;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cumulative(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Spreading, DirectionsAreTheCentresOfEqualEnergyBins) {
  // Expected: bin j of n spans F from j/n to (j + 1)/n, F the closed-form cumulative of cos²
  // or cos⁴ above, its edges found by bisection; its centre of energy n ∫_bin Δ D dΔ by the
  // test's Gauss–Legendre quadrature.
  double worst = 0.0;
  for (int n : {1, 2, 3, 8, 25}) {
    for (int which = 0; which < 2; ++which) {
      const double s = which == 0 ? 1.0 : 2.0;
      const auto F = [which](double d) {
        return which == 0 ? CumulativeCos2(d) : CumulativeCos4(d);
      };
      const std::vector<double> d = SpreadingDirections(s, n);
      ASSERT_EQ(static_cast<int>(d.size()), n);
      for (int j = 0; j < n; ++j) {
        const double lo = Invert(F, static_cast<double>(j) / n);
        const double hi = Invert(F, static_cast<double>(j + 1) / n);
        const double centre =
            n * GaussLegendre([&](double x) { return x * SpreadingDensity(s, x); }, lo, hi, 200);
        worst = std::max(worst, std::abs(d[j] - centre));
        EXPECT_EQ(d[j], -d[n - 1 - j]);  // exactly antisymmetric
        EXPECT_GT(d[j], lo);
        EXPECT_LT(d[j], hi);
      }
    }
  }
  EXPECT_EQ(SpreadingDirections(3.0, 1), std::vector<double>{0.0});
  std::printf("[measured] direction centres vs closed-form bins: max error %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(ShortCrested, DirectionalSpectrumSumsToThePointSpectrum) {
  // The test. Expected: the point spectrum S(ω) by the test's own Gauss–Legendre
  // quadrature of Spectrum::Density. (1) Σ ζ²/2 = m0 = H_s²/16 = ∫_0^∞ S dω. (2) The N_f
  // equal-energy frequency bins of the band [0.5, 6] ω_p, their edges found by the test from its
  // own cumulative: every bin holds its N_d components (all inside its edges) and exactly
  // m0/N_f of the variance, as the long-crested sea's component of that bin does. (3) Each bin
  // has every direction once, so S(ω, θ) = S(ω) D(θ) cell by cell: summed over directions it is
  // S(ω), summed over frequencies D(θ), and each direction Δ_j lies in its equal-energy bin of D
  // (closed-form cumulative of cos⁴, s = 2).
  const int nf = 24, nd = 9;
  DirectionalSpectrumSettings ds;
  ds.spectrum = Jonswap(3.0, 9.0, nf, 150.0 * kPi / 180);
  ds.directions = nd;
  ds.spreading = 2.0;
  const std::vector<WaveComponent> c = DiscretiseDirectionalSpectrum(ds);
  ASSERT_EQ(static_cast<int>(c.size()), nf * nd);
  const Spectrum sp = Spectrum::Create(ds.spectrum);
  const double wp = 2 * kPi / 9.0, m0 = 9.0 / 16.0;
  const auto S = [&](double w) { return sp.Density(w); };
  // (1): the spectrum's m0 from 0.2 to 60 ω_p (the rest, PM tails, below 1e-9 of m0).
  const double m0_quadrature = GaussLegendre(S, 0.2 * wp, 60 * wp, 4000);
  double variance = 0.0;
  for (const WaveComponent& w : c) variance += 0.5 * w.amplitude_m * w.amplitude_m;
  EXPECT_NEAR(variance, m0, 1e-12 * m0);
  EXPECT_NEAR(m0_quadrature, m0, 1e-6 * m0);
  // (2): the band's cumulative on a fine grid, its N_f equal-energy edges by interpolation.
  const int fine = 20000;
  const double lo = 0.5 * wp, hi = 6.0 * wp, h = (hi - lo) / fine;
  std::vector<double> cum(fine + 1, 0.0);
  for (int i = 0; i < fine; ++i)
    cum[i + 1] = cum[i] + GaussLegendre(S, lo + i * h, lo + (i + 1) * h, 1);
  std::vector<double> edge(nf + 1, lo);
  for (int b = 1; b <= nf; ++b) {
    const double target = cum.back() * b / nf;
    const int i = static_cast<int>(std::lower_bound(cum.begin(), cum.end(), target) - cum.begin());
    const int k = std::clamp(i, 1, fine);
    edge[b] = lo + (k - 1 + (target - cum[k - 1]) / (cum[k] - cum[k - 1])) * h;
  }
  const std::vector<WaveComponent> longcrested = DiscretiseSpectrum(ds.spectrum);
  const std::vector<double> delta = SpreadingDirections(ds.spreading, nd);
  for (int b = 0; b < nf; ++b) {
    SCOPED_TRACE("frequency bin " + std::to_string(b));
    double bin = 0.0;
    std::multiset<double> directions;
    for (int j = 0; j < nd; ++j) {
      const WaveComponent& w = c[b * nd + j];
      EXPECT_GE(w.omega_radps, edge[b] - 1e-7 * wp);
      EXPECT_LE(w.omega_radps, edge[b + 1] + 1e-7 * wp);
      bin += 0.5 * w.amplitude_m * w.amplitude_m;
      directions.insert(w.heading_rad - ds.spectrum.heading_rad);
    }
    EXPECT_NEAR(bin, m0 / nf, 1e-12 * m0);
    const WaveComponent& lc = longcrested[b];
    EXPECT_GE(lc.omega_radps, edge[b] - 1e-7 * wp);
    EXPECT_LE(lc.omega_radps, edge[b + 1] + 1e-7 * wp);
    EXPECT_NEAR(0.5 * lc.amplitude_m * lc.amplitude_m, bin, 1e-12 * m0);
    int j = 0;
    for (double d : directions) {  // ascending: the j-th is Δ_j, in bin j of D
      EXPECT_NEAR(d, delta[j], 1e-12);
      EXPECT_GT(CumulativeCos4(d), static_cast<double>(j) / nd);
      EXPECT_LT(CumulativeCos4(d), static_cast<double>(j + 1) / nd);
      ++j;
    }
  }
  // Summed over frequencies: each direction carries m0/N_d.
  for (int j = 0; j < nd; ++j) {
    double e = 0.0;
    for (const WaveComponent& w : c) {
      if (std::abs(w.heading_rad - ds.spectrum.heading_rad - delta[j]) < 1e-12) {
        e += 0.5 * w.amplitude_m * w.amplitude_m;
      }
    }
    EXPECT_NEAR(e, m0 / nd, 1e-12 * m0);
  }
}

TEST(ShortCrested, MeanDirectionAndSpreadMatchTheClosedForms) {
  // For D ∝ cos^(2s) Δ on |Δ| <= π/2, with I(s) = ∫cos^(2s) = √π Γ(s+½)/Γ(s+1) (a Beta
  // function): E[cos² Δ] = I(s+1)/I(s) = (s+½)/(s+1), so E[cos 2Δ] = 2E[cos²] − 1 = s/(s+1);
  // E[cos Δ] = B(½, s+1)/B(½, s+½) = Γ(s+1)²/(Γ(s+½) Γ(s+3/2)); E[sin Δ] = E[sin 2Δ] = 0 (D is
  // even), so the energy's mean direction is θ_mean. The circular spread (Kuik et al. 1988) is
  // σ = √(2 (1 − E[cos Δ])). The closed forms are checked against the test's quadrature too.
  // The discretised sea's energy-weighted moments converge on them with N_d (bin centres of
  // energy: about N_d^-1.4, the outer bins' curvature); printed for 8, 32 and 128 directions,
  // checked to decrease and at 128 within 1e-3 (measured 1.3e-4 to 5.9e-4).
  for (double s : {1.0, 3.5, 10.0}) {
    SCOPED_TRACE("s = " + std::to_string(s));
    const double c2 = s / (s + 1);
    const double c1 =
        std::exp(2 * std::lgamma(s + 1) - std::lgamma(s + 0.5) - std::lgamma(s + 1.5));
    EXPECT_NEAR(GaussLegendre([&](double d) { return SpreadingDensity(s, d) * std::cos(2 * d); },
                              -0.5 * kPi, 0.5 * kPi, 400),
                c2, 1e-10);
    EXPECT_NEAR(GaussLegendre([&](double d) { return SpreadingDensity(s, d) * std::cos(d); },
                              -0.5 * kPi, 0.5 * kPi, 400),
                c1, 1e-10);
    double previous = 1.0;
    for (int nd : {8, 32, 128}) {
      DirectionalSpectrumSettings ds;
      ds.spectrum = Jonswap(2.0, 8.0, std::max(1, 256 / nd), 0.7);
      ds.directions = nd;
      ds.spreading = s;
      double e = 0, ec = 0, es = 0, ec1 = 0, ec2 = 0;
      for (const WaveComponent& w : DiscretiseDirectionalSpectrum(ds)) {
        const double a2 = 0.5 * w.amplitude_m * w.amplitude_m, d = w.heading_rad - 0.7;
        e += a2;
        ec += a2 * std::cos(w.heading_rad);
        es += a2 * std::sin(w.heading_rad);
        ec1 += a2 * std::cos(d);
        ec2 += a2 * std::cos(2 * d);
      }
      EXPECT_NEAR(std::atan2(es, ec), 0.7, 1e-13);
      const double spread = std::sqrt(2 * (1 - ec1 / e)), want = std::sqrt(2 * (1 - c1));
      const double error = std::max(std::abs(ec2 / e - c2), std::abs(spread - want) / want);
      std::printf(
          "[measured] s = %g, %3d directions: E[cos 2Δ] %.6f (closed form %.6f), "
          "spread %.4f rad (%.4f), worst relative %.2g\n",
          s, nd, ec2 / e, c2, spread, want, error);
      EXPECT_LT(error, previous);  // converging
      previous = error;
      if (nd == 128) {
        EXPECT_LT(error, 1e-3);
      }
    }
  }
}

TEST(ShortCrested, OneDirectionIsTheLongCrestedSea) {
  // directions = 1: the components are DiscretiseSpectrum's, field for field, whatever s is.
  DirectionalSpectrumSettings ds;
  ds.spectrum = Jonswap(2.0, 8.0, 64, kPi);
  ds.directions = 1;
  ds.spreading = 4.0;
  const std::vector<WaveComponent> a = DiscretiseDirectionalSpectrum(ds);
  const std::vector<WaveComponent> b = DiscretiseSpectrum(ds.spectrum);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].amplitude_m, b[i].amplitude_m);
    EXPECT_EQ(a[i].omega_radps, b[i].omega_radps);
    EXPECT_EQ(a[i].phase_rad, b[i].phase_rad);
    EXPECT_EQ(a[i].heading_rad, b[i].heading_rad);
  }
  // And the sea is the planar one's on y = 0, with the same bits for head seas.
  const IrregularWave planar = IrregularWave::Create(b, kDeep, kRho, kG);
  const DirectionalSea sea = DirectionalSea::ShortCrested(ds, kDeep, kRho, kG);
  for (double z : {-9.0, -0.4}) {
    const IrregularWave::Point p2 = planar.PointAt(planar.ColumnAt(5.0, 21.0), z);
    const DirectionalSea::Point p3 = sea.PointAt(5.0, 0.0, z, 21.0);
    EXPECT_EQ(p3.velocity.x(), p2.velocity.x());
    EXPECT_EQ(p3.velocity.z(), p2.velocity.y());
    EXPECT_EQ(p3.acceleration.z(), p2.acceleration.y());
    EXPECT_EQ(p3.dynamic_pressure_Pa, p2.dynamic_pressure_Pa);
    EXPECT_EQ(p3.dynamic_gradient.x(), p2.dynamic_gradient.x());
  }
}

TEST(DirectionalSea, SatisfiesAiryTheoryAtAPoint) {
  // One deep-water component, heading 40°, H = 2 m, T = 8 s. Linear (Airy) theory with the
  // potential Φ = (gζ/ω) e^{kz} sin θ, θ = ωt − k(x cos θ0 + y sin θ0) + φ (Newman, Marine
  // Hydrodynamics §6.2; Faltinsen, Sea Loads ch. 2) gives η = ζ cos θ, u = ∇Φ and
  // p = −ρ g z − ρ ∂Φ/∂t = −ρ g z + ρ g η e^{kz}; with Wheeler stretching (docs/
  // hydrodynamics.md) the decay is e^{k(z−η)}, so p = 0 on the surface and w = ∂η/∂t there.
  const double th0 = 40.0 * kPi / 180, zeta = 1.0, omega = 2 * kPi / 8.0, k = omega * omega / kG;
  const double phi = 0.9;
  const DirectionalSea sea = DirectionalSea::Create({{zeta, omega, phi, th0}}, kDeep, kRho, kG);
  EXPECT_DOUBLE_EQ(sea.wave_number_radpm(0), k);
  double worst = 0.0;
  for (double x : {-7.0, 11.0}) {
    for (double y : {-3.0, 20.0}) {
      for (double t : {0.0, 2.3, 5.1}) {
        const double th = omega * t - k * (x * std::cos(th0) + y * std::sin(th0)) + phi;
        const double eta = zeta * std::cos(th);
        worst = std::max(worst, std::abs(sea.Elevation(x, y, t) - eta) / zeta);
        // On the surface: u = ζω (cos θ0, sin θ0) cos θ, w = −ζω sin θ = ∂η/∂t, p = 0.
        // On the sea's own surface (the closed form's η may round to just below it: dry).
        const DirectionalSea::Point s = sea.PointAt(x, y, sea.Elevation(x, y, t), t);
        const Vec3 u_surface(zeta * omega * std::cos(th0) * std::cos(th),
                             zeta * omega * std::sin(th0) * std::cos(th),
                             -zeta * omega * std::sin(th));
        worst = std::max(worst, (s.velocity - u_surface).norm() / (zeta * omega));
        const double dt = 1e-5;
        const double deta_dt =
            (sea.Elevation(x, y, t + dt) - sea.Elevation(x, y, t - dt)) / (2 * dt);
        EXPECT_NEAR(s.velocity.z(), deta_dt, 1e-8 * zeta * omega);
        EXPECT_NEAR(sea.TotalPressure(s), 0.0, 1e-9 * kRho * kG * zeta);
        for (double z : {-30.0, -4.0, -1.2}) {  // below the trough (ζ = 1 m): always wet
          const double e = std::exp(k * (z - eta));
          const double p = -kRho * kG * z + kRho * kG * eta * e;
          worst = std::max(worst,
                           std::abs(sea.TotalPressure(x, y, z, t) - p) / (kRho * kG * (zeta - z)));
          const Vec3 a(-zeta * omega * omega * e * std::sin(th) * std::cos(th0),
                       -zeta * omega * omega * e * std::sin(th) * std::sin(th0),
                       -zeta * omega * omega * e * std::cos(th));
          worst =
              std::max(worst, (sea.Acceleration(x, y, z, t) - a).norm() / (zeta * omega * omega));
          // Euler's linearised equation: ∇p = −ρ g ẑ − ρ ∂u/∂t.
          const Vec3 grad = -kRho * a - Vec3(0, 0, kRho * kG);
          worst = std::max(worst, (sea.PressureGradient(x, y, z, t) - grad).norm() / (kRho * kG));
        }
      }
    }
  }
  std::printf("[measured] one component vs Airy closed forms: max relative difference %.3g\n",
              worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(DirectionalSea, FieldIsPotentialFlow) {
  // Central differences of a short-crested sea (deep and 30 m): ∇·u = 0, ∇×u = 0 (Laplace's
  // equation for Φ, u = ∇Φ), ∇²p_d = 0 (p_d = −ρ ∂Φ/∂t is harmonic too), and the analytic
  // VelocityGradient = the differenced one. Wheeler stretching makes the field exactly harmonic
  // only to first order in steepness (z − η depends on x, y), so the sea here has H_s = 1 mm:
  // kζ ~ 1e-5. Steps 0.02 m (k ≤ 0.6 rad/m: (kh)² ~ 1e-4 truncation, relative to k |u|).
  for (double depth : {kDeep, 30.0}) {
    SCOPED_TRACE("depth " + std::to_string(depth));
    DirectionalSpectrumSettings ds;
    ds.spectrum = Jonswap(1e-3, 7.0, 16, 2.0);
    ds.directions = 8;
    ds.spreading = 1.5;
    const DirectionalSea sea = DirectionalSea::ShortCrested(ds, depth, kRho, kG);
    const Scales sc = ScalesOf(sea);
    double kmax = 0.0;
    for (int i = 0; i < sea.size(); ++i) kmax = std::max(kmax, sea.wave_number_radpm(i));
    const double h = 0.02, t = 4.0;
    double worst_div = 0, worst_curl = 0, worst_grad = 0, worst_lap = 0;
    for (const Vec3& P : {Vec3(1.0, 2.0, -3.0), Vec3(-15.0, 8.0, -0.7), Vec3(6.0, -9.0, -12.0)}) {
      const auto u = [&](const Vec3& q) { return sea.Velocity(q.x(), q.y(), q.z(), t); };
      const auto pd = [&](const Vec3& q) { return sea.DynamicPressure(q.x(), q.y(), q.z(), t); };
      Eigen::Matrix3d J;
      double lap = 0.0;
      for (int j = 0; j < 3; ++j) {
        const Vec3 e = h * Vec3::Unit(j);
        J.col(j) = (u(P + e) - u(P - e)) / (2 * h);
        lap += (pd(P + e) - 2 * pd(P) + pd(P - e)) / (h * h);
      }
      worst_div = std::max(worst_div, std::abs(J.trace()) / sc.du);
      worst_curl = std::max(worst_curl, (J - J.transpose()).norm() / sc.du);
      const Eigen::Matrix3d analytic = sea.VelocityGradient(sea.PointAt(P.x(), P.y(), P.z(), t));
      worst_grad = std::max(worst_grad, (analytic - J).norm() / sc.du);
      worst_lap = std::max(worst_lap, std::abs(lap) / (kRho * kG * sc.eta * kmax * kmax));
    }
    std::printf(
        "[measured] depth %g: |div u| %.2g, |curl u| %.2g, |J - FD| %.2g (of Σζωk), "
        "|lap p_d| %.2g (of ρgΣζ k_max²)\n",
        depth, worst_div, worst_curl, worst_grad, worst_lap);
    EXPECT_LT(worst_div, 1e-4);
    EXPECT_LT(worst_curl, 1e-4);
    EXPECT_LT(worst_grad, 1e-4);
    EXPECT_LT(worst_lap, 1e-4);
  }
}

TEST(DirectionalSea, CurrentIsSeenByTheFlowVelocityOnly) {
  // Definition (header): FlowVelocity = U + u in the water, 0 in the air; Velocity, the
  // acceleration and the pressures are the wave's, the same bits as without the current.
  DirectionalSpectrumSettings ds;
  ds.spectrum = Jonswap(2.0, 8.0, 16, 2.5);
  ds.directions = 4;
  const Vec3 U(0.4, -0.7, 0.05);
  const DirectionalSea still = DirectionalSea::ShortCrested(ds, 40.0, kRho, kG);
  const DirectionalSea flowing = DirectionalSea::ShortCrested(ds, 40.0, kRho, kG, U);
  EXPECT_EQ(flowing.current_mps(), U);
  for (double z : {-6.0, -0.1, 3.0}) {
    const DirectionalSea::Point a = still.PointAt(2.0, 3.0, z, 9.0);
    const DirectionalSea::Point b = flowing.PointAt(2.0, 3.0, z, 9.0);
    EXPECT_EQ(b.velocity, a.velocity);
    EXPECT_EQ(b.acceleration, a.acceleration);
    EXPECT_EQ(flowing.TotalPressure(b), still.TotalPressure(a));
    EXPECT_EQ(flowing.PressureGradient(b), still.PressureGradient(a));
    if (b.wet) {
      EXPECT_EQ(flowing.FlowVelocity(b), Vec3(U + a.velocity));
    } else {
      EXPECT_EQ(flowing.FlowVelocity(b), Vec3::Zero());
    }
  }
  const DirectionalSea calm = DirectionalSea::Calm(kRho, kG, U);
  EXPECT_EQ(calm.FlowVelocity(0.0, 0.0, -5.0, 1.0), U);
  EXPECT_DOUBLE_EQ(calm.TotalPressure(0.0, 0.0, -5.0, 1.0), 5.0 * kRho * kG);
  EXPECT_EQ(calm.PressureGradient(0.0, 0.0, -5.0, 1.0), Vec3(0.0, 0.0, -kRho * kG));
  EXPECT_EQ(calm.FlowVelocity(0.0, 0.0, 0.5, 1.0), Vec3::Zero());
}

TEST(DirectionalSea, ColumnSlopeIsTheElevationsGradient) {
  // The column's slope against central differences of the elevation (step 1e-4 m: truncation
  // (k h)²/6 ≈ 1e-9 of the slope for k ≈ 0.4 /m, round-off 1e-16 × η / 1e-4 m ≈ 1e-12).
  DirectionalSpectrumSettings ds;
  ds.spectrum = Jonswap(3.0, 10.0, 20, 1.0);
  ds.directions = 5;
  const DirectionalSea sea = DirectionalSea::ShortCrested(ds, 35.0, kRho, kG);
  DirectionalSea::Column col;
  const double h = 1e-4;
  for (double t : {0.0, 7.7, 31.0}) {
    sea.ColumnAt(-3.0, 8.0, t, &col);
    const double dx = (sea.Elevation(-3.0 + h, 8.0, t) - sea.Elevation(-3.0 - h, 8.0, t)) / (2 * h);
    const double dy = (sea.Elevation(-3.0, 8.0 + h, t) - sea.Elevation(-3.0, 8.0 - h, t)) / (2 * h);
    EXPECT_NEAR(col.slope_x, dx, 1e-8);
    EXPECT_NEAR(col.slope_y, dy, 1e-8);
  }
}

TEST(DirectionalSea, RampScalesTheWavesAndKeepsTheAccelerationTheVelocitysRate) {
  // WithRamp(T): every wave quantity times r(t) = (1 − cos(π t/T))/2 before T, unchanged after;
  // the acceleration is the time derivative of the ramped velocity (central differences, step
  // 1e-4 s: truncation (ω h)²/6 ≈ 1e-9 of it, round-off 1e-12); the current is not ramped.
  const RegularWave planar = RegularWave::Create({});
  const DirectionalSea sea = DirectionalSea::FromRegular(planar, Vec3(0.2, 0.0, 0.0));
  const DirectionalSea ramped = sea.WithRamp(20.0);
  for (double t : {0.0, 5.0, 12.3, 19.99, 20.0, 31.0}) {
    const double r = t < 20.0 ? 0.5 * (1.0 - std::cos(kPi * t / 20.0)) : 1.0;
    const DirectionalSea::Point a = sea.PointAt(3.0, 1.0, -2.0, t);
    const DirectionalSea::Point b = ramped.PointAt(3.0, 1.0, -2.0, t);
    EXPECT_NEAR(ramped.Elevation(3.0, 1.0, t), r * sea.Elevation(3.0, 1.0, t), 1e-15);
    EXPECT_LT((b.velocity - r * a.velocity).norm(), 1e-15);
    EXPECT_NEAR(b.dynamic_pressure_Pa, r * a.dynamic_pressure_Pa, 1e-9);
    EXPECT_EQ(ramped.FlowVelocity(b) - b.velocity, Vec3(0.2, 0.0, 0.0));
    const double h = 1e-4;
    const Vec3 dv = (ramped.PointAt(3.0, 1.0, -2.0, t + h).velocity -
                     ramped.PointAt(3.0, 1.0, -2.0, t - h).velocity) /
                    (2 * h);
    if (std::abs(t - 20.0) > h) {
      EXPECT_LT((b.acceleration - dv).norm(), 1e-7);
    }
    DirectionalSea::Column col;
    ramped.ColumnAt(3.0, 1.0, t, &col);
    EXPECT_EQ(col.eta_m, ramped.Elevation(3.0, 1.0, t));
    EXPECT_LT((ramped.PointAt(col, -2.0).acceleration - b.acceleration).norm(), 1e-12);
  }
  EXPECT_THROW(sea.WithRamp(-1.0), std::invalid_argument);
}

TEST(DirectionalSea, ColumnAndDirectQueriesAgreeAndDryPointsAreDry) {
  DirectionalSpectrumSettings ds;
  ds.spectrum = Jonswap(3.0, 10.0, 20, 1.0);
  ds.directions = 5;
  const DirectionalSea sea = DirectionalSea::ShortCrested(ds, 35.0, kRho, kG);
  DirectionalSea::Column col;
  for (double t : {0.0, 7.7}) {
    sea.ColumnAt(-3.0, 8.0, t, &col);  // refilled: the second call reuses the storage
    EXPECT_EQ(col.eta_m, sea.Elevation(-3.0, 8.0, t));
    for (double z : {-20.0, col.eta_m - 0.01, col.eta_m, col.eta_m + 0.01}) {
      const DirectionalSea::Point a = sea.PointAt(col, z), b = sea.PointAt(-3.0, 8.0, z, t);
      EXPECT_EQ(a.wet, z <= col.eta_m);
      EXPECT_EQ(a.velocity, b.velocity);
      EXPECT_EQ(a.velocity_gradient, b.velocity_gradient);
      EXPECT_EQ(a.dynamic_gradient, b.dynamic_gradient);
      if (!a.wet) {
        EXPECT_EQ(sea.Velocity(a), Vec3::Zero());
        EXPECT_EQ(sea.TotalPressure(a), 0.0);
        EXPECT_EQ(sea.PressureGradient(a), Vec3::Zero());
      }
    }
  }
}

TEST(ShortCrested, SameSeedSameSeaOtherSeedOtherSea) {
  DirectionalSpectrumSettings ds;
  ds.spectrum = Jonswap(2.0, 8.0, 32, kPi);
  ds.directions = 12;
  ds.spreading = 2.0;
  const std::vector<WaveComponent> a = DiscretiseDirectionalSpectrum(ds);
  const std::vector<WaveComponent> b = DiscretiseDirectionalSpectrum(ds);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].omega_radps, b[i].omega_radps);
    EXPECT_EQ(a[i].phase_rad, b[i].phase_rad);
    EXPECT_EQ(a[i].heading_rad, b[i].heading_rad);
  }
  const DirectionalSea sa = DirectionalSea::Create(a, kDeep, kRho, kG);
  const DirectionalSea sb = DirectionalSea::Create(b, kDeep, kRho, kG);
  EXPECT_EQ(sa.Elevation(3.0, -4.0, 10.0), sb.Elevation(3.0, -4.0, 10.0));
  // Another seed: other phases, and the directions in another order in most bins.
  ds.spectrum.seed = 12;
  const std::vector<WaveComponent> c = DiscretiseDirectionalSpectrum(ds);
  int same_phase = 0, same_heading = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    same_phase += a[i].phase_rad == c[i].phase_rad;
    same_heading += a[i].heading_rad == c[i].heading_rad;
  }
  EXPECT_EQ(same_phase, 0);
  EXPECT_LT(same_heading, static_cast<int>(a.size()) / 4);  // 1/12 expected by chance
  // Regression guard for "the same sea on every machine": the shuffle is integer arithmetic on
  // std::mt19937_64 (whose output the standard fixes), so the order of directions in the first
  // bin is a fixed fact of this seed; the values are this implementation's, recorded once.
  ds.spectrum.seed = 11;
  const std::vector<double> delta = SpreadingDirections(ds.spreading, ds.directions);
  std::vector<int> order;
  for (int j = 0; j < ds.directions; ++j) {
    const double d = a[j].heading_rad - kPi;
    order.push_back(static_cast<int>(
        std::min_element(delta.begin(), delta.end(),
                         [&](double p, double q) { return std::abs(p - d) < std::abs(q - d); }) -
        delta.begin()));
  }
  EXPECT_EQ(order, (std::vector<int>{6, 4, 8, 3, 11, 5, 10, 9, 0, 7, 2, 1}));
}

TEST(ShortCrested, RejectsBadSettings) {
  DirectionalSpectrumSettings ds;
  ds.spectrum = Jonswap(2.0, 8.0, 64, kPi);
  ds.directions = 0;
  EXPECT_THROW(DiscretiseDirectionalSpectrum(ds), std::invalid_argument);
  ds.directions = 9;  // 64 × 9 > 512
  EXPECT_THROW(DiscretiseDirectionalSpectrum(ds), std::invalid_argument);
  ds.directions = 8;
  ds.spreading = std::nan("");
  EXPECT_THROW(DiscretiseDirectionalSpectrum(ds), std::invalid_argument);
  ds.spreading = 2.0;
  EXPECT_NO_THROW(DiscretiseDirectionalSpectrum(ds));
  EXPECT_THROW(DirectionalSea::Create({}, kDeep, kRho, kG, Vec3(0, std::nan(""), 0)),
               std::invalid_argument);
  EXPECT_THROW(DirectionalSea::Create({{1.0, -1.0, 0.0, 0.0}}, kDeep, kRho, kG),
               std::invalid_argument);
}

}  // namespace
}  // namespace towsim::hydro
