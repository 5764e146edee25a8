#include "towsim/hydro/catenary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

// Internally all forces are divided by EA (so EA = 1) and lengths stay in metres; w is then
// the weight per length over EA [1/m]. This keeps every quantity O(strain) whatever the units.

constexpr double kRelTol = 1e-10;          // converged: |residual| <= kRelTol * position scale
constexpr int kMaxNewtonIterations = 100;  // damped Newton plus nested outer steps
constexpr int kMaxBacktracks = 40;
constexpr int kMaxBadSteps = 3;              // poor damped Newton steps before the nested solve
constexpr double kArmijo = 1e-4;             // sufficient-decrease constant of the line search
constexpr double kPsiNoise = 1e-13;          // relative rounding level of the merit function
constexpr double kMaxLogStep = 20.0;         // H may shrink by at most e^20 per Newton step
constexpr double kWeightlessRatio = 1e-200;  // w L / EA below this: weightless string
constexpr double kVerticalFraction = 1e-3;   // |span_x| <= this * tolerance: vertical closed form
// Damped Newton also iterates until its next step would change the end forces by at most this
// fraction of the larger end tension: near taut, a position residual within kRelTol can still
// mean a force error of EA/L times it, ~1e-5 of a small tension (e.g. the buoyant reference
// cable at chord = L). Newton's step estimates the remaining error, so forces are then right to
// ~1e-7. When the step cannot be taken (rounding), the position test decides.
constexpr double kForceRelTol = 1e-7;

// asinh(y) / y - 1 for y >= 0; a series near 0 avoids cancellation.
double AsinhcM1(double y) {
  if (y < 0.03) {
    const double y2 = y * y;
    return y2 * (-1.0 / 6.0 + y2 * (3.0 / 40.0 + y2 * (-5.0 / 112.0 + y2 * (35.0 / 1152.0))));
  }
  return std::asinh(y) / y - 1.0;
}

// asinh(y) / y for y >= 0 (1 at y = 0).
double Asinhc(double y) { return y < 0.03 ? 1.0 + AsinhcM1(y) : std::asinh(y) / y; }

// asinh(t) - t / sqrt(1 + t^2) for t >= 0; a series near 0 avoids cancellation.
double AsinhMinusSine(double t) {
  if (t < 0.03) {
    const double t2 = t * t;
    return t * t2 * (1.0 / 3.0 + t2 * (-3.0 / 10.0 + t2 * (15.0 / 56.0 + t2 * (-35.0 / 144.0))));
  }
  const double sine = t > 1e8 ? 1.0 - 0.5 / (t * t) : t / std::sqrt(1.0 + t * t);
  return std::asinh(t) - sine;
}

// Integrals over unstretched arc length [0, s] of a cable segment with horizontal tension h,
// vertical tension v at its start and weight w (forces / EA); u(t) = v + w t, T = sqrt(h^2 + u^2).
// All forms are free of division by w when the tension does not change sign along the segment
// (the only case possible when w -> 0), and free of cancellation.
struct Integrals {
  double inv_t = 0.0;  // ∫ 1/T
  double u_t = 0.0;    // ∫ u/T = (T(s) - T(0)) / w
  double h2_t3 = 0.0;  // ∫ h^2/T^3     (full only)
  double u2_t3 = 0.0;  // ∫ u^2/T^3     (full only)
  double u_t3 = 0.0;   // ∫ u/T^3       (full only)
  double t = 0.0;      // ∫ T           (full only)
};

