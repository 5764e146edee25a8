// BodyMemoryTerm (engine/strip_memory.h): the memory wrench summed over the strips that share a
// kernel against the strip-by-strip sum it replaces, each strip's force the convolution of its
// own velocity history (hydro::RadiationMemory) acting where the 3-D kernel applies it; and the
// kernels BuildRadiationKernels makes against the section table they come from.
#include "towsim/engine/strip_memory.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "towsim/hydro/section_radiation.h"

namespace towsim {
namespace {

using hydro::RetardationKernel;

constexpr double kRho = 1025.0, kG = 9.80665, kDt = 0.01;

// A box of 12 strips, 6 m long, whose strips are given three kernels by hand: strips 0–4 the
// first (a group at five stations), strip 5 alone the second (a group at one station), strips
// 6–10 the first again, strip 11 the zero kernel (no radiation). The kernels are heave-type
// strip kernels of three drafts, and a sign-changing coupling, so that every term differs.
struct Fixture {
  hydro::StripBody body = [] {
    hydro::StripBodyDef d;
    d.shape = hydro::HullShape::kBox;
    d.length_m = 6.0;
    d.beam_m = 2.0;
    d.height_m = 1.5;
    d.strips = 12;
    // Solved at the kernels' calm heave, 0.35 m (the keel 0.4 m under the water): sway and
    // roll kernels need the body's sections.
    return hydro::StripBody::Create(d).WithSectionRadiation(0.35, kRho, kG);
  }();
  RadiationKernels kernels = [] {
    hydro::RetardationKernelSettings s;
    s.time_step_s = kDt;
    s.duration_s = 2.0;
    const auto strip = [&s](double draft) {
      return RetardationKernel::ForStripSection(2.0, draft, kRho, kG, s);
    };
    const auto signed_b = [](double w) { return (1.0 - 2.0 * w * w) * std::exp(-w * w) * 300.0; };
    const RetardationKernel zero = RetardationKernel::FromDamping([](double) { return 0.0; }, s);
    RadiationKernels k;
    k.kernels = {strip(0.4), strip(0.7), zero};
    k.sway = {strip(0.9), strip(0.3), zero};
    k.coupling = {RetardationKernel::FromDamping(signed_b, s, RetardationKernel::Sign::kAny),
                  strip(0.5), zero};
    k.roll = {strip(0.6), strip(0.8), zero};
    k.strip_kernel = {0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 2};
    k.calm_heave_z_m = 0.35;
    return k;
  }();
};

TEST(BodyMemoryTerm, IsTheSumOfTheStripsForcesWhereTheKernelAppliesThem) {
  // Expected: each strip's μ3 = K33 ∗ w, μ2 = K22 ∗ v_O + K24 ∗ p, μ4 = K24 ∗ v_O + K44 ∗ p
  // from its own history, the force −L μ3 along z_B at (x, 0, ·), −L μ2 along y_B at
  // (x, 0, z_O) with z_O = −0.35 m, −L μ4 about x_B, summed about the origin. The two differ
  // only in the order of the sums: to 1e-12 of the largest term, over 400 steps of random
  // velocities (the 201-sample kernels' window filled twice).
  Fixture f;
  const std::vector<hydro::Strip>& strips = f.body.strips();
  const std::size_t n = strips.size();
  BodyMemoryTerm term(f.body, f.kernels);
  ASSERT_TRUE(term.has_sway_roll());
  hydro::RadiationMemory w_hist(n, f.kernels.kernels[0].size(), kDt),
      v_hist(n, f.kernels.kernels[0].size(), kDt), p_hist(1, f.kernels.kernels[0].size(), kDt);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double z_O = -0.35;
  double worst = 0.0;
  for (int step = 0; step < 400; ++step) {
    hydro::StripRadiationIO* io = term.Exchange();
    ASSERT_EQ(io->relative_velocity.size(), n);
    ASSERT_EQ(io->sway_relative_velocity.size(), n);
    EXPECT_TRUE(io->force_per_length.empty());  // no per-strip forces: the wrench is the term's
    Eigen::Matrix<double, 6, 1> expected = Eigen::Matrix<double, 6, 1>::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(f.kernels.strip_kernel[i]);
      const double L = strips[i].length_m, x = strips[i].x_B;
      const double p24 = p_hist.Force(0, f.kernels.coupling[k]);
      const double p44 = p_hist.Force(0, f.kernels.roll[k]);
      const double mu3 = w_hist.Force(i, f.kernels.kernels[k]);
      const double mu2 = v_hist.Force(i, f.kernels.sway[k]) + p24;
      const double mu4 = v_hist.Force(i, f.kernels.coupling[k]) + p44;
      const Eigen::Vector3d F_z(0.0, 0.0, -L * mu3), F_y(0.0, -L * mu2, 0.0);
      expected.head<3>() += F_z + F_y;
      expected.tail<3>() += Eigen::Vector3d(x, 0.0, 0.0).cross(F_z) +
                            Eigen::Vector3d(x, 0.0, z_O).cross(F_y) +
                            Eigen::Vector3d(-L * mu4, 0.0, 0.0);
      scale = std::max(
          {scale, std::abs(L * mu3), std::abs(L * mu2 * (std::abs(x) + 1.0)), std::abs(L * mu4)});
    }
    const Eigen::Matrix<double, 6, 1> got = term.wrench_B();
    if (step > 0) {
      EXPECT_GT(scale, 0.0);
    }
    for (int c = 0; c < 6; ++c) {
      ASSERT_NEAR(got(c), expected(c), 1e-12 * scale + 1e-300) << "step " << step << ", " << c;
      worst = std::max(worst, std::abs(got(c) - expected(c)) / std::max(scale, 1e-300));
    }
    // The kernel's part: velocities for this step (the zero-kernel strip's too: it is ignored).
    std::vector<double> w(n), v(n);
    for (std::size_t i = 0; i < n; ++i) {
      w[i] = io->relative_velocity[i] = u(rng);
      v[i] = io->sway_relative_velocity[i] = u(rng);
    }
    const double p = io->roll_rate_radps = u(rng);
    term.Push();
    w_hist.Push(w);
    v_hist.Push(v);
    p_hist.Push(std::vector<double>{p});
  }
  std::printf("[measured] BodyMemoryTerm against the strip-by-strip sum: %.2e of the largest\n",
              worst);
}

TEST(BodyMemoryTerm, HeaveOnlyKernelsLeaveSwayAndRollToTheKernel) {
  // Without sway and roll kernels the exchange has no sway buffer (the 3-D kernel then radiates
  // sway and roll at sway_roll_frequency_radps) and the wrench has heave and pitch only.
  Fixture f;
  f.kernels.sway.clear();
  f.kernels.coupling.clear();
  f.kernels.roll.clear();
  BodyMemoryTerm term(f.body, f.kernels);
  EXPECT_FALSE(term.has_sway_roll());
  for (int step = 0; step < 5; ++step) {
    hydro::StripRadiationIO* io = term.Exchange();
    EXPECT_TRUE(io->sway_relative_velocity.empty());
    for (double& w : io->relative_velocity) w = 0.5;
    term.Push();
  }
  term.Exchange();
  const Eigen::Matrix<double, 6, 1> w = term.wrench_B();
  EXPECT_LT(w(2), 0.0);  // a rising hull: the memory force resists it
  EXPECT_EQ(w(0), 0.0);
  EXPECT_EQ(w(1), 0.0);
  EXPECT_EQ(w(3), 0.0);
  EXPECT_EQ(w(5), 0.0);
}

TEST(BodyMemoryTerm, BadKernelsAreRefused) {
  Fixture f;
  RadiationKernels k = f.kernels;
  k.strip_kernel.pop_back();
  EXPECT_THROW(BodyMemoryTerm(f.body, k), std::invalid_argument);
  k = f.kernels;
  k.strip_kernel[3] = 3;
  EXPECT_THROW(BodyMemoryTerm(f.body, k), std::invalid_argument);
  k = f.kernels;
  k.roll.pop_back();
  EXPECT_THROW(BodyMemoryTerm(f.body, k), std::invalid_argument);
  // Sway and roll kernels on a body without its solved sections (no calm waterline points).
  hydro::StripBodyDef bare = f.body.def();
  EXPECT_THROW(BodyMemoryTerm(hydro::StripBody::Create(bare), f.kernels), std::invalid_argument);
}

// The reference ship's box (9 × 2 × 2.09 m, 3867.97 kg) with its sections solved, in 9 strips.
hydro::StripBody ReferenceBox(double* heave_z) {
  hydro::StripBodyDef d;
  d.shape = hydro::HullShape::kBox;
  d.length_m = 9.0;
  d.beam_m = 2.0;
  d.height_m = 2.09;
  d.hull_center_B = {0.0, 0.245};
  d.strips = 9;
  const hydro::StripBody bare = hydro::StripBody::Create(d);
  *heave_z = bare.FloatingHeave(3867.97, kRho);
  return bare.WithSectionRadiation(*heave_z, kRho, kG);
}

TEST(BodyMemoryTerm, ASteadySideslipMeetsNoWaveDamping) {
  // A hull drifting sideways at a steady 0.2 m/s relative to the water makes no waves once the
  // start has passed: the memory force tends to b22(0) v = 0 (2-D sway damping vanishes as
  // ω → 0), where a constant b22(ω) resists the drift at every speed. After the 20 s kernel's
  // window has filled, the memory's sway force is what the kernel's truncation leaves,
  // ∫₀^{t_max} K22 dt = b22(0) − ∫_{t_max}^∞ K22 dt: below 1 % of the constant damping at the
  // reference encounter frequency 1.76 rad/s (measured 0.26 %).
  double heave_z = 0.0;
  const hydro::StripBody body = ReferenceBox(&heave_z);
  RadiationKernelBuild build;
  build.sway_roll = true;
  BodyMemoryTerm term(body, BuildRadiationKernels(body, heave_z, kRho, kG, build));
  const double v = 0.2;
  for (int step = 0; step < 2100; ++step) {
    hydro::StripRadiationIO* io = term.Exchange();
    for (double& s : io->sway_relative_velocity) s = v;
    term.Push();
  }
  term.Exchange();
  double constant = 0.0;  // Σ L b22(1.76) v
  const hydro::SectionRadiationTable table = hydro::SectionRadiationTable::Create(
      body.PiercingSectionsAt(heave_z, build.panels).contours[0], kRho, kG,
      {build.frequencies, 0.0});
  for (const hydro::Strip& s : body.strips()) constant += s.length_m * table.At(1.76).b22 * v;
  std::printf("[measured] steady sideslip: memory sway force %.4g N, constant b22 %.4g N\n",
              term.wrench_B()(1), -constant);
  EXPECT_GT(constant, 50.0);
  EXPECT_LT(std::abs(term.wrench_B()(1)), 0.01 * constant);
}

TEST(BuildRadiationKernels, TheKernelsGiveBackTheSectionsDamping) {
  // The reference ship's box section (2 m beam at 0.21 m draft): each kernel's back-transform
  // ∫₀^{t_max} K cos ωt dt against the table's b(ω) that BuildRadiationKernels transformed, at
  // the study's frequencies. Within 1 % of the largest |b| of that coefficient: the 20 s
  // truncation (b ≈ ρ B² ω at low ω leaves (2/π) ρ B²/(ω t_max²), at most 0.8 % of b33's peak
  // at 0.5 rad/s; measured at most 0.2 % from 0.8 rad/s up) and the trapezoid rule at
  // dt = 0.01 s.
  double heave_z = 0.0;
  const hydro::StripBody body = ReferenceBox(&heave_z);
  RadiationKernelBuild build;
  build.sway_roll = true;
  const RadiationKernels k = BuildRadiationKernels(body, heave_z, kRho, kG, build);
  ASSERT_EQ(k.kernels.size(), 2u);  // the box's one section and the zero kernel
  EXPECT_EQ(k.calm_heave_z_m, heave_z);
  for (int i : k.strip_kernel) EXPECT_EQ(i, 0);
  EXPECT_EQ(k.kernels[1].max_damping(), 0.0);
  const hydro::CalmPiercingSections sections = body.PiercingSectionsAt(heave_z, build.panels);
  const hydro::SectionRadiationTable table = hydro::SectionRadiationTable::Create(
      sections.contours[0], kRho, kG, {build.frequencies, 0.0});
  const struct {
    const char* name;
    const RetardationKernel& kernel;
    double (*b)(const hydro::SectionRadiation&);
  } rows[] = {{"b33", k.kernels[0], [](const hydro::SectionRadiation& r) { return r.b33; }},
              {"b22", k.sway[0], [](const hydro::SectionRadiation& r) { return r.b22; }},
              {"b24", k.coupling[0], [](const hydro::SectionRadiation& r) { return r.b24; }},
              {"b44", k.roll[0], [](const hydro::SectionRadiation& r) { return r.b44; }}};
  for (const auto& row : rows) {
    for (double w : {0.8, 1.3, 1.76, 2.1, 3.0, 4.0}) {
      const double b = row.b(table.At(w));
      std::printf("[measured] %s at %.2f rad/s: kernel %.5g, table %.5g\n", row.name, w,
                  row.kernel.DampingAt(w), b);
      EXPECT_NEAR(row.kernel.DampingAt(w), b, 0.01 * row.kernel.max_damping())
          << row.name << " at " << w;
    }
  }
}

}  // namespace
}  // namespace towsim
