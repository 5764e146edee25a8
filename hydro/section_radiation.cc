#include "towsim/hydro/section_radiation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

using Complex = std::complex<double>;
constexpr double kEulerGamma = 0.57721566490153286061;

// Gauss–Legendre on [−1, 1]: 8 points for panels near the field point, 2 for far ones (the
// integrand is then smooth over the panel; the error falls like (length/distance)^4).
constexpr std::array<double, 8> kGaussX = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 2> kGauss2X = {-0.5773502691896257, 0.5773502691896257};
constexpr std::array<double, 2> kGauss2W = {1.0, 1.0};
constexpr std::array<double, 8> kGaussW = {
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// R(t) = e^t E1(t) + γ + ln t, smooth enough at t → 0 (like t ln t) to integrate by Gauss
// points; its derivative is e^t E1(t).
struct RValue {
  Complex r;      // R(t)
  Complex dr_dt;  // e^t E1(t)
};

// E1 by regions of t. |t| <= 2: the power series E1 = −γ − ln t − S(t),
// S = Σ_{n>=1} (−t)^n / (n n!). Elsewhere within 135° of the positive real axis, e^t E1 (which
// neither overflows nor underflows) by the continued fraction
// e^t E1 = 1/(t + 1 − 1²/(t + 3 − 2²/(t + 5 − …))) (modified Lentz), where the series would
// cancel. Nearer the negative axis, where the series' terms nearly share their sign, the series
// up to |t| = 20, beyond it the asymptotic series Σ (−1)^n n!/t^{n+1} cut at its smallest term
// (its error, about e^{−|t|}, is 2e-9 at |t| = 20; it omits the −iπ e^t that is as small there).
constexpr double kSeriesRadius = 2.0, kNegativeAxisSeriesRadius = 20.0;
constexpr double kNegativeAxisAngle = 0.75 * kPi;

bool UseSeries(Complex t) {
  const double r = std::abs(t);
  return r <= kSeriesRadius ||
         (std::abs(std::arg(t)) >= kNegativeAxisAngle && r <= kNegativeAxisSeriesRadius);
}

Complex SeriesS(Complex t) {
  Complex term = 1.0, s = 0.0;
  for (int n = 1; n < 200; ++n) {
    term *= -t / static_cast<double>(n);
    const Complex add = term / static_cast<double>(n);
    s += add;
    if (std::abs(add) < 1e-17 * std::max(1.0, std::abs(s))) break;
  }
  return s;
}

// e^t E1(t) where the series is not used.
Complex ScaledE1Far(Complex t) {
  if (std::abs(std::arg(t)) < kNegativeAxisAngle) {
    const double tiny = 1e-300;
    Complex b = t + 1.0;
    Complex c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 5000; ++i) {
      const double an = -static_cast<double>(i) * i;
      b += 2.0;
      d = 1.0 / (an * d + b);
      c = b + an / c;
      const Complex del = c * d;
      h *= del;
      if (std::abs(del - 1.0) < 1e-16) break;
    }
    return h;
  }
  Complex term = 1.0 / t, sum = term;
  for (int n = 1; n < 200; ++n) {
    const Complex next = term * (-static_cast<double>(n) / t);
    if (std::abs(next) >= std::abs(term)) break;
    term = next;
    sum += term;
    if (std::abs(term) < 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

RValue EvaluateR(Complex t) {
  if (UseSeries(t)) {
    // R = e^t E1 + γ + ln t = (1 − e^t)(γ + ln t) − e^t S: no cancellation as t → 0.
    const Complex s = SeriesS(t);
    const Complex et = std::exp(t);
    const Complex lg = kEulerGamma + std::log(t);
    return {(1.0 - et) * lg - et * s, et * (-lg - s)};
  }
  const Complex ete1 = ScaledE1Far(t);
  return {ete1 + kEulerGamma + std::log(t), ete1};
}

// ∫ over the segment a→b of ln|z − ζ| dl, and its gradient with respect to z (as (∂y, ∂z)).
// `on_segment`: z is the segment's own midpoint (the gradient's principal value, 0, is returned;
// the caller adds the jump).
struct LogIntegral {
  double value = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
};

LogIntegral LogSegment(Complex z, Complex a, Complex b, bool on_segment) {
  const double len = std::abs(b - a);
  const Complex dir = (b - a) / len;  // e^{iα}
  const Complex w1 = z - a, w2 = z - b;
  LogIntegral out;
  if (on_segment) {
    out.value = len * (std::log(0.5 * len) - 1.0);
    return out;
  }
  const Complex ratio_log = std::log(w2 / w1);
  out.value = len * (std::log(std::abs(w1)) - 1.0) - std::real(std::conj(dir) * w2 * ratio_log);
  const Complex fp = -std::conj(dir) * ratio_log;  // f'(z); ∇ Re f = (Re f', −Im f')
  out.gradient = {fp.real(), -fp.imag()};
  return out;
}

struct Panel {
  Complex a, b, mid;
  double length = 0.0;
  Eigen::Vector2d normal;  // out of the body, into the fluid
};

// Influence of the source panel `src` (unit strength) on the field point z: potential and
// gradient, Rankine parts in closed form, the wave part by Gauss points. nu = inf: G = ln r − ln
// r'.
struct Influence {
  Complex phi = 0.0;
  Eigen::Vector2cd grad = Eigen::Vector2cd::Zero();
};

template <size_t kPoints>
void AddWaveInfluence(Complex z, const Panel& src, double nu, const std::array<double, kPoints>& gx,
                      const std::array<double, kPoints>& gw, Influence* out) {
  const double y = z.real(), zz = z.imag();
  for (size_t q = 0; q < kPoints; ++q) {
    const Complex p = src.mid + 0.5 * gx[q] * (src.b - src.a);
    const double w = 0.5 * gw[q] * src.length;
    const double dy = y - p.real();
    const double sgn = dy >= 0.0 ? 1.0 : -1.0;
    const Complex t(nu * (zz + p.imag()), nu * std::abs(dy));
    const RValue rv = EvaluateR(t);
    const Complex etbar = std::exp(std::conj(t));
    out->phi += w * (-2.0 * rv.r.real() + Complex(0.0, 2.0 * kPi) * etbar);
    // ∇(−2 Re R) = (2ν s Im R', −2ν Re R'); ∇(2πi e^{t̄}) = (2πν s e^{t̄}, 2πiν e^{t̄}).
    out->grad.x() += w * (2.0 * nu * sgn * rv.dr_dt.imag() + 2.0 * kPi * nu * sgn * etbar);
    out->grad.y() += w * (-2.0 * nu * rv.dr_dt.real() + Complex(0.0, 2.0 * kPi * nu) * etbar);
  }
}

Influence PanelInfluence(Complex z, const Panel& src, bool self, double nu) {
  Influence out;
  const LogIntegral direct = LogSegment(z, src.a, src.b, self);
  const LogIntegral image = LogSegment(z, std::conj(src.a), std::conj(src.b), false);
  if (!std::isfinite(nu)) {
    out.phi = direct.value - image.value;
    out.grad = (direct.gradient - image.gradient).cast<Complex>();
    return out;
  }
  out.phi = direct.value + image.value + 2.0 * (kEulerGamma + std::log(nu)) * src.length;
  out.grad = (direct.gradient + image.gradient).cast<Complex>();
  // The distance to the panel's image decides: the wave term varies like ln t, and
  // |t| = ν |z − ζ̄| over the panel.
  if (std::abs(z - std::conj(src.mid)) < 4.0 * src.length) {
    AddWaveInfluence(z, src, nu, kGaussX, kGaussW, &out);
  } else {
    AddWaveInfluence(z, src, nu, kGauss2X, kGauss2W, &out);
  }
  return out;
}

Panel MirrorOf(const Panel& p) {
  Panel m = p;
  m.a = Complex(-p.a.real(), p.a.imag());
  m.b = Complex(-p.b.real(), p.b.imag());
  m.mid = Complex(-p.mid.real(), p.mid.imag());
  m.normal = {-p.normal.x(), p.normal.y()};
  return m;
}

// Immersed area of the half contour closed by the centreline and the waterline (shoelace).
double FullArea(const std::vector<Eigen::Vector2d>& nodes) {
  double twice = 0.0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i) {
    twice += nodes[i].x() * nodes[i + 1].y() - nodes[i + 1].x() * nodes[i].y();
  }
  // The closing pieces along z = 0 and y = 0 contribute nothing (one coordinate is zero).
  return std::abs(twice);  // twice the half section's area: the whole section's
}

SectionContour Finish(std::vector<Eigen::Vector2d> nodes) {
  SectionContour c;
  c.nodes = std::move(nodes);
  c.waterline_half_beam_m = c.nodes.back().x();
  c.draft_m = -c.nodes.front().y();
  c.area_m2 = FullArea(c.nodes);
  return c;
}

}  // namespace

Complex ExponentialIntegralE1(Complex t) {
  Require(std::abs(t) > 0.0, "ExponentialIntegralE1: t must not be 0");
  if (UseSeries(t)) return -kEulerGamma - std::log(t) - SeriesS(t);
  return ScaledE1Far(t) * std::exp(-t);
}

SectionContour HalfContourFromPoints(std::span<const Eigen::Vector2d> points, int panels) {
  Require(points.size() >= 2, "section contour: at least 2 points");
  Require(panels >= 4, "section contour: at least 4 panels");
  Require(points.front().x() == 0.0, "section contour: the first point must be on y = 0");
  Require(points.back().y() == 0.0, "section contour: the last point must be on z = 0");
  // The corners: repeated points dropped, collinear runs merged into one straight piece.
  std::vector<Eigen::Vector2d> corners{points.front()};
  double perimeter = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    Require(std::isfinite(points[i].x()) && std::isfinite(points[i].y()) && points[i].x() >= 0.0 &&
                points[i].y() <= 0.0,
            "section contour: points must be finite with y >= 0 and z <= 0");
    if (i > 0) perimeter += (points[i] - points[i - 1]).norm();
  }
  Require(perimeter > 0.0, "section contour: zero length");
  for (size_t i = 1; i < points.size(); ++i) {
    // A piece along the centreline would coincide with its mirror image.
    Require(points[i].x() > 0.0 || (points[i] - points.front()).norm() == 0.0,
            "section contour: only the keel point may lie on y = 0");
    Require(points[i].y() < 0.0 || i + 1 == points.size(),
            "section contour: only the last point may lie on the waterline z = 0");
    const Eigen::Vector2d d = points[i] - corners.back();
    if (d.norm() <= 1e-12 * perimeter) continue;
    if (corners.size() >= 2) {
      const Eigen::Vector2d prev = corners.back() - corners[corners.size() - 2];
      const double cross = prev.x() * d.y() - prev.y() * d.x();
      if (std::abs(cross) <= 1e-9 * prev.norm() * d.norm() && prev.dot(d) > 0.0) {
        corners.back() = points[i];
        continue;
      }
    }
    corners.push_back(points[i]);
  }
  Require(corners.size() >= 2, "section contour: zero length");
  // Panels per piece in proportion to its length (the last takes what is left), clustered by
  // cosine spacing toward its corners; the keel point on the centreline is no corner.
  const size_t pieces = corners.size() - 1;
  std::vector<int> count(pieces);
  int used = 0;
  for (size_t i = 0; i < pieces; ++i) {
    const double len = (corners[i + 1] - corners[i]).norm();
    count[i] = std::max(1, static_cast<int>(std::lround(panels * len / perimeter)));
    if (i + 1 == pieces) count[i] = std::max(1, panels - used);
    used += count[i];
  }
  std::vector<Eigen::Vector2d> nodes{corners.front()};
  for (size_t i = 0; i < pieces; ++i) {
    const int m = count[i];
    for (int j = 1; j <= m; ++j) {
      const double s = i == 0 ? std::sin(0.5 * kPi * j / m) : 0.5 * (1.0 - std::cos(kPi * j / m));
      nodes.push_back(j == m ? corners[i + 1] : corners[i] + (corners[i + 1] - corners[i]) * s);
    }
  }
  SectionContour c = Finish(std::move(nodes));
  c.points.assign(points.begin(), points.end());
  c.panels = panels;
  return c;
}

