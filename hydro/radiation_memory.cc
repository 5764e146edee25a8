#include "towsim/hydro/radiation_memory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/require.h"
#include "towsim/hydro/sections.h"

namespace towsim::hydro {
namespace {

// Kernel lengths beyond this are a units mistake (e.g. dt in ms), not a simulation.
constexpr double kMaxKernelSamples = 1e7;
// Frequencies per block of the cos/sin rotation recurrence before it is re-seeded from
// std::cos/std::sin: bounds the recurrence's rounding drift to about kBlock · 2⁻⁵³ relative.
constexpr std::size_t kBlock = 64;

void CheckSettings(const RetardationKernelSettings& s) {
  Require(std::isfinite(s.time_step_s) && s.time_step_s > 0.0,
          "RetardationKernelSettings.time_step_s must be > 0", s.time_step_s);
  Require(std::isfinite(s.duration_s) && s.duration_s > 0.0,
          "RetardationKernelSettings.duration_s must be > 0", s.duration_s);
  Require(s.duration_s / s.time_step_s < kMaxKernelSamples,
          "RetardationKernelSettings.duration_s / time_step_s must be < 1e7 samples",
          s.duration_s / s.time_step_s);
  Require(std::isfinite(s.max_frequency_step_radps) && s.max_frequency_step_radps > 0.0,
          "RetardationKernelSettings.max_frequency_step_radps must be > 0",
          s.max_frequency_step_radps);
  Require(std::isfinite(s.max_cutoff_radps) && s.max_cutoff_radps > 0.0,
          "RetardationKernelSettings.max_cutoff_radps must be > 0", s.max_cutoff_radps);
  Require(s.cutoff_relative_threshold > 0.0 && s.cutoff_relative_threshold < 1.0,
          "RetardationKernelSettings.cutoff_relative_threshold must be in (0, 1)",
          s.cutoff_relative_threshold);
}

// (1 − sin θ/θ)/θ without the cancellation of the direct form at small θ (series to θ⁵; the
// next term θ⁷/362880 is below 1e-19 for θ < 1e-2).
double OneMinusSincOverTheta(double theta) {
  if (theta < 1e-2) {
    const double t2 = theta * theta;
    return theta * (1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 / 5040.0));
  }
  return (1.0 - std::sin(theta) / theta) / theta;
}

double Sinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }

// Time samples whose cosine sums run side by side: independent recurrences the compiler can
// put in SIMD lanes, each lane doing exactly the operations of a lone sum.
constexpr std::size_t kLanes = 4;

// sum[l] = Σ_k w[k] cos(k θ_l) for kLanes angles, the cosines from a rotation recurrence
// re-seeded every kBlock terms.
void CosineSums(std::span<const double> w, const double (&theta)[kLanes], double (&sum)[kLanes]) {
  double cr[kLanes], sr[kLanes], c[kLanes], s[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) {
    cr[l] = std::cos(theta[l]);
    sr[l] = std::sin(theta[l]);
    sum[l] = 0.0;
  }
  for (std::size_t k0 = 0; k0 < w.size(); k0 += kBlock) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double phase = static_cast<double>(k0) * theta[l];
      c[l] = std::cos(phase);
      s[l] = std::sin(phase);
    }
    const std::size_t k1 = std::min(w.size(), k0 + kBlock);
    for (std::size_t k = k0; k < k1; ++k) {
      for (std::size_t l = 0; l < kLanes; ++l) {
        sum[l] += w[k] * c[l];
        const double c_next = c[l] * cr[l] - s[l] * sr[l];
        s[l] = s[l] * cr[l] + c[l] * sr[l];
        c[l] = c_next;
      }
    }
  }
}

}  // namespace

