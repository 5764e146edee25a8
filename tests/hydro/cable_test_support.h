// Test support for the cable kernels' tests (tests/hydro/catenary_test.cc,
// catenary_shooting_test.cc, cable_3d_test.cc): the cables they share.
#pragma once

#include "towsim/hydro/catenary.h"

namespace towsim::hydro::testing {

/// A catenary's parameters: length [m], EA [N], weight per length [N/m].
inline CatenaryParams Params(double length, double ea, double w) {
  CatenaryParams p;
  p.unstretched_length_m = length;
  p.axial_stiffness_N = ea;
  p.weight_per_length_N_per_m = w;
  return p;
}

}  // namespace towsim::hydro::testing
