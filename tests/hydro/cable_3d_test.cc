// The cable in three dimensions (issue 16). The catenary between two points at any azimuth is the
// planar one in the vertical plane through them: turned about z it equals the planar solution
// turned, its forces lie in that plane, and the vertical case has no horizontal force. The
// lumped cable with 3-D nodes in a cross current matches a steady 3-D shooting solution with drag
// (cable_test_support.h) and converges with the segments; a planar cable stays exactly planar, and
// the lumped cable turned about z equals the planar one turned.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "cable_test_support.h"
#include "towsim/hydro/catenary.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/lumped_cable.h"

namespace towsim::hydro {
namespace {

constexpr double kG = 9.80665;

using testing::MaxSpeed;
using testing::Params;
using testing::RunFixed;

Eigen::Matrix3d TurnAboutZ(double azimuth_deg) {
  return Eigen::AngleAxisd(azimuth_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Vector3d Embed(const Eigen::Vector2d& xz) { return {xz.x(), 0.0, xz.y()}; }

// Planar geometries (span_x, span_z) in the x-z plane with their cables: the regimes of
// catenary_shooting_test.cc that have a horizontal span.
struct PlanarCase {
  const char* name;
  CatenaryParams p;
  double x, z;
};

std::vector<PlanarCase> PlanarCases() {
  const double w = 0.02 * kG;  // the reference cable, dry
  const double len = 26.5, ea = 265000.0;
  const double c = len / std::hypot(21.0, 15.5);
  return {
      {"reference, chord 0.98 L", Params(len, ea, w), 0.98 * 21.0 * c, 0.98 * 15.5 * c},
      {"reference, stretched 1.001 L", Params(len, ea, w), 1.001 * 21.0 * c, 1.001 * 15.5 * c},
      {"top behind the bottom", Params(len, ea, w), -0.7 * 21.0 * c, 0.7 * 15.5 * c},
      {"inverted", Params(len, ea, w), 15.0, -10.0},
      {"buoyant", Params(len, ea, -0.5), 20.0, 5.0},
      {"heavy and long", Params(1000.0, 1e8, 50.0), 600.0, 300.0},
  };
}

// Turned about z by an azimuth (and moved off the origin), the catenary equals the planar one
// turned: forces and shape points. The 3-D solve sees the horizontal span hypot(x, y) of the
// turned ends, which equals |span_x| to a few ulps; the forces move by EA/L times that (the taut
// cases) at most, ~1e-16 EA/L x / T, and the rotation itself rounds at 1e-16. 1e-9 of the larger
// end tension (forces) and of L (points) is what the issue asks; measured: worst 1.7e-16 (forces),
// 4.2e-16 (points).
TEST(Catenary3d, TurnedAboutZEqualsThePlanarCatenaryTurned) {
  const Eigen::Vector3d offset(3.0, -2.0, -16.0);
  double worst_force = 0.0, worst_point = 0.0;
  for (const PlanarCase& pc : PlanarCases()) {
    const CatenarySolution planar = SolveCatenary(pc.p, pc.x, pc.z, nullptr);
    ASSERT_EQ(planar.status, CatenaryStatus::kOk) << pc.name;
    const int n = 33;
    std::vector<Eigen::Vector2d> shape2(n);
    CatenaryShape(pc.p, planar, pc.x, n, shape2.data());
    const double t_scale = std::max(planar.tension_bottom_N, planar.tension_top_N);
    for (double az : {0.0, 30.0, 90.0, 180.0, -135.0}) {
      const Eigen::Matrix3d r = TurnAboutZ(az);
      const Eigen::Vector3d bottom = r * offset;
      const Eigen::Vector3d top = r * (offset + Eigen::Vector3d(pc.x, 0.0, pc.z));
      const CatenarySolution3d sol = SolveCatenary3d(pc.p, bottom, top, nullptr);
      ASSERT_EQ(sol.planar.status, CatenaryStatus::kOk) << pc.name << " at " << az;
      const double ef =
          std::max((sol.force_on_bottom_N - r * Embed(planar.force_on_bottom_N)).norm(),
                   (sol.force_on_top_N - r * Embed(planar.force_on_top_N)).norm()) /
          t_scale;
      std::vector<Eigen::Vector3d> shape3(n);
      CatenaryShape3d(pc.p, sol, bottom, n, shape3.data());
      double ep = 0.0;
      for (int i = 0; i < n; ++i) {
        ep = std::max(ep, (shape3[i] - r * (offset + Embed(shape2[i]))).norm());
      }
      ep /= pc.p.unstretched_length_m;
      EXPECT_LE(ef, 1e-9) << pc.name << " at " << az << " deg";
      EXPECT_LE(ep, 1e-9) << pc.name << " at " << az << " deg";
      worst_force = std::max(worst_force, ef);
      worst_point = std::max(worst_point, ep);
    }
  }
  std::printf("catenary turned about z: worst force error %.2e of the tension, points %.2e of L\n",
              worst_force, worst_point);
}

// Ends at y = 0: the x and z of the 3-D solution are SolveCatenary's bits at the ends'
// differences (top.x - bottom.x, top.z - bottom.z), y exactly 0 (the promise the lumped cable's
// start and any planar caller rely on).
TEST(Catenary3d, EndsInTheXZPlaneGiveThePlanarBits) {
  for (const PlanarCase& pc : PlanarCases()) {
    CatenaryWarmStart warm2, warm3;
    const Eigen::Vector3d bottom(-4.0, 0.0, -12.0), top = bottom + Eigen::Vector3d(pc.x, 0.0, pc.z);
    const double span_x = top.x() - bottom.x(), span_z = top.z() - bottom.z();
    const CatenarySolution planar = SolveCatenary(pc.p, span_x, span_z, &warm2);
    const CatenarySolution3d sol = SolveCatenary3d(pc.p, bottom, top, &warm3);
    EXPECT_EQ(sol.force_on_bottom_N, Embed(planar.force_on_bottom_N)) << pc.name;
    EXPECT_EQ(sol.force_on_top_N, Embed(planar.force_on_top_N)) << pc.name;
    EXPECT_EQ(sol.planar.tension_top_N, planar.tension_top_N) << pc.name;
    EXPECT_EQ(warm3.horizontal_tension_N, warm2.horizontal_tension_N) << pc.name;
    EXPECT_EQ(warm3.vertical_force_bottom_N, warm2.vertical_force_bottom_N) << pc.name;
    std::vector<Eigen::Vector2d> shape2(9);
    std::vector<Eigen::Vector3d> shape3(9);
    CatenaryShape(pc.p, planar, span_x, 9, shape2.data());
    CatenaryShape3d(pc.p, sol, bottom, 9, shape3.data());
    for (int i = 0; i < 9; ++i) {
      EXPECT_EQ(shape3[i].x(), bottom.x() + shape2[i].x()) << pc.name << " point " << i;
      EXPECT_EQ(shape3[i].y(), 0.0) << pc.name << " point " << i;
      EXPECT_EQ(shape3[i].z(), bottom.z() + shape2[i].y()) << pc.name << " point " << i;
    }
  }
}

// The force on each end lies in the vertical plane through the two ends: its horizontal part is
// parallel to the ends' horizontal offset d (cross product zero to rounding: 1e-14 of |F_h| |d|
// allows a few ulps of each product), pointing from the bottom toward the top on the bottom end
// and back on the top end. The tensions are the planar solution's at the horizontal distance.
TEST(Catenary3d, ForcesLieInTheVerticalPlaneThroughTheEnds) {
  const CatenaryParams p = Params(26.5, 265000.0, 0.02 * kG);
  const Eigen::Vector3d bottom(-21.0, 4.0, -16.0);
  for (const Eigen::Vector3d& d_in :
       {Eigen::Vector3d(17.0, 9.0, 13.0), Eigen::Vector3d(-3.0, 19.0, 15.0),
        Eigen::Vector3d(-12.0, -14.0, 8.0), Eigen::Vector3d(1e-3, -2e-3, 20.0),
        Eigen::Vector3d(5.0, -25.0, -3.0)}) {
    const Eigen::Vector3d top = bottom + d_in;
    const Eigen::Vector3d d = top - bottom;  // the offset the solver sees (rounded)
    const CatenarySolution3d sol = SolveCatenary3d(p, bottom, top, nullptr);
    ASSERT_EQ(sol.planar.status, CatenaryStatus::kOk);
    const double hd = std::hypot(d.x(), d.y());
    EXPECT_EQ(sol.horizontal_span_m, hd);
    EXPECT_EQ(sol.vertical_span_m, d.z());
    const CatenarySolution planar = SolveCatenary(p, hd, d.z(), nullptr);
    EXPECT_EQ(sol.planar.tension_bottom_N, planar.tension_bottom_N);
    EXPECT_EQ(sol.planar.tension_top_N, planar.tension_top_N);
    for (const Eigen::Vector3d& f : {sol.force_on_bottom_N, sol.force_on_top_N}) {
      const double fh = std::hypot(f.x(), f.y());
      EXPECT_GT(fh, 0.0);
      EXPECT_LE(std::fabs(f.x() * d.y() - f.y() * d.x()), 1e-14 * fh * hd) << d_in.transpose();
    }
    EXPECT_GT(sol.force_on_bottom_N.x() * d.x() + sol.force_on_bottom_N.y() * d.y(), 0.0);
    EXPECT_LT(sol.force_on_top_N.x() * d.x() + sol.force_on_top_N.y() * d.y(), 0.0);
    EXPECT_NEAR(sol.force_on_bottom_N.norm(), planar.tension_bottom_N,
                1e-15 * planar.tension_bottom_N);  // |H e| = H: e is a unit vector to an ulp
  }
}

// Ends on one vertical: there is no horizontal direction. The horizontal forces are exactly zero
// (H = 0, SolveCatenary's vertical closed form), the vertical ones SolveCatenary's at span_x = 0,
// the axis is the documented (1, 0, 0) and the shape hangs on the vertical through the ends.
// Hanging taut, folded (ends closer than L) and standing below, weight of both signs.
TEST(Catenary3d, VerticalEndsHaveNoHorizontalForce) {
  const Eigen::Vector3d bottom(2.0, -3.0, -20.0);
  for (double w : {0.02 * kG, -0.5}) {
    const CatenaryParams p = Params(26.5, 265000.0, w);
    for (double dz : {26.6, 10.0, 0.0, -10.0, -26.6}) {
      const CatenarySolution3d sol =
          SolveCatenary3d(p, bottom, bottom + Eigen::Vector3d(0.0, 0.0, dz), nullptr);
      const CatenarySolution planar = SolveCatenary(p, 0.0, dz, nullptr);
      ASSERT_EQ(sol.planar.status, CatenaryStatus::kOk) << w << " " << dz;
      EXPECT_EQ(sol.horizontal_span_m, 0.0);
      EXPECT_EQ(sol.horizontal_W, Eigen::Vector3d::UnitX());
      for (const Eigen::Vector3d& f : {sol.force_on_bottom_N, sol.force_on_top_N}) {
        EXPECT_EQ(f.x(), 0.0);
        EXPECT_EQ(f.y(), 0.0);
      }
      EXPECT_EQ(sol.force_on_bottom_N.z(), planar.force_on_bottom_N.y());
      EXPECT_EQ(sol.force_on_top_N.z(), planar.force_on_top_N.y());
      std::vector<Eigen::Vector3d> shape(5);
      CatenaryShape3d(p, sol, bottom, 5, shape.data());
      for (const Eigen::Vector3d& q : shape) {
        EXPECT_EQ(q.x(), bottom.x());
        EXPECT_EQ(q.y(), bottom.y());
      }
    }
  }
}

// A warm start carries over when the plane turns (H and V do not depend on the azimuth): after
// the reference cable's solve at azimuth 0, the same ends turned by 90 deg need no Newton step
// (the warm H and V already meet the tolerance) where a cold solve needs some; then moved 1 mm
// (a step's motion), the warm-started solve takes exactly the steps of the planar warm-started
// solve of the same move: the turn costs nothing. Forces against the cold solve to 1e-7 of the
// tension, the solver's force tolerance (hydro/catenary.h).
TEST(Catenary3d, WarmStartSurvivesTheTurn) {
  const CatenaryParams p = Params(26.5, 265000.0, 0.02 * kG);
  const Eigen::Vector3d bottom(0.0, 0.0, -16.0), d(20.5, 0.0, 15.0);
  CatenaryWarmStart warm, warm_planar;
  ASSERT_EQ(SolveCatenary3d(p, bottom, bottom + d, &warm).planar.status, CatenaryStatus::kOk);
  ASSERT_EQ(SolveCatenary(p, d.x(), d.z(), &warm_planar).status, CatenaryStatus::kOk);
  const Eigen::Vector3d turned = TurnAboutZ(90.0) * d;
  const CatenarySolution3d w = SolveCatenary3d(p, bottom, bottom + turned, &warm);
  const CatenarySolution3d c = SolveCatenary3d(p, bottom, bottom + turned, nullptr);
  ASSERT_EQ(w.planar.status, CatenaryStatus::kOk);
  EXPECT_EQ(w.planar.iterations, 0);
  EXPECT_GT(c.planar.iterations, 0);
  EXPECT_LT((w.force_on_top_N - c.force_on_top_N).norm(), 1e-7 * c.planar.tension_top_N);
  EXPECT_GT(std::fabs(w.force_on_top_N.y()), 0.5 * w.planar.tension_top_N);  // it did turn
  // Moved 1 mm further out.
  const Eigen::Vector3d moved = turned * (1.0 + 1e-3 / turned.norm());
  const CatenarySolution3d wm = SolveCatenary3d(p, bottom, bottom + moved, &warm);
  const CatenarySolution pm =
      SolveCatenary(p, std::hypot(moved.x(), moved.y()), moved.z(), &warm_planar);
  ASSERT_EQ(wm.planar.status, CatenaryStatus::kOk);
  EXPECT_GE(wm.planar.iterations, 1);
  EXPECT_EQ(wm.planar.iterations, pm.iterations);
  std::printf("warm start: turned %d steps (cold %d), then moved 1 mm %d steps (planar %d)\n",
              w.planar.iterations, c.planar.iterations, wm.planar.iterations, pm.iterations);
}

// Non-finite ends: kInvalidInput and finite zero forces, like SolveCatenary (no throw).
TEST(Catenary3d, NonFiniteEndsAreInvalidWithZeroForces) {
  const CatenaryParams p = Params(26.5, 265000.0, 0.02 * kG);
  const double inf = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& top :
       {Eigen::Vector3d(std::nan(""), 0.0, 1.0), Eigen::Vector3d(inf, 1.0, 1.0),
        Eigen::Vector3d(1.0, 1.0, -inf)}) {
    const CatenarySolution3d sol = SolveCatenary3d(p, Eigen::Vector3d::Zero(), top, nullptr);
    EXPECT_EQ(sol.planar.status, CatenaryStatus::kInvalidInput);
    EXPECT_EQ(sol.force_on_bottom_N, Eigen::Vector3d::Zero());
    EXPECT_EQ(sol.force_on_top_N, Eigen::Vector3d::Zero());
    EXPECT_TRUE(sol.horizontal_W.allFinite());
  }
}

// ---------------------------------------------------------------------------------------------
// The lumped cable in three dimensions.

// Nodes on the weight-only elastic catenary through the ends (the adapter's start).
std::vector<Eigen::Vector3d> CatenaryStart(const LumpedCableParams& p, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b) {
  const CatenaryParams cp =
      Params(p.unstretched_length_m, p.axial_stiffness_N, p.weight_per_length_N_per_m);
  const CatenarySolution3d sol = SolveCatenary3d(cp, a, b, nullptr);
  std::vector<Eigen::Vector3d> pts(p.segments + 1);
  CatenaryShape3d(cp, sol, a, p.segments + 1, pts.data());
  pts.front() = a;
  pts.back() = b;
  return pts;
}

// A 150 m tow cable of the reference cable's section (5 mm, 0.02 kg/m, EA 265 kN, dry weight),
// the scene's drag and added mass coefficients, between the vehicle at the origin and a towing
// point 0.95 L away along the reference scene's cable angle (21 m aft, 15.5 m up for 26.5 m), in
// a current of 1 m/s along +y: across the cable's plane.
LumpedCableParams CrossCurrentCable(int segments) {
  LumpedCableParams p = testing::ReferenceLumpedCable(segments);
  p.unstretched_length_m = 150.0;
  p.normal_drag_coefficient = 1.2;
  p.tangential_drag_coefficient = 0.008;
  p.added_mass_coefficient = 0.2;
  p.internal_damping_Ns = 20.0;
  p.mass_damping_per_s = 2.0;  // relaxation only: zero at rest, so the steady state is unchanged
  p.current_mps = Eigen::Vector3d(0.0, 1.0, 0.0);
  return p;
}

Eigen::Vector3d CrossCurrentTop() {
  const double c = 0.95 * 150.0 / std::hypot(21.0, 15.5);
  return {21.0 * c, 0.0, 15.5 * c};
}

struct SteadyError {
  double force = 0.0;     // max over both ends of |F_lumped - F_steady| / |F_steady|
  double position = 0.0;  // max over nodes of |node - steady point at s_i| [m]
  double max_speed = 0.0;
};

SteadyError CrossCurrentError(int segments, const Eigen::Vector3d& t0,
                              const testing::SteadyCableEnd& end) {
  const LumpedCableParams p = CrossCurrentCable(segments);
  const LumpedCable cable = LumpedCable::Create(p);
  const Eigen::Vector3d top = CrossCurrentTop();
  const std::vector<Eigen::Vector3d> pts = CatenaryStart(p, Eigen::Vector3d::Zero(), top);
  LumpedCableState s =
      cable.MakeState(pts.data(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, nullptr);
  RunFixed(cable, &s, 400.0, 0.01);
  std::vector<Eigen::Vector3d> samples;
  testing::IntegrateSteadyCable(p, t0, &samples, segments + 1);
  SteadyError e;
  e.max_speed = MaxSpeed(s);
  // On the bottom attachment the tension pulls toward the cable, +T(0); on the top one -T(L).
  e.force = std::max((s.force_on_bottom_N - t0).norm() / t0.norm(),
                     (s.force_on_top_N + end.t_top).norm() / end.t_top.norm());
  for (int i = 0; i <= segments; ++i) {
    e.position = std::max(e.position, (s.position_W[i] - samples[i]).norm());
  }
  return e;
}

// The check: the lumped cable in a cross current relaxes to the steady 3-D solution with
// drag (cable_test_support.h: RK4 in arc length, shot onto the towing point) and converges with the
// segments. Expected rate: second order, the error falling ~4x per halving of the segment. Each
// segment carries the Morison drag of its straight chord at its midpoint velocity and half of
// its weight and drag goes to each node: a midpoint rule for the distributed load, whose error
// in the end forces and the node positions is O(l^2) (as for the weight alone,
// StaticShapeConvergesToCatenary in lumped_cable_test.cc). Asked: >= 3.5x per halving (a clean
// 1/N would give 2x), and the second-order yardstick of the planar tests, relative force error
// <= 1/N^2 and node error <= 0.1 L/N^2 at N = 40. Relaxation: the sideways swing of a cable in
// a current is overdamped by its drag (linearised drag 2 (1/2 rho C_dn d) U = 6 N s/m^2 against a
// geometric stiffness ~T pi^2 / L^2), so its slowest mode decays at only ~0.06 1/s whatever the
// mass damping (which is kept: it calms the fast modes). After 400 s the nodes must be at rest to
// 1e-8 m/s: still moving at that speed, a node is ~1e-8 / 0.06 = 2e-7 m from its rest position,
// far below the discretisation error. Measured (bottom / top tension 380.3 / 396.9 N against the
// weight-only catenary's 16.4 / 33.0 N, the midpoint 20.7 m downstream of the ends' plane):
// force error 6.29e-3, 1.57e-3, 3.91e-4 and nodes 98.7, 24.5, 6.1 mm at 10, 20, 40 segments,
// ratios 4.01 and 4.00 (N^2 e_force = 0.63 at every N); rest to ~1e-10 m/s.
TEST(LumpedCable3d, CrossCurrentMatchesSteadyShootingAndConverges) {
  const Eigen::Vector3d top = CrossCurrentTop();
  const LumpedCableParams p = CrossCurrentCable(10);
  const Eigen::Vector3d t0 = testing::ShootSteadyCable(p, top);
  const testing::SteadyCableEnd end = testing::IntegrateSteadyCable(p, t0);
  // The shooting stops at a miss of 1e-12 L (or its rounding floor); 1e-9 m says it converged.
  ASSERT_LT((end.r - top).norm(), 1e-9);
  // The current carries the load across the plane: the bottom force leans into +y, the cable
  // bows out of the plane of its ends, and the tension is far above the weight-only catenary's.
  const CatenarySolution3d cat =
      SolveCatenary3d(Params(150.0, 265000.0, 0.02 * kG), Eigen::Vector3d::Zero(), top, nullptr);
  std::vector<Eigen::Vector3d> mid;
  testing::IntegrateSteadyCable(p, t0, &mid, 3);
  std::printf(
      "cross current: T bottom %.2f N (%.2f, %.2f, %.2f), top %.2f N; catenary %.2f / "
      "%.2f N; midpoint y %.2f m\n",
      t0.norm(), t0.x(), t0.y(), t0.z(), end.t_top.norm(), cat.planar.tension_bottom_N,
      cat.planar.tension_top_N, mid[1].y());
  EXPECT_GT(t0.y(), 0.2 * t0.norm());
  EXPECT_GT(mid[1].y(), 0.1 * 150.0);
  std::vector<SteadyError> errors;
  const std::vector<int> counts = {10, 20, 40};
  for (int n : counts) {
    errors.push_back(CrossCurrentError(n, t0, end));
    std::printf(
        "cross current, %d segments: force error %.3e, position error %.3e m "
        "(max speed %.1e m/s)\n",
        n, errors.back().force, errors.back().position, errors.back().max_speed);
    EXPECT_LT(errors.back().max_speed, 1e-8) << n << " segments: not at rest";
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    std::printf("cross current, %d -> %d segments: force error ratio %.2f, position %.2f\n",
                counts[i - 1], counts[i], errors[i - 1].force / errors[i].force,
                errors[i - 1].position / errors[i].position);
    EXPECT_GT(errors[i - 1].force / errors[i].force, 3.5) << i;
    EXPECT_GT(errors[i - 1].position / errors[i].position, 3.5) << i;
  }
  EXPECT_LT(errors.back().force, 1.0 / (40.0 * 40.0));
  EXPECT_LT(errors.back().position, 0.1 * 150.0 / (40.0 * 40.0));
}

// A water field that varies in x and z only (a wave-like orbital velocity), y component zero.
struct PlanarField : WaterVelocityField {
  Eigen::Vector3d VelocityAt(const Eigen::Vector3d& p, double t) const override {
    const double a = 0.4 * std::exp(0.1 * std::min(p.z(), 0.0));
    return {a * std::cos(0.2 * p.x() - t), 0.0, a * std::sin(0.2 * p.x() - t)};
  }
};

// Nothing in y anywhere (ends moving in x-z, current and water field in x-z, drag, added mass,
// damping on): every y of every node, velocity, force and the end forces stays exactly 0.
TEST(LumpedCable3d, PlanarCableStaysExactlyPlanar) {
  LumpedCableParams p = CrossCurrentCable(20);
  p.unstretched_length_m = 26.5;
  p.mass_damping_per_s = 0.0;
  p.internal_damping_Ns = 50.0;
  p.current_mps = Eigen::Vector3d(-2.572, 0.0, 0.1);
  const LumpedCable cable = LumpedCable::Create(p);
  const Eigen::Vector3d bottom0(-21.0, 0.0, -16.0), span(21.0, 0.0, 15.5);
  const std::vector<Eigen::Vector3d> pts = CatenaryStart(p, bottom0, bottom0 + span);
  const PlanarField field;
  LumpedCableState s =
      cable.MakeState(pts.data(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, &field);
  const double omega = 2.0 * kPi / 3.58;
  for (int k = 1; k <= 1000; ++k) {
    const double t = 0.01 * k;
    const Eigen::Vector3d top(0.5 * std::sin(0.3 * t), 0.0, -0.5 + 0.3 * std::sin(omega * t));
    const Eigen::Vector3d top_v(0.15 * std::cos(0.3 * t), 0.0, 0.3 * omega * std::cos(omega * t));
    const Eigen::Vector3d bottom = bottom0 + Eigen::Vector3d(0.0, 0.0, 0.1 * std::sin(t));
    ASSERT_EQ(cable.Advance(0.01, bottom, Eigen::Vector3d(0.0, 0.0, 0.1 * std::cos(t)), top, top_v,
                            &field, &s),
              LumpedCableStatus::kOk);
  }
  ASSERT_GT(MaxSpeed(s), 0.01);  // it moved
  for (size_t i = 0; i < s.position_W.size(); ++i) {
    EXPECT_EQ(s.position_W[i].y(), 0.0) << i;
    EXPECT_EQ(s.velocity_W[i].y(), 0.0) << i;
    EXPECT_EQ(s.force_W[i].y(), 0.0) << i;
  }
  EXPECT_EQ(s.force_on_bottom_N.y(), 0.0);
  EXPECT_EQ(s.force_on_top_N.y(), 0.0);
}

// Turned about z, the lumped cable equals the planar one turned: ends, current and start turned
// by each azimuth, 10 s of motion toward the steady state in a current (every term of the model
// active). The arithmetic differs only by rounding (1e-16 relative per operation); the motion
// is damped, so it stays near that. Asked: 1e-9 of L for the nodes, 1e-9 of the tension for the
// end forces. Measured: nodes 3e-15 of L; forces 2e-11 of the tension, that node rounding times
// the segment's axial stiffness EA / l = 2e5 N/m (3e-15 * 26.5 m * 2e5 N/m = 2e-8 N of ~400 N).
TEST(LumpedCable3d, TurnedAboutZEqualsThePlanarCableTurned) {
  LumpedCableParams p = CrossCurrentCable(20);
  p.unstretched_length_m = 26.5;
  p.mass_damping_per_s = 0.0;
  const Eigen::Vector3d current(-1.5, 0.0, 0.0), top(20.5, 0.0, 15.0);
  auto run = [&](const Eigen::Matrix3d& r) {
    LumpedCableParams pr = p;
    pr.current_mps = r * current;
    const LumpedCable cable = LumpedCable::Create(pr);
    const std::vector<Eigen::Vector3d> pts = CatenaryStart(pr, Eigen::Vector3d::Zero(), r * top);
    LumpedCableState s =
        cable.MakeState(pts.data(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, nullptr);
    RunFixed(cable, &s, 10.0, 0.01);
    return s;
  };
  const LumpedCableState planar = run(Eigen::Matrix3d::Identity());
  ASSERT_GT(planar.force_on_top_N.norm(), 50.0);  // the drag loads it
  double worst_node = 0.0, worst_force = 0.0;
  for (double az : {30.0, 90.0, 180.0, -135.0}) {
    const Eigen::Matrix3d r = TurnAboutZ(az);
    const LumpedCableState s = run(r);
    for (size_t i = 0; i < s.position_W.size(); ++i) {
      worst_node = std::max(worst_node, (s.position_W[i] - r * planar.position_W[i]).norm() / 26.5);
    }
    worst_force = std::max(worst_force,
                           std::max((s.force_on_top_N - r * planar.force_on_top_N).norm(),
                                    (s.force_on_bottom_N - r * planar.force_on_bottom_N).norm()) /
                               planar.force_on_top_N.norm());
  }
  std::printf("lumped cable turned about z: worst node error %.2e of L, force %.2e\n", worst_node,
              worst_force);
  EXPECT_LT(worst_node, 1e-9);
  EXPECT_LT(worst_force, 1e-9);
}

}  // namespace
}  // namespace towsim::hydro