void Integrate(double h, double v, double w, double s, bool full, Integrals* r) {
  const double va = v;
  const double vb = v + w * s;
  const double ta = std::sqrt(h * h + va * va);
  const double tb = std::sqrt(h * h + vb * vb);
  const double sum_v = va + vb;
  const double sum_t = ta + tb;
  // (T(s) - T(0)) / w = s (va + vb) / (ta + tb); 0/0 only for a tensionless weightless string.
  r->u_t = sum_t > 0.0 ? s * sum_v / sum_t : 0.0;
  if (!(h > 0.0)) {
    // Vertical cable: the horizontal integrals are only ever multiplied by h = 0.
    *r = Integrals{0.0, r->u_t, 0.0, 0.0, 0.0, 0.0};
    return;
  }
  const bool same_sign = va >= 0.0 || vb <= 0.0;
  double vt = 0.0;  // (vb tb - va ta) / w
  if (same_sign) {
    // asinh(vb/h) - asinh(va/h) = asinh(w s q) with q = (va + vb) / (vb ta + va tb) > 0.
    const double d1 = vb * ta + va * tb;
    const double q = d1 != 0.0 ? sum_v / d1 : 1.0 / h;
    const double y = w * s * q;
    r->inv_t = s * q * Asinhc(y);
    if (full) {
      const double tt = ta * tb;
      r->h2_t3 = h * h * s * q / tt;
      const double rest = (h * h * (va * va + vb * vb) + va * va * vb * vb) / (tt * (tt + h * h));
      r->u2_t3 = s * q * (AsinhcM1(y) + rest);
      const double s1 = vb * tb + va * ta;
      vt = s1 != 0.0 ? s * sum_v * (h * h + va * va + vb * vb) / s1 : s * h;
    }
  } else {
    // Tension vertical component changes sign (va < 0 < vb, so w > 0): terms add up.
    r->inv_t = (std::asinh(vb / h) - std::asinh(va / h)) / w;
    if (full) {
      r->h2_t3 = (vb / tb - va / ta) / w;
      r->u2_t3 = (AsinhMinusSine(vb / h) + AsinhMinusSine(-va / h)) / w;
      vt = (vb * tb - va * ta) / w;
    }
  }
  if (full) {
    r->u_t3 = r->u_t / (ta * tb);
    r->t = 0.5 * (vt + h * h * r->inv_t);
  }
}

// Position at arc length s of the cable (scaled forces h >= 0, v, w), unmirrored span frame.
Eigen::Vector2d PositionAt(double h, double v, double w, double s) {
  Integrals r;
  Integrate(h, v, w, s, false, &r);
  return {h * (s + r.inv_t), s * (v + 0.5 * w * s) + r.u_t};
}

// The scaled problem: span (x_span >= 0 after mirroring), length and weight.
struct Problem {
  double length = 0.0;
  double w = 0.0;  // weight per length / EA [1/m]
  double x_span = 0.0;
  double z_span = 0.0;
  double chord = 0.0;
};

// Residual, Jacobian and merit function at (h, v).
struct Eval {
  double fx = 0.0, fz = 0.0;  // end position minus span
  double res = 0.0;           // |(fx, fz)|
  double j11 = 0.0, j12 = 0.0, j22 = 0.0, det = 1.0;
  double psi = 0.0;        // convex merit whose gradient is (fx, fz)
  double psi_scale = 0.0;  // sum of |terms| of psi, for its rounding level
};

void Evaluate(const Problem& pb, double h, double v, Eval* e) {
  const double len = pb.length;
  Integrals r;
  Integrate(h, v, pb.w, len, true, &r);
  const double va = v;
  const double vb = v + pb.w * len;
  // End position: x = H L/EA + H ∫1/T, z = (V L + w L^2/2)/EA + ∫u/T.
  e->fx = h * (len + r.inv_t) - pb.x_span;
  e->fz = 0.5 * len * (va + vb) + r.u_t - pb.z_span;
  e->res = std::sqrt(e->fx * e->fx + e->fz * e->fz);
  // Jacobian d(x, z)/d(H, V): symmetric positive definite, >= L/EA * I.
  e->j11 = len + r.u2_t3;
  e->j12 = -h * r.u_t3;
  e->j22 = len + r.h2_t3;
  // det = (L + K11)(L + K22) - K12^2 expanded; trace K = ∫1/T exactly, det K >= 0.
  const double det_k = std::max(0.0, std::fma(r.u2_t3, r.h2_t3, -e->j12 * e->j12));
  e->det = len * len + len * r.inv_t + det_k;
  // Complementary energy Φ = ∫T + ∫T^2/2 (EA = 1) minus the work of the end forces.
  const double int_t2 = len * h * h + len * ((va + vb) * (va + vb) + va * va + vb * vb) / 6.0;
  const double work_x = h * pb.x_span;
  const double work_z = v * pb.z_span;
  e->psi = r.t + 0.5 * int_t2 - work_x - work_z;
  e->psi_scale = r.t + 0.5 * int_t2 + work_x + std::fabs(work_z);
}