RetardationKernel RetardationKernel::FromDamping(const DampingFunction& damping,
                                                 const RetardationKernelSettings& settings,
                                                 Sign sign) {
  CheckSettings(settings);
  if (!damping) throw std::invalid_argument("RetardationKernel::FromDamping: no damping function");
  RetardationKernel kernel;
  kernel.dt_ = settings.time_step_s;
  const auto n =
      static_cast<std::size_t>(std::ceil(settings.duration_s / settings.time_step_s)) + 1;
  const double t_max = kernel.dt_ * static_cast<double>(n - 1);

  // Frequency grid: dω <= the setting and <= π/(16 t_max), ending exactly on the cap.
  const double dw_max = std::min(settings.max_frequency_step_radps, kPi / (16.0 * t_max));
  const auto n_cap = static_cast<std::size_t>(std::ceil(settings.max_cutoff_radps / dw_max));
  const double dw = settings.max_cutoff_radps / static_cast<double>(n_cap);
  kernel.dw_ = dw;

  // Sweep b over [0, cap]; reject non-finite values (and negative ones where b is diagonal).
  std::vector<double> b(n_cap + 1);
  for (std::size_t k = 0; k <= n_cap; ++k) {
    const double omega = dw * static_cast<double>(k);
    b[k] = damping(omega);
    if (!std::isfinite(b[k]) || (sign == Sign::kNonNegative && b[k] < 0.0)) {
      std::ostringstream os;
      os.precision(17);
      os << "RetardationKernel: damping b(ω) must be finite"
         << (sign == Sign::kNonNegative ? " and >= 0" : "") << ", got " << b[k]
         << " at ω = " << omega << " rad/s";
      throw std::invalid_argument(os.str());
    }
    kernel.max_b_ = std::max(kernel.max_b_, std::abs(b[k]));
  }

  // Cut-off: the grid frequency after the last significant |b| (or the cap).
  const double floor_b = settings.cutoff_relative_threshold * kernel.max_b_;
  std::size_t last = 0;
  for (std::size_t k = 0; k <= n_cap; ++k) {
    if (std::abs(b[k]) >= floor_b && b[k] != 0.0) last = k;
  }
  const std::size_t n_w = std::min(last + 1, n_cap);
  kernel.capped_ = last == n_cap;
  kernel.cutoff_ = dw * static_cast<double>(n_w);
  b.resize(n_w + 1);

  // Trapezoid weights of the piecewise-linear interpolant's nodes.
  const double b_end = b[n_w];
  b.front() *= 0.5;
  b.back() *= 0.5;

  // K(t_j) = (2/π)[dω sinc²(θ/2) Σ w_k cos kθ + b_N sin(Ωt) (1 − sinc θ)/t], θ = t dω.
  kernel.samples_.resize(n);
  for (std::size_t j0 = 0; j0 < n; j0 += kLanes) {
    // A group of kLanes samples (the last group repeats its first time in unused lanes).
    double theta[kLanes], sums[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t j = j0 + l < n ? j0 + l : j0;
      theta[l] = kernel.dt_ * static_cast<double>(j) * dw;
    }
    CosineSums(b, theta, sums);
    for (std::size_t l = 0; l < kLanes && j0 + l < n; ++l) {
      const double t = kernel.dt_ * static_cast<double>(j0 + l);
      const double sinc_half = Sinc(0.5 * theta[l]);
      double k_t = dw * sinc_half * sinc_half * sums[l];
      if (b_end != 0.0) {
        k_t += b_end * std::sin(kernel.cutoff_ * t) * dw * OneMinusSincOverTheta(theta[l]);
      }
      kernel.samples_[j0 + l] = (2.0 / kPi) * k_t;
    }
  }
  return kernel;
}

RetardationKernel RetardationKernel::ForStripSection(double waterline_beam_m, double draft_m,
                                                     double density_kgpm3, double gravity_mps2,
                                                     const RetardationKernelSettings& settings) {
  Require(std::isfinite(waterline_beam_m) && waterline_beam_m > 0.0,
          "RetardationKernel::ForStripSection: waterline beam must be > 0 m", waterline_beam_m);
  Require(std::isfinite(draft_m) && draft_m > 0.0,
          "RetardationKernel::ForStripSection: draft must be > 0 m", draft_m);
  Require(std::isfinite(density_kgpm3) && density_kgpm3 > 0.0,
          "RetardationKernel::ForStripSection: density must be > 0 kg/m³", density_kgpm3);
  Require(std::isfinite(gravity_mps2) && gravity_mps2 > 0.0,
          "RetardationKernel::ForStripSection: gravity must be > 0 m/s²", gravity_mps2);
  return FromDamping(
      [&](double omega) {
        return HeaveRadiationDampingPerLength(waterline_beam_m, draft_m, omega, density_kgpm3,
                                              gravity_mps2);
      },
      settings);
}

double RetardationKernel::DampingAt(double omega) const {
  Require(std::isfinite(omega) && omega >= 0.0,
          "RetardationKernel::DampingAt: ω must be >= 0 rad/s", omega);
  const std::size_t n = samples_.size();
  double sum = 0.5 * samples_[0];
  for (std::size_t j = 1; j + 1 < n; ++j) {
    sum += samples_[j] * std::cos(omega * dt_ * static_cast<double>(j));
  }
  sum += 0.5 * samples_[n - 1] * std::cos(omega * duration_s());
  return dt_ * sum;
}

