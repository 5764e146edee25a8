#include "towsim/engine/planar_joint_solver.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace towsim {

namespace {

// The in-plane components of one side of a row. The linear effect is Bullet's
// c.m_contactNormal * body.internalGetInvMass(), component by component.
template <typename Side>
Side MakeRowSide(int body, const btVector3& normal, const btVector3& relpos_cross_normal,
                 const btVector3& angular_component, const btVector3& inv_mass) {
  const btVector3 linear = normal * inv_mass;
  Side s;
  s.body = body;
  s.n_x = normal.x();
  s.n_z = normal.z();
  s.r_y = relpos_cross_normal.y();
  s.l_x = linear.x();
  s.l_z = linear.z();
  s.w_y = angular_component.y();
  return s;
}

// Bullet's normal·Δv + (relpos × normal)·Δω without the locked (exactly zero) components.
template <typename Side, typename Body>
double Sees(const Side& s, const Body& b) {
  return (s.n_x * b.dv_x + s.n_z * b.dv_z) + s.r_y * b.dw_y;
}

// Bullet's btSolverBody::internalApplyImpulse on the free components (factors 1).
template <typename Side, typename Body>
void Apply(const Side& s, Body& b, double impulse) {
  b.dv_x += s.l_x * impulse;
  b.dv_z += s.l_z * impulse;
  b.dw_y += s.w_y * impulse;
}

// True if the last sweep left every body's corrections exactly (bit for bit) as it found them.
template <typename Body>
bool SweepLeftCorrections(const std::vector<Body>& bodies) {
  for (const Body& p : bodies) {
    const std::array<double, 3> now = {p.dv_x, p.dv_z, p.dw_y};
    for (int i = 0; i < 3; ++i) {
      if (std::bit_cast<std::uint64_t>(now[i]) != std::bit_cast<std::uint64_t>(p.sweep_start[i])) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

PlanarJointSolver::PlanarJointSolver() {
  planar_bodies_.reserve(8);
  planar_rows_.reserve(24);
}

int PlanarJointSolver::PlanarIndex(int id) {
  btSolverBody& sb = m_tmpSolverBodyPool[id];
  if (!sb.m_originalBody) return kFixed;  // internalApplyImpulse leaves it at rest
  for (size_t i = 0; i < planar_bodies_.size(); ++i) {
    if (planar_bodies_[i].body == &sb) return static_cast<int>(i);
  }
  // Only the unit factors of the x–z plane make the dropped components exactly zero and the
  // kept ones unscaled.
  if (sb.m_linearFactor != btVector3(1, 0, 1) || sb.m_angularFactor != btVector3(0, 1, 0)) {
    return kNotPlanar;
  }
  const btVector3 dv = sb.internalGetDeltaLinearVelocity();
  const btVector3 dw = sb.internalGetDeltaAngularVelocity();
  planar_bodies_.push_back({&sb, dv.x(), dv.z(), dw.y(), {}});
  return static_cast<int>(planar_bodies_.size()) - 1;
}

bool PlanarJointSolver::Gather(btTypedConstraint** constraints, int num_constraints,
                               const btContactSolverInfo& info) {
  planar_bodies_.clear();
  planar_rows_.clear();
  if (m_tmpSolverContactConstraintPool.size() != 0 ||
      m_tmpSolverContactFrictionConstraintPool.size() != 0 ||
      m_tmpSolverContactRollingFrictionConstraintPool.size() != 0 ||
      (info.m_solverMode & SOLVER_RANDMIZE_ORDER) ||
      m_resolveSingleConstraintRowGeneric != getScalarConstraintRowSolverGeneric()) {
    return false;
  }
  // Sliders only: their solveConstraintObsolete is Bullet's no-op, which the loop leaves out.
  for (int j = 0; j < num_constraints; ++j) {
    if (constraints[j]->getConstraintType() != SLIDER_CONSTRAINT_TYPE) return false;
  }
  for (int j = 0; j < m_tmpSolverNonContactConstraintPool.size(); ++j) {
    btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[m_orderNonContactConstraintPool[j]];
    const int a = PlanarIndex(c.m_solverBodyIdA), b = PlanarIndex(c.m_solverBodyIdB);
    if (a == kNotPlanar || b == kNotPlanar) return false;
    PlanarRow r;
    r.row = &c;
    r.a = MakeRowSide<RowSide>(a, c.m_contactNormal1, c.m_relpos1CrossNormal, c.m_angularComponentA,
                               m_tmpSolverBodyPool[c.m_solverBodyIdA].internalGetInvMass());
    r.b = MakeRowSide<RowSide>(b, c.m_contactNormal2, c.m_relpos2CrossNormal, c.m_angularComponentB,
                               m_tmpSolverBodyPool[c.m_solverBodyIdB].internalGetInvMass());
    r.rhs = c.m_rhs;
    r.cfm = c.m_cfm;
    r.jac_inv = c.m_jacDiagABInv;
    r.residual_scale = 1. / c.m_jacDiagABInv;  // Bullet divides in every iteration; same value
    r.lower = c.m_lowerLimit;
    r.upper = c.m_upperLimit;
    r.applied = c.m_appliedImpulse;
    r.iterations = c.m_overrideNumSolverIterations;
    planar_rows_.push_back(r);
  }
  return true;
}

btScalar PlanarJointSolver::solveGroupCacheFriendlyIterations(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  // The planar loop does Bullet's arithmetic in double: with single-precision Bullet it would
  // not be Bullet's bit for bit, so such builds always take Bullet's own loop.
  planar_path_ = sizeof(btScalar) == sizeof(double) && Gather(constraints, num_constraints, info);
  if (!planar_path_) {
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
  PlanarBody* pb = planar_bodies_.data();
  const PlanarBody at_rest;  // what a row sees of a fixed body
  // A sweep that leaves every velocity correction bit for bit where it found it is repeated
  // exactly by every later sweep, as long as each row takes the same branch: a row's update
  // depends on the corrections, and on its own impulse only through cfm (0 here) and the
  // limits. A row held at a limit (its last update 0) stays there; a free row adds the same
  // delta to its impulse in every sweep. So the repeated sweeps reduce to those additions,
  // until a free row would reach a limit; then full sweeps resume.
  bool repeatable = true;
  for (const PlanarRow& r : planar_rows_) {
    repeatable = repeatable && r.cfm == 0.0 && r.iterations >= max_iterations;
  }
  int iteration = 0;
  for (; iteration < max_iterations; ++iteration) {
    for (PlanarBody& p : planar_bodies_) p.sweep_start = {p.dv_x, p.dv_z, p.dw_y};
    bool same_branches = true;  // every row free, or held at a limit it was already at
    double residual_max = 0.0;
    for (PlanarRow& r : planar_rows_) {
      if (iteration >= r.iterations) continue;
      // gResolveSingleConstraintRowGeneric_scalar_reference on the in-plane components.
      double delta = r.rhs - r.applied * r.cfm;
      const double dot_a = Sees(r.a, r.a.body >= 0 ? pb[r.a.body] : at_rest);
      const double dot_b = Sees(r.b, r.b.body >= 0 ? pb[r.b.body] : at_rest);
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
      if (r.a.body >= 0) Apply(r.a, pb[r.a.body], delta);
      if (r.b.body >= 0) Apply(r.b, pb[r.b.body], delta);
      const double residual = delta * r.residual_scale;
      residual_max = btMax(residual_max, residual * residual);
    }
    m_leastSquaresResidual = residual_max;
    if (m_leastSquaresResidual <= info.m_leastSquaresResidualThreshold ||
        iteration >= max_iterations - 1) {
      break;
    }
    if (!repeatable || !same_branches || !SweepLeftCorrections(planar_bodies_)) continue;
    // The repeated sweeps: the same residual (above the threshold, or we would have stopped).
    int next = iteration + 1;
    for (; next < max_iterations; ++next) {
      bool reaches_limit = false;
      for (const PlanarRow& r : planar_rows_) {
        const double sum = r.applied + r.last_delta;
        reaches_limit = reaches_limit || (!r.held && (sum < r.lower || sum > r.upper));
      }
      if (reaches_limit) break;
      for (PlanarRow& r : planar_rows_) {
        if (!r.held) r.applied = r.applied + r.last_delta;
      }
    }
    repeated_sweeps_ += next - iteration - 1;
    iteration = next - 1;  // the last sweep done; a full sweep follows if any remain
    if (next >= max_iterations) break;
  }
  // Back into Bullet's solver bodies and rows, for solveGroupCacheFriendlyFinish.
  for (const PlanarBody& p : planar_bodies_) {
    p.body->internalGetDeltaLinearVelocity().setX(p.dv_x);
    p.body->internalGetDeltaLinearVelocity().setZ(p.dv_z);
    p.body->internalGetDeltaAngularVelocity().setY(p.dw_y);
  }
  for (const PlanarRow& r : planar_rows_) r.row->m_appliedImpulse = r.applied;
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
