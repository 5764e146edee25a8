// The solver shortcut: Bullet's sequential-impulse solver with a lean Gauss–Seidel loop for the
// contact-free, slider-jointed worlds towsim builds, planar or free (bit for bit Bullet's).
#pragma once

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include <array>
#include <vector>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's

namespace towsim {

/// Bullet's sequential-impulse solver with a lean Gauss–Seidel loop for the worlds towsim builds:
/// no contacts, only slider joints, and the jointed bodies either all held in the x–z plane
/// (linear factor (1, 0, 1), angular factor (0, 1, 0): the planar model) or all free (every
/// factor 1: the 6-DOF model). The iterations then run, row by row and in Bullet's order, the
/// operations of Bullet's scalar row solver on the free components only — three per body in the
/// plane, six when free. In the plane the locked components of the velocity corrections are
/// exactly zero in Bullet's loop (every impulse is multiplied by a zero factor), so each dropped
/// term is a ±0 added to a sum: the results are Bullet's bit for bit, except possibly the sign
/// of a zero; free bodies drop nothing. What it saves is Bullet's per-row indirect call, the
/// products with the locked components, the per-iteration passes over the empty contact pools,
/// and, once a sweep repeats the one before exactly, the sweeps themselves (reduced to the
/// rows' impulse additions). Any other world (contacts, other joints, randomised order, mixed or
/// other factors, a non-scalar row solver, single-precision Bullet) runs Bullet's own loop.
class JointSolver : public btSequentialImpulseConstraintSolver {
 public:
  /// Which loop the last solve ran.
  enum class Path { kBullet, kPlanar, kFree };

  /// Room for a few sliders' rows (at most 6 each) up front, so that no solve allocates.
  JointSolver();
  Path last_path() const { return path_; }
  /// Sweeps so far that repeated the one before exactly and were reduced to impulse additions.
  long repeated_sweeps() const { return repeated_sweeps_; }

  /// The velocity corrections of one solver body on its N free components: planar (N = 3) linear
  /// x, z and angular y; free (N = 6) linear x, y, z and angular x, y, z.
  template <int N>
  struct LeanBody {
    btSolverBody* body = nullptr;
    std::array<double, N> d{};
    std::array<double, N> sweep_start{};  // the corrections when the current sweep began
  };
  /// One side of a constraint row: its body (an index into the bodies, or kFixed), what the row
  /// sees of the body's corrections (normal, then relpos × normal) and what a unit impulse does
  /// to them (normal · inverse mass, then the angular component), on the same components.
  template <int N>
  struct LeanSide {
    int body = -1;
    std::array<double, N> sees{};
    std::array<double, N> moves{};
  };
  template <int N>
  struct LeanRow {
    btSolverConstraint* row = nullptr;
    LeanSide<N> a, b;
    double rhs = 0.0, cfm = 0.0, jac_inv = 0.0, residual_scale = 0.0;
    double lower = 0.0, upper = 0.0, applied = 0.0;
    double last_delta = 0.0;  // this row's impulse change in the last sweep
    bool held = false;        // the last sweep clamped it to a limit
    int iterations = 0;
  };
  static constexpr int kFixed = -1;
  static constexpr int kNotCovered = -2;

 protected:
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int num_bodies,
                                             btPersistentManifold** manifolds, int num_manifolds,
                                             btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info,
                                             btIDebugDraw* debug_drawer) override;

 private:
  // Fills the bodies and rows of layout N; false if this solve is not one that loop covers.
  template <int N>
  bool Gather(std::vector<LeanBody<N>>* bodies, std::vector<LeanRow<N>>* rows);
  // Index into `bodies` of a solver body (added on first use), or kFixed or kNotCovered.
  template <int N>
  int LeanIndex(int solver_body_id, std::vector<LeanBody<N>>* bodies);
  // Bullet's sweeps on the gathered rows; returns the index of the last sweep done.
  template <int N>
  int Sweep(std::vector<LeanBody<N>>* bodies, std::vector<LeanRow<N>>* rows,
            const btContactSolverInfo& info, int max_iterations);
  // True if Bullet's own loop must run (contacts, other joints, its randomised order, another
  // row solver, single precision).
  bool OnlyBulletCovers(btTypedConstraint** constraints, int num_constraints,
                        const btContactSolverInfo& info);

  Path path_ = Path::kBullet;
  long repeated_sweeps_ = 0;
  // Cleared, not freed: no allocation once warm.
  std::vector<LeanBody<3>> planar_bodies_;
  std::vector<LeanRow<3>> planar_rows_;
  std::vector<LeanBody<6>> free_bodies_;
  std::vector<LeanRow<6>> free_rows_;
};

}  // namespace towsim
