// The solver shortcut: Bullet's sequential-impulse solver with an in-plane Gauss–Seidel loop
// for the contact-free, slider-jointed, planar worlds towsim builds (bit for bit Bullet's).
#pragma once

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include <array>
#include <vector>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's

namespace towsim {

/// Bullet's sequential-impulse solver with a lean Gauss–Seidel loop for the worlds towsim builds:
/// no contacts, only slider joints, and every body held in the x–z plane (linear factor (1, 0, 1),
/// angular factor (0, 1, 0)). The iterations then run on the in-plane components only — three
/// per body — with, row by row and in Bullet's order, the operations of Bullet's scalar row
/// solver on those components. The locked components of the velocity corrections are exactly
/// zero in Bullet's loop (every impulse is multiplied by a zero factor), so each dropped term is
/// a ±0 added to a sum: the results are Bullet's bit for bit, except possibly the sign of a zero.
/// What it saves is Bullet's per-row indirect call, the products with the locked components and
/// the per-iteration passes over the empty contact pools. Any other world (contacts, other
/// joints, randomised order, other factors, a non-scalar row solver) runs Bullet's own loop.
class PlanarJointSolver : public btSequentialImpulseConstraintSolver {
 public:
  /// Room for a few sliders' rows (at most 6 each) up front, so that no solve allocates.
  PlanarJointSolver();
  /// False when the last solve ran Bullet's own iterations.
  bool planar_path() const { return planar_path_; }
  /// Sweeps so far that repeated the one before exactly and were reduced to impulse additions.
  long repeated_sweeps() const { return repeated_sweeps_; }

 protected:
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int num_bodies,
                                             btPersistentManifold** manifolds, int num_manifolds,
                                             btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info,
                                             btIDebugDraw* debug_drawer) override;

 private:
  // In-plane velocity corrections of one solver body: linear x, z and angular y.
  struct PlanarBody {
    btSolverBody* body = nullptr;
    double dv_x = 0.0, dv_z = 0.0, dw_y = 0.0;
    std::array<double, 3> sweep_start{};  // the corrections when the current sweep began
  };
  // One side of a constraint row: its body (an index into planar_bodies_, or kFixed) and the
  // in-plane components of what the row sees of the body and what a unit impulse does to it.
  struct RowSide {
    int body = -1;
    double n_x = 0.0, n_z = 0.0, r_y = 0.0;  // contact normal, relpos × normal
    double l_x = 0.0, l_z = 0.0, w_y = 0.0;  // normal · inverse mass, angular component
  };
  struct PlanarRow {
    btSolverConstraint* row = nullptr;
    RowSide a, b;
    double rhs = 0.0, cfm = 0.0, jac_inv = 0.0, residual_scale = 0.0;
    double lower = 0.0, upper = 0.0, applied = 0.0;
    double last_delta = 0.0;  // this row's impulse change in the last sweep
    bool held = false;        // the last sweep clamped it to a limit
    int iterations = 0;
  };
  // Fills planar_bodies_ and planar_rows_; false if this solve is not one the loop covers.
  bool Gather(btTypedConstraint** constraints, int num_constraints,
              const btContactSolverInfo& info);
  // Index into planar_bodies_ of a solver body (added on first use), or one of these.
  static constexpr int kFixed = -1;
  static constexpr int kNotPlanar = -2;
  int PlanarIndex(int solver_body_id);

  bool planar_path_ = false;
  long repeated_sweeps_ = 0;
  std::vector<PlanarBody> planar_bodies_;  // cleared, not freed: no allocation once warm
  std::vector<PlanarRow> planar_rows_;
};

}  // namespace towsim
