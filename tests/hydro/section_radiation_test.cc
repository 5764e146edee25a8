// The 2-D section radiation solver (hydro/section_radiation.h) against answers it does not share
// code with: the exponential integral's definition, the semicircle's exact infinite-frequency
// added mass, causality (Kramers–Kronig between its own a(ω) and b(ω)), and the independent
// multipole and eigenfunction solutions of tests/hydro/section_reference.h.
#include "towsim/hydro/section_radiation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "section_reference.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/radiation_memory.h"
#include "towsim/hydro/sections.h"

namespace towsim::hydro {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;
constexpr double kInf = std::numeric_limits<double>::infinity();
using Complex = std::complex<double>;

// E1(t) = ∫_1^∞ e^{−t s}/s ds for Re t > 0, by the trapezoid rule in s = e^u on a fine grid.
Complex E1ByQuadrature(Complex t) {
  Complex sum = 0.0;
  const double du = 1e-4;
  for (double u = 0.5 * du; u < 40.0; u += du) {
    const double s = std::exp(u);
    const Complex f = std::exp(-t * s);
    sum += f * du;
    if (std::abs(f) < 1e-18) break;
  }
  return sum;
}

TEST(SectionRadiation, ExponentialIntegralMatchesItsDefinition) {
  // Series (|t| <= 8) and continued fraction (|t| > 8) both, in the right half plane where the
  // defining integral converges; 1e-7 is the quadrature's own error.
  for (Complex t : {Complex(0.3, 0.1), Complex(2.0, -1.5), Complex(0.05, 3.0), Complex(9.0, 4.0),
                    Complex(0.5, 12.0)}) {
    const Complex e = ExponentialIntegralE1(t), q = E1ByQuadrature(t);
    EXPECT_NEAR(e.real(), q.real(), 1e-7 * std::max(1.0, std::abs(q))) << t;
    EXPECT_NEAR(e.imag(), q.imag(), 1e-7 * std::max(1.0, std::abs(q))) << t;
  }
  // Left half plane: E1(−x ± i0) = −Ei(x) ∓ iπ; Ei(1) = 1.8951178163559368 (Abramowitz &
  // Stegun 5.1.2, table 5.1), Ei(10) = 2492.2289762418777 (A&S table 5.1).
  const Complex e1 = ExponentialIntegralE1(Complex(-1.0, 0.0));
  EXPECT_NEAR(e1.real(), -1.8951178163559368, 1e-12);
  EXPECT_NEAR(e1.imag(), -kPi, 1e-12);
  const Complex e10 = ExponentialIntegralE1(Complex(-10.0, 0.0));
  EXPECT_NEAR(e10.real(), -2492.2289762418777, 1e-8 * 2492.0);
  // The regions meet continuously (e^t E1, relative 1e-9 but where said): the series and the
  // continued fraction at |t| = 2, the continued fraction and the series at 135° (|t| up to 20),
  // the series and the asymptotic series at |t| = 20 near the negative axis.
  const auto scaled = [](Complex t) { return ExponentialIntegralE1(t) * std::exp(t); };
  const auto continuous = [&](Complex a, Complex b, double tolerance = 1e-9) {
    EXPECT_NEAR(std::abs(scaled(a) - scaled(b)), 0.0, tolerance * std::abs(scaled(a))) << a << b;
  };
  for (double deg = -180.0; deg <= 180.0; deg += 15.0) {
    continuous(std::polar(2.0 - 1e-12, deg * kPi / 180), std::polar(2.0 + 1e-12, deg * kPi / 180));
  }
  for (double r : {3.0, 8.0, 19.0}) {
    continuous(std::polar(r, 0.75 * kPi - 1e-13), std::polar(r, 0.75 * kPi + 1e-13));
  }
  for (double deg = 140.0; deg <= 180.0; deg += 10.0) {
    // The asymptotic series' truncation, about e^{−|t|} √(2π|t|) = 2.3e-8 at |t| = 20, and on
    // the axis the −iπ e^t it omits (6.5e-9 against |e^t E1| = 0.05).
    continuous(std::polar(20.0 - 1e-11, deg * kPi / 180), std::polar(20.0 + 1e-11, deg * kPi / 180),
               2e-7);
  }
  // Across the cut: continuity from above.
  const Complex above = ExponentialIntegralE1(Complex(-3.0, 1e-9));
  const Complex on = ExponentialIntegralE1(Complex(-3.0, 0.0));
  EXPECT_NEAR(above.real(), on.real(), 1e-7);
  EXPECT_NEAR(above.imag(), on.imag(), 1e-7);
}

Section Semicircle(double r) { return {SectionShape::kEllipse, 2.0 * r, 2.0 * r}; }

SectionRadiation Extrapolated(const Section& s, double waterline, double omega) {
  return ExtrapolatedSectionRadiation(ImmersedHalfContour(s, waterline, kDefaultSectionPanels),
                                      omega, kRho, kG);
}

TEST(SectionRadiation, SemicircleHeavesWithHalfTheCircleAddedMassAtInfiniteFrequency) {
  // With φ = 0 on the surface the heaving semicircle is half of a circle translating in an
  // unbounded fluid: a33∞ = ρ π R² / 2 exactly (Lamb, Hydrodynamics §68). A single solve is
  // first-order accurate (0.34/N relative); the extrapolated one within 0.1 %.
  const double r = 1.3;
  const double exact = kRho * kPi * r * r / 2.0;
  const SectionRadiation x = Extrapolated(Semicircle(r), 0.0, kInf);
  EXPECT_NEAR(x.a33, exact, 1e-3 * exact);
  // Roll about the centre of a circle: every pressure acts through it; the inscribed polygon
  // leaves 6e-5 of ρπR⁴/2.
  EXPECT_NEAR(x.a44, 0.0, 1e-4 * exact * r * r);
  const SectionRadiation single =
      SolveSectionRadiation(ImmersedHalfContour(Semicircle(r), 0.0, 40), kInf, kRho, kG);
  EXPECT_NEAR(single.a33, exact, 0.02 * exact);
  EXPECT_GT(std::abs(single.a33 - exact), std::abs(x.a33 - exact));
}

// Relative differences, for the failure messages.
double Rel(double got, double want) { return (got - want) / want; }

TEST(SectionRadiation, SemicircleAgreesWithUrsellsMultipoles) {
  // Heave and sway of a floating semicircle against Ursell's multipole expansion (1949; written
  // independently in section_reference.cc: no panels, no Green-function integral), deep water,
  // ω²R/g from 0.25 to 2 — the range of ship sections in waves of 2–12 s. Tolerance 3 % (the
  // issue's); measured ≤ 0.07 % in added mass, ≤ 0.7 % in damping (at ω²R/g = 2, where b33 is
  // small and falling).
  const double r = 1.0;
  for (double xi : {0.25, 0.5, 1.0, 1.5, 2.0}) {
    SCOPED_TRACE("w^2 R/g = " + std::to_string(xi));
    const double w = std::sqrt(xi * kG / r);
    const test_reference::SectionCoefficients ref =
        test_reference::SemicircleUrsell(r, w, kRho, kG);
    const SectionRadiation x = Extrapolated(Semicircle(r), 0.0, w);
    EXPECT_NEAR(x.a33, ref.a33, 0.03 * ref.a33) << Rel(x.a33, ref.a33);
    EXPECT_NEAR(x.b33, ref.b33, 0.03 * ref.b33) << Rel(x.b33, ref.b33);
    EXPECT_NEAR(x.a22, ref.a22, 0.03 * ref.a22) << Rel(x.a22, ref.a22);
    EXPECT_NEAR(x.b22, ref.b22, 0.03 * ref.b22) << Rel(x.b22, ref.b22);
  }
}

TEST(SectionRadiation, RectanglesAgreeWithMatchedEigenfunctions) {
  // Rectangles of B/T = 2 to 10 against the matched-eigenfunction solution of
  // section_reference.cc (Black, Mei & Bray 1971; Zheng, You & Shen 2004; the keel corner's
  // singularity carried by Gegenbauer functions after Porter & Evans 1995), at a depth where it is
  // the deep-water answer to 0.1 %. Every coefficient of sway, heave, roll about the waterline
  // centre and their coupling, at ω²B/2g = 0.25–1.5 (below the first irregular frequency, 1.71 for
  // B/T = 2). Tolerance 3 % (the issue's); measured ≤ 0.5 % but for b44 of B/T = 4 at 1.5 (1.6 %).
  const double beam = 2.0;
  struct Case {
    double beam_to_draft;
    std::vector<double> frequencies;  // ω²B/2g
  };
  for (const Case& c : {Case{2.0, {0.25, 0.5, 1.0, 1.5}}, Case{4.0, {0.25, 0.5, 1.0, 1.5}},
                        Case{6.0, {0.5}}, Case{8.0, {0.5}}, Case{10.0, {0.25, 0.5, 1.0, 1.5}}}) {
    const double draft = beam / c.beam_to_draft;
    const Section s{SectionShape::kRectangle, beam, 2.0 * draft};
    for (double nd : c.frequencies) {
      SCOPED_TRACE("B/T = " + std::to_string(c.beam_to_draft) +
                   ", w^2 B/2g = " + std::to_string(nd));
      const double w = std::sqrt(nd * 2.0 * kG / beam);
      const test_reference::SectionCoefficients ref =
          test_reference::RectangleDeepWater(beam, draft, w, kRho, kG);
      const SectionRadiation x = Extrapolated(s, 0.0, w);
      // Near-zero values (b44 of B/T = 4 passes through zero near ω²B/2g = 1.5) get a floor of
      // 0.1 % of their kind's scale ρ b^n (×ω for damping), b = B/2, n = 2, 3, 4 for the
      // translations, the coupling and roll.
      const double b = 0.5 * beam;
      const double s2 = kRho * b * b, s3 = s2 * b, s4 = s3 * b;
      struct Pair {
        double got, want, scale;
      };
      for (const Pair& p :
           {Pair{x.a22, ref.a22, s2}, Pair{x.b22, ref.b22, s2 * w}, Pair{x.a33, ref.a33, s2},
            Pair{x.b33, ref.b33, s2 * w}, Pair{x.a44, ref.a44, s4}, Pair{x.b44, ref.b44, s4 * w},
            Pair{x.a24, ref.a24, s3}, Pair{x.b24, ref.b24, s3 * w}}) {
        EXPECT_NEAR(p.got, p.want, 0.03 * std::abs(p.want) + 1e-3 * p.scale) << Rel(p.got, p.want);
      }
    }
  }
}

TEST(SectionRadiation, AddedMassAndDampingObeyKramersKronig) {
  // Causality ties a(ω) to b(ω): a(ω) − a∞ = −(1/ω) ∫ K(t) sin ωt dt with
  // K(t) = (2/π) ∫ b cos ωt dω (radiation_memory.h). The solver computes a and b separately from
  // one potential, so the relation checks its radiation condition and its infinite-frequency
  // limit. Heave of the reference ship's section (B = 2 m, T = 0.21 m) and of a rectangle with
  // B/T = 2; within 3 % of a(ω) − a∞ plus 1 % of a∞ (the table's linear interpolation and the
  // tail beyond ω_max, which the kernel integrates).
  for (const auto& [beam, height, draft] :
       {std::array<double, 3>{2.0, 2.09, 0.2096}, std::array<double, 3>{2.0, 2.0, 1.0}}) {
    const Section s{SectionShape::kRectangle, beam, height};
    const double h = draft - 0.5 * height;
    const SectionRadiationTable table = SectionRadiationTable::Create(
        ImmersedHalfContour(s, h, kDefaultSectionPanels), kRho, kG, {64, 0.0});
    RetardationKernelSettings ks;
    ks.time_step_s = 0.01;
    ks.duration_s = 40.0;
    const RetardationKernel k =
        RetardationKernel::FromDamping([&](double w) { return table.At(w).b33; }, ks);
    const double a_inf = table.Infinite().a33;
    for (double w : {0.8, 1.3, 2.0, 3.0}) {
      SCOPED_TRACE("B/T = " + std::to_string(beam / draft) + ", w = " + std::to_string(w));
      const double da = table.At(w).a33 - a_inf;
      EXPECT_NEAR(k.AddedMassChangeAt(w), da, 0.03 * std::abs(da) + 0.01 * a_inf);
    }
  }
}

TEST(SectionRadiation, TabulatedBoxSectionIsTheRectangle) {
  // A tabulated section of constant breadth is cut into the rectangle's panels exactly, so a
  // mesh box and the parametric box get the same coefficients.
  std::array<double, kTabulatedLevels> breadth;
  breadth.fill(2.0);
  const Section tab = TabulatedSection(2.09, breadth);
  const Section rect{SectionShape::kRectangle, 2.0, 2.09};
  const SectionContour a = ImmersedHalfContour(tab, -0.8, 24);
  const SectionContour b = ImmersedHalfContour(rect, -0.8, 24);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_NEAR((a.nodes[i] - b.nodes[i]).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(a.area_m2, 2.0 * (2.09 / 2 - 0.8), 1e-12);
}

TEST(SectionRadiation, RejectsBadInput) {
  const Section rect{SectionShape::kRectangle, 2.0, 1.0};
  EXPECT_THROW(ImmersedHalfContour(rect, 0.6, 24), std::invalid_argument);   // dry
  EXPECT_THROW(ImmersedHalfContour(rect, -0.6, 24), std::invalid_argument);  // submerged
  EXPECT_THROW(ImmersedHalfContour(rect, 0.0, 3), std::invalid_argument);
  const SectionContour c = ImmersedHalfContour(rect, 0.0, 24);
  EXPECT_THROW(SolveSectionRadiation(c, 0.0, kRho, kG), std::invalid_argument);
  EXPECT_THROW(SolveSectionRadiation(c, 1.0, -1.0, kG), std::invalid_argument);
  const std::vector<Eigen::Vector2d> off_axis = {{0.1, -1.0}, {1.0, 0.0}};
  EXPECT_THROW(HalfContourFromPoints(off_axis, 24), std::invalid_argument);
}

}  // namespace
}  // namespace towsim::hydro
