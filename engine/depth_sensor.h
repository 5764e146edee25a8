// The depth sensor between the vehicle and the controller: first-order lag, bias, Gaussian
// noise, resolution and a sample-and-hold. Pure arithmetic; no Bullet. The ideal sensor (all
// settings zero) passes the true depth through bit for bit, as the paper's controller reads it.
#pragma once

#include <cstdint>

namespace towsim {

/// What the depth sensor adds to the truth. Every field's zero is ideal.
struct DepthSensorSettings {
  double noise_std_m = 0.0;      ///< standard deviation of white Gaussian noise per sample
  double bias_m = 0.0;           ///< constant offset added to the reading (+: reads shallower)
  double resolution_m = 0.0;     ///< readings are rounded to whole multiples of this; 0: exact
  double sample_period_s = 0.0;  ///< a new reading every this long, held between; 0: every step
  double lag_s = 0.0;            ///< time constant of the first-order lag on the truth; 0: none
  std::uint64_t seed = 1;        ///< seed of the noise (the same seed gives the same readings)
};

/// A depth sensor sampled by a world stepping at a fixed step dt. It is given the true z at
/// t = 0 and after every step; it filters it (exact discretisation of dy/dt = (z − y)/lag), and at
/// each sample instant (steps 0, n, 2n, …, n = sample_period/dt) it reads y + bias + noise, rounded
/// to the resolution, and holds that reading until the next sample. Allocates nothing.
class DepthSensor {
 public:
  /// Throws std::invalid_argument if a setting is negative or non-finite, or the sample period is
  /// not a whole number of steps (within 1e-9 relative).
  DepthSensor(const DepthSensorSettings& settings, double step_s);

  /// The true z [m] now: first at t = 0, then after each step. Returns the held reading.
  double Update(double true_z_m);
  /// The reading held now (NaN before the first Update).
  double reading_m() const { return reading_; }
  const DepthSensorSettings& settings() const { return settings_; }

 private:
  double Gaussian();  // standard normal: Box–Muller on SplitMix64

  DepthSensorSettings settings_;
  long steps_per_sample_ = 1;
  double lag_gain_ = 1.0;  // 1 − exp(−dt/lag); 1 without lag
  long step_ = 0;
  bool started_ = false;
  double filtered_ = 0.0;
  double reading_;
  std::uint64_t rng_state_ = 0;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace towsim
