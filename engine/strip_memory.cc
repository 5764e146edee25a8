#include "towsim/engine/strip_memory.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "towsim/hydro/section_radiation.h"

namespace towsim {
namespace {

using hydro::RetardationKernel;

// The kernel of one coefficient of `table`.
template <class Coefficient>
RetardationKernel KernelOf(const hydro::SectionRadiationTable& table, Coefficient b,
                           const hydro::RetardationKernelSettings& settings,
                           RetardationKernel::Sign sign) {
  return RetardationKernel::FromDamping([&table, b](double w) { return b(table.At(w)); }, settings,
                                        sign);
}

}  // namespace

RadiationKernels BuildRadiationKernels(const hydro::StripBody& body, double heave_z_m,
                                       double density_kgpm3, double gravity_mps2,
                                       const RadiationKernelBuild& build) {
  hydro::RetardationKernelSettings ks;
  ks.time_step_s = build.time_step_s;
  const hydro::CalmPiercingSections sections = body.PiercingSectionsAt(heave_z_m, build.panels);
  constexpr auto kDiagonal = RetardationKernel::Sign::kNonNegative;
  RadiationKernels out;
  for (const hydro::SectionContour& contour : sections.contours) {
    const hydro::SectionRadiationTable table = hydro::SectionRadiationTable::Create(
        contour, density_kgpm3, gravity_mps2, {build.frequencies, 0.0});
    out.kernels.push_back(KernelOf(
        table, [](const hydro::SectionRadiation& r) { return r.b33; }, ks, kDiagonal));
    if (!build.sway_roll) continue;
    out.sway.push_back(KernelOf(
        table, [](const hydro::SectionRadiation& r) { return r.b22; }, ks, kDiagonal));
    out.coupling.push_back(KernelOf(
        table, [](const hydro::SectionRadiation& r) { return r.b24; }, ks,
        RetardationKernel::Sign::kAny));
    out.roll.push_back(KernelOf(
        table, [](const hydro::SectionRadiation& r) { return r.b44; }, ks, kDiagonal));
  }
  // A strip dry or fully submerged at rest (a gap in a mesh hull, a bulb) radiates nothing in
  // the linearised memory: the zero kernel.
  const int zero_kernel = static_cast<int>(out.kernels.size());
  const RetardationKernel zero = RetardationKernel::FromDamping([](double) { return 0.0; }, ks);
  out.kernels.push_back(zero);
  if (build.sway_roll) {
    out.sway.push_back(zero);
    out.coupling.push_back(zero);
    out.roll.push_back(zero);
  }
  for (int k : sections.strip_section) out.strip_kernel.push_back(k < 0 ? zero_kernel : k);
  out.calm_heave_z_m = heave_z_m;
  return out;
}

namespace {

// Throws unless `k` has one index per strip into non-empty kernel lists of one size and step.
void CheckKernels(const RadiationKernels& k, std::size_t strips) {
  const std::size_t n_k = k.kernels.size();
  if (k.strip_kernel.size() != strips || n_k == 0) {
    throw std::invalid_argument("radiation memory: one kernel index per strip");
  }
  if (k.has_sway_roll() &&
      (k.sway.size() != n_k || k.coupling.size() != n_k || k.roll.size() != n_k)) {
    throw std::invalid_argument(
        "radiation memory: one sway, coupling and roll kernel per heave kernel");
  }
  const std::size_t size = k.kernels[0].size();
  const double dt = k.kernels[0].time_step_s();
  const auto fits = [size, dt](const std::vector<RetardationKernel>& list) {
    for (const RetardationKernel& kernel : list) {
      if (kernel.size() != size || kernel.time_step_s() != dt) return false;
    }
    return true;
  };
  if (!fits(k.kernels) || !fits(k.sway) || !fits(k.coupling) || !fits(k.roll)) {
    throw std::invalid_argument("radiation memory: the kernels differ in length or time step");
  }
  for (int i : k.strip_kernel) {
    if (i < 0 || static_cast<std::size_t>(i) >= n_k) {
      throw std::invalid_argument("radiation memory: bad kernel index");
    }
  }
}

bool IsZero(const RetardationKernel& k) { return k.max_damping() == 0.0; }

}  // namespace

BodyMemoryTerm::BodyMemoryTerm(const hydro::StripBody& body, RadiationKernels kernels)
    : kernels_(std::move(kernels)), body_(&body) {
  const std::vector<hydro::Strip>& strips = body.strips();
  CheckKernels(kernels_, strips.size());
  const bool sway_roll = kernels_.has_sway_roll();
  if (sway_roll && !body.has_section_radiation()) {
    throw std::invalid_argument(
        "radiation memory: sway and roll kernels need the body's solved sections "
        "(WithSectionRadiation at the heave the kernels were built at)");
  }
  // One group per kernel that radiates (the zero kernel of dry or submerged strips has none).
  std::vector<int> group_of_kernel(kernels_.kernels.size(), -1);
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const auto k = static_cast<std::size_t>(kernels_.strip_kernel[i]);
    const bool radiates = !IsZero(kernels_.kernels[k]) ||
                          (sway_roll && !(IsZero(kernels_.sway[k]) && IsZero(kernels_.roll[k]) &&
                                          IsZero(kernels_.coupling[k])));
    if (!radiates) {
      strip_group_.push_back(-1);
      continue;
    }
    if (group_of_kernel[k] < 0) {
      group_of_kernel[k] = static_cast<int>(groups_.size());
      Group g;
      g.kernel = k;
      g.station_m = strips[i].x_B;
      groups_.push_back(g);
    }
    Group& g = groups_[group_of_kernel[k]];
    g.length_m += strips[i].length_m;
    g.length_x_m2 += strips[i].length_m * strips[i].x_B;
    if (strips[i].x_B != g.station_m) g.single_station = false;
    strip_group_.push_back(group_of_kernel[k]);
  }
  std::size_t channels = 0;
  for (Group& g : groups_) {
    g.channel = channels;
    channels += (g.single_station ? 1 : 2) * (sway_roll ? 2 : 1);
  }
  roll_channel_ = channels;
  if (sway_roll) ++channels;
  memory_ = std::make_unique<hydro::RadiationMemory>(std::max<std::size_t>(channels, 1),
                                                     kernels_.kernels[0].size(),
                                                     kernels_.kernels[0].time_step_s());
  channels_.assign(memory_->channels(), 0.0);
  relative_velocity_.assign(strips.size(), 0.0);
  io_.relative_velocity = relative_velocity_;
  if (sway_roll) {
    sway_velocity_.assign(strips.size(), 0.0);
    io_.sway_relative_velocity = sway_velocity_;
  }
}

