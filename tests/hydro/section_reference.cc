#include "section_reference.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/require.h"

namespace towsim::test_reference {
namespace {

using Complex = std::complex<double>;
using hydro::kPi;

// Gauss–Legendre nodes and weights on [a, b] (Newton on P_n from Chebyshev guesses).
void GaussLegendre(int n, double a, double b, std::vector<double>* x, std::vector<double>* w) {
  x->assign(n, 0.0);
  w->assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    (*x)[i] = 0.5 * (a + b) + 0.5 * (b - a) * t;
    (*w)[i] = (b - a) / ((1.0 - t * t) * dp * dp);
  }
}

// ---------------------------------------------------------------------------------------------
// Ursell's semicircle. Units R = 1, unit body velocity; K = ω²R/g. Polar coordinates about the
// centre, ζ = d + i y = r e^{iθ}, d = −z ≥ 0, θ ∈ [−π/2, π/2] from the downward vertical.
// f(ζ) = PV ∫₀^∞ e^{−kζ}/(k − K) dk = −e^{−Kζ} Ei(Kζ) (Ei continued from the positive axis with
// the principal logarithm); f′ = −1/ζ − K f. The wave source is Re f − iπ Re e^{−Kζ}, outgoing
// (→ −iπ e^{−Kd − iK|y|}); the sway wave dipole is its ∂/∂y.
Complex SourceF(double K, Complex zeta) {
  const Complex w = K * zeta;
  Complex sum = 0.0, term = 1.0;
  for (int n = 1; n < 400; ++n) {
    term *= w / double(n);
    const Complex add = term / double(n);
    sum += add;
    if (std::abs(add) < 1e-17 * std::abs(sum)) break;
  }
  return -std::exp(-w) * (std::numbers::egamma + std::log(w) + sum);
}

// Potential and ∂/∂r on r = 1 of basis function j at angle θ. j = 0 is the wave source (heave)
// or dipole (sway), complex; j ≥ 1 the wave-free multipoles (real):
//   heave  cos 2jθ / r^{2j} + K/(2j−1) cos (2j−1)θ / r^{2j−1}
//   sway   sin (2j+1)θ / r^{2j+1} + K/(2j) sin 2jθ / r^{2j}
// each satisfying K φ − ∂φ/∂d = 0 on θ = ±π/2 and decaying without waves.
void UrsellBasis(bool heave, double K, int j, double theta, Complex* value, Complex* dr) {
  if (j == 0) {
    const Complex e = std::polar(1.0, theta), zeta = e;  // r = 1
    const Complex f = SourceF(K, zeta), f1 = -1.0 / zeta - K * f, ex = std::exp(-K * zeta);
    const Complex I(0.0, 1.0);
    // potential = Re h1 + i Re h2 with h1, h2 analytic in ζ; ∂/∂r = Re(e^{iθ} h′) parts.
    Complex h1, h1p, h2, h2p;
    if (heave) {
      h1 = f, h1p = f1, h2 = -kPi * ex, h2p = kPi * K * ex;
    } else {
      const Complex f2 = 1.0 / (zeta * zeta) - K * f1;
      h1 = I * f1, h1p = I * f2, h2 = I * kPi * K * ex, h2p = -I * kPi * K * K * ex;
    }
    *value = Complex(h1.real(), h2.real());
    *dr = Complex((e * h1p).real(), (e * h2p).real());
    return;
  }
  if (heave) {
    const int n = 2 * j;
    *value = std::cos(n * theta) + K / (n - 1) * std::cos((n - 1) * theta);
    *dr = -n * std::cos(n * theta) - K * std::cos((n - 1) * theta);
  } else {
    const int n = 2 * j + 1;
    *value = std::sin(n * theta) + K / (n - 1) * std::sin((n - 1) * theta);
    *dr = -n * std::sin(n * theta) - K * std::sin((n - 1) * theta);
  }
}

// Solves one symmetric (heave) or antisymmetric (sway) problem on the unit semicircle: returns
// ∫ φ n_j dθ over the whole wetted surface and the far-field potential amplitude |φ_far|.
void UrsellProblem(bool heave, double K, int terms, Complex* force, double* far_amplitude) {
  const int unknowns = terms + 1, points = 2 * unknowns + 16;
  std::vector<double> th, wt;
  GaussLegendre(points, 0.0, 0.5 * kPi, &th, &wt);
  Eigen::MatrixXcd A(points, unknowns);
  Eigen::VectorXcd rhs(points);
  for (int q = 0; q < points; ++q) {
    const double s = std::sqrt(wt[q]);
    for (int j = 0; j < unknowns; ++j) {
      Complex v, dr;
      UrsellBasis(heave, K, j, th[q], &v, &dr);
      A(q, j) = s * dr;
    }
    rhs(q) = s * (heave ? -std::cos(th[q]) : std::sin(th[q]));  // n_3 = −cos θ, n_2 = sin θ
  }
  const Eigen::VectorXcd c = A.colPivHouseholderQr().solve(rhs);
  std::vector<double> tf, wf;
  GaussLegendre(128, 0.0, 0.5 * kPi, &tf, &wf);
  Complex sum = 0.0;
  for (int q = 0; q < 128; ++q) {
    Complex phi = 0.0;
    for (int j = 0; j < unknowns; ++j) {
      Complex v, dr;
      UrsellBasis(heave, K, j, tf[q], &v, &dr);
      phi += c(j) * v;
    }
    sum += wf[q] * phi * (heave ? -std::cos(tf[q]) : std::sin(tf[q]));
  }
  *force = 2.0 * sum;  // both halves
  *far_amplitude = kPi * std::abs(c(0)) * (heave ? 1.0 : K);
}

// ---------------------------------------------------------------------------------------------
// Rectangle. Vertical coordinate u = z + h ∈ [0, h] (u = 0 on the sea bed, u = d = h − T under
// the keel). Outer eigenfunction Z(u) = cos(k u) (evanescent) or cosh(k u)/cosh(k h)
// (propagating, scaled to 1 at the surface); C = Z, S its companion (sin, sinh/cosh kh), so that
// C′ = σ k S, S′ = k C with σ = −1 (trig) or +1 (hyperbolic).
struct VerticalMode {
  double k = 0.0, h = 0.0;
  bool propagating = false;
  double C(double u) const {
    if (!propagating) return std::cos(k * u);
    return std::exp(k * (u - h)) * (1.0 + std::exp(-2.0 * k * u)) / (1.0 + std::exp(-2.0 * k * h));
  }
  double S(double u) const {
    if (!propagating) return std::sin(k * u);
    return std::exp(k * (u - h)) * (1.0 - std::exp(-2.0 * k * u)) / (1.0 + std::exp(-2.0 * k * h));
  }
  double sigma() const { return propagating ? 1.0 : -1.0; }
  // ∫_a^b u^p Z du, p = 0 or 1, from the antiderivatives S/k and u S/k − C/(σ k²).
  double Moment(int p, double a, double b) const {
    const auto prim = [&](double u) {
      return p == 0 ? S(u) / k : u * S(u) / k - C(u) / (sigma() * k * k);
    };
    return prim(b) - prim(a);
  }
  double Norm() const {  // ∫_0^h Z² du
    if (!propagating) return 0.5 * h + std::sin(2.0 * k * h) / (4.0 * k);
    const double sech = 1.0 / std::cosh(std::min(k * h, 700.0));
    return 0.5 * h * sech * sech + std::tanh(k * h) / (2.0 * k);
  }
};

std::vector<VerticalMode> OuterModes(double K, double h, int count) {
  std::vector<VerticalMode> modes;
  const double Kh = K * h;
  double x = std::max(Kh, std::sqrt(Kh));  // x tanh x = Kh
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(x), dx = (x * t - Kh) / (t + x * (1.0 - t * t));
    x -= dx;
    if (std::abs(dx) < 1e-15 * x) break;
  }
  modes.push_back({x / h, h, true});
  for (int n = 1; n < count; ++n) {  // x sin x + Kh cos x = 0 on ((n − ½)π, nπ): safeguarded Newton
    double lo = (n - 0.5) * kPi, hi = n * kPi;
    const auto f = [Kh](double y) { return y * std::sin(y) + Kh * std::cos(y); };
    const bool neg_lo = f(lo) < 0.0;
    x = 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it) {
      const double fx = f(x);
      if ((fx < 0.0) == neg_lo) {
        lo = x;
      } else {
        hi = x;
      }
      const double fp = (1.0 - Kh) * std::sin(x) + x * std::cos(x);
      double next = x - fx / fp;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - x) < 4e-16 * x;
      x = next;
      if (done) break;
    }
    modes.push_back({x / h, h, false});
  }
  return modes;
}

