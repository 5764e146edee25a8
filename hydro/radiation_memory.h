// Cummins radiation memory for strip sections: the retardation kernel K(t) of one section from
// its radiation damping b(ω), and a many-channel velocity history that evaluates the memory
// convolution μ_i(t) = ∫₀^{t_max} K_i(τ) v_i(t − τ) dτ once per time step without allocating.
//
// Sign convention (Cummins 1962, Ogilvie 1964): the radiation force per unit length on strip i is
//   f_i(t) = −a∞_i v̇_i(t) − μ_i(t),
// with a∞ the infinite-frequency added mass and v_i the strip's velocity in the direction of the
// damping (heave: z up). For v = cos ωt this is the frequency-domain −(a(ω) v̇ + b(ω) v), where
//   b(ω) = ∫₀^∞ K(t) cos ωt dt,   a(ω) − a∞ = −(1/ω) ∫₀^∞ K(t) sin ωt dt,
//   K(t) = (2/π) ∫₀^∞ b(ω) cos ωt dω.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace towsim::hydro {

/// How a RetardationKernel is sampled and integrated. Defaults suit the heave damping of ship
/// strips (beam about 2.5 m, drafts 0.3–1 m); all in SI.
struct RetardationKernelSettings {
  /// Time step dt > 0 [s] of the samples t_j = j dt (the simulation's step).
  double time_step_s = 0.01;
  /// Kernel length t_max > 0 [s]: n = ceil(duration / dt) + 1 samples, t_max = (n − 1) dt.
  /// Strip kernels decay only like −(2/π) ρ B²/t² (b ≈ ρ B² ω at low ω), so cutting them at
  /// t_max changes b(ω) by about (2/π) ρ B²/(ω t_max²): for B = 2.5 m at most 74, 18 and
  /// 7 N s/m² over 0.5–6 rad/s for 10, 20 and 30 s (peak b 5900–9200 N s/m² for T = 1–0.3 m).
  double duration_s = 20.0;
  /// Largest frequency step dω [rad/s] of the quadrature. The step used is at most this and at
  /// most π / (16 t_max) (32 nodes per period of cos ωt at t = t_max), shrunk so that the grid
  /// ends exactly on the cap. The Filon weights integrate cos ωt exactly, so dω is set by b's
  /// curvature (error ∝ dω², ~1e-6 of K(0) for strips at 0.005 rad/s); the t_max rule keeps the
  /// grid's alias of the kernel, at t = 2π/dω − t, 32 t_max away, beyond any kernel length.
  double max_frequency_step_radps = 0.005;
  /// The sweep evaluates b on [0, max_cutoff_radps]; the quadrature stops at the first grid
  /// frequency beyond which every swept b is below cutoff_relative_threshold · max b (or at the
  /// cap if b never decays that far; RetardationKernel::cutoff_capped() then says so).
  double max_cutoff_radps = 60.0;
  double cutoff_relative_threshold = 1e-9;  ///< in (0, 1)
};

/// The retardation (memory) kernel K(t_j), j = 0 … n−1, of one section. Immutable once built.
///
/// Quadrature: b is sampled on ω_k = k dω (k = 0 … N, N dω = cut-off Ω) and replaced by its
/// piecewise-linear interpolant, whose cosine transform is integrated exactly (Filon's idea):
///   K(t) = (2/π) [ dω sinc²(t dω/2) (b_0/2 + Σ_{0<k<N} b_k cos ω_k t + b_N/2 cos Ωt)
///                  + b_N sin(Ωt) (1 − sinc(t dω)) / t ],   sinc x = sin x / x.
/// The cosine factor is therefore never under-resolved; the error is that of linear
/// interpolation, |ΔK| <= (2/π) (dω²/8) ∫|b''| dω for every t, plus (2/π) ∫_Ω^∞ b dω.
class RetardationKernel {
 public:
  /// Damping per unit length [N s/m per m] at ω [rad/s]; called for ω in [0, max_cutoff_radps]
  /// (ω = 0 included) while the kernel is built, never afterwards. Must return finite values,
  /// >= 0 for a diagonal damping.
  using DampingFunction = std::function<double(double omega_radps)>;

  /// What sign the damping may take: a diagonal term (b22, b33, b44) is >= 0 at every frequency
  /// (the energy a mode radiates); a coupling term (b24) may take either sign.
  enum class Sign { kNonNegative, kAny };

  /// Builds the kernel of `damping`. The cut-off and max_damping() are on |b|. Throws
  /// std::invalid_argument naming the bad setting, or the frequency at which damping returned a
  /// non-finite value (or, for Sign::kNonNegative, a negative one).
  static RetardationKernel FromDamping(const DampingFunction& damping,
                                       const RetardationKernelSettings& settings = {},
                                       Sign sign = Sign::kNonNegative);