namespace {

SectionContour ContourOfSection(const Section& s, double h, int panels) {
  Require(panels >= 4, "section contour: at least 4 panels");
  const double half_d = 0.5 * s.height_m;
  Require(std::isfinite(h) && h > -half_d && h < half_d && s.beam_m > 0.0,
          "section contour: the section must pierce the waterline");
  const double draft = h + half_d;
  switch (s.shape) {
    case SectionShape::kRectangle: {
      const double b = 0.5 * s.beam_m;
      const std::array<Eigen::Vector2d, 3> corners = {
          Eigen::Vector2d(0.0, -draft), Eigen::Vector2d(b, -draft), Eigen::Vector2d(b, 0.0)};
      return HalfContourFromPoints(corners, panels);
    }
    case SectionShape::kEllipse: {
      // Equal angles from the keel to the waterline.
      std::vector<Eigen::Vector2d> nodes;
      const double a = 0.5 * s.beam_m, c = half_d;
      const double top = std::asin(std::clamp(h / c, -1.0, 1.0));
      for (int i = 0; i <= panels; ++i) {
        const double phi = -0.5 * kPi + (top + 0.5 * kPi) * i / panels;
        nodes.emplace_back(i == 0 ? 0.0 : a * std::cos(phi),
                           i == panels ? 0.0 : c * std::sin(phi) - h);
      }
      return Finish(std::move(nodes));
    }
    case SectionShape::kTabulated: {
      // The keel where the breadth begins (the last zero-breadth level below the first
      // positive one), its flat part if any, the breadths below the waterline, then the
      // waterline itself.
      int first = 0;
      while (first < kTabulatedLevels && !(s.breadth_m[first] > 0.0)) ++first;
      const int keel = std::max(0, first - 1);
      const double keel_zeta = TabulationLevel(s.height_m, keel);
      Require(keel_zeta < h, "section contour: the section must pierce the waterline");
      std::vector<Eigen::Vector2d> corners{{0.0, keel_zeta - h}};
      for (int k = first; k < kTabulatedLevels; ++k) {
        const double zeta = TabulationLevel(s.height_m, k);
        if (zeta >= h) break;
        Require(s.breadth_m[k] > 0.0,
                "section contour: a section that narrows to nothing "
                "below its waterline (two hulls?) has no single contour");
        corners.emplace_back(0.5 * s.breadth_m[k], zeta - h);
      }
      corners.emplace_back(0.5 * BreadthAt(s, h), 0.0);
      return HalfContourFromPoints(corners, panels);
    }
  }
  throw std::invalid_argument("section contour: unknown shape");
}

}  // namespace

