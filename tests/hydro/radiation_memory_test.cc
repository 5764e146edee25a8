// Retardation kernels and the memory convolution against closed forms and independent
// frequency-domain computations.
#include "towsim/hydro/radiation_memory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/sections.h"

namespace towsim::hydro {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;
constexpr double kBeam = 2.5;

// Bound on the kernel's quadrature error for every t (hydro/radiation_memory.h): the
// piecewise-linear interpolant of b misses it by at most dω²/8 |b''| per unit ω, so
// |ΔK| <= (2/π) (dω²/8) ∫₀^Ω |b''| dω. ∫|b''| is the total variation of b', summed here from
// second differences on a grid 10x finer than the kernel's.
double QuadratureBound(const std::function<double(double)>& b, const RetardationKernel& k) {
  const double h = 0.1 * k.frequency_step_radps();
  const int n = static_cast<int>(std::ceil(k.cutoff_radps() / h));
  double variation = 0.0;
  for (int i = 1; i < n; ++i) {
    const double w = i * h;
    variation += std::abs(b(w + h) - 2.0 * b(w) + b(w - h)) / h;
  }
  const double dw = k.frequency_step_radps();
  return (2.0 / kPi) * dw * dw / 8.0 * variation;
}

// Dawson's integral F(x) = e^{−x²} ∫₀ˣ e^{y²} dy by its Maclaurin series
// Σ (−1)ⁿ 2ⁿ x^{2n+1} / (1·3·…·(2n+1)) (Abramowitz & Stegun 7.1.15 with erfi), which converges
// for every x; for x <= 3 the largest term is below 1e3, so rounding stays below 1e-12.
double Dawson(double x) {
  double term = x, sum = x;
  for (int n = 1; n < 200; ++n) {
    term *= -2.0 * x * x / (2.0 * n + 1.0);
    sum += term;
    if (std::abs(term) < 1e-18 * std::abs(sum)) break;
  }
  return sum;
}

// Added-mass change from the damping alone, by the frequency-domain Kramers–Kronig relation
// a(ω) − a∞ = (2/π) PV ∫₀^∞ b(ν)/(ν² − ω²) dν. The pole is removed by subtracting b(ω):
// ∫₀^Λ (b(ν) − b(ω))/(ν² − ω²) dν + b(ω) ln((Λ − ω)/(Λ + ω))/(2ω), midpoint rule with step h;
// above Λ = 40 rad/s the strip damping is below 1e-30 of its peak and is dropped. The midpoint
// error h²/24 ∫|f''| is below 1e-4 of the result for h = 1e-3 rad/s.
double AddedMassChangeFromDamping(const std::function<double(double)>& b, double omega) {
  const double lambda = 40.0, h = 1e-3;
  const int n = static_cast<int>(lambda / h);
  const double b_w = b(omega);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double nu = (i + 0.5) * h;
    sum += (b(nu) - b_w) / (nu * nu - omega * omega);
  }
  const double pole = b_w * std::log((lambda - omega) / (lambda + omega)) / (2.0 * omega);
  return (2.0 / kPi) * (sum * h + pole);
}

// Strip heave damping of hydro/sections.h for beam kBeam and draft T.
std::function<double(double)> StripDamping(double draft_m) {
  return
      [draft_m](double w) { return HeaveRadiationDampingPerLength(kBeam, draft_m, w, kRho, kG); };
}