// Edge basis for the horizontal velocity U on the matching line under the keel, x = u/d ∈ [0, 1]:
// v_q = (1 − x²)^{−1/3} C_{2q}^{(1/6)}(x), q < P — even in x (the sea bed is a symmetry plane),
// with the (1 − x)^{−1/3} velocity singularity of the keel corner (fluid angle 3π/2). Gegenbauer's
// integral gives its cosine transforms: ∫_0^1 v_q cos(a x) dx = γ_q J_{2q+1/6}(a)/a^{1/6} and
// ∫_0^1 v_q cosh(a x) dx = |γ_q| I_{2q+1/6}(a)/a^{1/6}, γ_q = (−1)^q (π/2) 2^{5/6} Γ(2q + 1/3) /
// ((2q)! Γ(1/6)).
class EdgeBasis {
 public:
  static constexpr double kNu = 1.0 / 6.0;
  explicit EdgeBasis(int terms) : gamma_(terms) {
    for (int q = 0; q < terms; ++q) {
      gamma_[q] =
          (q % 2 ? -0.5 : 0.5) * kPi * std::pow(2.0, 1.0 - kNu) *
          std::exp(std::lgamma(2 * q + 2 * kNu) - std::lgamma(2 * q + 1.0) - std::lgamma(kNu));
    }
  }
  int size() const { return int(gamma_.size()); }
  double gamma(int q) const { return gamma_[q]; }
  // ∫_0^1 v_q dx (zero for q ≥ 1 by orthogonality) and ∫_0^1 x² v_q dx (zero for q ≥ 2), from
  // ∫_0^1 x^{2j} (1 − x²)^{−1/3} dx = B(j + ½, ⅔)/2 and C_2 = 2ν(1 + ν) x² − ν.
  double Moment(int power, int q) const {
    const auto m = [](double j) { return 0.5 * std::beta(j + 0.5, 2.0 / 3.0); };
    if (power == 0) return q == 0 ? m(0) : 0.0;
    if (q == 0) return m(1);
    return q == 1 ? 2.0 * kNu * (1.0 + kNu) * m(2) - kNu * m(1) : 0.0;
  }
  // out[q] = ∫_0^1 v_q cos(a x) dx. Upward recurrence in the order where it is stable (a well
  // above the highest order), std::cyl_bessel_j otherwise.
  void Cos(double a, double* out) const {
    const int P = size(), top = 2 * P - 2;
    if (a < 1e-9) {
      for (int q = 0; q < P; ++q) out[q] = Moment(0, q);
      return;
    }
    const double scale = std::pow(a, -kNu);
    if (a < 2.0 * top + 20.0) {
      for (int q = 0; q < P; ++q) out[q] = gamma_[q] * std::cyl_bessel_j(2 * q + kNu, a) * scale;
      return;
    }
    double prev = std::cyl_bessel_j(kNu, a), cur = std::cyl_bessel_j(1.0 + kNu, a);
    out[0] = gamma_[0] * prev * scale;
    for (int n = 1; n < top; ++n) {  // cur = J_{n+ν}
      const double next = 2.0 * (n + kNu) / a * cur - prev;
      prev = cur;
      cur = next;
      if ((n + 1) % 2 == 0) out[(n + 1) / 2] = gamma_[(n + 1) / 2] * cur * scale;
    }
  }
  void Cosh(double a, double factor, double* out) const {
    for (int q = 0; q < size(); ++q)
      out[q] = factor * std::abs(gamma_[q]) * std::cyl_bessel_i(2 * q + kNu, a) * std::pow(a, -kNu);
  }