SectionContour ImmersedHalfContour(const Section& s, double h, int panels) {
  SectionContour c = ContourOfSection(s, h, panels);
  c.section = s;
  c.waterline_zeta_m = h;
  c.from_section = true;
  c.points.clear();
  c.panels = panels;
  return c;
}

double FirstIrregularFrequency(const SectionContour& c, double g) {
  const double beam = 2.0 * c.waterline_half_beam_m;
  const double mean_draft = c.area_m2 / beam;
  return std::sqrt(g * kPi / beam / std::tanh(kPi * mean_draft / beam));
}

SectionRadiation SolveSectionRadiation(const SectionContour& contour, double omega, double rho,
                                       double g) {
  Require(contour.nodes.size() >= 3, "section radiation: at least 2 panels");
  Require(omega > 0.0 && !std::isnan(omega), "section radiation: ω must be > 0");
  Require(rho > 0.0 && std::isfinite(rho) && g > 0.0 && std::isfinite(g),
          "section radiation: density and gravity must be > 0");
  const double nu = std::isfinite(omega) ? omega * omega / g : omega;
  // Panels along the port half, normals to the right of the keel-to-waterline direction.
  std::vector<Panel> panels;
  for (size_t i = 0; i + 1 < contour.nodes.size(); ++i) {
    Panel p;
    p.a = {contour.nodes[i].x(), contour.nodes[i].y()};
    p.b = {contour.nodes[i + 1].x(), contour.nodes[i + 1].y()};
    p.mid = 0.5 * (p.a + p.b);
    p.length = std::abs(p.b - p.a);
    if (p.length <= 0.0) continue;
    const Complex tangent = (p.b - p.a) / p.length;
    p.normal = {tangent.imag(), -tangent.real()};
    panels.push_back(p);
  }
  const int n = static_cast<int>(panels.size());
  Require(n >= 2, "section radiation: at least 2 panels");

  // Normal derivative (S: symmetric, A: antisymmetric sources on the mirror) and potential.
  Eigen::MatrixXcd dn_sym(n, n), dn_anti(n, n), phi_sym(n, n), phi_anti(n, n);
  for (int i = 0; i < n; ++i) {
    const Complex z = panels[i].mid;
    const Eigen::Vector2cd ni = panels[i].normal.cast<Complex>();
    for (int j = 0; j < n; ++j) {
      const Influence d = PanelInfluence(z, panels[j], i == j, nu);
      const Influence m = PanelInfluence(z, MirrorOf(panels[j]), false, nu);
      const Complex dnd = ni.dot(d.grad) + (i == j ? kPi : 0.0);
      const Complex dnm = ni.dot(m.grad);
      dn_sym(i, j) = dnd + dnm;
      dn_anti(i, j) = dnd - dnm;
      phi_sym(i, j) = d.phi + m.phi;
      phi_anti(i, j) = d.phi - m.phi;
    }
  }
  Eigen::VectorXcd n2(n), n3(n), n4(n);
  Eigen::VectorXd len(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& nv = panels[i].normal;
    const Complex p = panels[i].mid;
    n2(i) = nv.x();
    n3(i) = nv.y();
    n4(i) = p.real() * nv.y() - p.imag() * nv.x();
    len(i) = panels[i].length;
  }
  const Eigen::VectorXcd phi3 = phi_sym * dn_sym.partialPivLu().solve(n3);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> anti(dn_anti);
  const Eigen::VectorXcd phi2 = phi_anti * anti.solve(n2);
  const Eigen::VectorXcd phi4 = phi_anti * anti.solve(n4);
  // F_j = iωρ ∫ φ_k n_j dl over the whole contour (twice the half): a = −ρ Re ∫, b = ωρ Im ∫.
  const auto integral = [&](const Eigen::VectorXcd& phi, const Eigen::VectorXcd& nj) {
    Complex sum = 0.0;
    for (int i = 0; i < n; ++i) sum += phi(i) * nj(i) * len(i);
    return 2.0 * sum;
  };
  const double w = std::isfinite(omega) ? omega : 0.0;
  SectionRadiation r;
  const Complex i22 = integral(phi2, n2), i33 = integral(phi3, n3), i44 = integral(phi4, n4);
  // The coupling is symmetric in theory; the average of both integrals halves the panel error.
  const Complex i24 = 0.5 * (integral(phi4, n2) + integral(phi2, n4));
  r.a22 = -rho * i22.real();
  r.a33 = -rho * i33.real();
  r.a44 = -rho * i44.real();
  r.a24 = -rho * i24.real();
  r.b22 = w * rho * i22.imag();
  r.b33 = w * rho * i33.imag();
  r.b44 = w * rho * i44.imag();
  r.b24 = w * rho * i24.imag();
  return r;
}