hydro::StripRadiationIO* BodyMemoryTerm::Exchange() {
  // Per group: the heave force Σ L μ3 and its x-moment Σ L x μ3; the sway force Σ L μ2, its
  // x-moment Σ L x μ2 and the roll moment Σ L μ4 (μ2 = K22 ∗ v_O + K24 ∗ p, μ4 = K24 ∗ v_O +
  // K44 ∗ p). The strip forces are −L μ along z_B at (x, 0, z_S) and along y_B at
  // (x, 0, z_O), z_O = −calm heave, and −L μ4 about x_B; their moments about the origin are
  // r × F: (0, −x F_z, 0) and (−z_O F_y, 0, x F_y).
  const hydro::RadiationMemory& m = *memory_;
  const bool sway_roll = kernels_.has_sway_roll();
  const double z_O = -kernels_.calm_heave_z_m;
  double f_y = 0.0, f_z = 0.0, m_x = 0.0, m_y = 0.0, m_z = 0.0;
  for (const Group& g : groups_) {
    const std::size_t c = g.channel, weighted = g.single_station ? 0 : 1;
    const double heave = m.Force(c, kernels_.kernels[g.kernel]);
    const double heave_x =
        g.single_station ? g.station_m * heave : m.Force(c + 1, kernels_.kernels[g.kernel]);
    f_z -= heave;
    m_y += heave_x;
    if (!sway_roll) continue;
    const std::size_t v = c + 1 + weighted;  // Σ L v_O (and Σ L x v_O after it)
    const RetardationKernel& k22 = kernels_.sway[g.kernel];
    const RetardationKernel& k24 = kernels_.coupling[g.kernel];
    const double p24 = m.Force(roll_channel_, k24),
                 p44 = m.Force(roll_channel_, kernels_.roll[g.kernel]);
    const double sway = m.Force(v, k22) + g.length_m * p24;
    const double sway_x =
        g.single_station ? g.station_m * sway : m.Force(v + 1, k22) + g.length_x_m2 * p24;
    const double roll = m.Force(v, k24) + g.length_m * p44;
    f_y -= sway;
    m_x += z_O * sway - roll;
    m_z -= sway_x;
  }
  wrench_B_ << 0.0, f_y, f_z, m_x, m_y, m_z;
  io_.roll_rate_radps = 0.0;
  return &io_;
}

void BodyMemoryTerm::Push() {
  std::fill(channels_.begin(), channels_.end(), 0.0);
  const std::vector<hydro::Strip>& strips = body_->strips();
  const bool sway_roll = kernels_.has_sway_roll();
  for (std::size_t i = 0; i < strips.size(); ++i) {
    if (strip_group_[i] < 0) continue;
    const Group& g = groups_[strip_group_[i]];
    const double L = strips[i].length_m, x = strips[i].x_B;
    std::size_t c = g.channel;
    channels_[c++] += L * relative_velocity_[i];
    if (!g.single_station) channels_[c++] += L * x * relative_velocity_[i];
    if (!sway_roll) continue;
    channels_[c++] += L * sway_velocity_[i];
    if (!g.single_station) channels_[c] += L * x * sway_velocity_[i];
  }
  if (sway_roll) channels_[roll_channel_] = io_.roll_rate_radps;
  memory_->Push(channels_);
}

}  // namespace towsim
