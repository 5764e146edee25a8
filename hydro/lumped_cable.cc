#include "towsim/hydro/lumped_cable.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

constexpr int kMaxSegments = 100000;
// Segments shorter than this fraction of their unstretched length have no defined direction.
constexpr double kDegenerateFraction = 1e-12;
// The drag limit uses this multiple of the largest relative speed at the start of the step, as
// the speed can grow during the step.
constexpr double kDragSpeedMargin = 2.0;

bool Finite(const Eigen::Vector3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// Throws std::invalid_argument naming the first bad field and its rule, with the value.
void CheckParams(const LumpedCableParams& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  Require(positive(p.unstretched_length_m), "unstretched_length_m must be finite and > 0",
          p.unstretched_length_m);
  Require(p.segments >= 1 && p.segments <= kMaxSegments, "segments must be in [1, 100000]",
          p.segments);
  Require(positive(p.axial_stiffness_N), "axial_stiffness_N must be finite and > 0",
          p.axial_stiffness_N);
  Require(positive(p.mass_per_length_kgpm), "mass_per_length_kgpm must be finite and > 0",
          p.mass_per_length_kgpm);
  Require(std::isfinite(p.weight_per_length_N_per_m), "weight_per_length_N_per_m must be finite",
          p.weight_per_length_N_per_m);
  Require(non_negative(p.diameter_m), "diameter_m must be finite and >= 0", p.diameter_m);
  Require(positive(p.water_density_kgpm3), "water_density_kgpm3 must be finite and > 0",
          p.water_density_kgpm3);
  Require(non_negative(p.normal_drag_coefficient),
          "normal_drag_coefficient must be finite and >= 0", p.normal_drag_coefficient);
  Require(non_negative(p.tangential_drag_coefficient),
          "tangential_drag_coefficient must be finite and >= 0", p.tangential_drag_coefficient);
  Require(non_negative(p.added_mass_coefficient), "added_mass_coefficient must be finite and >= 0",
          p.added_mass_coefficient);
  Require(non_negative(p.internal_damping_Ns), "internal_damping_Ns must be finite and >= 0",
          p.internal_damping_Ns);
  Require(non_negative(p.mass_damping_per_s), "mass_damping_per_s must be finite and >= 0",
          p.mass_damping_per_s);
  Require(Finite(p.current_mps), "current_mps must be finite");
  Require(p.stability_fraction > 0.0 && p.stability_fraction <= 1.0,
          "stability_fraction must be in (0, 1]", p.stability_fraction);
}

}  // namespace

const char* ToString(LumpedCableStatus s) noexcept {
  switch (s) {
    case LumpedCableStatus::kOk:
      return "ok";
    case LumpedCableStatus::kNonFinite:
      return "lumped cable state became non-finite (end motion too violent for the step)";
  }
  return "unknown lumped cable status";
}

LumpedCable LumpedCable::Create(const LumpedCableParams& p) {
  CheckParams(p);
  return LumpedCable(p);
}

LumpedCable::LumpedCable(const LumpedCableParams& p) : p_(p) {
  seg_len_ = p.unstretched_length_m / p.segments;
  node_mass_kg_ = p.mass_per_length_kgpm * seg_len_;
  const double area = 0.25 * kPi * p.diameter_m * p.diameter_m;
  node_added_mass_kg_ = p.added_mass_coefficient * p.water_density_kgpm3 * area * seg_len_;
  node_weight_N_ = p.weight_per_length_N_per_m * seg_len_;
  normal_drag_ = 0.5 * p.water_density_kgpm3 * p.normal_drag_coefficient * p.diameter_m;
  tangential_drag_ =
      0.5 * p.water_density_kgpm3 * p.tangential_drag_coefficient * kPi * p.diameter_m;
  wave_speed_ = std::sqrt(p.axial_stiffness_N / p.mass_per_length_kgpm);
  // Highest axial mode of the chain: omega = 2 c / l, damping ratio zeta = C / (l sqrt(EA m)).
  // Central-difference limit with explicit damping (Belytschko): dt <= 2/omega (sqrt(1+z^2) - z).
  const double omega = 2.0 * wave_speed_ / seg_len_;
  const double zeta =
      p.internal_damping_Ns / (seg_len_ * std::sqrt(p.axial_stiffness_N * p.mass_per_length_kgpm));
  double dt = 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
  if (p.mass_damping_per_s > 0.0) dt = std::min(dt, 2.0 / p.mass_damping_per_s);
  axial_dt_ = p.stability_fraction * dt;
}

