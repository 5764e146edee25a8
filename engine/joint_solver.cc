#include "towsim/engine/joint_solver.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace towsim {

namespace {

// The components a layout keeps of a body's linear and angular vectors, in its order: planar
// (N = 3) x and z of the linear, y of the angular; free (N = 6) all.
template <int N>
std::array<double, N> Kept(const btVector3& linear, const btVector3& angular) {
  if constexpr (N == 3) {
    return {linear.x(), linear.z(), angular.y()};
  } else {
    return {linear.x(), linear.y(), linear.z(), angular.x(), angular.y(), angular.z()};
  }
}

template <int N>
JointSolver::LeanSide<N> MakeRowSide(int body, const btVector3& normal,
                                     const btVector3& relpos_cross_normal,
                                     const btVector3& angular_component,
                                     const btVector3& inv_mass) {
  // The linear effect is Bullet's c.m_contactNormal * body.internalGetInvMass(), component by
  // component.
  const btVector3 linear = normal * inv_mass;
  JointSolver::LeanSide<N> s;
  s.body = body;
  s.sees = Kept<N>(normal, relpos_cross_normal);
  s.moves = Kept<N>(linear, angular_component);
  return s;
}

// Bullet's normal·Δv + (relpos × normal)·Δω, with btVector3::dot's order of additions; planar,
// without the locked (exactly zero) components.
template <int N>
double Sees(const JointSolver::LeanSide<N>& s, const std::array<double, N>& d) {
  const auto& c = s.sees;
  if constexpr (N == 3) {
    return (c[0] * d[0] + c[1] * d[1]) + c[2] * d[2];
  } else {
    return ((c[0] * d[0] + c[1] * d[1]) + c[2] * d[2]) +
           ((c[3] * d[3] + c[4] * d[4]) + c[5] * d[5]);
  }
}

// Bullet's btSolverBody::internalApplyImpulse on the free components (factors 1).
template <int N>
void Apply(const JointSolver::LeanSide<N>& s, std::array<double, N>& d, double impulse) {
  for (int i = 0; i < N; ++i) d[i] += s.moves[i] * impulse;
}

// True if the last sweep left every body's corrections exactly (bit for bit) as it found them.
template <int N>
bool SweepLeftCorrections(const std::vector<JointSolver::LeanBody<N>>& bodies) {
  for (const JointSolver::LeanBody<N>& p : bodies) {
    for (int i = 0; i < N; ++i) {
      if (std::bit_cast<std::uint64_t>(p.d[i]) != std::bit_cast<std::uint64_t>(p.sweep_start[i])) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

JointSolver::JointSolver() {
  planar_bodies_.reserve(8);
  planar_rows_.reserve(24);
  free_bodies_.reserve(8);
  free_rows_.reserve(24);
}

template <int N>
int JointSolver::LeanIndex(int id, std::vector<LeanBody<N>>* bodies) {
  btSolverBody& sb = m_tmpSolverBodyPool[id];
  if (!sb.m_originalBody) return kFixed;  // internalApplyImpulse leaves it at rest
  for (size_t i = 0; i < bodies->size(); ++i) {
    if ((*bodies)[i].body == &sb) return static_cast<int>(i);
  }
  // Only unit factors leave the kept components unscaled, and only the x–z plane's make the
  // dropped ones exactly zero.
  const btVector3 linear = N == 3 ? btVector3(1, 0, 1) : btVector3(1, 1, 1);
  const btVector3 angular = N == 3 ? btVector3(0, 1, 0) : btVector3(1, 1, 1);
  if (sb.m_linearFactor != linear || sb.m_angularFactor != angular) return kNotCovered;
  LeanBody<N> b;
  b.body = &sb;
  b.d = Kept<N>(sb.internalGetDeltaLinearVelocity(), sb.internalGetDeltaAngularVelocity());
  bodies->push_back(b);
  return static_cast<int>(bodies->size()) - 1;
}

bool JointSolver::OnlyBulletCovers(btTypedConstraint** constraints, int num_constraints,
                                   const btContactSolverInfo& info) {
  // The lean loops do Bullet's arithmetic in double: with single-precision Bullet they would not
  // be Bullet's bit for bit.
  if (sizeof(btScalar) != sizeof(double)) return true;
  if (m_tmpSolverContactConstraintPool.size() != 0 ||
      m_tmpSolverContactFrictionConstraintPool.size() != 0 ||
      m_tmpSolverContactRollingFrictionConstraintPool.size() != 0 ||
      (info.m_solverMode & SOLVER_RANDMIZE_ORDER) ||
      m_resolveSingleConstraintRowGeneric != getScalarConstraintRowSolverGeneric()) {
    return true;
  }
  // Sliders only: their solveConstraintObsolete is Bullet's no-op, which the loop leaves out.
  for (int j = 0; j < num_constraints; ++j) {
    if (constraints[j]->getConstraintType() != SLIDER_CONSTRAINT_TYPE) return true;
  }
  return false;
}

template <int N>
bool JointSolver::Gather(std::vector<LeanBody<N>>* bodies, std::vector<LeanRow<N>>* rows) {
  bodies->clear();
  rows->clear();
  for (int j = 0; j < m_tmpSolverNonContactConstraintPool.size(); ++j) {
    btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[m_orderNonContactConstraintPool[j]];
    const int a = LeanIndex<N>(c.m_solverBodyIdA, bodies);
    const int b = LeanIndex<N>(c.m_solverBodyIdB, bodies);
    if (a == kNotCovered || b == kNotCovered) return false;
    LeanRow<N> r;
    r.row = &c;
    r.a = MakeRowSide<N>(a, c.m_contactNormal1, c.m_relpos1CrossNormal, c.m_angularComponentA,
                         m_tmpSolverBodyPool[c.m_solverBodyIdA].internalGetInvMass());
    r.b = MakeRowSide<N>(b, c.m_contactNormal2, c.m_relpos2CrossNormal, c.m_angularComponentB,
                         m_tmpSolverBodyPool[c.m_solverBodyIdB].internalGetInvMass());
    r.rhs = c.m_rhs;
    r.cfm = c.m_cfm;
    r.jac_inv = c.m_jacDiagABInv;
    r.residual_scale = 1. / c.m_jacDiagABInv;  // Bullet divides in every iteration; same value
    r.lower = c.m_lowerLimit;
    r.upper = c.m_upperLimit;
    r.applied = c.m_appliedImpulse;
    r.iterations = c.m_overrideNumSolverIterations;
    rows->push_back(r);
  }
  return true;
}

template <int N>
int JointSolver::Sweep(std::vector<LeanBody<N>>* bodies, std::vector<LeanRow<N>>* rows,
                       const btContactSolverInfo& info, int max_iterations) {
  LeanBody<N>* pb = bodies->data();
  const std::array<double, N> at_rest{};  // what a row sees of a fixed body
  // A sweep that leaves every velocity correction bit for bit where it found it is repeated
  // exactly by every later sweep, as long as each row takes the same branch: a row's update
  // depends on the corrections, and on its own impulse only through cfm (0 here) and the
  // limits. A row held at a limit (its last update 0) stays there; a free row adds the same
  // delta to its impulse in every sweep. So the repeated sweeps reduce to those additions,
  // until a free row would reach a limit; then full sweeps resume.
  bool repeatable = true;
  for (const LeanRow<N>& r : *rows) {
    repeatable = repeatable && r.cfm == 0.0 && r.iterations >= max_iterations;
  }
  int iteration = 0;
  for (; iteration < max_iterations; ++iteration) {
    for (LeanBody<N>& p : *bodies) p.sweep_start = p.d;
    bool same_branches = true;  // every row free, or held at a limit it was already at
    double residual_max = 0.0;
    for (LeanRow<N>& r : *rows) {
      if (iteration >= r.iterations) continue;
      // gResolveSingleConstraintRowGeneric_scalar_reference on the kept components.
      double delta = r.rhs - r.applied * r.cfm;
      const double dot_a = Sees<N>(r.a, r.a.body >= 0 ? pb[r.a.body].d : at_rest);
      const double dot_b = Sees<N>(r.b, r.b.body >= 0 ? pb[r.b.body].d : at_rest);
      delta -= dot_a * r.jac_inv;
      delta -= dot_b * r.jac_inv;
      const double sum = r.applied + delta;
      r.held = true;
      if (sum < r.lower) {
        delta = r.lower - r.applied;
        r.applied = r.lower;
      } else if (sum > r.upper) {
        delta = r.upper - r.applied;
        r.applied = r.upper;
      } else {
        r.applied = sum;
        r.held = false;
      }
      same_branches = same_branches && (!r.held || delta == 0.0);
      r.last_delta = delta;
      if (r.a.body >= 0) Apply<N>(r.a, pb[r.a.body].d, delta);
      if (r.b.body >= 0) Apply<N>(r.b, pb[r.b.body].d, delta);
      const double residual = delta * r.residual_scale;
      residual_max = btMax(residual_max, residual * residual);
    }
    m_leastSquaresResidual = residual_max;
    if (m_leastSquaresResidual <= info.m_leastSquaresResidualThreshold ||
        iteration >= max_iterations - 1) {
      break;
    }
    if (!repeatable || !same_branches || !SweepLeftCorrections<N>(*bodies)) continue;
    // The repeated sweeps: the same residual (above the threshold, or we would have stopped).
    int next = iteration + 1;
    for (; next < max_iterations; ++next) {
      bool reaches_limit = false;
      for (const LeanRow<N>& r : *rows) {
        const double sum = r.applied + r.last_delta;
        reaches_limit = reaches_limit || (!r.held && (sum < r.lower || sum > r.upper));
      }
      if (reaches_limit) break;
      for (LeanRow<N>& r : *rows) {
        if (!r.held) r.applied = r.applied + r.last_delta;
      }
    }
    repeated_sweeps_ += next - iteration - 1;
    iteration = next - 1;  // the last sweep done; a full sweep follows if any remain
    if (next >= max_iterations) break;
  }
  // Back into Bullet's solver bodies and rows, for solveGroupCacheFriendlyFinish.
  for (const LeanBody<N>& p : *bodies) {
    btVector3& dv = p.body->internalGetDeltaLinearVelocity();
    btVector3& dw = p.body->internalGetDeltaAngularVelocity();
    if constexpr (N == 3) {
      dv.setX(p.d[0]);
      dv.setZ(p.d[1]);
      dw.setY(p.d[2]);
    } else {
      dv.setValue(p.d[0], p.d[1], p.d[2]);
      dw.setValue(p.d[3], p.d[4], p.d[5]);
    }
  }
  for (const LeanRow<N>& r : *rows) r.row->m_appliedImpulse = r.applied;
  return iteration;
}

btScalar JointSolver::solveGroupCacheFriendlyIterations(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  // The layout of the last solve first: a world keeps its bodies' factors.
  const bool free_first = path_ == Path::kFree;
  path_ = Path::kBullet;
  if (!OnlyBulletCovers(constraints, num_constraints, info)) {
    if (!free_first && Gather<3>(&planar_bodies_, &planar_rows_)) {
      path_ = Path::kPlanar;
    } else if (Gather<6>(&free_bodies_, &free_rows_)) {
      path_ = Path::kFree;
    } else if (free_first && Gather<3>(&planar_bodies_, &planar_rows_)) {
      path_ = Path::kPlanar;
    }
  }
  if (path_ == Path::kBullet) {
    return btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyIterations(
        bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
        debug_drawer);
  }
  // Bullet's loop (btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyIterations): the
  // split-impulse pass (contacts only, so nothing here), then Gauss–Seidel sweeps until the
  // largest squared row residual is at most the threshold or the iterations are used up.
  solveGroupCacheFriendlySplitImpulseIterations(bodies, num_bodies, manifolds, num_manifolds,
                                                constraints, num_constraints, info, debug_drawer);
  const int max_iterations = std::max(m_maxOverrideNumSolverIterations, info.m_numIterations);
  const int iteration = path_ == Path::kPlanar
                            ? Sweep<3>(&planar_bodies_, &planar_rows_, info, max_iterations)
                            : Sweep<6>(&free_bodies_, &free_rows_, info, max_iterations);
  // The same analytics Bullet records (none when there was no iteration).
  if (max_iterations <= 0) return 0.f;
  m_analyticsData.m_numSolverCalls++;
  m_analyticsData.m_numIterationsUsed = iteration + 1;
  m_analyticsData.m_islandId = num_bodies > 0 ? bodies[0]->getCompanionId() : -2;
  m_analyticsData.m_numBodies = num_bodies;
  m_analyticsData.m_numContactManifolds = num_manifolds;
  m_analyticsData.m_remainingLeastSquaresResidual = m_leastSquaresResidual;
  return 0.f;
}

}  // namespace towsim