// The strip kernel's long-time tail, from the damping's two non-smooth points by integrating
// ∫₀^∞ b cos ωt dω by parts three times: K(t) ≈ (2/π) [−b'(0)/t² + J sin(ω_c t)/t³] + O(t⁻⁴).
// For ω → 0, Ā ≈ k B, so b ≈ ρ g² (ω² B/g)²/ω³ = ρ B² ω: b'(0) = ρ B². At ω_c, where k B/2 reaches
// π/2 and sin(min(kB/2, π/2)) stops growing, b' is continuous but b'' jumps by
// J = ρ g² 4 e^{−2 k_c T}/ω_c³ · 2 (ω_c B/g)² = 8 ρ B² e^{−2π T/B}/ω_c (k_c = π/B).
struct StripTail {
  double c = 0.0;        // (2/π) ρ B²
  double j = 0.0;        // (2/π) J
  double omega_c = 0.0;  // √(π g/B)
  double At(double t) const { return -c / (t * t) + j * std::sin(omega_c * t) / (t * t * t); }
};

StripTail TailOf(double draft_m) {
  StripTail tail;
  tail.omega_c = std::sqrt(kPi * kG / kBeam);
  tail.c = 2.0 / kPi * kRho * kBeam * kBeam;
  tail.j = 2.0 / kPi * 8.0 * kRho * kBeam * kBeam * std::exp(-2.0 * kPi * draft_m / kBeam) /
           tail.omega_c;
  return tail;
}

// The O(t⁻⁴) rest of the tail, as a fraction of the leading term c/t² at t_max = 20 s (it
// falls like t⁻² relative to it; TailFollowsTheTwoTermAsymptote checks it).
constexpr double kTailRest = 0.02;

// Truncating K at T = t_max changes the back-transforms by −∫_T^∞ K(t) {cos, sin}(ωt) dt
// (AddedMassChangeAt: that over ω). Term by term: |∫_T^∞ cos(ωt)/t² dt| <= 1/(ωT²) +
// (2/ω) ∫_T^∞ dt/t³ = 2/(ωT²) by parts (the same for sin); |∫_T^∞ sin(ω_c t) cos(ωt)/t³ dt|
// <= 1/(2T²); and a rest below kTailRest c T²/t⁴ integrates to kTailRest c/(3T).
double TruncationBound(const StripTail& tail, double omega, double t_max) {
  const double t2 = t_max * t_max;
  return 2.0 * tail.c / (omega * t2) + tail.j / (2.0 * t2) + kTailRest * tail.c / (3.0 * t_max);
}

// Error of DampingAt/AddedMassChangeAt beyond truncation: the kernel's quadrature error ΔK
// integrated over [0, t_max].
double KernelErrorInTransforms(const std::function<double(double)>& b, const RetardationKernel& k) {
  return QuadratureBound(b, k) * k.duration_s();
}

// Expects f to throw std::invalid_argument whose message contains `part`.
void ExpectInvalidArgument(const std::function<void()>& f, const std::string& part) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    return;
  }
  ADD_FAILURE() << "no std::invalid_argument; expected one saying \"" << part << "\"";
}