 private:
  std::vector<double> gamma_;
};

struct RectangleSolution {
  Complex force[3][3] = {};  // ∫ φ_k n_j ds, indices 0 = sway, 1 = heave, 2 = roll
  Complex far[3] = {};       // outer propagating coefficient A_0 (potential at the surface)
};

// A block of consecutive terms of the outer or inner series of one problem: projections of the
// edge basis on the eigenfunctions (rows × P), the weight 1/(κ_n N_n) or 1/(μ_m d ε_m), the
// forcing w_n = ∫_d^h W Z_n or π_m = ∫_0^d ∂_y φ_p(b, u) cos λ_m u (a column per case) and the
// weights with which the coefficients enter the forces (outer: ∫_{−T}^0 Z dz and ∫ (−z) Z dz on
// the side; inner: ∫_0^b of the y-function at the keel, times y for sway and roll).
struct SeriesBlock {
  Eigen::MatrixXd proj, source, force;
  Eigen::VectorXd weight;
};

// Outer terms n0 .. n0 + rows − 1. The propagating term (n = 0) gets weight 0: its weight
// 1/(i k_0 N_0) is complex and is applied by the caller.
SeriesBlock OuterBlock(const std::vector<VerticalMode>& z, int n0, int rows, bool symmetric,
                       double d, double h, const EdgeBasis& basis) {
  const int P = basis.size();
  SeriesBlock s{Eigen::MatrixXd(rows, P), Eigen::MatrixXd(rows, symmetric ? 1 : 2),
                Eigen::MatrixXd(rows, 2), Eigen::VectorXd(rows)};
  std::vector<double> buf(P);
  for (int r = 0; r < rows; ++r) {
    const VerticalMode& zn = z[n0 + r];
    if (zn.propagating) {
      const double kh = std::min(zn.k * h, 700.0);
      basis.Cosh(zn.k * d, 2.0 * std::exp(-kh) / (1.0 + std::exp(-2.0 * kh)), buf.data());
    } else {
      basis.Cos(zn.k * d, buf.data());
    }
    for (int q = 0; q < P; ++q) s.proj(r, q) = d * buf[q];
    s.weight(r) = zn.propagating ? 0.0 : 1.0 / (zn.k * zn.Norm());
    s.force(r, 0) = zn.Moment(0, d, h);
    s.force(r, 1) = h * s.force(r, 0) - zn.Moment(1, d, h);
    if (symmetric) {
      s.source(r, 0) = 0.0;  // heave: W = 0 on the sides
    } else {
      s.source(r, 0) = s.force(r, 0);  // sway: W = 1
      s.source(r, 1) = s.force(r, 1);  // roll: W = −z = h − u
    }
  }
  return s;
}