bool FiniteEval(const Eval& e) {
  return std::isfinite(e.res) && std::isfinite(e.psi) && std::isfinite(e.j11) &&
         std::isfinite(e.j12) && std::isfinite(e.j22) && std::isfinite(e.det) && e.det > 0.0;
}

// Inextensible catenary through the ends (chord < L): Peyrot-Goulois λ0 = sqrt(3 (r^2 - 1)),
// an upper bound of the root of sinh(λ) = r λ (λ = w X / 2H, r = sqrt(L^2 - Z^2) / X), refined
// by monotone Newton on asinh(r λ) - λ.
bool InextensibleGuess(const Problem& pb, double* h, double* v) {
  const double len = pb.length;
  if (!(pb.chord < len) || !(pb.x_span > 0.0)) return false;
  const double az = std::fabs(pb.z_span);
  const double r = std::sqrt((len - az) * (len + az)) / pb.x_span;
  double lam = std::sqrt(3.0 * (len - pb.chord) * (len + pb.chord)) / pb.x_span;
  if (!(lam > 0.0) || !std::isfinite(lam)) return false;
  for (int i = 0; i < 60; ++i) {
    const double rl = r * lam;
    const double g = std::asinh(rl) - lam;
    const double dg = r / std::sqrt(1.0 + rl * rl) - 1.0;
    if (!(dg < 0.0)) break;
    const double next = lam - g / dg;
    if (!(next > 0.0) || !std::isfinite(next)) break;
    const bool done = std::fabs(next - lam) <= 1e-12 * lam;
    lam = next;
    if (done) break;
  }
  *h = pb.w * pb.x_span / (2.0 * lam);
  *v = 0.5 * pb.w * (pb.z_span / std::tanh(lam) - len);
  return *h > 0.0 && std::isfinite(*h) && std::isfinite(*v);
}

// Taut cable with small parabolic sag along the chord: L (1 + T/EA) = c + (w X/c)^2 c^3 / 24 T^2,
// i.e. L T^3 + (L - c) T^2 - w^2 X^2 c / 24 = 0 (EA = 1), solved by monotone Newton from above.
bool TautGuess(const Problem& pb, double* h, double* v) {
  const double c = pb.chord;
  if (!(pb.x_span > 0.0)) return false;
  const double a = pb.length;
  const double b = pb.length - c;
  const double k = pb.w * pb.w * pb.x_span * pb.x_span * c / 24.0;
  double t = b > 0.0 ? std::min(std::cbrt(k / a), std::sqrt(k / b)) : -b / a + std::cbrt(k / a);
  for (int i = 0; i < 60; ++i) {
    const double g = (a * t + b) * t * t - k;
    const double dg = (3.0 * a * t + 2.0 * b) * t;
    if (!(dg > 0.0)) break;
    const double next = t - g / dg;
    if (!(next > 0.0) || !std::isfinite(next)) break;
    const bool done = std::fabs(next - t) <= 1e-12 * t;
    t = next;
    if (done) break;
  }
  if (!(t > 0.0) || !std::isfinite(t)) return false;
  *h = t * pb.x_span / c;
  *v = t * pb.z_span / c - 0.5 * pb.w * pb.length;
  return *h > 0.0 && std::isfinite(*h) && std::isfinite(*v);
}

// A start point for the solver with its evaluation.
struct Guess {
  bool found = false;
  double h = 0.0, v = 0.0;
  Eval eval;
};

// Keeps (h, v) in *best if it is usable (finite, h > 0) and has lower Ψ than the current one.
void ConsiderGuess(const Problem& pb, double h, double v, Guess* best) {
  if (!(h > 0.0) || !std::isfinite(h) || !std::isfinite(v)) return;
  Eval e;
  Evaluate(pb, h, v, &e);
  if (!FiniteEval(e) || (best->found && !(e.psi < best->eval.psi))) return;
  best->found = true;
  best->h = h;
  best->v = v;
  best->eval = e;
}

