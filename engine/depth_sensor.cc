#include "towsim/engine/depth_sensor.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/require.h"

namespace towsim {

DepthSensor::DepthSensor(const DepthSensorSettings& s, double step_s)
    : settings_(s), reading_(std::numeric_limits<double>::quiet_NaN()), rng_state_(s.seed) {
  Require(step_s > 0.0 && std::isfinite(step_s), "DepthSensor: the step must be > 0 s", step_s);
  for (const auto& [name, value] :
       {std::pair{"noise_std", s.noise_std_m}, std::pair{"resolution", s.resolution_m},
        std::pair{"sample_period", s.sample_period_s}, std::pair{"lag", s.lag_s}}) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("sensor.depth.") + name +
                                  ": must be finite and >= 0, got " + std::to_string(value));
    }
  }
  if (!std::isfinite(s.bias_m)) throw std::invalid_argument("sensor.depth.bias: must be finite");
  if (s.sample_period_s > 0.0) {
    const double ratio = s.sample_period_s / step_s;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      throw std::invalid_argument(
          "sensor.depth.sample_period: " + std::to_string(s.sample_period_s) +
          " s must be a whole multiple of simulation.dt " + std::to_string(step_s) + " s");
    }
    steps_per_sample_ = std::lround(ratio);
  }
  if (s.lag_s > 0.0) lag_gain_ = -std::expm1(-step_s / s.lag_s);
}

double DepthSensor::Gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // SplitMix64 (Steele, Lea & Flood 2014): a fixed, portable sequence for a given seed, unlike
  // std::normal_distribution, whose algorithm the standard leaves to the library.
  const auto next_unit = [this] {
    std::uint64_t z = (rng_state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
  };
  const double u1 = next_unit(), u2 = next_unit();
  const double r = std::sqrt(-2.0 * std::log(u1)), a = 2.0 * hydro::kPi * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

double DepthSensor::Update(double true_z) {
  if (!started_) {
    filtered_ = true_z;  // the sensor starts settled at the vehicle's depth
    started_ = true;
  } else if (settings_.lag_s > 0.0) {
    filtered_ += lag_gain_ * (true_z - filtered_);
  } else {
    filtered_ = true_z;
  }
  if (step_++ % steps_per_sample_ == 0) {
    double r = filtered_ + settings_.bias_m;
    if (settings_.noise_std_m > 0.0) r += settings_.noise_std_m * Gaussian();
    if (settings_.resolution_m > 0.0)
      r = std::round(r / settings_.resolution_m) * settings_.resolution_m;
    reading_ = r;
  }
  return reading_;
}

}  // namespace towsim