// Inner terms m0 .. m0 + rows − 1, λ_m = mπ/d; y-functions cosh λy/cosh λb (symmetric) or
// sinh λy/sinh λb, and 1 or y/b for m = 0 (weight 0 for the free constant of the symmetric case).
SeriesBlock InnerBlock(int m0, int rows, bool symmetric, double b, double d,
                       const EdgeBasis& basis) {
  const int P = basis.size();
  SeriesBlock s{Eigen::MatrixXd(rows, P), Eigen::MatrixXd(rows, symmetric ? 1 : 2),
                Eigen::MatrixXd(rows, 1), Eigen::VectorXd(rows)};
  std::vector<double> buf(P);
  for (int r = 0; r < rows; ++r) {
    const int m = m0 + r;
    const double lambda = m * kPi / d, sign = m % 2 ? -1.0 : 1.0;
    basis.Cos(m * kPi, buf.data());
    for (int q = 0; q < P; ++q) s.proj(r, q) = d * buf[q];
    if (m == 0) {
      s.weight(r) = symmetric ? 0.0 : b / d;  // μ_0 = 0 or 1/b, ε_0 = 1
      s.force(r, 0) = symmetric ? b : b * b / 3.0;
    } else {
      const double t = std::tanh(lambda * b), mu = symmetric ? lambda * t : lambda / t;
      s.weight(r) = 1.0 / (mu * d * 0.5);
      s.force(r, 0) = sign * (symmetric ? t / lambda : b / (t * lambda) - 1.0 / (lambda * lambda));
    }
    if (symmetric) {  // heave: φ_p = ((z+h)² − y²)/(2d), ∂_y φ_p(b) = −b/d
      s.source(r, 0) = m == 0 ? -b : 0.0;
    } else {  // sway: φ_p = 0; roll: φ_p = y u²/(2d) − y³/(6d), ∂_y φ_p(b) = (u² − b²)/(2d)
      s.source(r, 0) = 0.0;
      s.source(r, 1) = m == 0 ? d * d / 6.0 - 0.5 * b * b : sign / (lambda * lambda);
    }
  }
  return s;
}

