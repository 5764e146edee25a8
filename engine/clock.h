// Simulated time shared by the adapters of one world, and the one action that advances it.
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>

#include <cmath>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's

namespace towsim {

/// Simulated time shared by the adapters of one world.
struct SimClock {
  double t_s = 0.0;
};

/// Advances a SimClock by each internal step; the clock's only writer. Add it to the world
/// before the other adapters, so that they all see the step's end time. Over a run of steps of
/// the same length (Bullet's fixed substeps) the time is t_0 + n·dt exactly, without the
/// round-off a running sum gathers over many steps; a step of another length starts a new run
/// from the time reached.
///
/// `fixed_step_s`, if given, is the world's fixed step as the host meant it: a step Bullet
/// reports within kBtScalarTolerance of it counts as exactly that long. With single-precision
/// Bullet the step Bullet reports is float(0.01 s) = 0.0099999998 s; without the nominal step
/// the clock would read 399.99999 s after 40 000 steps of 0.01 s.
class ClockAction : public btActionInterface {
 public:
  explicit ClockAction(SimClock* clock, double fixed_step_s = 0.0)
      : clock_(clock), fixed_step_s_(fixed_step_s) {}
  void updateAction(btCollisionWorld*, btScalar bullet_dt) override {
    double dt = bullet_dt;
    if (fixed_step_s_ > 0.0 && std::abs(dt - fixed_step_s_) <= kBtScalarTolerance * fixed_step_s_) {
      dt = fixed_step_s_;
    }
    if (dt != run_dt_) {
      run_start_s_ = clock_->t_s;
      run_dt_ = dt;
      run_steps_ = 0;
    }
    clock_->t_s = run_start_s_ + static_cast<double>(++run_steps_) * run_dt_;
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  SimClock* clock_;
  double fixed_step_s_ = 0.0;
  double run_start_s_ = 0.0;
  double run_dt_ = 0.0;
  long run_steps_ = 0;
};

}  // namespace towsim