TEST(RetardationKernel, GaussianDampingGivesGaussianKernel) {
  // b(ω) = e^{−aω²}: K(t) = (2/π) ∫₀^∞ e^{−aω²} cos ωt dω = (2/π) (1/2) √(π/a) e^{−t²/(4a)}
  // = e^{−t²/(4a)}/√(πa) (the Gaussian's Fourier transform).
  const double a = 1.0;
  const auto b = [a](double w) { return std::exp(-a * w * w); };
  RetardationKernelSettings s;
  s.time_step_s = 0.01;
  s.duration_s = 15.0;  // K(15 s) = e^{−56}/√π: the truncation is below rounding
  const RetardationKernel k = RetardationKernel::FromDamping(b, s);
  ASSERT_EQ(k.size(), 1501u);  // ceil(15/0.01) + 1
  EXPECT_FALSE(k.cutoff_capped());
  // Cut-off where e^{−aΩ²} = 1e-9 (max b = 1 at ω = 0): Ω = √(ln 1e9 / a), within one step.
  EXPECT_NEAR(k.cutoff_radps(), std::sqrt(std::log(1e9) / a), k.frequency_step_radps());
  // Tolerance: the quadrature bound plus the dropped tail (2/π) ∫_Ω^∞ e^{−aω²} dω <=
  // (2/π) e^{−aΩ²}/(2aΩ).
  const double omega_c = k.cutoff_radps();
  const double tol = QuadratureBound(b, k) + (2.0 / kPi) * b(omega_c) / (2.0 * a * omega_c);
  for (std::size_t j = 0; j < k.size(); j += 7) {
    const double t = 0.01 * static_cast<double>(j);
    EXPECT_NEAR(k.samples()[j], std::exp(-t * t / (4.0 * a)) / std::sqrt(kPi * a), tol)
        << "t = " << t;
  }

  // Back-transforms. ∫₀^∞ K cos ωt dt = b(ω) = e^{−aω²}; and
  // a(ω) − a∞ = −(1/ω) ∫₀^∞ e^{−t²/(4a)} sin ωt dt/√(πa) = −2 F(ω√a)/(ω√π), F Dawson's integral
  // (∫₀^∞ e^{−αt²} sin ωt dt = F(ω/(2√α))/√α). Errors: the kernel's error integrated over t_max;
  // the trapezoid rule's aliasing (b at 2π/dt − ω, nil) for the even cosine integrand; for the
  // sine integrand f = K sin ωt, Euler–Maclaurin's (dt²/12) f'(0) = (dt²/12) K(0) ω, i.e.
  // (dt²/12) K(0) in a(ω).
  const double tol_b = tol * k.duration_s() + 1e-12;
  const double tol_a = tol * k.duration_s() + 0.01 * 0.01 / 12.0 * k.samples()[0];
  for (double w = 0.25; w <= 3.0; w += 0.25) {
    EXPECT_NEAR(k.DampingAt(w), b(w), tol_b) << "ω = " << w;
    EXPECT_NEAR(k.AddedMassChangeAt(w), -2.0 * Dawson(w * std::sqrt(a)) / (w * std::sqrt(kPi)),
                tol_a)
        << "ω = " << w;
  }
}

TEST(RetardationKernel, QuadraticGaussianDampingMatchesItsTransform) {
  // b(ω) = ω² e^{−ω²} = −∂²/∂t² of the Gaussian's integrand cos ωt, so
  // K(t) = −(d²/dt²) e^{−t²/4}/√π = (1/2 − t²/4) e^{−t²/4}/√π.
  const auto b = [](double w) { return w * w * std::exp(-w * w); };
  RetardationKernelSettings s;
  s.duration_s = 12.0;  // K(12 s) ~ 36 e^{−36}: nil
  const RetardationKernel k = RetardationKernel::FromDamping(b, s);
  const double tol = QuadratureBound(b, k) + 1e-9 * (2.0 / kPi);  // + the tail above Ω (< 1e-9)
  for (std::size_t j = 0; j < k.size(); j += 5) {
    const double t = s.time_step_s * static_cast<double>(j);
    EXPECT_NEAR(k.samples()[j], (0.5 - 0.25 * t * t) * std::exp(-0.25 * t * t) / std::sqrt(kPi),
                tol)
        << "t = " << t;
  }
}