// One symmetric (heave) or antisymmetric (sway, roll) problem on the right half, b = B/2, with
// `inner` modes under the body and the outer modes z. Unknowns: the coefficients α_q of
// U = ∂φ/∂y(b, u) = Σ α_q v_q(u/d) on the matching line (and, symmetric, the inner constant B_0).
//   outer  A_n = −(Σ α_q g_nq + w_n)/(κ_n N_n),   g_nq = ∫_0^d v_q Z_n,
//   inner  B_m μ_m d ε_m = Σ α_q c_mq − π_m,      c_mq = ∫_0^d v_q cos λ_m u,
// and continuity of φ at y = b, tested with each v_p (Galerkin), closes the system. The series
// are summed in blocks, twice (system, then forces), so that memory stays O(P²).
void RectangleProblem(bool symmetric, double b, double T, double h,
                      const std::vector<VerticalMode>& z, int inner, const EdgeBasis& basis,
                      RectangleSolution* out) {
  constexpr int kBlock = 2048;
  const int N = int(z.size()), M = inner, P = basis.size(), cases = symmetric ? 1 : 2;
  const double d = h - T;
  const SeriesBlock wave = OuterBlock(z, 0, 1, symmetric, d, h, basis);  // n = 0
  const Complex f0 = Complex(0.0, -1.0) / (z[0].k * z[0].Norm());        // 1/(i k_0 N_0)
  Eigen::MatrixXd Qr = Eigen::MatrixXd::Zero(P, P), Rr = Eigen::MatrixXd::Zero(P, cases);
  for (int n0 = 0; n0 < N; n0 += kBlock) {
    const SeriesBlock s = OuterBlock(z, n0, std::min(kBlock, N - n0), symmetric, d, h, basis);
    Qr += s.proj.transpose() * s.weight.asDiagonal() * s.proj;
    Rr -= s.proj.transpose() * s.weight.asDiagonal() * s.source;
  }
  for (int m0 = 0; m0 < M; m0 += kBlock) {
    const SeriesBlock s = InnerBlock(m0, std::min(kBlock, M - m0), symmetric, b, d, basis);
    Qr += s.proj.transpose() * s.weight.asDiagonal() * s.proj;
    Rr += s.proj.transpose() * s.weight.asDiagonal() * s.source;
  }
  // Smooth part of the tails of both sums, from J_μ J_ν ≈ (cos((μ−ν)π/2) + cos(2a − (μ+ν+1)π/2))
  // /(π a): outer (k_n ≈ nπ/h, N_n ≈ h/2) 2 d^{2/3} h^{4/3} π^{−10/3} Σ_{n≥N} n^{−7/3}; inner
  // (a = mπ, the second cosine −½) d² π^{−10/3} Σ_{m≥M} m^{−7/3}; Σ_{n≥N} n^{−7/3} ≈
  // ¾ (N − ½)^{−4/3}; each times |γ_p γ_q|.
  const double tail = std::pow(kPi, -10.0 / 3.0) * 0.75 *
                      (2.0 * std::cbrt(d * d * h * h * h * h) * std::pow(N - 0.5, -4.0 / 3.0) +
                       d * d * std::pow(M - 0.5, -4.0 / 3.0));
  for (int p = 0; p < P; ++p)
    for (int q = 0; q < P; ++q) Qr(p, q) += tail * std::abs(basis.gamma(p) * basis.gamma(q));
  for (int p = 0; p < P; ++p) {  // − ∫_0^d φ_p(b, u) v_p du
    const double m0 = d * basis.Moment(0, p), m2 = d * d * d * basis.Moment(2, p);
    if (symmetric) {
      Rr(p, 0) -= (m2 - b * b * m0) / (2.0 * d);
    } else {
      Rr(p, 1) -= b * m2 / (2.0 * d) - b * b * b * m0 / (6.0 * d);
    }
  }
  const Eigen::VectorXcd g0 = wave.proj.row(0).transpose().cast<Complex>();
  const Eigen::MatrixXcd Q = Qr.cast<Complex>() + f0 * g0 * g0.transpose();
  const Eigen::MatrixXcd rhs = Rr.cast<Complex>() - f0 * g0 * wave.source.row(0).cast<Complex>();
  Eigen::MatrixXcd alpha(P, cases);
  Complex B0 = 0.0;
  if (symmetric) {  // bordered by mass conservation under the keel, Σ α_q c_0q = π_0, for B_0
    const SeriesBlock first = InnerBlock(0, 1, true, b, d, basis);
    Eigen::MatrixXcd S = Eigen::MatrixXcd::Zero(P + 1, P + 1);
    Eigen::VectorXcd r(P + 1);
    S.topLeftCorner(P, P) = Q;
    S.block(0, P, P, 1) = first.proj.row(0).transpose().cast<Complex>();
    S.block(P, 0, 1, P) = first.proj.row(0).cast<Complex>();
    r << rhs.col(0), first.source(0, 0);
    const Eigen::VectorXcd x = S.partialPivLu().solve(r);
    alpha = x.head(P);
    B0 = x(P);
  } else {
    alpha = Q.partialPivLu().solve(rhs);
  }
  // Forces: ∫ φ n_3 = −2 ∫_0^b φ(y, −T) dy; ∫ φ n_2 = 2 ∫_{−T}^0 φ(b, z) dz; ∫ φ n_4 =
  // 2 ∫_{−T}^0 (−z) φ(b, z) dz − 2 ∫_0^b y φ(y, −T) dy.
  Eigen::MatrixXcd side = Eigen::MatrixXcd::Zero(2, cases),
                   bottom = Eigen::MatrixXcd::Zero(1, cases);
  const Eigen::RowVectorXcd A0 =
      -f0 * (wave.proj.cast<Complex>() * alpha + wave.source.cast<Complex>());
  side += wave.force.transpose().cast<Complex>() * A0;
  for (int n0 = 0; n0 < N; n0 += kBlock) {
    const SeriesBlock s = OuterBlock(z, n0, std::min(kBlock, N - n0), symmetric, d, h, basis);
    const Eigen::MatrixXcd A = s.weight.cast<Complex>().asDiagonal() *
                               (s.proj.cast<Complex>() * alpha + s.source.cast<Complex>());
    side -= s.force.transpose().cast<Complex>() * A;
  }
  for (int m0 = 0; m0 < M; m0 += kBlock) {
    const SeriesBlock s = InnerBlock(m0, std::min(kBlock, M - m0), symmetric, b, d, basis);
    Eigen::MatrixXcd B = s.weight.cast<Complex>().asDiagonal() *
                         (s.proj.cast<Complex>() * alpha - s.source.cast<Complex>());
    if (symmetric && m0 == 0) B(0, 0) = B0;
    bottom += s.force.transpose().cast<Complex>() * B;
  }
  for (int k = 0; k < cases; ++k) {
    if (symmetric) {
      out->force[1][1] = -2.0 * (0.5 * b * d - b * b * b / (6.0 * d) + bottom(0, k));
      out->far[1] = A0(k);
    } else {
      const Complex particular = k == 1 ? d * b * b * b / 6.0 - std::pow(b, 5) / (30.0 * d) : 0.0;
      const int mode = k == 0 ? 0 : 2;
      out->force[0][mode] = 2.0 * side(0, k);
      out->force[2][mode] = 2.0 * side(1, k) - 2.0 * (bottom(0, k) + particular);
      out->far[mode] = A0(k);
    }
  }
}

}  // namespace

