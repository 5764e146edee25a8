// The Cummins memory term of a strip body's surface-piercing strips, as the hydrodynamic actions
// (HydroBodyAction, HydroBodyAction3) run it: each strip's retardation kernel, the strips'
// velocity history, and the buffers the strip kernel reads the memory forces from and writes the
// relative velocities into (hydro::StripRadiationIO). No allocation once built.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "towsim/hydro/radiation_memory.h"
#include "towsim/hydro/strip_body.h"

namespace towsim {

class StripMemoryTerm {
 public:
  /// `kernels[strip_kernel[i]]` is strip i's kernel (i < strips), all of one size and time step.
  /// Throws std::invalid_argument on a size mismatch or a bad index.
  StripMemoryTerm(std::size_t strips, std::vector<hydro::RetardationKernel> kernels,
                  const std::vector<int>& strip_kernel);

  /// This step's exchange: the memory forces μ_i from the history up to the last step (an
  /// explicit, one-step lag) and the buffer for the strips' relative velocities.
  hydro::StripRadiationIO Exchange();
  /// Appends the velocities the strip kernel wrote into the last Exchange to the history.
  void Push();

 private:
  std::vector<hydro::RetardationKernel> kernels_;
  std::vector<const hydro::RetardationKernel*> strip_kernels_;
  std::unique_ptr<hydro::RadiationMemory> memory_;
  std::vector<double> force_, relative_velocity_;
};

}  // namespace towsim