TEST(RetardationKernel, CouplingDampingOfEitherSignMatchesItsTransform) {
  // A coupling term such as b24 changes sign with ω. b(ω) = (1 − 2ω²) e^{−ω²}, negative above
  // ω = 1/√2, is the Gaussian's damping less twice the quadratic one (the two tests above), so
  // K(t) = e^{−t²/4}/√π − 2 (1/2 − t²/4) e^{−t²/4}/√π = t² e^{−t²/4}/(2√π): the
  // difference of their closed forms. Tolerance: the quadrature bound on this b plus the
  // dropped tail above Ω (|b| < 1e-9 there, as above).
  const auto b = [](double w) { return (1.0 - 2.0 * w * w) * std::exp(-w * w); };
  RetardationKernelSettings s;
  s.duration_s = 12.0;
  const RetardationKernel k =
      RetardationKernel::FromDamping(b, s, RetardationKernel::Sign::kAny);
  EXPECT_FALSE(k.cutoff_capped());
  EXPECT_DOUBLE_EQ(k.max_damping(), 1.0);  // |b| largest at ω = 0
  const double tol = QuadratureBound(b, k) + 1e-9 * (2.0 / kPi);
  for (std::size_t j = 0; j < k.size(); j += 5) {
    const double t = s.time_step_s * static_cast<double>(j);
    EXPECT_NEAR(k.samples()[j], t * t * std::exp(-0.25 * t * t) / (2.0 * std::sqrt(kPi)), tol)
        << "t = " << t;
  }
  // The back-transform gives the negative damping back (the tolerance as in
  // GaussianDampingGivesGaussianKernel's).
  EXPECT_LT(k.DampingAt(1.5), 0.0);
  for (double w = 0.25; w <= 3.0; w += 0.25) {
    EXPECT_NEAR(k.DampingAt(w), b(w), tol * k.duration_s() + 1e-12) << "ω = " << w;
  }
  // A diagonal damping may not be negative: the default refuses the same b.
  ExpectInvalidArgument([&] { RetardationKernel::FromDamping(b, s); }, "must be finite and >= 0");
}

TEST(RetardationKernel, PiecewiseLinearDampingIsIntegratedExactly) {
  // b(ω) = 2 + ω never decays, so the quadrature stops at the cap Ω = 5 rad/s. A linear b is its
  // own interpolant, so the only error is rounding. Closed form:
  // (2/π) ∫₀^Ω (2 + ω) cos ωt dω = (2/π) [(2 + Ω) sin Ωt/t + (cos Ωt − 1)/t²], and
  // (2/π) (2Ω + Ω²/2) at t = 0.
  const auto b = [](double w) { return 2.0 + w; };
  RetardationKernelSettings s;
  s.duration_s = 10.0;
  s.max_cutoff_radps = 5.0;
  const RetardationKernel k = RetardationKernel::FromDamping(b, s);
  EXPECT_TRUE(k.cutoff_capped());
  EXPECT_DOUBLE_EQ(k.cutoff_radps(), 5.0);
  const double omega = 5.0;
  EXPECT_NEAR(k.samples()[0], (2.0 / kPi) * (2.0 * omega + 0.5 * omega * omega), 1e-12);
  // Rounding: about 1e3 terms of size <= 7 dω with the recurrence's 1e-14 relative drift.
  for (std::size_t j = 1; j < k.size(); ++j) {
    const double t = s.time_step_s * static_cast<double>(j);
    const double expected = (2.0 / kPi) * ((2.0 + omega) * std::sin(omega * t) / t +
                                           (std::cos(omega * t) - 1.0) / (t * t));
    ASSERT_NEAR(k.samples()[j], expected, 1e-11) << "t = " << t;
  }
}

TEST(RetardationKernel, StripCutoffIsWhereDampingHasDecayed) {
  // The documented rule: Ω is the first grid frequency after the last b >= 1e-9 max b.
  for (double draft : {0.3, 0.6, 1.0}) {
    const auto b = StripDamping(draft);
    const RetardationKernel k = RetardationKernel::ForStripSection(kBeam, draft, kRho, kG);
    EXPECT_FALSE(k.cutoff_capped());
    const double floor_b = 1e-9 * k.max_damping();
    EXPECT_LT(b(k.cutoff_radps()), floor_b) << "T = " << draft;
    EXPECT_GE(b(k.cutoff_radps() - k.frequency_step_radps()), floor_b) << "T = " << draft;
    // For large ω, Ā = 2 e^{−kT}: b ≈ 4ρg² e^{−2ω²T/g}/ω³ falls monotonically, so nothing above
    // Ω exceeds the floor either.
    for (double w = k.cutoff_radps(); w < 60.0; w += 0.5) EXPECT_LT(b(w), floor_b);
  }
}