// Damped Newton on the convex merit Ψ(H, V) (whose gradient is the end residual and whose Hessian
// is the Jacobian); H decreases along H exp(α dH / H) so it stays > 0. Stops after max_steps
// steps, after max_bad_steps steps that were damped (α < 1) or reduced the residual less than
// twofold, or when the line search stalls; *h_io, *v_io, *e_io are then the best iterate.
int DampedNewton(const Problem& pb, double tol, int max_steps, int max_bad_steps, const Eval* start,
                 double* h_io, double* v_io, Eval* e_io, bool* converged) {
  double h = *h_io;
  double v = *v_io;
  Eval cur;
  if (start != nullptr) {
    cur = *start;
  } else {
    Evaluate(pb, h, v, &cur);
  }
  // Converged: position residual within tol and the Newton force step within kForceRelTol.
  auto done = [&pb, tol](const Eval& e, double eh, double ev) {
    if (!(e.res <= tol)) return false;
    const double dh = (-e.fx * e.j22 + e.fz * e.j12) / e.det;
    const double dv = (-e.fz * e.j11 + e.fx * e.j12) / e.det;
    const double t_max = std::max(std::hypot(eh, ev), std::hypot(eh, ev + pb.w * pb.length));
    return std::hypot(dh, dv) <= kForceRelTol * t_max;
  };
  *converged = FiniteEval(cur) && done(cur, h, v);
  Eval best = cur;
  double best_h = h, best_v = v;
  int iterations = 0;
  int bad_steps = 0;
  while (!*converged && iterations < max_steps && bad_steps < max_bad_steps && FiniteEval(cur)) {
    // Newton direction d = -J^{-1} F (2x2 symmetric).
    const double dh = (-cur.fx * cur.j22 + cur.fz * cur.j12) / cur.det;
    const double dv = (-cur.fz * cur.j11 + cur.fx * cur.j12) / cur.det;
    const double slope = cur.fx * dh + cur.fz * dv;  // dΨ/dα at α = 0, = -dᵀ J d < 0
    if (!(slope < 0.0) || !std::isfinite(dh) || !std::isfinite(dv)) break;
    // Backtracking line search with safeguarded quadratic interpolation.
    double alpha = dh < 0.0 ? std::min(1.0, kMaxLogStep * h / -dh) : 1.0;
    bool accepted = false;
    double th = h, tv = v;
    Eval trial;
    for (int ls = 0; ls < kMaxBacktracks; ++ls) {
      th = dh >= 0.0 ? h + alpha * dh : h * std::exp(alpha * dh / h);
      tv = v + alpha * dv;
      Evaluate(pb, th, tv, &trial);
      if (th > 0.0 && FiniteEval(trial)) {
        const double dpsi = trial.psi - cur.psi;
        const double noise = kPsiNoise * std::max(cur.psi_scale, trial.psi_scale);
        // Sufficient decrease of Ψ, or (Ψ flat to rounding) a decrease of the residual.
        if (dpsi <= kArmijo * alpha * slope || (dpsi <= noise && trial.res < cur.res)) {
          accepted = true;
          break;
        }
        const double curv = (dpsi - slope * alpha) / (alpha * alpha);
        const double a_min = curv > 0.0 ? -slope / (2.0 * curv) : 0.5 * alpha;
        alpha = std::clamp(a_min, 0.1 * alpha, 0.5 * alpha);
      } else {
        alpha *= 0.25;
      }
    }
    if (!accepted) break;  // stalled: cannot decrease Ψ or the residual any further
    if (alpha < 1.0 || trial.res > 0.5 * cur.res) ++bad_steps;
    h = th;
    v = tv;
    cur = trial;
    ++iterations;
    if (cur.res < best.res) {
      best = cur;
      best_h = h;
      best_v = v;
    }
    *converged = done(cur, h, v);
  }
  // The force step could not be taken further (rounding): the position tolerance decides.
  if (!*converged && FiniteEval(cur) && cur.res <= tol) *converged = true;
  if (*converged) {
    best = cur;
    best_h = h;
    best_v = v;
  }
  *h_io = best_h;
  *v_io = best_v;
  *e_io = best;
  return iterations;
}