double RetardationKernel::AddedMassChangeAt(double omega) const {
  Require(std::isfinite(omega) && omega > 0.0,
          "RetardationKernel::AddedMassChangeAt: ω must be > 0 rad/s", omega);
  const std::size_t n = samples_.size();
  double sum = 0.0;  // the j = 0 term is K(0) sin 0 = 0
  for (std::size_t j = 1; j + 1 < n; ++j) {
    sum += samples_[j] * std::sin(omega * dt_ * static_cast<double>(j));
  }
  sum += 0.5 * samples_[n - 1] * std::sin(omega * duration_s());
  return -dt_ * sum / omega;
}

RadiationMemory::RadiationMemory(std::size_t channels, std::size_t kernel_size, double time_step_s)
    : channels_(channels), size_(kernel_size), dt_(time_step_s) {
  Require(channels >= 1, "RadiationMemory: channels must be >= 1", 0.0);
  Require(kernel_size >= 2, "RadiationMemory: kernel_size must be >= 2",
          static_cast<double>(kernel_size));
  Require(std::isfinite(time_step_s) && time_step_s > 0.0,
          "RadiationMemory: time_step_s must be > 0", time_step_s);
  history_.assign(channels_ * 2 * size_, 0.0);
}

void RadiationMemory::Push(std::span<const double> velocities) {
  if (velocities.size() != channels_) {
    throw std::invalid_argument("RadiationMemory::Push: got " + std::to_string(velocities.size()) +
                                " velocities for " + std::to_string(channels_) + " channels");
  }
  // The newest sample goes one ring position back, written twice so that the window
  // [head_, head_ + size_) is contiguous, newest first.
  head_ = head_ == 0 ? size_ - 1 : head_ - 1;
  for (std::size_t c = 0; c < channels_; ++c) {
    double* ring = history_.data() + c * 2 * size_;
    ring[head_] = velocities[c];
    ring[head_ + size_] = velocities[c];
  }
  ++pushes_;
}

void RadiationMemory::CheckKernel(const RetardationKernel& kernel) const {
  if (kernel.size() != size_ || kernel.time_step_s() != dt_) {
    std::ostringstream os;
    os.precision(17);
    os << "RadiationMemory: kernel of " << kernel.size()
       << " samples at dt = " << kernel.time_step_s() << " s does not fit a history of " << size_
       << " samples at dt = " << dt_ << " s";
    throw std::invalid_argument(os.str());
  }
}

double RadiationMemory::Convolve(std::size_t channel, std::span<const double> k) const {
  const double* v = history_.data() + channel * 2 * size_ + head_;  // v[j] = v(t − j dt)
  // Σ_j K_j v_j in four interleaved partial sums (a fixed order, so the result does not depend
  // on the compiler's vectorisation), then the trapezoid's half weights at both ends.
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  const std::size_t n4 = size_ - size_ % 4;
  for (std::size_t j = 0; j < n4; j += 4) {
    for (std::size_t l = 0; l < 4; ++l) acc[l] += k[j + l] * v[j + l];
  }
  for (std::size_t j = n4; j < size_; ++j) acc[j - n4] += k[j] * v[j];
  const double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  const double ends = 0.5 * (k[0] * v[0] + k[size_ - 1] * v[size_ - 1]);
  return dt_ * (sum - ends);
}

double RadiationMemory::Force(std::size_t channel, const RetardationKernel& kernel) const {
  if (channel >= channels_) {
    throw std::invalid_argument("RadiationMemory::Force: channel " + std::to_string(channel) +
                                " out of range (" + std::to_string(channels_) + " channels)");
  }
  CheckKernel(kernel);
  return Convolve(channel, kernel.samples());
}

void RadiationMemory::Forces(std::span<const RetardationKernel* const> kernels,
                             std::span<double> out) const {
  if (kernels.size() != channels_ || out.size() != channels_) {
    throw std::invalid_argument("RadiationMemory::Forces: got " + std::to_string(kernels.size()) +
                                " kernels and " + std::to_string(out.size()) + " outputs for " +
                                std::to_string(channels_) + " channels");
  }
  for (std::size_t c = 0; c < channels_; ++c) {
    if (kernels[c] == nullptr) {
      throw std::invalid_argument("RadiationMemory::Forces: kernel " + std::to_string(c) +
                                  " is null");
    }
    CheckKernel(*kernels[c]);
  }
  for (std::size_t c = 0; c < channels_; ++c) out[c] = Convolve(c, kernels[c]->samples());
}

void RadiationMemory::Reset() {
  std::fill(history_.begin(), history_.end(), 0.0);
  head_ = 0;
  pushes_ = 0;
}

}  // namespace towsim::hydro