TEST(RetardationKernel, TailFollowsTheTwoTermAsymptote) {
  // K(t) against StripTail at 15 s and at t_max = 20 s (default settings); the rest is O(t⁻⁴),
  // allowed kTailRest of the leading term at 20 s and (20/t)² times that earlier. Without the
  // kink's term the T = 0.3 m kernel would miss by 4 % at 20 s and 6 % at 15 s.
  for (double draft : {0.3, 0.6, 1.0}) {
    const RetardationKernel k = RetardationKernel::ForStripSection(kBeam, draft, kRho, kG);
    const StripTail tail = TailOf(draft);
    ASSERT_EQ(k.size(), 2001u);
    for (std::size_t j : {1500u, 2000u}) {
      const double t = k.time_step_s() * static_cast<double>(j);
      const double allowed = kTailRest * (400.0 / (t * t)) * tail.c / (t * t);
      EXPECT_NEAR(k.samples()[j], tail.At(t), allowed) << "T = " << draft << ", t = " << t;
    }
  }
}

TEST(RetardationKernel, StripKernelReproducesTheStripDamping) {
  // Back-transform of the strip kernel (default settings: 20 s at 0.01 s) against
  // HeaveRadiationDampingPerLength itself over 0.5–6 rad/s, and its Kramers–Kronig added mass
  // against the frequency-domain Kramers–Kronig integral of the same damping. Tolerances: the
  // truncation bound (TruncationBound; over ω for the added mass), the kernel's quadrature
  // error, for a(ω) the trapezoid's (dt²/12) K(0) and 1e-4 for the independent integral.
  for (double draft : {0.3, 0.6, 1.0}) {
    const auto b = StripDamping(draft);
    const RetardationKernel k = RetardationKernel::ForStripSection(kBeam, draft, kRho, kG);
    const double t_max = k.duration_s();
    ASSERT_DOUBLE_EQ(t_max, 20.0);
    const double kernel_error = KernelErrorInTransforms(b, k);
    const StripTail tail = TailOf(draft);
    for (double w = 0.5; w <= 6.0; w += 0.25) {
      const double tol_b = TruncationBound(tail, w, t_max) + kernel_error;
      EXPECT_NEAR(k.DampingAt(w), b(w), tol_b) << "T = " << draft << ", ω = " << w;
      const double a_kk = AddedMassChangeFromDamping(b, w);
      const double tol_a = tol_b / w + k.time_step_s() * k.time_step_s() / 12.0 * k.samples()[0] +
                           1e-4 * std::abs(a_kk);
      EXPECT_NEAR(k.AddedMassChangeAt(w), a_kk, tol_a) << "T = " << draft << ", ω = " << w;
    }
  }
}