SectionContour RefinedContour(const SectionContour& c) {
  const size_t panels = c.nodes.size() - 1;
  if (c.from_section || !c.points.empty()) {
    const SectionContour r = c.from_section
                                 ? ImmersedHalfContour(c.section, c.waterline_zeta_m, 2 * c.panels)
                                 : HalfContourFromPoints(c.points, 2 * c.panels);
    if (r.nodes.size() - 1 >= 2 * panels - 1) return r;
  }
  SectionContour b = c;
  b.from_section = false;
  b.points.clear();
  b.nodes.clear();
  for (size_t i = 0; i < panels; ++i) {
    b.nodes.push_back(c.nodes[i]);
    b.nodes.push_back(0.5 * (c.nodes[i] + c.nodes[i + 1]));
  }
  b.nodes.push_back(c.nodes.back());
  b.panels = 2 * c.panels;
  return b;
}

namespace {

SectionRadiation Richardson(const SectionContour& coarse, const SectionContour& fine, double omega,
                            double rho, double g) {
  const SectionRadiation c = SolveSectionRadiation(coarse, omega, rho, g);
  const SectionRadiation f = SolveSectionRadiation(fine, omega, rho, g);
  const auto x = [](double vc, double vf) { return 2.0 * vf - vc; };
  SectionRadiation r{x(c.a22, f.a22), x(c.b22, f.b22), x(c.a33, f.a33), x(c.b33, f.b33),
                     x(c.a44, f.a44), x(c.b44, f.b44), x(c.a24, f.a24), x(c.b24, f.b24)};
  r.b22 = std::max(0.0, r.b22);
  r.b33 = std::max(0.0, r.b33);
  r.b44 = std::max(0.0, r.b44);
  return r;
}

// Half-width of the band around the first irregular frequency that is bridged.
constexpr double kIrregularBand = 0.05;

double MeanDraft(const SectionContour& c) { return c.area_m2 / (2.0 * c.waterline_half_beam_m); }

}  // namespace

