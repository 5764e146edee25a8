// Bullet's btScalar is float or double depending on BT_USE_DOUBLE_PRECISION, and the two builds
// are not interchangeable: a btRigidBody of one is garbage to code compiled for the other.
// towsim::engine carries the precision it was built with (TOWSIM_BULLET_DOUBLE, from CMake or
// `pkg-config --cflags towsim`); every header of ours that exposes Bullet includes this one, so
// a host translation unit compiled with the other precision fails to build, here, with a
// message that says what to change.
#pragma once

#include <LinearMath/btScalar.h>

#ifndef TOWSIM_BULLET_DOUBLE
#error "TOWSIM_BULLET_DOUBLE is not defined: link the CMake target towsim::engine, or compile with `pkg-config --cflags towsim`"
#endif

#if TOWSIM_BULLET_DOUBLE
static_assert(sizeof(btScalar) == sizeof(double),
              "towsim was built with double-precision Bullet (bullet-float64): compile this host "
              "with BT_USE_DOUBLE_PRECISION and link libBullet*-float64, or build towsim with "
              "-DTOWSIM_BULLET_PRECISION=single");
#else
static_assert(sizeof(btScalar) == sizeof(float),
              "towsim was built with single-precision Bullet: compile this host without "
              "BT_USE_DOUBLE_PRECISION, or build towsim with -DTOWSIM_BULLET_PRECISION=double");
#endif

#include <algorithm>
#include <limits>

namespace towsim {

/// Relative tolerance for "the same" step length, control period or gravity when one side has
/// passed through btScalar: 1e-9 with double-precision Bullet, 16 float epsilons (1.9e-6) with
/// single, where a double 0.01 s and Bullet's float step of 0.01 s differ by 2e-8 relative.
inline constexpr double kBtScalarTolerance =
    std::max(1e-9, 16.0 * static_cast<double>(std::numeric_limits<btScalar>::epsilon()));

}  // namespace towsim