TEST(RadiationMemory, SteadySinusoidGivesDampingAndAddedMassForces) {
  // μ(t) = ∫₀^{t_max} K(τ) cos ω(t − τ) dτ = cos ωt ∫K cos ωτ dτ + sin ωt ∫K sin ωτ dτ
  //      = B(ω) cos ωt − ω (A(ω) − A∞) sin ωt
  // once t > t_max (no zero history left in the window). With the trapezoid rule on the same
  // samples, B and A are exactly DampingAt and AddedMassChangeAt: the identity holds to rounding
  // (the cosines' arguments ω t_n differ from ω(t_n − t_j) + ω t_j by about 1e-14), so the
  // tolerance is 1e-12 of dt Σ|K_j|. Against b(ω) and the frequency-domain added mass the
  // tolerance is that of StripKernelReproducesTheStripDamping. Three channels, three drafts and
  // frequencies, through Forces.
  const double drafts[3] = {0.3, 0.6, 1.0};
  const double omegas[3] = {0.7, 1.9, 3.6};
  std::vector<RetardationKernel> kernels;
  for (double d : drafts) kernels.push_back(RetardationKernel::ForStripSection(kBeam, d, kRho, kG));
  const RetardationKernel* ptrs[3] = {&kernels[0], &kernels[1], &kernels[2]};
  const double dt = kernels[0].time_step_s();
  RadiationMemory memory(3, kernels[0].size(), dt);
  const std::size_t steps = kernels[0].size() + 400;
  double mu[3] = {0.0, 0.0, 0.0};
  for (std::size_t n = 0; n < steps; ++n) {
    const double t = dt * static_cast<double>(n);
    const double v[3] = {std::cos(omegas[0] * t), std::cos(omegas[1] * t), std::cos(omegas[2] * t)};
    memory.Push(v);
    if (n < kernels[0].size() || n % 50 != 0) continue;
    memory.Forces(ptrs, mu);
    for (int c = 0; c < 3; ++c) {
      const RetardationKernel& k = kernels[c];
      const double w = omegas[c];
      EXPECT_EQ(mu[c], memory.Force(c, k));
      double abs_sum = 0.0;
      for (double x : k.samples()) abs_sum += std::abs(x);
      const double discrete =
          k.DampingAt(w) * std::cos(w * t) - w * k.AddedMassChangeAt(w) * std::sin(w * t);
      EXPECT_NEAR(mu[c], discrete, 1e-12 * dt * abs_sum) << "channel " << c << ", t = " << t;

      const auto b = StripDamping(drafts[c]);
      const double kernel_error = KernelErrorInTransforms(b, k);
      const double a_kk = AddedMassChangeFromDamping(b, w);
      const double continuous = b(w) * std::cos(w * t) - w * a_kk * std::sin(w * t);
      const double tol_b = TruncationBound(TailOf(drafts[c]), w, k.duration_s()) + kernel_error;
      const double tol_a = tol_b / w + k.time_step_s() * k.time_step_s() / 12.0 * k.samples()[0] +
                           1e-4 * std::abs(a_kk);
      const double tol = tol_b + w * tol_a;
      EXPECT_NEAR(mu[c], continuous, tol) << "channel " << c << ", t = " << t;
    }
  }
}

TEST(RadiationMemory, UnitImpulseReturnsTheKernel) {
  // v = δ at step m0 (one sample of 1, else 0): the trapezoid sum picks K_j v_0 with weight dt
  // (dt/2 at j = 0 and j = n − 1), so μ after j further pushes is dt K_j exactly (products with
  // 0 add nothing; K_0 − K_0/2 is exact), and 0 once the impulse has left the window. The ring
  // has wrapped several times before the impulse (3n + 7 zero pushes) and channel 0 carries a
  // constant, so the test also sees that channels and ring positions do not mix.
  RetardationKernelSettings s;
  s.duration_s = 2.0;
  const RetardationKernel k = RetardationKernel::ForStripSection(kBeam, 0.6, kRho, kG, s);
  const std::size_t n = k.size();
  RadiationMemory memory(2, n, s.time_step_s);
  for (std::size_t i = 0; i < 3 * n + 7; ++i) memory.Push(std::vector<double>{1.0, 0.0});
  const double dt = s.time_step_s;
  for (std::size_t j = 0; j < n + 3; ++j) {
    memory.Push(std::vector<double>{1.0, j == 0 ? 1.0 : 0.0});
    double expected = 0.0;
    if (j < n) expected = (j == 0 || j == n - 1 ? 0.5 : 1.0) * k.samples()[j];
    EXPECT_EQ(memory.Force(1, k), dt * expected) << "j = " << j;
  }
  // Channel 0 (v ≡ 1 for longer than the kernel): the trapezoid integral of K, accumulated in
  // the same order as the history's four partial sums.
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t j = 0; j < n; ++j) acc[j % 4] += k.samples()[j];
  const double ends = 0.5 * (k.samples()[0] + k.samples()[n - 1]);
  EXPECT_EQ(memory.Force(0, k), dt * (((acc[0] + acc[1]) + (acc[2] + acc[3])) - ends));
}