// For fixed h, solves z(h, V) = Z for V by Newton safeguarded with bisection. z is increasing in V
// with slope >= L/EA, so the root lies within |fz| / L of any V: a bracket from the start.
// Stops when both |fz| and the x shift it implies, |fz J12 / J22|, are below tol_z.
void SolveForV(const Problem& pb, double h, double tol_z, double* v_io, Eval* e) {
  double v = *v_io;
  Evaluate(pb, h, v, e);
  const double reach = std::fabs(e->fz) / pb.length;
  double lo = e->fz > 0.0 ? v - reach : v;
  double hi = e->fz > 0.0 ? v : v + reach;
  auto balanced = [tol_z](const Eval& ev) {
    return std::fabs(ev.fz) * std::max(1.0, std::fabs(ev.j12 / ev.j22)) <= tol_z;
  };
  for (int i = 0; i < 200 && !balanced(*e) && FiniteEval(*e); ++i) {
    if (e->fz > 0.0) {
      hi = v;
    } else {
      lo = v;
    }
    double next = v - e->fz / e->j22;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == v || !(next > lo && next < hi)) break;  // bracket exhausted (rounding)
    v = next;
    Evaluate(pb, h, v, e);
  }
  *v_io = v;
}

// Nested solve, robust where Ψ is far from quadratic (near-vertical cables whose tension nearly
// vanishes somewhere): V(H) balances z for each H, and ln x(H, V(H)) = ln X, which is increasing
// in ln H (derivative H det J / (J22 x) > 0), is solved by bracketed Newton in ln H.
int NestedSolve(const Problem& pb, double tol, int max_steps, double* h_io, double* v_io, Eval* e,
                bool* converged) {
  double h = *h_io;
  double v = *v_io;
  const double tol_z = 1e-3 * tol;
  SolveForV(pb, h, tol_z, &v, e);
  double u = std::log(h);
  double u_lo = -HUGE_VAL, u_hi = HUGE_VAL;
  int iterations = 0;
  *converged = FiniteEval(*e) && e->res <= tol;
  while (!*converged && iterations < max_steps && FiniteEval(*e)) {
    const double x = e->fx + pb.x_span;
    const double f = std::log(x / pb.x_span);
    if (f > 0.0) {
      u_hi = u;
    } else {
      u_lo = u;
    }
    const double df = h * (e->det / e->j22) / x;
    double un = u - std::clamp(f / df, -kMaxLogStep, kMaxLogStep);
    if (!(un > u_lo && un < u_hi)) {
      un = std::isfinite(u_lo) && std::isfinite(u_hi) ? 0.5 * (u_lo + u_hi)
                                                      : u + (f > 0.0 ? -1.0 : 1.0) * kMaxLogStep;
    }
    if (un == u || !std::isfinite(un)) break;
    // Predict V along the curve z = Z (dV/dH = -J12 / J22), then re-balance.
    const double hn = std::exp(un);
    v -= e->j12 / e->j22 * (hn - h);
    h = hn;
    u = un;
    SolveForV(pb, h, tol_z, &v, e);
    ++iterations;
    *converged = FiniteEval(*e) && e->res <= tol;
  }
  *h_io = h;
  *v_io = v;
  return iterations;
}