  /// The heave kernel of a surface-piercing strip section of waterline beam B > 0 and draft
  /// T > 0 [m] in fluid of density ρ > 0 [kg/m³] under gravity g > 0 [m/s²], from
  /// HeaveRadiationDampingPerLength(B, T, ω, ρ, g) (hydro/sections.h). Throws
  /// std::invalid_argument for non-positive arguments or bad settings.
  static RetardationKernel ForStripSection(double waterline_beam_m, double draft_m,
                                           double density_kgpm3, double gravity_mps2,
                                           const RetardationKernelSettings& settings = {});

  /// K(t_j) [N/m², i.e. (N/m) per (m/s) per s], j = 0 … size()−1.
  std::span<const double> samples() const { return samples_; }
  std::size_t size() const { return samples_.size(); }
  double time_step_s() const { return dt_; }
  /// t_max = (size() − 1) dt.
  double duration_s() const { return dt_ * static_cast<double>(samples_.size() - 1); }
  /// Ω: the last frequency of the quadrature [rad/s].
  double cutoff_radps() const { return cutoff_; }
  /// True if b had not decayed below the threshold by max_cutoff_radps (Ω is then the cap).
  bool cutoff_capped() const { return capped_; }
  /// dω actually used [rad/s].
  double frequency_step_radps() const { return dw_; }
  /// Largest |b| seen by the sweep [N s/m per m].
  double max_damping() const { return max_b_; }

  /// Damping recovered from the samples, ∫₀^{t_max} K(t) cos ωt dt by the trapezoid rule
  /// [N s/m per m], any ω >= 0. Differs from b(ω) by the kernel's truncation at t_max.
  double DampingAt(double omega_radps) const;
  /// Added-mass change recovered from the samples (Kramers–Kronig),
  /// a(ω) − a∞ = −(1/ω) ∫₀^{t_max} K(t) sin ωt dt by the trapezoid rule [kg/m], ω > 0.
  /// Throws std::invalid_argument for ω <= 0.
  double AddedMassChangeAt(double omega_radps) const;

 private:
  RetardationKernel() = default;

  std::vector<double> samples_;
  double dt_ = 0.0;
  double dw_ = 0.0;
  double cutoff_ = 0.0;
  double max_b_ = 0.0;
  bool capped_ = false;
};

/// Velocity history of `channels` channels (one per strip), kernel_size samples each, spaced by
/// the kernels' time step, and the memory convolution over it. All storage is allocated by the
/// constructor; Push, Force, Forces and Reset never allocate. Velocities before the first Push
/// are zero. Results depend only on the pushed values and the kernels (not on the ring's
/// position), so the same input gives the same bits.
class RadiationMemory {
 public:
  /// channels >= 1, kernel_size >= 2 (RetardationKernel::size() of the kernels to be used),
  /// time_step_s > 0. Throws std::invalid_argument otherwise.
  RadiationMemory(std::size_t channels, std::size_t kernel_size, double time_step_s);

  std::size_t channels() const { return channels_; }
  std::size_t kernel_size() const { return size_; }
  double time_step_s() const { return dt_; }
  /// Number of Push calls since construction or Reset.
  std::size_t pushes() const { return pushes_; }

  /// Appends the current velocities v_i(t) [m/s], one per channel, once per time step (t advances
  /// by dt). Throws std::invalid_argument if velocities.size() != channels().
  void Push(std::span<const double> velocities);

  /// μ_i(t) = ∫₀^{t_max} K(τ) v_i(t − τ) dτ [N/m] by the trapezoid rule over the stored samples,
  /// t the time of the last Push (whose sample enters with weight dt/2 · K(0)). The radiation
  /// force per length on the strip is −a∞ v̇_i − μ_i. Throws std::invalid_argument if
  /// channel >= channels() or the kernel's size or time step differ from this history's.
  double Force(std::size_t channel, const RetardationKernel& kernel) const;

  /// Force(i, *kernels[i]) for every channel into out[i]. Throws std::invalid_argument if the
  /// spans' sizes differ from channels() or a kernel does not fit (as Force).
  void Forces(std::span<const RetardationKernel* const> kernels, std::span<double> out) const;

  /// Forgets the history (all velocities zero again).
  void Reset();

 private:
  void CheckKernel(const RetardationKernel& kernel) const;
  double Convolve(std::size_t channel, std::span<const double> k) const;

  std::size_t channels_ = 0;
  std::size_t size_ = 0;
  double dt_ = 0.0;
  std::size_t head_ = 0;    // ring position of the newest sample, in [0, size_)
  std::size_t pushes_ = 0;  // Push calls since construction or Reset
  // Channel c's samples at [c · 2 size_, (c + 1) · 2 size_): each sample is written at ring
  // position p and p + size_, so v(t − j dt) = history_[base + head_ + j] for j < size_, one
  // contiguous run in kernel order.
  std::vector<double> history_;
};

}  // namespace towsim::hydro