double FiniteDepthWaveNumber(double omega_radps, double depth_m, double g) {
  Require(omega_radps > 0.0 && depth_m > 0.0 && g > 0.0,
          "section reference: omega, depth and g must be > 0");
  return OuterModes(omega_radps * omega_radps / g, depth_m, 1)[0].k;
}

double DampingFromWaveRatio(double wave_ratio, double omega_radps, double depth_m, double rho,
                            double g) {
  if (!std::isfinite(depth_m))
    return rho * g * g * wave_ratio * wave_ratio / (omega_radps * omega_radps * omega_radps);
  const double k = FiniteDepthWaveNumber(omega_radps, depth_m, g), kh = 2.0 * k * depth_m;
  const double cg = omega_radps / (2.0 * k) * (1.0 + (kh < 700.0 ? kh / std::sinh(kh) : 0.0));
  return 2.0 * rho * g * wave_ratio * wave_ratio * cg / (omega_radps * omega_radps);
}

SectionCoefficients SemicircleUrsell(double radius_m, double omega_radps, double rho, double g,
                                     int terms) {
  Require(radius_m > 0.0 && omega_radps > 0.0 && rho > 0.0 && g > 0.0 && terms >= 1,
          "section reference: semicircle: radius, omega, rho, g and terms must be > 0");
  const double K = omega_radps * omega_radps * radius_m / g;
  Require(K <= 25.0,
          "section reference: semicircle: omega^2 R/g must be <= 25 (series evaluation of Ei)");
  SectionCoefficients s;
  Complex f;
  double far;
  const double R2 = radius_m * radius_m;
  UrsellProblem(true, K, terms, &f, &far);
  s.a33 = -rho * R2 * f.real();
  s.b33 = rho * omega_radps * R2 * f.imag();
  s.wave_ratio3 = K * far;  // |η| = (ω/g)|φ_far| per unit velocity, × ω per unit amplitude
  UrsellProblem(false, K, terms, &f, &far);
  s.a22 = -rho * R2 * f.real();
  s.b22 = rho * omega_radps * R2 * f.imag();
  s.wave_ratio2 = K * far;
  return s;
}