// Damped Newton from the guess while it makes good progress; if it has not converged, the nested
// solve continues from its best iterate, and then damped Newton again with the remaining budget.
// start, if not null, is the evaluation at (*h_io, *v_io). Returns the total number of steps.
int Solve(const Problem& pb, double tol, const Eval* start, double* h_io, double* v_io,
          double* res_out, bool* converged) {
  Eval e;
  int iterations =
      DampedNewton(pb, tol, kMaxNewtonIterations, kMaxBadSteps, start, h_io, v_io, &e, converged);
  if (!*converged) {
    double h = *h_io, v = *v_io;
    Eval en;
    iterations += NestedSolve(pb, tol, kMaxNewtonIterations - iterations, &h, &v, &en, converged);
    if (*converged || (FiniteEval(en) && en.res < e.res)) {
      *h_io = h;
      *v_io = v;
      e = en;
    }
  }
  if (!*converged && iterations < kMaxNewtonIterations) {
    iterations += DampedNewton(pb, tol, kMaxNewtonIterations - iterations, kMaxNewtonIterations, &e,
                               h_io, v_io, &e, converged);
  }
  *res_out = e.res;
  return iterations;
}

// Closed form for a vertical cable (H = 0): hanging taut (all tension pulling the bottom end
// up), standing taut downward (top end below by more than L), or folded in between.
double VerticalV(const Problem& pb) {
  const double len = pb.length;
  const double w = pb.w;
  const double z_up = len + 0.5 * w * len * len;  // top height where V = 0
  const double z = pb.z_span;
  if (z >= z_up) return (z - len) / len - 0.5 * w * len;
  if (z <= -z_up) return (z + len) / len - 0.5 * w * len;
  // Folded at s0 = -V/w: z = L - 2 s0 + (V L + w L^2/2)/EA.
  return w * (z - z_up) / (2.0 + w * len);
}

bool ParamsValid(const CatenaryParams& p) {
  return std::isfinite(p.unstretched_length_m) && p.unstretched_length_m > 0.0 &&
         std::isfinite(p.axial_stiffness_N) && p.axial_stiffness_N > 0.0 &&
         std::isfinite(p.weight_per_length_N_per_m);
}

// Writes forces and tensions (physical units) for scaled H, V into sol.
void FillForces(const CatenaryParams& p, double sign_x, double h, double v, CatenarySolution* sol) {
  const double ea = p.axial_stiffness_N;
  const double big_h = h * ea;
  const double big_v = v * ea;
  const double weight = p.weight_per_length_N_per_m * p.unstretched_length_m;
  sol->horizontal_tension_N = big_h;
  sol->vertical_force_bottom_N = big_v;
  sol->force_on_bottom_N = Eigen::Vector2d(sign_x * big_h, big_v);
  sol->force_on_top_N = Eigen::Vector2d(-sign_x * big_h, -(big_v + weight));
  sol->tension_bottom_N = sol->force_on_bottom_N.norm();
  sol->tension_top_N = sol->force_on_top_N.norm();
}

}  // namespace

const char* ToString(CatenaryStatus s) noexcept {
  switch (s) {
    case CatenaryStatus::kOk:
      return "ok";
    case CatenaryStatus::kMaxIterations:
      return "catenary solver did not converge (iteration cap or stalled line search)";
    case CatenaryStatus::kInvalidInput:
      return "invalid catenary input (non-finite span or weight, L <= 0 or EA <= 0)";
  }
  return "unknown catenary status";
}

void CheckCatenaryParams(const CatenaryParams& p) {
  Require(std::isfinite(p.unstretched_length_m) && p.unstretched_length_m > 0.0,
          "unstretched_length_m must be finite and > 0", p.unstretched_length_m);
  Require(std::isfinite(p.axial_stiffness_N) && p.axial_stiffness_N > 0.0,
          "axial_stiffness_N must be finite and > 0", p.axial_stiffness_N);
  Require(std::isfinite(p.weight_per_length_N_per_m), "weight_per_length_N_per_m must be finite",
          p.weight_per_length_N_per_m);
}