void LumpedCable::SampleWater(const WaterVelocityField* field, LumpedCableState* s) const {
  const size_t n = s->position_W.size();
  for (size_t i = 0; i < n; ++i) {
    s->water_W[i] = p_.current_mps;
    if (field != nullptr) s->water_W[i] += field->VelocityAt(s->position_W[i], s->t_s);
  }
}

double LumpedCable::ComputeForces(LumpedCableState* s) const {
  const int n = p_.segments;
  const double l = seg_len_;
  const double ea = p_.axial_stiffness_N;
  // Weight and buoyancy: half a segment's at each end node, a whole segment's inside.
  for (int i = 0; i <= n; ++i) {
    const double share = (i == 0 || i == n) ? 0.5 : 1.0;
    s->force_W[i] = Eigen::Vector3d(0.0, 0.0, -share * node_weight_N_);
  }
  // Largest squared relative speed: sqrt is monotonic and correctly rounded, so one sqrt at the
  // end gives the largest speed exactly.
  double max_speed2 = 0.0;
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d d = s->position_W[j + 1] - s->position_W[j];
    const double len = d.norm();
    const Eigen::Vector3d q =
        len > kDegenerateFraction * l ? Eigen::Vector3d(d / len) : Eigen::Vector3d::Zero();
    s->tangent_W[j] = q;
    // Axial force: elastic plus Kelvin-Voigt while stretched, never compressive.
    const double strain = len / l - 1.0;
    double t = 0.0;
    if (strain > 0.0) {
      const double rate = (s->velocity_W[j + 1] - s->velocity_W[j]).dot(q) / l;
      t = std::max(0.0, ea * strain + p_.internal_damping_Ns * rate);
    }
    s->tension_N[j] = t;
    s->force_W[j] += t * q;
    s->force_W[j + 1] -= t * q;
    // Morison drag on the segment's mean velocity relative to the water, half to each node.
    const Eigen::Vector3d u =
        0.5 * (s->water_W[j] + s->water_W[j + 1]) - 0.5 * (s->velocity_W[j] + s->velocity_W[j + 1]);
    max_speed2 = std::max(max_speed2, u.squaredNorm());
    const double ut = u.dot(q);
    const Eigen::Vector3d un = u - ut * q;
    const Eigen::Vector3d f =
        len * (normal_drag_ * un.norm() * un + tangential_drag_ * std::fabs(ut) * ut * q);
    s->force_W[j] += 0.5 * f;
    s->force_W[j + 1] += 0.5 * f;
  }
  // Optional relaxation damping on the interior nodes.
  if (p_.mass_damping_per_s > 0.0) {
    for (int i = 1; i < n; ++i) {
      s->force_W[i] -= p_.mass_damping_per_s * node_mass_kg_ * s->velocity_W[i];
    }
  }
  s->force_on_bottom_N = s->force_W[0];
  s->force_on_top_N = s->force_W[n];
  return std::sqrt(max_speed2);
}