TEST(RadiationMemory, ZeroHistoryGivesZero) {
  // Velocities before the first Push are zero, and so after Reset.
  const RetardationKernel k = RetardationKernel::ForStripSection(kBeam, 0.6, kRho, kG);
  RadiationMemory memory(4, k.size(), k.time_step_s());
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(memory.Force(c, k), 0.0);
  const double zeros[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 10; ++i) memory.Push(zeros);
  EXPECT_EQ(memory.Force(2, k), 0.0);
  const double v[4] = {1.0, -2.0, 3.0, 0.5};
  memory.Push(v);
  EXPECT_NE(memory.Force(2, k), 0.0);
  memory.Reset();
  EXPECT_EQ(memory.pushes(), 0u);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(memory.Force(c, k), 0.0);
}

TEST(RadiationMemory, SameInputGivesSameBitsWhateverTheRingPosition) {
  // Three histories fed the same velocities: a fresh one; one that had 123 other pushes and a
  // Reset; one that had 77 other pushes and then a full window of zeros, so its ring sits at
  // another position (77 mod n) while its window holds the same zeros. The sums run in kernel
  // order whatever the ring position, so all three agree bit for bit.
  RetardationKernelSettings s;
  s.duration_s = 3.0;
  const RetardationKernel k = RetardationKernel::ForStripSection(kBeam, 0.45, kRho, kG, s);
  RadiationMemory a(1, k.size(), s.time_step_s), b(1, k.size(), s.time_step_s),
      c(1, k.size(), s.time_step_s);
  for (int i = 0; i < 123; ++i) b.Push(std::vector<double>{std::sin(0.3 * i)});
  b.Reset();
  for (int i = 0; i < 77; ++i) c.Push(std::vector<double>{std::sin(0.7 * i)});
  for (std::size_t i = 0; i < k.size(); ++i) c.Push(std::vector<double>{0.0});
  for (int i = 0; i < 700; ++i) {
    const double v = std::sin(0.05 * i) + 0.3 * std::cos(0.31 * i);
    a.Push(std::vector<double>{v});
    b.Push(std::vector<double>{v});
    c.Push(std::vector<double>{v});
    ASSERT_EQ(a.Force(0, k), b.Force(0, k)) << "step " << i;
    ASSERT_EQ(a.Force(0, k), c.Force(0, k)) << "step " << i;
  }
}