SectionRadiation ExtrapolatedSectionRadiation(const SectionContour& contour, double omega,
                                              double rho, double g) {
  Require(omega > 0.0 && !std::isnan(omega), "section radiation: ω must be > 0");
  const SectionContour fine = RefinedContour(contour);
  // Bridge the band around the first irregular frequency, where the solution spikes (for a
  // rectangle, whose estimate is exact, within ±2 % of it; a semicircle's lies 2 % below it).
  const double w_irr = FirstIrregularFrequency(contour, g);
  const double lo = (1.0 - kIrregularBand) * w_irr, hi = (1.0 + kIrregularBand) * w_irr;
  if (!std::isfinite(omega) || omega <= lo || omega >= hi) {
    return Richardson(contour, fine, omega, rho, g);
  }
  const SectionRadiation a = Richardson(contour, fine, lo, rho, g);
  const SectionRadiation b = Richardson(contour, fine, hi, rho, g);
  const double f = (omega - lo) / (hi - lo);
  const auto mix = [f](double p, double q) { return p + f * (q - p); };
  return {mix(a.a22, b.a22), mix(a.b22, b.b22), mix(a.a33, b.a33), mix(a.b33, b.b33),
          mix(a.a44, b.a44), mix(a.b44, b.b44), mix(a.a24, b.a24), mix(a.b24, b.b24)};
}

