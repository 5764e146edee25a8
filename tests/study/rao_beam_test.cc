// The box barge in beam seas (study/rao.h, BoxBeamSeaRao and BoxRollNaturalPeriods): the
// Froude–Krylov integrals against the pressure integrated numerically, the long- and short-wave
// limits, the heave against BoxRao's, the roll natural periods against hand computations, the
// symmetry and energy of the sway–roll system, the relative-motion excitation against the exact
// two-dimensional one (Haskind's relation with the solver's damping), and the strip RAOs under
// that exact excitation against NEMOH's 3-D beam-sea table.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "towsim/sim/timeseries.h"
#include "towsim/study/rao.h"

namespace towsim {
namespace {

using Complex = std::complex<double>;
constexpr Complex kI(0.0, 1.0);
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

// The reference ship's box (scenes/paper_head_waves.yaml): 9 × 2 m, 3867.97 kg (draft 0.2096 m),
// CG 0.8 m above the keel, a roll gyradius of 0.35 B.
study::BoxBarge ReferenceBox() {
  study::BoxBarge b;
  b.length_m = 9.0;
  b.beam_m = 2.0;
  b.mass_kg = 3867.97;
  b.kg_m = 0.8;
  b.roll_gyradius_m = 0.35 * b.beam_m;
  return b;
}

// A deeper barge: 20 × 6 m at a draft of 2 m (B/T = 3 against the reference's 9.5), KG 2 m,
// GM_T = 0.5 m.
study::BoxBarge DeeperBarge() {
  study::BoxBarge b;
  b.length_m = 20.0;
  b.beam_m = 6.0;
  b.mass_kg = b.density_kgpm3 * 20.0 * 6.0 * 2.0;
  b.kg_m = 2.0;
  b.roll_gyradius_m = 0.35 * b.beam_m;
  return b;
}

double Omega(double period_s) { return 2.0 * kPi / period_s; }

TEST(BoxBeamSea, FroudeKrylovIsTheIncidentPressureIntegratedOverTheWettedSection) {
  // −∮ p n dS of p = ρ g e^{kz} e^{−iky} over the two sides and the bottom, by Simpson's rule on
  // 4000 intervals each: its error, h⁴/180 max|f''''| ~ (k h)⁴/180 of the integrand, is below
  // 1e-13 at kB = 8 (h = B/4000), so 1e-10 of the largest value leaves room for the rounding
  // of the 12 000 terms. The bottom's ∫ e^{−iky} dy is the heave factor sin(kB/2)/(kB/2).
  for (const study::BoxBarge& b : {ReferenceBox(), DeeperBarge()}) {
    const double rho_g = b.density_kgpm3 * b.gravity_mps2, T = b.draft_m(), a = 0.5 * b.beam_m;
    const double z_g = b.kg_m - T, L = b.length_m;
    for (double kB : {0.05, 1.0, 3.0, 8.0}) {
      const double k = kB / b.beam_m;
      SCOPED_TRACE("kB = " + std::to_string(kB));
      const auto p = [&](double y, double z) {
        return rho_g * std::exp(k * z) * std::exp(-kI * k * y);
      };
      const auto simpson = [](auto f, double lo, double hi) {
        constexpr int n = 4000;
        const double h = (hi - lo) / n;
        Complex s = f(lo) + f(hi);
        for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(lo + i * h);
        return s * h / 3.0;
      };
      // Port side y = a, outward normal +y: force −p ŷ; starboard y = −a, normal −y: +p ŷ;
      // bottom z = −T, normal −z: +p ẑ. Roll about the CG: M = (y − 0) f_z − (z − z_G) f_y.
      const Complex port = simpson([&](double z) { return p(a, z); }, -T, 0.0);
      const Complex starboard = simpson([&](double z) { return p(-a, z); }, -T, 0.0);
      const Complex bottom = simpson([&](double y) { return p(y, -T); }, -a, a);
      const Complex port_arm = simpson([&](double z) { return (z - z_g) * p(a, z); }, -T, 0.0);
      const Complex starboard_arm =
          simpson([&](double z) { return (z - z_g) * p(-a, z); }, -T, 0.0);
      const Complex bottom_arm = simpson([&](double y) { return y * p(y, -T); }, -a, a);
      const Complex sway = (starboard - port) * L, heave = bottom * L;
      const Complex roll = (bottom_arm + port_arm - starboard_arm) * L;
      const study::BeamSeaExcitation f = study::BoxBeamSeaFroudeKrylov(b, k);
      const double scale = std::abs(heave) + std::abs(sway);
      EXPECT_LT(std::abs(f.sway_N - sway), 1e-10 * scale);
      EXPECT_LT(std::abs(f.heave_N - heave), 1e-10 * scale);
      EXPECT_LT(std::abs(f.roll_Nm - roll), 1e-10 * (std::abs(roll) + scale * b.beam_m));
      // The factor itself, as the header states it.
      const double sinc = std::sin(0.5 * kB) / (0.5 * kB);
      EXPECT_NEAR(f.heave_N.real(), rho_g * b.beam_m * L * std::exp(-k * T) * sinc,
                  1e-12 * rho_g * b.beam_m * L);
      EXPECT_EQ(f.heave_N.imag(), 0.0);
    }
  }
}

// The first-order long-wave values, expanded in k from the equations of rao.h (deep water,
// ω² = g k, kinematics at the centroid d = T/2, section coefficients about the CG, per length):
// - heave: the Froude–Krylov's −kT cancels the heave inertia's −ω² m'/(ρ g B) = −kT, and the
//   relative motion's a33 terms cancel to first order: 1 + O(k²);
// - sway: the body moves with the water at the centroid, −i e^{−kT/2}, and its roll −ik (the
//   slope) drags it through the coupling added mass: −i (1 − kT/2 − k a24'/(m' + a22));
// - roll: −i (1 + k ε + r), r = ω² (I' + a44' − a24'²/(m' + a22))/c44' the dynamic amplification
//   with the coupled inertia, ε = (T²/3 + z_G T/2 − B²/12)/GM_T from the next term of the
//   Froude–Krylov moment.
// The first neglected order: products of the first-order terms (r² above all: 1/(1 − r) =
// 1 + r + r² …) and the second-order terms of each expansion (k² T², (kB)²/24, and the damping,
// ω b with b ∝ ω in heave and ω³ in sway and roll). `tolerance` is 2 δ² + (kB)², δ the sum of
// the magnitudes of a mode's first-order terms (kT for heave, whose two cancel).
struct LongWave {
  Complex value;
  double tolerance;
};
struct LongWaves {
  LongWave sway, heave, roll;
};
LongWaves FirstOrder(const study::BoxBarge& b, double omega) {
  const double g = b.gravity_mps2, k = omega * omega / g, T = b.draft_m(), B = b.beam_m;
  const double z_g = b.kg_m - T, L = b.length_m, m = b.mass_kg / L;
  const hydro::SectionRadiation c = study::RollAboutHeight(study::BoxBargeSection(b, omega), z_g);
  const double i44 = m * b.roll_gyradius_m * b.roll_gyradius_m;
  const double c44 = b.roll_restoring_Nmprad() / L, gm = b.transverse_metacentric_height_m();
  const double eps = (T * T / 3.0 + 0.5 * z_g * T - B * B / 12.0) / gm;
  const double r = omega * omega * (i44 + c.a44 - c.a24 * c.a24 / (m + c.a22)) / c44;
  const double drag = k * c.a24 / (m + c.a22);
  const auto tolerance = [&](double delta) { return 2.0 * delta * delta + k * B * k * B; };
  return {{-kI * (1.0 - 0.5 * k * T - drag), tolerance(0.5 * k * T + std::abs(drag))},
          {1.0, tolerance(k * T)},
          {-kI * (1.0 + k * eps + r), tolerance(k * std::abs(eps) + r)}};
}

TEST(BoxBeamSea, LongWavesAreFollowedToFirstOrder) {
  // At T = 30 s (reference box kB = 0.009, deeper barge 0.027) the RAOs against their first-order
  // values above, complex (the phases too: heave in phase with the elevation, sway and roll
  // −90°, with the surface particles' excursion and the slope), to the first neglected order.
  // Measured residuals (tolerances): reference box sway 2.2e-6 (8.1e-5), heave 6.0e-6 (8.2e-5),
  // roll 2.1e-5 (1.7e-4), where the first-order terms are 4.3e-4 in sway and 4.0e-3 in roll
  // (k ε = −1.3e-3 of it); deeper barge sway 2.7e-5 (7.7e-4), heave 2.1e-4 (8.8e-4), roll 2.3e-3
  // (1.0e-2; r = 0.054, r² = 2.9e-3, k ε = −0.015) against first-order terms of 5.0e-3 and
  // 3.9e-2. So a missing or wrong first-order term fails.
  for (const study::BoxBarge& b : {ReferenceBox(), DeeperBarge()}) {
    const double omega = Omega(30.0), k = omega * omega / b.gravity_mps2;
    const study::BeamSeaRao r = study::BoxBeamSeaRao(b, omega);
    const LongWaves e = FirstOrder(b, omega);
    std::printf(
        "beam %.0f m, T = 30 s: residual (tolerance) sway %.2e (%.2e) heave %.2e (%.2e) "
        "roll %.2e (%.2e); first-order terms sway %.2e roll %.2e\n",
        b.beam_m, std::abs(r.sway - e.sway.value), e.sway.tolerance,
        std::abs(r.heave - e.heave.value), e.heave.tolerance, std::abs(r.roll - e.roll.value),
        e.roll.tolerance, std::abs(e.sway.value + kI), std::abs(e.roll.value + kI));
    EXPECT_LT(std::abs(r.sway - e.sway.value), e.sway.tolerance);
    EXPECT_LT(std::abs(r.heave - e.heave.value), e.heave.tolerance);
    EXPECT_LT(std::abs(r.roll - e.roll.value), e.roll.tolerance);
    EXPECT_NEAR(r.wave_number_radpm, k, 1e-15 * k);
    EXPECT_NEAR(r.period_s, 30.0, 1e-12);
  }
}

TEST(BoxBeamSea, ShortWavesAreFiltered) {
  // Waves of kT = 10 (the reference box: T = 0.29 s, kB = 95), with the sections' limit at
  // ω → ∞ (a∞, no damping; the solver's finite-frequency values are not valid that far above
  // the first irregular frequency, 0.90 s). The diffraction terms see the water's motion at the
  // centroid, e^{−kT/2} = 6.7e-3 of the surface's, and drive the barge through a/(m' + a) < 1;
  // the Froude–Krylov decays like e^{−kT} on the bottom and like 1/(kB) on the sides against
  // the barge's inertia ω² m'. So every RAO is below e^{−kT/2} + 2/(kB) = 0.028 (roll per wave
  // slope: its moment is also over k).
  const study::BoxBarge b = ReferenceBox();
  const double T = b.draft_m(), k = 10.0 / T, omega = std::sqrt(k * b.gravity_mps2);
  const study::BeamSeaRao r = study::BoxBeamSeaRao(
      b, omega, study::BoxBargeSection(b, std::numeric_limits<double>::infinity()));
  const double bound = std::exp(-0.5 * k * T) + 2.0 / (k * b.beam_m);
  std::printf("kT = 10: sway %.2e heave %.2e roll %.2e, bound %.2e\n", std::abs(r.sway),
              std::abs(r.heave), std::abs(r.roll), bound);
  EXPECT_LT(std::abs(r.sway), bound);
  EXPECT_LT(std::abs(r.heave), bound);
  EXPECT_LT(std::abs(r.roll), bound);
}

TEST(BoxBeamSea, HeaveIsBoxRaosBeamSeaHeaveWithTheFroudeKrylovAcrossTheBeam) {
  // With the water's kinematics at the keel (BoxRao's e^{−kT}), the beam-sea heave is BoxRao's
  // at cos μ = 0 and zero speed, the same a33 and b33, except for the Froude–Krylov, which BoxRao
  // takes without variation across the beam: the difference is ρ g B L e^{−kT} (sinc − 1)/Z3,
  // Z3 = ρ g B L − ω² (m + a33 L) + i ω b33 L. Same arithmetic in another order: 1e-12.
  const study::BoxBarge b = ReferenceBox();
  const double rho = b.density_kgpm3, g = b.gravity_mps2, L = b.length_m, B = b.beam_m;
  const double T = b.draft_m();
  for (double period : {3.0, 4.8, 8.0}) {
    const double omega = Omega(period), k = omega * omega / g;
    const hydro::SectionRadiation s = study::BoxBargeSection(b, omega);
    study::BoxRaoInput in{L, B, T, b.kg_m, b.mass_kg, 1.0, s.a33 * L, 0.0, s.b33, rho, g, 0.0};
    in.relative_added_mass_per_length_kgpm = s.a33;
    double heave = 0, pitch = 0;
    Complex box_rao;
    study::BoxRao(in, k, omega, omega, &heave, &pitch, &box_rao);
    const Complex z3(rho * g * B * L - omega * omega * (b.mass_kg + s.a33 * L), omega * s.b33 * L);
    const double sinc = std::sin(0.5 * k * B) / (0.5 * k * B);
    const Complex expected = box_rao + rho * g * B * L * std::exp(-k * T) * (sinc - 1.0) / z3;
    const study::BeamSeaRao r = study::BoxBeamSeaRao(b, omega, s, 1.0);
    EXPECT_LT(std::abs(r.heave - expected), 1e-12 * std::abs(expected)) << "T = " << period;
  }
}

TEST(BoxBeamSea, RollNaturalPeriodsByHand) {
  // Without added inertia (a44 = a24 = 0) both periods are 2π √(I44/(ρ g ∇ GM_T)) exactly. With
  // constant coefficients about the waterline (no iteration needed) the uncoupled period is
  // 2π √((I44 + L (a44 + 2 z_G a24 + z_G² a22))/C44), and the coupled one the root of the 2 × 2
  // determinant written about the waterline centre O instead of the CG: there the body's mass
  // matrix couples, [[m, −m z_G], [−m z_G, I44 + m z_G²]], and the coefficients are the solver's
  // own, so the transfer to the CG is checked:
  //   ω² = C44 (m + A22) / ((m + A22)(I44 + m z_G² + A44) − (A24 − m z_G)²).
  // Both to 1e-12 (the iteration's stopping rule).
  const study::BoxBarge b = ReferenceBox();
  const double c44 = b.roll_restoring_Nmprad(), L = b.length_m, m = b.mass_kg;
  const double i44 = m * b.roll_gyradius_m * b.roll_gyradius_m, z_g = b.kg_m - b.draft_m();
  const study::RollNaturalPeriods dry =
      study::BoxRollNaturalPeriods(b, [](double) { return hydro::SectionRadiation{}; });
  const double dry_period = 2.0 * kPi * std::sqrt(i44 / c44);
  EXPECT_NEAR(dry.uncoupled_s, dry_period, 1e-12 * dry_period);
  EXPECT_NEAR(dry.coupled_s, dry_period, 1e-12 * dry_period);
  hydro::SectionRadiation c;
  c.a22 = 150.0;
  c.a24 = -100.0;
  c.a44 = 300.0;
  c.b22 = c.b24 = c.b44 = 1e3;  // damping does not enter the undamped periods
  const study::RollNaturalPeriods p = study::BoxRollNaturalPeriods(b, [&](double) { return c; });
  const double a44_cg = L * (c.a44 + 2.0 * z_g * c.a24 + z_g * z_g * c.a22);
  const double uncoupled = 2.0 * kPi * std::sqrt((i44 + a44_cg) / c44);
  const double a22 = L * c.a22, a24 = L * c.a24, a44 = L * c.a44;
  const double omega2 =
      c44 * (m + a22) /
      ((m + a22) * (i44 + m * z_g * z_g + a44) - (a24 - m * z_g) * (a24 - m * z_g));
  const double coupled = 2.0 * kPi / std::sqrt(omega2);
  EXPECT_NEAR(p.uncoupled_s, uncoupled, 1e-12 * uncoupled);
  EXPECT_NEAR(p.coupled_s, coupled, 1e-12 * coupled);
  EXPECT_NEAR(p.a44_uncoupled_kgm2, a44_cg, 1e-9 * a44_cg);
}

TEST(BoxBeamSea, RollNaturalPeriodsWithTheSolversSections) {
  // The periods are fixed points: at the returned period's frequency ω the solver's sections
  // give ω² = C44/(I44 + A) again (to the iteration's 1e-12). The coupled period is the
  // shorter (sway's share A24²/(m + A22) >= 0 comes off the inertia) and within the 3 %
  // of the uncoupled formula. Measured: reference box 2.1529 s uncoupled, 2.1522 s coupled
  // (−0.03 %: its CG, 0.59 m above the waterline, sits near the height where the sway–roll
  // added mass vanishes); the deeper barge 6.989 and 6.968 s (−0.29 %). The dry periods are
  // 1.485 and 5.959 s: the added inertia, 110 % and 38 % of I44, is what sets the period.
  struct Case {
    study::BoxBarge barge;
    double uncoupled_s, coupled_s;  // the documented values (docs/seakeeping.md), to 5e-4 s
  };
  for (const Case& cs :
       {Case{ReferenceBox(), 2.1529, 2.1522}, Case{DeeperBarge(), 6.9887, 6.9684}}) {
    const study::BoxBarge& b = cs.barge;
    const study::RollNaturalPeriods p = study::BoxRollNaturalPeriods(b);
    const double c44 = b.roll_restoring_Nmprad(), z_g = b.kg_m - b.draft_m(), L = b.length_m;
    const double i44 = b.mass_kg * b.roll_gyradius_m * b.roll_gyradius_m;
    std::printf(
        "beam %.0f m: roll period uncoupled %.5f s, coupled %.5f s (%+.3f %%), dry %.4f s;"
        " A44 %.1f kg m2, effective %.1f, I44 %.1f\n",
        b.beam_m, p.uncoupled_s, p.coupled_s, 100.0 * (p.coupled_s / p.uncoupled_s - 1.0),
        2.0 * kPi * std::sqrt(i44 / c44), p.a44_uncoupled_kgm2, p.effective_a44_coupled_kgm2, i44);
    const double w_u = 2.0 * kPi / p.uncoupled_s;
    const hydro::SectionRadiation s = study::RollAboutHeight(study::BoxBargeSection(b, w_u), z_g);
    EXPECT_NEAR(w_u * w_u * (i44 + s.a44 * L), c44, 1e-10 * c44);
    const double w_c = 2.0 * kPi / p.coupled_s;
    const hydro::SectionRadiation t = study::RollAboutHeight(study::BoxBargeSection(b, w_c), z_g);
    const double effective = L * (t.a44 - t.a24 * t.a24 * L / (b.mass_kg + t.a22 * L));
    EXPECT_NEAR(w_c * w_c * (i44 + effective), c44, 1e-10 * c44);
    EXPECT_LT(p.coupled_s, p.uncoupled_s);
    EXPECT_GT(p.coupled_s, 0.97 * p.uncoupled_s);
    EXPECT_NEAR(p.uncoupled_s, cs.uncoupled_s, 5e-4);
    EXPECT_NEAR(p.coupled_s, cs.coupled_s, 5e-4);
  }
}

TEST(BoxBeamSea, SwayRollDampingIsRankOneAsTwoDimensionalRadiationRequires) {
  // Sway and roll of a symmetric section both radiate the same antisymmetric pair of waves, so
  // b_jk ∝ Re(A_j A_k*) of their far-field amplitudes, and reciprocity (b24 = b42, Haskind) makes
  // A_2 and A_4 in phase: b24² = b22 b44 exactly in potential flow. The solver gives it to its
  // discretisation error, measured 1 − b24²/(b22 b44) = 6e-5 … 7e-4 from 0.5 to 6 rad/s; 2e-3
  // allowed. (Above the first irregular frequency, 7.0 rad/s for this section, it fails: 0.10
  // at 10 rad/s.) The transfer to the CG, Pᵀ b P with det P = 1, keeps the determinant
  // b22 b44 − b24² (to round-off of b22 b44) and leaves sway and heave alone.
  const study::BoxBarge b = ReferenceBox();
  const double z_g = b.kg_m - b.draft_m();
  for (double omega : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
    SCOPED_TRACE("ω = " + std::to_string(omega));
    const hydro::SectionRadiation s = study::BoxBargeSection(b, omega);
    const hydro::SectionRadiation c = study::RollAboutHeight(s, z_g);
    EXPECT_NEAR(s.b24 * s.b24 / (s.b22 * s.b44), 1.0, 2e-3);
    const double det = s.b22 * s.b44 - s.b24 * s.b24;
    EXPECT_NEAR(c.b22 * c.b44 - c.b24 * c.b24, det, 1e-12 * s.b22 * s.b44);
    const double det_a = s.a22 * s.a44 - s.a24 * s.a24;
    EXPECT_NEAR(c.a22 * c.a44 - c.a24 * c.a24, det_a, 1e-12 * s.a22 * s.a44);
    EXPECT_EQ(c.a22, s.a22);
    EXPECT_EQ(c.b22, s.b22);
    EXPECT_EQ(c.a33, s.a33);
    EXPECT_EQ(c.b33, s.b33);
  }
}

TEST(BoxBeamSea, WaveEnergyInIsRadiationDampingOut) {
  // Over a cycle the excitation's power into the barge, ½ Re{F · conj(iωX)}, equals what the
  // radiation damping takes, ½ ω² Xᴴ B X, exactly when the inertia and stiffness matrices are
  // symmetric (one a24' in both off-diagonal places; any asymmetry leaves an imaginary part in
  // Xᴴ (C − ω² (M + A)) X whose real power does not balance), whatever the excitation. Per
  // length, sway–roll and heave; round-off: 1e-9 of the power.
  for (const study::BoxBarge& b : {ReferenceBox(), DeeperBarge()}) {
    for (double period : {3.0, 4.8, 8.0}) {
      const double omega = Omega(period), k = omega * omega / b.gravity_mps2;
      const hydro::SectionRadiation s = study::BoxBargeSection(b, omega);
      const hydro::SectionRadiation c = study::RollAboutHeight(s, b.kg_m - b.draft_m());
      const study::BeamSeaExcitation x = study::BoxBeamSeaExcitation(b, omega, s);
      const study::BeamSeaRao r = study::BoxBeamSeaResponse(b, omega, s, x);
      const double L = b.length_m;
      const Complex x2 = r.sway, x4 = r.roll * k, x3 = r.heave;
      const double in =
          0.5 / L *
          std::real(x.sway_N * std::conj(kI * omega * x2) + x.roll_Nm * std::conj(kI * omega * x4));
      const double out = 0.5 * omega * omega *
                         std::real(std::conj(x2) * (c.b22 * x2 + c.b24 * x4) +
                                   std::conj(x4) * (c.b24 * x2 + c.b44 * x4));
      EXPECT_NEAR(in, out, 1e-9 * std::abs(out)) << "T = " << period;
      const double in3 = 0.5 / L * std::real(x.heave_N * std::conj(kI * omega * x3));
      const double out3 = 0.5 * omega * omega * c.b33 * std::norm(x3);
      EXPECT_NEAR(in3, out3, 1e-9 * out3) << "T = " << period;
    }
  }
}

// The exact two-dimensional excitation by Haskind's relation, per unit wave amplitude from one
// side, deep water: |X_j|² = ρ g² b_jj/ω per length (long waves: ρ g B in heave and
// ω² (m' + a22) in sway, Taylor's), and, b being of rank one, X4 = X2 b24'/b22 about the CG (a
// real ratio). Its phase is not known, but the RAO magnitudes need only the relative phase.
struct Magnitudes {
  double sway, heave, roll;        // RAOs under the exact excitation
  double sway_x, heave_x, roll_x;  // |relative-motion excitation| / |exact|
};
Magnitudes Haskind(const study::BoxBarge& b, double omega) {
  const double rho = b.density_kgpm3, g = b.gravity_mps2, L = b.length_m;
  const hydro::SectionRadiation s = study::BoxBargeSection(b, omega);
  const hydro::SectionRadiation c = study::RollAboutHeight(s, b.kg_m - b.draft_m());
  study::BeamSeaExcitation exact;
  exact.sway_N = std::sqrt(rho * g * g * c.b22 / omega) * L;
  exact.heave_N = std::sqrt(rho * g * g * c.b33 / omega) * L;
  exact.roll_Nm = exact.sway_N * c.b24 / c.b22;
  const study::BeamSeaRao r = study::BoxBeamSeaResponse(b, omega, s, exact);
  const study::BeamSeaExcitation f = study::BoxBeamSeaExcitation(b, omega, s);
  return {std::abs(r.sway),
          std::abs(r.heave),
          std::abs(r.roll),
          std::abs(f.sway_N / exact.sway_N),
          std::abs(f.heave_N / exact.heave_N),
          std::abs(f.roll_Nm / exact.roll_Nm)};
}

TEST(BoxBeamSea, RelativeMotionExcitationIsTheExactOneInLongWaves) {
  // In long waves the relative-motion excitation (Froude–Krylov plus a u̇ + b u) tends to the
  // exact 2-D diffraction force (Haskind's relation on the solver's damping, which checks b22,
  // b33 and b24 of the solver at low frequency too): at T = 30 s within k (B + T) of each, one
  // unit of the first order where the two differ (the exact solution sees the wave's variation
  // across the section). Measured ratios: reference box sway 1.0013, heave 1.0000, roll 1.0024
  // (tolerance 0.0099); deeper barge 1.0016, 0.9999, 1.0164 (0.036).
  // At shorter waves they part, most in roll, where the single point of relative motion misses
  // the wave's variation across the beam: docs/seakeeping.md, printed by the NEMOH test below.
  for (const study::BoxBarge& b : {ReferenceBox(), DeeperBarge()}) {
    const double omega = Omega(30.0), k = omega * omega / b.gravity_mps2;
    const Magnitudes h = Haskind(b, omega);
    const double tol = k * (b.beam_m + b.draft_m());
    std::printf("beam %.0f m, T = 30 s: excitation ratios %.4f %.4f %.4f\n", b.beam_m, h.sway_x,
                h.heave_x, h.roll_x);
    EXPECT_NEAR(h.sway_x, 1.0, tol);
    EXPECT_NEAR(h.heave_x, 1.0, tol);
    EXPECT_NEAR(h.roll_x, 1.0, tol);
  }
}

TEST(BoxBeamSea, ExactTwoDimensionalExcitationGivesNemohsBeamSeaRaos) {
  // The independent reference: NEMOH's 3-D potential flow of the reference box in beam seas
  // (tests/data/potential_flow/box_barge_nemoh.csv, roll gyradius 0.7 m = 0.35 B, the same
  // draft and KG; no viscous roll damping). Under the exact 2-D excitation (Haskind above) the
  // strip RAOs meet it within 1.5 % from 3 to 12 s: measured at most 0.3 % in sway, 0.1 % in
  // heave and 1.1 % in roll (3 s; 0.6 % from 4 s on), what 3-D flow around the ends of a box
  // 4.5 beams long and NEMOH's mesh (its A24 and A44 converged to 1 %) leave. This checks the
  // solver's sway and roll coefficients, their transfer to the CG and the 2 × 2 system. The
  // relative-motion closed form (BoxBeamSeaRao) is printed beside it: its single point
  // overstates the excitation, roll most (docs/seakeeping.md).
  const Timeseries table = ReadTimeseriesCsv(std::string(TOWSIM_SOURCE_DIR) +
                                             "/tests/data/potential_flow/box_barge_nemoh.csv");
  const study::BoxBarge b = ReferenceBox();
  int rows = 0;
  for (size_t i = 0; i < table.rows(); ++i) {
    const double period = table["period_s"][i];
    if (period < 3.0 - 1e-9 || period > 12.0 + 1e-9) continue;
    ++rows;
    const double w = Omega(period);
    const Magnitudes e = Haskind(b, w);
    const study::BeamSeaRao r = study::BoxBeamSeaRao(b, w);
    const double sway = table["sway_rao_beam"][i], heave = table["heave_rao_beam"][i];
    const double roll = table["roll_rao_beam"][i];
    std::printf(
        "T %5.2f s: NEMOH / exact 2-D / relative motion: sway %.4f / %.4f / %.4f, heave"
        " %.4f / %.4f / %.4f, roll %.4f / %.4f / %.4f; excitation relative motion / exact"
        " %.3f %.3f %.3f\n",
        period, sway, e.sway, std::abs(r.sway), heave, e.heave, std::abs(r.heave), roll, e.roll,
        std::abs(r.roll), e.sway_x, e.heave_x, e.roll_x);
    SCOPED_TRACE("T = " + std::to_string(period));
    EXPECT_NEAR(e.sway, sway, 0.015 * sway);
    EXPECT_NEAR(e.heave, heave, 0.015 * heave);
    EXPECT_NEAR(e.roll, roll, 0.015 * roll);
  }
  EXPECT_GE(rows, 8) << "the table should cover 3-12 s";
}

TEST(BoxBeamSea, ReferenceShipTable) {
  // The table of docs/seakeeping.md ("Beam seas (closed form)"): amplitude to 5e-4, phase to
  // 0.05° as printed there.
  struct Row {
    double period_s, sway, sway_deg, heave, heave_deg, roll, roll_deg;
  };
  const Row rows[] = {
      {3.0, 0.9493, -91.99, 0.9739, -0.83, 1.8450, -91.60},
      {4.0, 0.9743, -90.34, 0.9942, -0.46, 1.3218, -90.30},
      {4.8, 0.9824, -90.11, 0.9981, -0.27, 1.1975, -90.10},
      {6.0, 0.9888, -90.03, 0.9997, -0.12, 1.1153, -90.03},
      {8.0, 0.9938, -90.01, 1.0001, -0.04, 1.0606, -90.01},
  };
  const study::BoxBarge b = ReferenceBox();
  for (const Row& row : rows) {
    const study::BeamSeaRao r = study::BoxBeamSeaRao(b, Omega(row.period_s));
    std::printf("| %.1f | %.4f | %.2f | %.4f | %.2f | %.4f | %.2f |\n", row.period_s,
                std::abs(r.sway), std::arg(r.sway) * kDeg, std::abs(r.heave),
                std::arg(r.heave) * kDeg, std::abs(r.roll), std::arg(r.roll) * kDeg);
    SCOPED_TRACE("T = " + std::to_string(row.period_s));
    EXPECT_NEAR(std::abs(r.sway), row.sway, 5e-4);
    EXPECT_NEAR(std::arg(r.sway) * kDeg, row.sway_deg, 0.05);
    EXPECT_NEAR(std::abs(r.heave), row.heave, 5e-4);
    EXPECT_NEAR(std::arg(r.heave) * kDeg, row.heave_deg, 0.05);
    EXPECT_NEAR(std::abs(r.roll), row.roll, 5e-4);
    EXPECT_NEAR(std::arg(r.roll) * kDeg, row.roll_deg, 0.05);
  }
}

TEST(BoxBeamSea, RefusesBadInput) {
  study::BoxBarge b = ReferenceBox();
  EXPECT_THROW(study::BoxBeamSeaRao(b, 0.0), std::invalid_argument);
  EXPECT_THROW(study::BoxBeamSeaRao(b, 1.0, hydro::SectionRadiation{}, 1.5), std::invalid_argument);
  EXPECT_THROW(study::BoxBeamSeaFroudeKrylov(b, -1.0), std::invalid_argument);
  b.kg_m = 3.0;  // GM_T < 0
  EXPECT_THROW(study::BoxRollNaturalPeriods(b), std::invalid_argument);
  b = ReferenceBox();
  b.beam_m = 0.0;
  EXPECT_THROW(study::BoxBargeSection(b, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace towsim