CatenarySolution SolveCatenary(const CatenaryParams& p, double span_x_m, double span_z_m,
                               CatenaryWarmStart* warm) noexcept {
  CatenarySolution sol;
  if (!ParamsValid(p) || !std::isfinite(span_x_m) || !std::isfinite(span_z_m)) {
    sol.status = CatenaryStatus::kInvalidInput;
    sol.residual_m = std::numeric_limits<double>::infinity();
    return sol;
  }
  // Mirror to span_x >= 0 and scale forces by EA. A buoyant cable (w < 0) is the mirror image in
  // z of the cable of weight |w| whose top end is at -span_z: solve that one, vertical forces
  // and z flip back (z_sign), so every regime below sees w >= 0.
  const double ea = p.axial_stiffness_N;
  const double z_sign = p.weight_per_length_N_per_m < 0.0 ? -1.0 : 1.0;
  Problem pb;
  pb.length = p.unstretched_length_m;
  pb.w = std::fabs(p.weight_per_length_N_per_m) / ea;
  pb.x_span = std::fabs(span_x_m);
  pb.z_span = z_sign * span_z_m;
  pb.chord = std::hypot(pb.x_span, pb.z_span);
  const double sign_x = span_x_m < 0.0 ? -1.0 : 1.0;
  // Position scale: L, chord, 1 m, and the self-weight stretch w L^2 / EA (which only matters for
  // absurdly soft or heavy cables, whose end position is a difference of terms that large).
  const double tol = kRelTol * std::max({pb.length, pb.chord, 1.0, pb.w * pb.length * pb.length});

  double h = 0.0;
  double v = 0.0;
  bool converged = true;
  if (pb.w * pb.length <= kWeightlessRatio) {
    // Weightless string: straight spring when stretched, tensionless (any shape) when slack.
    if (pb.chord > pb.length) {
      const double t = (pb.chord - pb.length) / pb.length;
      h = t * pb.x_span / pb.chord;
      v = t * pb.z_span / pb.chord;
      const Eigen::Vector2d end = PositionAt(h, v, 0.0, pb.length);
      sol.residual_m = std::hypot(end.x() - pb.x_span, end.y() - pb.z_span);
    }
  } else if (pb.x_span <= kVerticalFraction * tol) {
    // Vertical (or coincident) ends: closed form with H = 0; |span_x| is left as residual.
    v = VerticalV(pb);
    const Eigen::Vector2d end = PositionAt(0.0, v, pb.w, pb.length);
    sol.residual_m = std::hypot(end.x() - pb.x_span, end.y() - pb.z_span);
  } else {
    // Initial guess: the lowest-Ψ (closest in the energy norm) of the warm start, the taut guess
    // and, when cold, the inextensible catenary.
    Guess guess;
    if (warm != nullptr && warm->valid) {
      ConsiderGuess(pb, warm->horizontal_tension_N / ea,
                    z_sign * warm->vertical_force_bottom_N / ea, &guess);
    }
    const bool cold = !guess.found;
    double gh = 0.0, gv = 0.0;
    if (TautGuess(pb, &gh, &gv)) ConsiderGuess(pb, gh, gv, &guess);
    if (cold && InextensibleGuess(pb, &gh, &gv)) ConsiderGuess(pb, gh, gv, &guess);
    if (!guess.found) {
      // Fallback (not expected): half the weight at each end, H of order w L.
      ConsiderGuess(pb, pb.w * pb.length, -0.5 * pb.w * pb.length, &guess);
    }
    h = guess.h;
    v = guess.v;
    double res = 0.0;
    sol.iterations = Solve(pb, tol, guess.found ? &guess.eval : nullptr, &h, &v, &res, &converged);
    sol.residual_m = res;
  }
  FillForces(p, sign_x, h, z_sign * v, &sol);
  sol.status = converged ? CatenaryStatus::kOk : CatenaryStatus::kMaxIterations;
  if (converged && warm != nullptr) {
    warm->horizontal_tension_N = sol.horizontal_tension_N;
    warm->vertical_force_bottom_N = sol.vertical_force_bottom_N;
    warm->valid = true;
  }
  return sol;
}

