// The Cummins memory term of a strip body's surface-piercing strips, as the hydrodynamic actions
// (HydroBodyAction, HydroBodyAction3) run it: the strips' retardation kernels (built once from
// the 2-D radiation solver's sections, BuildRadiationKernels), their velocity histories, the
// buffers the strip kernel writes the relative velocities into (hydro::StripRadiationIO), and
// the memory wrench on the body. No allocation once built.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "towsim/hydro/radiation_memory.h"
#include "towsim/hydro/strip_body.h"

namespace towsim {

/// A strip body's retardation kernels: per distinct calm-water section (and a zero kernel for
/// strips dry or submerged at rest) the heave kernel of b33(ω), and with sway and roll those of
/// b22(ω), b24(ω) and b44(ω) about the section's calm waterline point; and each strip's entry.
/// All kernels have one size and time step. Built for the body level with its origin at
/// calm_heave_z_m, so that the calm waterline points are at z_B = −calm_heave_z_m.
struct RadiationKernels {
  std::vector<hydro::RetardationKernel> kernels;  ///< heave
  std::vector<int> strip_kernel;                  ///< per strip: an index into every list
  /// Sway, sway–roll coupling and roll, one each per entry of `kernels`; empty: sway and roll
  /// are not radiated by memory (the planar model, or constant coefficients).
  std::vector<hydro::RetardationKernel> sway, coupling, roll;
  double calm_heave_z_m = 0.0;
  bool has_sway_roll() const { return !sway.empty(); }
};

/// How BuildRadiationKernels samples the sections.
struct RadiationKernelBuild {
  double time_step_s = 0.01;  ///< the simulation's step
  /// With the sway, coupling and roll kernels (the 3-D kernel), or heave alone.
  bool sway_roll = false;
  /// The section tables (SectionRadiationTable) are solved on contours of this many panels
  /// (and twice as many: ExtrapolatedSectionRadiation) at this many frequencies: 0.5 % in b33
  /// for a fifth of the cost of the defaults (a mesh hull has a table per distinct section;
  /// docs/performance.md).
  int panels = 12;
  int frequencies = 24;
};

/// The kernels of `body`'s strips that pierce the calm surface with the body level and its
/// origin at heave_z_m (the floating heave), in fluid of density ρ under gravity g: one
/// SectionRadiationTable per distinct section (StripBody::PiercingSectionsAt), each kernel
/// RetardationKernel::FromDamping of its damping (the coupling of either sign). Throws
/// std::invalid_argument for bad arguments.
RadiationKernels BuildRadiationKernels(const hydro::StripBody& body, double heave_z_m,
                                       double density_kgpm3, double gravity_mps2,
                                       const RadiationKernelBuild& build);

/// The memory term of a strip body as one wrench on the body, as HydroBodyAction and
/// HydroBodyAction3 run it: heave, and with their kernels (the 3-D kernel's) sway and roll. Each
/// strip's radiation force is the convolution of its kernel with its velocity history, and it acts
/// along the body's axes at a point fixed in the body (heave along z_B at the strip's centre, sway
/// along y_B at its calm waterline point O, roll about x_B), so by linearity the strips that share
/// a kernel sum into a few convolutions of their summed (and x-weighted) velocities: per distinct
/// section K33 on Σ L w and Σ L x w, K22 on Σ L v_O and Σ L x v_O, K24 on Σ L v_O, and K24 and
/// K44 on the roll rate (times Σ L and Σ L x). The reference ship's 36 strips of one box section
/// then cost 7 convolutions a step instead of 36 × 3 + 2. (A group whose strips share one
/// station, as each distinct section of a mesh hull usually is, needs no x-weighted ones.) The
/// same forces as strip by strip but for rounding, and but for the strips' instantaneous
/// wetness: the kernel hands out w and v_O as 0 where a strip is dry or fully submerged, but
/// the roll rate's terms act on every strip of a group, and a strip that has emerged still
/// carries its memory force, as in linear theory about the calm pose. The kernels must have been
/// built at the heave of the body's solved sections (O is at z_B = −calm_heave_z_m).
class BodyMemoryTerm {
 public:
  /// The memory of `body` (which must outlive it, with the sections the kernels were built
  /// from). Throws std::invalid_argument if the kernels do not have one entry per strip, an
  /// index is out of range, or the kernels differ in size or step.
  BodyMemoryTerm(const hydro::StripBody& body, RadiationKernels kernels);

  bool has_sway_roll() const { return kernels_.has_sway_roll(); }

  /// This step's exchange: the memory wrench from the histories up to the last step (an
  /// explicit, one-step lag; wrench_B), and the buffers for the strip kernel to write the
  /// relative velocities into (no per-strip forces: pass it to the kernel as it is).
  hydro::StripRadiationIO* Exchange();
  /// The last Exchange's memory force and moment about the body origin in body axes [N, N m].
  const Eigen::Matrix<double, 6, 1>& wrench_B() const { return wrench_B_; }
  /// Sums the velocities the strip kernel wrote into the last Exchange and appends them to the
  /// histories.
  void Push();

 private:
  struct Group {
    std::size_t kernel = 0;    // index into the kernel lists
    double length_m = 0.0;     // Σ L over the group's strips
    double length_x_m2 = 0.0;  // Σ L x
    double station_m = 0.0;    // the strips' x when they share one (single_station)
    bool single_station = true;
    std::size_t channel = 0;  // first channel: Σ L w, Σ L x w, Σ L v_O, Σ L x v_O (as needed)
  };
  RadiationKernels kernels_;
  const hydro::StripBody* body_;
  std::vector<Group> groups_;
  std::vector<int> strip_group_;  // per strip: index into groups_, −1 none (a zero kernel)
  std::size_t roll_channel_ = 0;
  std::unique_ptr<hydro::RadiationMemory> memory_;
  std::vector<double> relative_velocity_, sway_velocity_, channels_;
  Eigen::Matrix<double, 6, 1> wrench_B_ = Eigen::Matrix<double, 6, 1>::Zero();
  hydro::StripRadiationIO io_;
};

}  // namespace towsim