LumpedCableState LumpedCable::MakeState(const Eigen::Vector3d* points,
                                        const Eigen::Vector3d& v_bottom,
                                        const Eigen::Vector3d& v_top, double t_s,
                                        const WaterVelocityField* field) const {
  const int n = p_.segments;
  LumpedCableState s;
  s.t_s = t_s;
  s.position_W.assign(points, points + n + 1);
  s.velocity_W.resize(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    s.velocity_W[i] = (1.0 - f) * v_bottom + f * v_top;
  }
  s.tension_N.assign(n, 0.0);
  s.water_W.assign(n + 1, Eigen::Vector3d::Zero());
  s.force_W.assign(n + 1, Eigen::Vector3d::Zero());
  s.tangent_W.assign(n, Eigen::Vector3d::Zero());
  SampleWater(field, &s);
  ComputeForces(&s);
  return s;
}

LumpedCableStatus LumpedCable::Advance(double dt_s, const Eigen::Vector3d& bottom_p_W,
                                       const Eigen::Vector3d& bottom_v_W,
                                       const Eigen::Vector3d& top_p_W,
                                       const Eigen::Vector3d& top_v_W,
                                       const WaterVelocityField* field, LumpedCableState* s) const {
  const int n = p_.segments;
  const Eigen::Vector3d p0b = s->position_W[0], v0b = s->velocity_W[0];
  const Eigen::Vector3d p0t = s->position_W[n], v0t = s->velocity_W[n];
  SampleWater(field, s);
  // Sub-step: the axial limit, and the drag limit dt <= 2 / (d drag / d u / mass) with the
  // drag's derivative 2 (1/2 rho C_d d l) |u| per node at a margin over the current speed.
  const double speed =
      kDragSpeedMargin * std::max({ComputeForces(s), (bottom_v_W - s->water_W[0]).norm(),
                                   (top_v_W - s->water_W[n]).norm()});
  double h_max = axial_dt_;
  const double drag_rate = 2.0 * seg_len_ * speed *
                           std::max(normal_drag_ / (node_mass_kg_ + node_added_mass_kg_),
                                    tangential_drag_ / node_mass_kg_);
  if (drag_rate > 0.0) h_max = std::min(h_max, p_.stability_fraction * 2.0 / drag_rate);
  const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / h_max)));
  const double h = dt_s / steps;
  for (int k = 0; k < steps; ++k) {
    if (k > 0) ComputeForces(s);
    // Interior nodes: symplectic Euler with the added mass normal to the local tangent.
    for (int i = 1; i < n; ++i) {
      Eigen::Vector3d tan = s->tangent_W[i - 1] + s->tangent_W[i];
      const double tn = tan.norm();
      const Eigen::Vector3d& f = s->force_W[i];
      Eigen::Vector3d a;
      if (tn > 0.0) {
        tan /= tn;
        const Eigen::Vector3d f_t = f.dot(tan) * tan;
        a = f_t / node_mass_kg_ + (f - f_t) / (node_mass_kg_ + node_added_mass_kg_);
      } else {
        a = f / (node_mass_kg_ + node_added_mass_kg_);
      }
      s->velocity_W[i] += h * a;
      s->position_W[i] += h * s->velocity_W[i];
    }
    // Prescribed ends, linear in time over the step.
    const double tau = static_cast<double>(k + 1) / steps;
    s->position_W[0] = (1.0 - tau) * p0b + tau * bottom_p_W;
    s->velocity_W[0] = (1.0 - tau) * v0b + tau * bottom_v_W;
    s->position_W[n] = (1.0 - tau) * p0t + tau * top_p_W;
    s->velocity_W[n] = (1.0 - tau) * v0t + tau * top_v_W;
  }
  s->t_s += dt_s;
  s->last_substeps = steps;
  ComputeForces(s);
  for (int i = 0; i <= n; ++i) {
    if (!Finite(s->position_W[i]) || !Finite(s->velocity_W[i])) {
      return LumpedCableStatus::kNonFinite;
    }
  }
  if (!Finite(s->force_on_bottom_N) || !Finite(s->force_on_top_N)) {
    return LumpedCableStatus::kNonFinite;
  }
  return LumpedCableStatus::kOk;
}

}  // namespace towsim::hydro