namespace {

// The parametric shape of a solution in the span frame, x on the side span_x >= 0.
struct Shape {
  double h = 0.0, v = 0.0, w = 0.0;  // scaled by EA, unmirrored in z
  double len = 0.0;
  double z_sign = 1.0;
};

// False for invalid params or a non-finite solution (no shape).
bool ShapeOf(const CatenaryParams& p, const CatenarySolution& sol, Shape* sh) {
  if (!ParamsValid(p) || !std::isfinite(sol.horizontal_tension_N) ||
      !std::isfinite(sol.vertical_force_bottom_N)) {
    return false;
  }
  const double ea = p.axial_stiffness_N;
  sh->len = p.unstretched_length_m;
  // Buoyant (w < 0): the shape of weight |w| with V mirrored, then z mirrored back.
  sh->z_sign = p.weight_per_length_N_per_m < 0.0 ? -1.0 : 1.0;
  sh->w = std::fabs(p.weight_per_length_N_per_m) / ea;
  sh->h = std::max(0.0, sol.horizontal_tension_N / ea);
  sh->v = sh->z_sign * sol.vertical_force_bottom_N / ea;
  return true;
}

// Point i of n (n >= 2) at s_i = L i / (n - 1), z mirrored back, x >= 0.
Eigen::Vector2d ShapePoint(const Shape& sh, int i, int n) {
  const double s =
      i == n - 1 ? sh.len : sh.len * static_cast<double>(i) / static_cast<double>(n - 1);
  const Eigen::Vector2d pt = PositionAt(sh.h, sh.v, sh.w, s);
  return {pt.x(), sh.z_sign * pt.y()};
}

}  // namespace

void CatenaryShape(const CatenaryParams& p, const CatenarySolution& sol, double span_x_m, int n,
                   Eigen::Vector2d* out_points) noexcept {
  if (n < 2 || out_points == nullptr) return;
  Shape sh;
  if (!ShapeOf(p, sol, &sh)) {
    for (int i = 0; i < n; ++i) out_points[i].setZero();
    return;
  }
  // Mirrored to the sign of span_x.
  const double sign_x = span_x_m < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d pt = ShapePoint(sh, i, n);
    out_points[i] = Eigen::Vector2d(sign_x * pt.x(), pt.y());
  }
}

CatenarySolution3d SolveCatenary3d(const CatenaryParams& p, const Eigen::Vector3d& bottom_W,
                                   const Eigen::Vector3d& top_W, CatenaryWarmStart* warm) noexcept {
  CatenarySolution3d sol;
  const Eigen::Vector3d d = top_W - bottom_W;
  // hypot(x, 0) == |x| exactly, so a cable at y = 0 solves the planar span bit for bit.
  sol.horizontal_span_m = std::hypot(d.x(), d.y());
  sol.vertical_span_m = d.z();
  const double hs = sol.horizontal_span_m;
  // Ends on one vertical (hs == 0, or non-finite input): the default axis, H = 0 below.
  if (hs > 0.0 && std::isfinite(hs)) {
    sol.horizontal_W = Eigen::Vector3d(d.x() / hs, d.y() / hs, 0.0);
  }
  sol.planar = SolveCatenary(p, hs, sol.vertical_span_m, warm);
  // span_x >= 0: the planar forces' x are +H (bottom) and -H (top).
  const Eigen::Vector3d& e = sol.horizontal_W;
  const Eigen::Vector2d& fb = sol.planar.force_on_bottom_N;
  const Eigen::Vector2d& ft = sol.planar.force_on_top_N;
  sol.force_on_bottom_N = Eigen::Vector3d(fb.x() * e.x(), fb.x() * e.y(), fb.y());
  sol.force_on_top_N = Eigen::Vector3d(ft.x() * e.x(), ft.x() * e.y(), ft.y());
  return sol;
}

void CatenaryShape3d(const CatenaryParams& p, const CatenarySolution3d& sol,
                     const Eigen::Vector3d& bottom_W, int n, Eigen::Vector3d* out_points) noexcept {
  if (n < 2 || out_points == nullptr) return;
  Shape sh;
  if (!ShapeOf(p, sol.planar, &sh)) {
    for (int i = 0; i < n; ++i) out_points[i] = bottom_W;
    return;
  }
  const Eigen::Vector3d& e = sol.horizontal_W;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d pt = ShapePoint(sh, i, n);
    out_points[i] = bottom_W + Eigen::Vector3d(pt.x() * e.x(), pt.x() * e.y(), pt.y());
  }
}

}  // namespace towsim::hydro