SectionCoefficients RectangleEigenfunction(double beam_m, double draft_m, double depth_m,
                                           double omega_radps, double rho, double g, int edge_terms,
                                           int modes) {
  Require(beam_m > 0.0 && draft_m > 0.0 && omega_radps > 0.0 && rho > 0.0 && g > 0.0,
          "section reference: rectangle: beam, draft, omega, rho and g must be > 0");
  Require(std::isfinite(depth_m) && depth_m > draft_m,
          "section reference: rectangle: depth must exceed the draft");
  Require(edge_terms >= 0 && modes >= 0,
          "section reference: rectangle: edge_terms and modes must be >= 0");
  const double aspect = depth_m / draft_m;
  if (edge_terms == 0) edge_terms = std::clamp(int(std::ceil(6.0 * std::sqrt(aspect))), 48, 128);
  if (modes == 0) modes = std::max(8000, int(std::ceil(100.0 * aspect)));
  Require(modes >= 2, "section reference: rectangle: modes must be >= 2");
  const double K = omega_radps * omega_radps / g;
  const std::vector<VerticalMode> z = OuterModes(K, depth_m, modes);
  Require(z[0].k * depth_m <= 600.0, "section reference: rectangle: k0 h must be <= 600");
  const EdgeBasis basis(edge_terms);
  RectangleSolution sol;
  RectangleProblem(true, 0.5 * beam_m, draft_m, depth_m, z, modes, basis, &sol);
  RectangleProblem(false, 0.5 * beam_m, draft_m, depth_m, z, modes, basis, &sol);
  const auto a = [&](int j, int k) { return -rho * sol.force[j][k].real(); };
  const auto b = [&](int j, int k) { return rho * omega_radps * sol.force[j][k].imag(); };
  SectionCoefficients s;
  s.a22 = a(0, 0), s.b22 = b(0, 0);
  s.a33 = a(1, 1), s.b33 = b(1, 1);
  s.a44 = a(2, 2), s.b44 = b(2, 2);
  s.a24 = a(0, 2), s.b24 = b(0, 2);
  s.a42 = a(2, 0), s.b42 = b(2, 0);
  s.wave_ratio2 = K * std::abs(sol.far[0]);
  s.wave_ratio3 = K * std::abs(sol.far[1]);
  s.wave_ratio4 = K * std::abs(sol.far[2]);
  return s;
}

double DeepWaterDepth(double beam_m, double omega_radps, double g) {
  Require(beam_m > 0.0 && omega_radps > 0.0 && g > 0.0,
          "section reference: deep water: beam, omega, g must be > 0");
  return std::max(4.0 * kPi * g / (omega_radps * omega_radps), 16.0 * beam_m);
}

SectionCoefficients RectangleDeepWater(double beam_m, double draft_m, double omega_radps,
                                       double rho, double g) {
  return RectangleEigenfunction(beam_m, draft_m, DeepWaterDepth(beam_m, omega_radps, g),
                                omega_radps, rho, g);
}

}  // namespace towsim::test_reference
