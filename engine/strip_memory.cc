#include "towsim/engine/strip_memory.h"

#include <stdexcept>
#include <utility>

namespace towsim {

StripMemoryTerm::StripMemoryTerm(std::size_t strips, std::vector<hydro::RetardationKernel> kernels,
                                 const std::vector<int>& strip_kernel)
    : kernels_(std::move(kernels)) {
  if (strip_kernel.size() != strips || kernels_.empty()) {
    throw std::invalid_argument("radiation memory: one kernel index per strip");
  }
  for (int k : strip_kernel) {
    if (k < 0 || static_cast<std::size_t>(k) >= kernels_.size() ||
        kernels_[k].size() != kernels_[0].size()) {
      throw std::invalid_argument("radiation memory: bad kernel index or length");
    }
    strip_kernels_.push_back(&kernels_[k]);
  }
  memory_ = std::make_unique<hydro::RadiationMemory>(strips, kernels_[0].size(),
                                                     kernels_[0].time_step_s());
  force_.assign(strips, 0.0);
  relative_velocity_.assign(strips, 0.0);
}

hydro::StripRadiationIO StripMemoryTerm::Exchange() {
  memory_->Forces(strip_kernels_, force_);
  return hydro::StripRadiationIO{force_, relative_velocity_};
}

void StripMemoryTerm::Push() { memory_->Push(relative_velocity_); }

}  // namespace towsim
