#include "towsim/hydro/sections.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

constexpr int kIntervals = kTabulatedLevels - 1;

// Area and first moment about ζ = 0 of a tabulated section below ζ = top (clamped to the
// section): whole trapezoids up to the level below `top`, then the part of the next one.
struct AreaMoment {
  double area_m2 = 0.0;
  double moment_m3 = 0.0;
};

AreaMoment TabulatedBelow(const Section& s, double top) {
  AreaMoment r;
  const double D = s.height_m;
  for (int k = 0; k < kIntervals; ++k) {
    const double z0 = TabulationLevel(D, k);
    if (z0 >= top) break;
    const double z1_full = TabulationLevel(D, k + 1);
    const double w0 = s.breadth_m[k];
    double z1 = z1_full, w1 = s.breadth_m[k + 1];
    if (top < z1_full) {
      z1 = top;
      w1 = BreadthAt(s, top);
    }
    // Trapezoid of height t and breadths w0, w1: area t (w0 + w1)/2, moment about its base
    // ∫₀ᵗ s w(s) ds = t² (w0 + 2 w1)/6.
    const double t = z1 - z0;
    const double area = 0.5 * t * (w0 + w1);
    r.area_m2 += area;
    r.moment_m3 += z0 * area + t * t * (w0 + 2.0 * w1) / 6.0;
  }
  return r;
}

}  // namespace

double TabulationLevel(double D, int k) {
  if (k >= kIntervals) return 0.5 * D;
  return -0.5 * D + D * k / kIntervals;
}

Section TabulatedSection(double D, const std::array<double, kTabulatedLevels>& breadth) {
  if (!std::isfinite(D) || D < 0.0) {
    throw std::invalid_argument("tabulated section: height must be finite and >= 0, got " +
                                std::to_string(D));
  }
  Section s;
  s.shape = SectionShape::kTabulated;
  s.height_m = D;
  for (int k = 0; k < kTabulatedLevels; ++k) {
    if (!std::isfinite(breadth[k]) || breadth[k] < 0.0) {
      throw std::invalid_argument("tabulated section: breadth at level " + std::to_string(k) +
                                  " must be finite and >= 0, got " + std::to_string(breadth[k]));
    }
    s.beam_m = std::max(s.beam_m, breadth[k]);
  }
  s.breadth_m = breadth;
  return s;
}

double SectionArea(const Section& s) {
  if (s.shape == SectionShape::kTabulated) return TabulatedBelow(s, 0.5 * s.height_m).area_m2;
  if (s.shape == SectionShape::kRectangle) return s.beam_m * s.height_m;
  return kPi * 0.25 * s.beam_m * s.height_m;
}

double BreadthAt(const Section& s, double zeta) {
  const double b = 0.5 * s.height_m;
  if (b <= 0.0 || std::abs(zeta) > b) return 0.0;
  if (s.shape == SectionShape::kRectangle) return s.beam_m;
  if (s.shape == SectionShape::kTabulated) {
    // Interval k holding ζ, and the fraction of the way up it.
    const double u = (zeta + b) / s.height_m * kIntervals;
    if (std::isnan(u)) return u;
    const int k = std::clamp(static_cast<int>(u), 0, kIntervals - 1);
    const double f = std::clamp(u - k, 0.0, 1.0);
    return s.breadth_m[k] + f * (s.breadth_m[k + 1] - s.breadth_m[k]);
  }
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
  if (s.shape == SectionShape::kTabulated) {
    const AreaMoment below = TabulatedBelow(s, r.top_zeta_m);
    r.area_m2 = below.area_m2;
    r.centroid_zeta_m = r.area_m2 > 0.0 ? below.moment_m3 / r.area_m2 : -half;
  } else if (s.shape == SectionShape::kRectangle) {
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
    if (s.shape == SectionShape::kTabulated) {
      // Double-body Lewis form of the section's lower half (beam B, draft D/2, area A/2).
      const double sigma = SectionArea(s) / (s.beam_m * s.height_m);
      return rho * kPi * a * a * LewisHeaveCoefficient(s.beam_m / s.height_m, sigma);
    }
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

double SwayAddedMassPerLength(const Section& s, double rho) {
  if (s.beam_m <= 0.0 || s.height_m <= 0.0) return 0.0;
  const double a = 0.5 * s.height_m;  // the half-"beam" of the section on its side
  if (s.shape == SectionShape::kEllipse) return rho * kPi * a * a;
  const double sigma =
      s.shape == SectionShape::kTabulated ? SectionArea(s) / (s.beam_m * s.height_m) : 1.0;
  return rho * kPi * a * a * LewisHeaveCoefficient(s.height_m / s.beam_m, sigma);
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

double HeaveRadiationDamping::PerLengthAt(double waterline_beam_m, double draft_m) const {
  return waterline_beam_m == beam_
             ? PerLength(draft_m)
             : HeaveRadiationDampingPerLength(waterline_beam_m, draft_m, omega_, rho_, g_);
}

}  // namespace towsim::hydro