SectionRadiationTable SectionRadiationTable::Create(const SectionContour& contour, double rho,
                                                    double g, const Settings& settings) {
  Require(settings.frequencies >= 2, "section radiation table: at least 2 frequencies");
  Require(std::isfinite(settings.max_frequency_radps) && settings.max_frequency_radps >= 0.0,
          "section radiation table: max_frequency must be >= 0");
  SectionRadiationTable t;
  t.gravity_ = g;
  t.mean_draft_m_ = MeanDraft(contour);
  const double w_max = settings.max_frequency_radps > 0.0
                           ? settings.max_frequency_radps
                           : std::min(12.0, 0.85 * FirstIrregularFrequency(contour, g));
  const SectionContour fine = RefinedContour(contour);
  for (int k = 1; k <= settings.frequencies; ++k) {
    const double w = w_max * k / settings.frequencies;
    t.omega_.push_back(w);
    t.values_.push_back(Richardson(contour, fine, w, rho, g));
  }
  t.infinite_ = Richardson(contour, fine, std::numeric_limits<double>::infinity(), rho, g);
  return t;
}

SectionRadiation SectionRadiationTable::Tail(const SectionRadiation& at_max,
                                             const SectionRadiation& inf, double wm, double w,
                                             double mean_draft, double g) {
  const auto mix = [](double p, double q, double s) { return p + s * (q - p); };
  const double s = 1.0 - (wm * wm) / (w * w);
  const double decay = std::pow(wm / w, 3) * std::exp(-2.0 * (w * w - wm * wm) / g * mean_draft);
  SectionRadiation r;
  r.a22 = mix(at_max.a22, inf.a22, s);
  r.a33 = mix(at_max.a33, inf.a33, s);
  r.a44 = mix(at_max.a44, inf.a44, s);
  r.a24 = mix(at_max.a24, inf.a24, s);
  r.b22 = at_max.b22 * decay;
  r.b33 = at_max.b33 * decay;
  r.b44 = at_max.b44 * decay;
  r.b24 = at_max.b24 * decay;
  return r;
}

SectionRadiation SectionRadiationTable::At(double w) const {
  if (!(w < std::numeric_limits<double>::infinity())) return infinite_;
  if (w >= omega_.back()) {
    return Tail(values_.back(), infinite_, omega_.back(), w, mean_draft_m_, gravity_);
  }
  if (w <= omega_.front()) {
    // Below the table: a(ω₀) held, the damping falling linearly to 0 at ω = 0.
    SectionRadiation r = values_.front();
    const double f = std::max(0.0, w) / omega_.front();
    r.b22 *= f;
    r.b33 *= f;
    r.b44 *= f;
    r.b24 *= f;
    return r;
  }
  const double dw = omega_[1] - omega_[0];
  const size_t k = std::min(omega_.size() - 2, static_cast<size_t>((w - omega_[0]) / dw));
  const double s = (w - omega_[k]) / (omega_[k + 1] - omega_[k]);
  const SectionRadiation& p = values_[k];
  const SectionRadiation& q = values_[k + 1];
  const auto mix = [s](double a, double b) { return a + s * (b - a); };
  return {mix(p.a22, q.a22), mix(p.b22, q.b22), mix(p.a33, q.a33), mix(p.b33, q.b33),
          mix(p.a44, q.a44), mix(p.b44, q.b44), mix(p.a24, q.a24), mix(p.b24, q.b24)};
}

}  // namespace towsim::hydro
