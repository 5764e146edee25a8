// Added-mass coefficients of three-dimensional bodies in unbounded fluid, in closed form; the
// strip model's 2-D sections (hydro/sections.h) lack the 3-D end effects these include.
#pragma once

namespace towsim::hydro {

/// Lamb's added-mass coefficients of a prolate spheroid (Lamb, Hydrodynamics §373), each a
/// fraction of the displaced fluid: A11 = k1 ρ V (along the axis), A33 = k2 ρ V (across it),
/// A55 = k_pitch · ρ V (L² + D²)/20 (rotation about a transverse axis, k' of the moment of
/// inertia of the displaced fluid).
struct SpheroidAddedMass {
  double k1 = 0.0;
  double k2 = 0.0;
  double k_pitch = 0.0;
};

/// Lamb's k1, k2 and k' for a prolate spheroid of length-to-diameter ratio L/D >= 1, from the
/// closed forms of his α0, β0 integrals in the eccentricity e = √(1 − (D/L)²):
///   α0 = 2(1−e²)/e³ (½ ln((1+e)/(1−e)) − e),  β0 = 1/e² − (1−e²)/(2e³) ln((1+e)/(1−e)),
///   k1 = α0/(2−α0),  k2 = β0/(2−β0),  k' = e⁴(β0−α0) / ((2−e²)(2e² − (2−e²)(β0−α0))).
/// Near the sphere (small e) their Taylor series are used instead, so L/D = 1 gives the
/// sphere's k1 = k2 = 1/2, k' = 0 exactly and the result is smooth through it. Throws
/// std::invalid_argument for L/D < 1 (an oblate body) or a non-finite ratio.
SpheroidAddedMass ProlateSpheroidAddedMass(double length_to_diameter);

}  // namespace towsim::hydro