TEST(RetardationKernel, BadArgumentsThrow) {
  const auto b = [](double w) { return std::exp(-w * w); };
  const auto build = [&](const RetardationKernelSettings& s) {
    return [&b, s] { RetardationKernel::FromDamping(b, s); };
  };
  RetardationKernelSettings s;
  s.time_step_s = 0.0;
  ExpectInvalidArgument(build(s), "time_step_s must be > 0 (got 0)");
  s.time_step_s = -0.01;
  ExpectInvalidArgument(build(s), "time_step_s must be > 0 (got -0.01");
  s = {};
  s.duration_s = 0.0;
  ExpectInvalidArgument(build(s), "duration_s must be > 0 (got 0)");
  s.duration_s = std::nan("");
  ExpectInvalidArgument(build(s), "duration_s must be > 0 (got nan)");
  s = {};
  s.cutoff_relative_threshold = 1.0;
  ExpectInvalidArgument(build(s), "cutoff_relative_threshold must be in (0, 1)");
  s = {};
  s.max_frequency_step_radps = 0.0;
  ExpectInvalidArgument(build(s), "max_frequency_step_radps must be > 0");
  s = {};
  s.max_cutoff_radps = -1.0;
  ExpectInvalidArgument(build(s), "max_cutoff_radps must be > 0");
  // Negative or non-finite damping: the message names the value and the frequency.
  ExpectInvalidArgument(
      [] { RetardationKernel::FromDamping([](double w) { return w < 2.0 ? 1.0 : -1.0; }); },
      "must be finite and >= 0, got -1 at ω = 2");
  ExpectInvalidArgument([] { RetardationKernel::FromDamping([](double) { return std::nan(""); }); },
                        "got nan at ω = 0");
  ExpectInvalidArgument([] { RetardationKernel::FromDamping({}); }, "no damping function");
  ExpectInvalidArgument([] { RetardationKernel::ForStripSection(0.0, 0.6, kRho, kG); },
                        "waterline beam must be > 0");
  ExpectInvalidArgument([] { RetardationKernel::ForStripSection(kBeam, -0.1, kRho, kG); },
                        "draft must be > 0");
  ExpectInvalidArgument([] { RetardationKernel::ForStripSection(kBeam, 0.6, 0.0, kG); },
                        "density must be > 0");
  ExpectInvalidArgument([] { RetardationKernel::ForStripSection(kBeam, 0.6, kRho, -kG); },
                        "gravity must be > 0");
  s = {};
  s.duration_s = 1.0;
  const RetardationKernel k = RetardationKernel::FromDamping(b, s);
  ExpectInvalidArgument([&] { k.AddedMassChangeAt(0.0); }, "ω must be > 0");
  ExpectInvalidArgument([&] { k.DampingAt(-1.0); }, "ω must be >= 0");
}

TEST(RadiationMemory, BadArgumentsThrow) {
  RetardationKernelSettings s;
  s.duration_s = 1.0;
  const auto one = [](double) { return 1.0; };
  const RetardationKernel k = RetardationKernel::FromDamping(one, s);
  ExpectInvalidArgument([&] { RadiationMemory(0, k.size(), 0.01); }, "channels must be >= 1");
  ExpectInvalidArgument([] { RadiationMemory(2, 1, 0.01); }, "kernel_size must be >= 2");
  ExpectInvalidArgument([&] { RadiationMemory(2, k.size(), 0.0); }, "time_step_s must be > 0");
  RadiationMemory memory(2, k.size(), 0.01);
  // Channel count mismatch in Push: the message gives both counts, and nothing is stored.
  ExpectInvalidArgument(
      [&] {
        memory.Push(std::vector<double>{1.0, 2.0, 3.0});
      },
      "got 3 velocities for 2 channels");
  EXPECT_EQ(memory.pushes(), 0u);
  ExpectInvalidArgument([&] { memory.Force(2, k); }, "channel 2 out of range (2 channels)");
  // A kernel of another length, or of the same length at another time step, does not fit.
  RetardationKernelSettings other = s;
  other.duration_s = 2.0;
  const RetardationKernel longer = RetardationKernel::FromDamping(one, other);
  ExpectInvalidArgument([&] { memory.Force(0, longer); },
                        "kernel of 201 samples at dt = 0.01 s does not fit a history of 101");
  other.time_step_s = 0.02;  // the same 101 samples at twice the step
  const RetardationKernel coarser = RetardationKernel::FromDamping(one, other);
  ExpectInvalidArgument([&] { memory.Force(0, coarser); }, "at dt = 0.02 s does not fit");
  // Forces: spans of the wrong size, or a null kernel.
  const RetardationKernel* kernels1[1] = {&k};
  const RetardationKernel* kernels2[2] = {&k, nullptr};
  double out1[1];
  double out2[2];
  ExpectInvalidArgument([&] { memory.Forces(kernels1, out2); },
                        "got 1 kernels and 2 outputs for 2 channels");
  ExpectInvalidArgument([&] { memory.Forces(kernels2, out1); },
                        "got 2 kernels and 1 outputs for 2 channels");
  ExpectInvalidArgument([&] { memory.Forces(kernels2, out2); }, "kernel 1 is null");
}

}  // namespace
}  // namespace towsim::hydro
