#include "hydro/sections.h"

#include <algorithm>
#include <cmath>

#include "hydro/frames.h"

namespace towsim::hydro {

double SectionArea(const Section& s) {
  if (s.shape == SectionShape::kRectangle) return s.beam_m * s.height_m;
  return kPi * 0.25 * s.beam_m * s.height_m;
}

double BreadthAt(const Section& s, double zeta) {
  const double b = 0.5 * s.height_m;
  if (b <= 0.0 || std::abs(zeta) > b) return 0.0;
  if (s.shape == SectionShape::kRectangle) return s.beam_m;
  const double u = zeta / b;
  return s.beam_m * std::sqrt(std::max(0.0, 1.0 - u * u));
}

ImmersedSection Immerse(const Section& s, double h) {
  ImmersedSection r;
  const double half = 0.5 * s.height_m;
  r.bottom_zeta_m = -half;
  if (h <= -half || s.beam_m <= 0.0 || s.height_m <= 0.0) {
    r.top_zeta_m = -half;
    return r;
  }
  r.fully_submerged = h >= half;
  r.top_zeta_m = std::min(h, half);
  r.draft_m = r.top_zeta_m - r.bottom_zeta_m;
  if (s.shape == SectionShape::kRectangle) {
    r.area_m2 = s.beam_m * r.draft_m;
    r.centroid_zeta_m = 0.5 * (r.top_zeta_m + r.bottom_zeta_m);
  } else {
    // Ellipse with semi-axes a (horizontal), b (vertical) cut at ζ = h, u = h/b:
    // area = a b (π/2 + u√(1−u²) + asin u), first moment = −(2/3) a b² (1−u²)^{3/2}.
    const double a = 0.5 * s.beam_m, b = half;
    const double u = std::clamp(r.top_zeta_m / b, -1.0, 1.0);
    const double root = std::sqrt(std::max(0.0, 1.0 - u * u));
    r.area_m2 = a * b * (0.5 * kPi + u * root + std::asin(u));
    const double moment = -(2.0 / 3.0) * a * b * b * root * root * root;
    r.centroid_zeta_m = r.area_m2 > 0.0 ? moment / r.area_m2 : -half;
  }
  r.waterline_beam_m = r.fully_submerged ? 0.0 : BreadthAt(s, r.top_zeta_m);
  return r;
}

double LewisHeaveCoefficient(double H0, double sigma, bool* clamped) {
  // Lewis map x + iy = a[(1+a1)ζ + a3/ζ³] fitted to the beam/draft ratio and area coefficient
  // (e.g. Journée & Massie §6.3.1): c1 = 3 + 4σ/π + (1 − 4σ/π)((H0−1)/(H0+1))²,
  // a3 = (−c1 + 3 + √(9 − 2 c1))/c1, a1 = (1 + a3)(H0 − 1)/(H0 + 1),
  // C33 = ((1 + a1)² + 3 a3²)/(1 + a1 + a3)².
  bool was_clamped = false;
  // Area coefficient range of conventional (loop-free) Lewis forms: 3π/32 (2 − 1/H0) < σ <
  // 3π/32 (10 + H0 + 1/H0); clamp into it.
  const double h0 = std::max(H0, 1e-6);
  const double sigma_min = 3.0 * kPi / 32.0 * (2.0 - 1.0 / h0);
  const double sigma_max = 3.0 * kPi / 32.0 * (10.0 + h0 + 1.0 / h0);
  double sg = sigma;
  if (sg < sigma_min) {
    sg = sigma_min;
    was_clamped = true;
  }
  if (sg > sigma_max) {
    sg = sigma_max;
    was_clamped = true;
  }
  const double r = (h0 - 1.0) / (h0 + 1.0);
  const double c1 = 3.0 + 4.0 * sg / kPi + (1.0 - 4.0 * sg / kPi) * r * r;
  const double disc = std::max(0.0, 9.0 - 2.0 * c1);
  if (9.0 - 2.0 * c1 < 0.0) was_clamped = true;
  const double a3 = (-c1 + 3.0 + std::sqrt(disc)) / c1;
  const double a1 = (1.0 + a3) * r;
  if (clamped) *clamped = was_clamped;
  const double num = (1.0 + a1) * (1.0 + a1) + 3.0 * a3 * a3;
  const double den = (1.0 + a1 + a3) * (1.0 + a1 + a3);
  return num / den;
}

double HeaveAddedMassPerLength(const Section& s, double h, double rho) {
  const ImmersedSection im = Immerse(s, h);
  if (im.area_m2 <= 0.0) return 0.0;
  const double a = 0.5 * s.beam_m;
  if (im.fully_submerged) {
    if (s.shape == SectionShape::kEllipse) return rho * kPi * a * a;
    // Double-body rectangle: the Lewis coefficient of its lower half (beam B, draft D/2).
    const double c = LewisHeaveCoefficient(s.beam_m / s.height_m, 1.0);
    return rho * kPi * a * a * c;
  }
  const double B = im.waterline_beam_m;
  const double T = im.draft_m;
  if (B <= 0.0 || T <= 0.0) return 0.0;
  const double sigma = im.area_m2 / (B * T);
  return LewisHeaveCoefficient(B / (2.0 * T), sigma) * rho * kPi * B * B / 8.0;
}

double HeaveRadiationDampingPerLength(double B, double T, double omega, double rho, double g) {
  if (B <= 0.0 || T <= 0.0 || omega <= 0.0) return 0.0;
  return HeaveRadiationDamping(B, omega, rho, g).PerLength(T);
}

HeaveRadiationDamping::HeaveRadiationDamping(double B, double omega, double rho, double g)
    : beam_(B), omega_(omega), rho_(rho), g_(g), valid_(!(B <= 0.0 || omega <= 0.0)) {
  if (!valid_) return;
  k_ = omega * omega / g;
  beam_sin_ = 2.0 * std::sin(std::min(0.5 * k_ * B, 0.5 * kPi));
}

double HeaveRadiationDamping::PerLength(double T) const {
  if (!valid_ || T <= 0.0) return 0.0;
  // b33 = ρ g² Ā² / ω³ with Ā = 2 sin(k B/2) e^{−k T}.
  const double ratio = beam_sin_ * std::exp(-k_ * T);
  return rho_ * g_ * g_ * ratio * ratio / (omega_ * omega_ * omega_);
}

}  // namespace towsim::hydro
