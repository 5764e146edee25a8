// Hydrostatics at heel and trim (hydro/hydrostatics.h) against closed forms: the wall-sided
// righting arm of box barges, the half ellipsoid, a box's metacentric heights and its trim, and
// a box at heel and trim together against a column-by-column integration written here.
#include "towsim/hydro/hydrostatics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "towsim/hydro/attitude.h"
#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

double Deg(double d) { return d * kPi / 180.0; }

// A box hull L × B × D whose keel is `kg` below the body origin (the CG, as sim/model.cc has
// it: the ship's body origin is its CG), in N strips.
StripBody Box(double L, double B, double D, double kg, int strips) {
  StripBodyDef d;
  d.shape = HullShape::kBox;
  d.length_m = L;
  d.beam_m = B;
  d.height_m = D;
  d.hull_center_B = {0.0, 0.5 * D - kg};
  d.strips = strips;
  return StripBody::Create(d);
}

// The reference ship (scenes/paper_head_waves.yaml): ship.mass 3867.97 kg, hull box 9 × 2 ×
// 2.09 m, centre [0, 0.245] (the CG 0.8 m above the keel), 36 strips; water 1025 kg/m³.
constexpr double kShipMass = 3867.97, kShipL = 9.0, kShipB = 2.0, kShipD = 2.09, kShipKG = 0.8;

TEST(Hydrostatics, UprightBoxHasItsClosedFormMetacentricHeights) {
  // Box at draft T = m/(ρ L B): KB = T/2, BM_T = B²/(12T), BM_L = L²/(12T) (the waterplane's
  // second moments B³L/12 and L³B/12 over ∇ = L B T). The strips' waterplane is the box's
  // exactly, so these hold to the heave's bisection (1e-12 of the reach) and round-off: 1e-10.
  const HullHydrostatics h(Box(kShipL, kShipB, kShipD, kShipKG, 36));
  const UprightStability u = h.Upright(kShipMass, Eigen::Vector3d::Zero(), kRho);
  const double T = kShipMass / (kRho * kShipL * kShipB);
  EXPECT_NEAR(u.draft_m, T, 1e-10);
  EXPECT_NEAR(u.heave_m, kShipKG - T, 1e-10);  // the CG above the surface
  EXPECT_NEAR(u.volume_m3, kShipMass / kRho, 1e-9);
  EXPECT_NEAR(u.kb_m, T / 2, 1e-10);
  EXPECT_NEAR(u.kg_m, kShipKG, 1e-12);
  EXPECT_NEAR(u.waterplane_area_m2, kShipL * kShipB, 1e-10);
  EXPECT_NEAR(u.bm_transverse_m, kShipB * kShipB / (12 * T), 1e-9);
  EXPECT_NEAR(u.bm_longitudinal_m, kShipL * kShipL / (12 * T), 1e-8);
  EXPECT_NEAR(u.gm_transverse_m, T / 2 + kShipB * kShipB / (12 * T) - kShipKG, 1e-9);
  // The planar strip body's own floating heave (StripBody::FloatingHeave), to its bisection.
  EXPECT_NEAR(u.heave_m, Box(kShipL, kShipB, kShipD, kShipKG, 36).FloatingHeave(kShipMass, kRho),
              1e-9);
}

// GZ(φ) of a box barge against the wall-sided formula sin φ (GM_T + ½ BM_T tan² φ), written
// here, for φ from 0.5° to where the bilge emerges or the deck edge immerses. The box's
// sections are rectangles, clipped exactly, and every strip is the same: the only errors are
// the heave's bisection (1e-12 of the reach) and round-off, so 1e-9 relative (the issue asks
// 0.5 %; measured 2.1e-11 for the ship's box, 1.6e-12 and 1.2e-11 for the deeper ones).
// Returns the worst relative error.
double WorstWallSidedError(double B, double D, double T, double kg, double limit_rad) {
  const double L = 9.0, mass = kRho * L * B * T;
  const HullHydrostatics h(Box(L, B, D, kg, 36));
  const double bm = B * B / (12 * T), gm = T / 2 + bm - kg;
  double worst = 0.0;
  for (double phi = Deg(0.5); phi <= limit_rad; phi += Deg(0.5)) {
    const double expected = std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
    const RightingArm a = h.RightingArmAt(phi, mass, Eigen::Vector3d::Zero(), kRho);
    EXPECT_NEAR(a.gz_m / expected, 1.0, 1e-9) << "heel " << phi * 180 / kPi << " deg";
    EXPECT_NEAR(a.volume_m3, mass / kRho, 1e-9);
    worst = std::max(worst, std::abs(a.gz_m / expected - 1.0));
  }
  // And the limit itself, within round-off of the formula's last point.
  const double t = std::tan(limit_rad);
  const RightingArm a = h.RightingArmAt(limit_rad, mass, Eigen::Vector3d::Zero(), kRho);
  EXPECT_NEAR(a.gz_m, std::sin(limit_rad) * (gm + 0.5 * bm * t * t), 1e-9);
  return worst;
}

TEST(Hydrostatics, ReferenceBoxRightingArmIsWallSidedUntilTheBilgeEmerges) {
  // The reference ship's box floats at T = 3867.97 / (1025 · 9 · 2) = 0.209646 m. With the
  // waterline pivoting about the centreline (a wall-sided box keeps its centreline draft at
  // constant displacement), the bilge emerges at tan φ = T/(B/2) = 0.209646, φ = 11.840°, and
  // the deck edge would immerse at tan φ = (D − T)/(B/2) = 1.880, 61.995°: the bilge comes first.
  // (The 11.9° is atan 0.21, with the draft rounded to 0.21 m: 11.860°.)
  const double T = kShipMass / (kRho * kShipL * kShipB);
  const WallSidedBox w = WallSidedBoxOf(kShipB, kShipD, T, kShipKG);
  EXPECT_NEAR(w.bilge_rad * 180 / kPi, 11.840, 5e-4);
  EXPECT_NEAR(w.deck_edge_rad * 180 / kPi, 61.995, 5e-4);
  EXPECT_EQ(w.LimitRad(), w.bilge_rad);
  EXPECT_NEAR(w.gm_m, T / 2 + kShipB * kShipB / (12 * T) - kShipKG, 1e-12);
  EXPECT_LT(WorstWallSidedError(kShipB, kShipD, T, kShipKG, w.LimitRad()), 1e-9);
  // Past the limit the wall-sided formula no longer holds and the clipped sections say so: at
  // 20° the emerged bilge has cut GZ to 0.74 of it (0.254 m against 0.342 m), so the check
  // above can fail.
  const HullHydrostatics h(Box(kShipL, kShipB, kShipD, kShipKG, 36));
  const RightingArm a = h.RightingArmAt(Deg(20), kShipMass, Eigen::Vector3d::Zero(), kRho);
  EXPECT_LT(a.gz_m, 0.8 * w.RightingArm(Deg(20)));
}

TEST(Hydrostatics, DeeperBoxRightingArmIsWallSided) {
  // A deeper barge of the same beam and depth: T = 0.8 m (T/B = 0.4 against the ship's 0.105),
  // KG = 0.6 m. GM_T = 0.4 + 4/9.6 − 0.6 = 0.2167 m; the bilge emerges at atan 0.8 = 38.66°,
  // before the deck edge (atan 1.29 = 52.2°).
  const double B = 2.0, D = 2.09, T = 0.8, kg = 0.6;
  const WallSidedBox w = WallSidedBoxOf(B, D, T, kg);
  EXPECT_NEAR(w.LimitRad() * 180 / kPi, 38.660, 5e-4);
  EXPECT_NEAR(w.gm_m, 0.4 + 4.0 / 9.6 - 0.6, 1e-12);
  EXPECT_LT(WorstWallSidedError(B, D, T, kg, w.LimitRad()), 1e-9);
  // A deep one whose deck edge immerses first: T = 1.5 m of D = 2.09, KG = 0.9: the deck edge
  // at atan 0.59 = 30.54°, the bilge only at atan 1.5 = 56.3°.
  const WallSidedBox deck = WallSidedBoxOf(B, D, 1.5, 0.9);
  EXPECT_EQ(deck.LimitRad(), deck.deck_edge_rad);
  EXPECT_NEAR(deck.LimitRad() * 180 / kPi, 30.541, 5e-4);
  EXPECT_LT(WorstWallSidedError(B, D, 1.5, 0.9, deck.LimitRad()), 1e-9);
}

TEST(Hydrostatics, TabulatedBoxEqualsTheBox) {
  // A mesh hull's strips are tabulated sections: a box tabulated at constant breadth (as
  // StripsFromMesh makes of models/ship_hull.obj) gives the box's GZ to round-off at any heel,
  // the deck immersed (70°) and past 90° (120°) too.
  const StripBody box = Box(kShipL, kShipB, kShipD, kShipKG, 36);
  StripBodyDef d;
  d.shape = HullShape::kMesh;
  std::array<double, kTabulatedLevels> breadth;
  breadth.fill(kShipB);
  for (Strip s : box.strips()) {
    s.section = TabulatedSection(kShipD, breadth);
    d.mesh_strips.push_back(s);
  }
  const HullHydrostatics hb(box), ht(StripBody::Create(d));
  for (double deg : {5.0, 11.84, 25.0, 45.0, 70.0, 90.0, 120.0}) {
    const RightingArm a = hb.RightingArmAt(Deg(deg), kShipMass, Eigen::Vector3d::Zero(), kRho);
    const RightingArm b = ht.RightingArmAt(Deg(deg), kShipMass, Eigen::Vector3d::Zero(), kRho);
    EXPECT_NEAR(a.gz_m, b.gz_m, 1e-10) << deg;
    EXPECT_NEAR(a.heave_m, b.heave_m, 1e-10) << deg;
  }
}

TEST(Hydrostatics, SmallHeelArmIsGMTransverseForAnyHull) {
  // GZ(φ) → GM_T sin φ as φ → 0 on any hull: the arm from clipping the heeled sections, GM_T
  // from the upright waterplane's second moment (Upright) — two computations that share only
  // the polygons. The reference ship's mass on an ellipsoid hull and on a flared, tapered mesh
  // hull (tabulated sections widening upward and narrowing to the ends). At 0.2° the arm's next
  // term is O(BM_T tan²φ) ~ 1e-5 GM_T (measured 3.2e-5 and 4.1e-5 of it); tolerance 1e-4.
  StripBodyDef ell;
  ell.shape = HullShape::kEllipsoid;
  ell.length_m = kShipL, ell.beam_m = kShipB, ell.height_m = kShipD;
  ell.hull_center_B = {0.0, 0.5 * kShipD - kShipKG};
  ell.strips = 36;
  StripBodyDef flared;
  flared.shape = HullShape::kMesh;
  for (int i = 0; i < 36; ++i) {
    Strip s;
    s.length_m = kShipL / 36;
    s.x_B = -0.5 * kShipL + (i + 0.5) * s.length_m;
    s.center_z_B = 0.5 * kShipD - kShipKG;
    const double taper = 1.0 - 0.6 * std::pow(2.0 * s.x_B / kShipL, 2);
    std::array<double, kTabulatedLevels> breadth;
    for (int k = 0; k < kTabulatedLevels; ++k) {
      const double up = TabulationLevel(kShipD, k) / kShipD + 0.5;  // 0 at the keel, 1 at deck
      breadth[k] = kShipB * taper * (0.9 + 0.3 * up);
    }
    s.section = TabulatedSection(kShipD, breadth);
    flared.mesh_strips.push_back(s);
  }
  for (const StripBodyDef* d : {&ell, &flared}) {
    const HullHydrostatics h(StripBody::Create(*d));
    const UprightStability u = h.Upright(kShipMass, Eigen::Vector3d::Zero(), kRho);
    ASSERT_GT(u.gm_transverse_m, 0.05);
    const double phi = Deg(0.2);
    const RightingArm a = h.RightingArmAt(phi, kShipMass, Eigen::Vector3d::Zero(), kRho);
    EXPECT_NEAR(a.gz_m / std::sin(phi), u.gm_transverse_m, 1e-4 * u.gm_transverse_m)
        << static_cast<int>(d->shape);
  }
}

TEST(Hydrostatics, BoxTrimRestoresWithGMLongitudinal) {
  // Trim θ (nose up) at constant displacement, about the CG: the nose-up moment is
  // −ρ g ∇ sin θ (GM_L + ½ BM_L tan² θ) (the wall-sided formula in pitch, the waterline on the
  // sides along the whole length while L/2 tan θ < T). The strips sum the waterplane's second
  // moment by the midpoint rule: Σ B L_s x_i² = B L³/12 (1 − 1/N²) exactly (the sum of the
  // squares of the stations of N equal strips), so the strips' BM_L' = BM_L (1 − 1/N²) in both
  // terms, and with it the formula holds to round-off (1e-9 relative); against the hull's own
  // BM_L = L²/(12T) the moment is low by BM_L/(N² GM_L) = 7.9e-4 for the ship (N = 36).
  const int N = 36;
  const HullHydrostatics h(Box(kShipL, kShipB, kShipD, kShipKG, N));
  const double T = kShipMass / (kRho * kShipL * kShipB), V = kShipMass / kRho;
  const double bm = kShipL * kShipL / (12 * T), gm = T / 2 + bm - kShipKG;
  const double bm_strips = bm * (1.0 - 1.0 / (N * N)), gm_strips = gm - bm / (N * N);
  for (double deg : {-2.0, -0.5, 0.25, 0.5, 2.0}) {
    const double th = Deg(deg), t2 = std::tan(th) * std::tan(th);
    const Eigen::Quaterniond q = OrientationFromEuler({0.0, th, 0.0});
    const double z = h.FloatingHeave(kShipMass, kRho, 0.0, th);
    const Buoyancy b = h.At({0.0, 0.0, z}, q, kRho, kG);
    const double nose_up = -b.moment_W.y();  // hydro/frames.h: M = −M_y
    EXPECT_NEAR(b.volume_m3, V, 1e-9);
    const double strips = -kRho * kG * V * std::sin(th) * (gm_strips + 0.5 * bm_strips * t2);
    EXPECT_NEAR(nose_up / strips, 1.0, 1e-9) << deg;
    const double hull = -kRho * kG * V * std::sin(th) * (gm + 0.5 * bm * t2);
    EXPECT_NEAR(nose_up / hull, 1.0, 1.05 * bm / (N * N * gm)) << deg;
    if (std::abs(deg) <= 0.5) {
      // Small trim: ρ g ∇ GM_L sin θ alone, the tan² term adding at most ½ BM_L tan² θ / GM_L
      // = 3.9e-5 at 0.5°.
      EXPECT_NEAR(nose_up / (-kRho * kG * V * gm * std::sin(th)), 1.0,
                  1.05 * bm / (N * N * gm) + 4e-5)
          << deg;
    }
  }
}

TEST(Hydrostatics, FreeTrimBalancesAForwardCentreOfGravity) {
  // A CG forward of amidships by x_G trims the box by θ with x_G = −tan θ (GM_L' + ½ BM_L'
  // tan² θ) (G and B on one vertical: cos θ (x_B − x_G) = sin θ (z_B − z_G), the centre of
  // buoyancy of the trimmed strips at x_B = −BM_L' tan θ, z_B = KB + ½ BM_L' tan² θ above the
  // keel, BM_L' the strips' value of the test above: exact for the strips). Chosen θ = −2°,
  // x_G = 1.1 m; the free-trim search finds it to its 1e-10 rad resolution (1e-9 here). At a
  // heel the box with its CG amidships needs no trim.
  const int N = 36;
  const HullHydrostatics h(Box(kShipL, kShipB, kShipD, kShipKG, N));
  const double T = kShipMass / (kRho * kShipL * kShipB);
  const double bm = kShipL * kShipL / (12 * T) * (1.0 - 1.0 / (N * N)), gm = T / 2 + bm - kShipKG;
  const double th = Deg(-2.0), t = std::tan(th);
  const Eigen::Vector3d cg(-t * (gm + 0.5 * bm * t * t), 0.0, 0.0);
  const RightingArm a = h.RightingArmAt(0.0, kShipMass, cg, kRho, TrimMode::kFree);
  EXPECT_NEAR(a.trim_rad, th, 1e-9);
  EXPECT_NEAR(a.trim_lever_m, 0.0, 1e-9);
  EXPECT_NEAR(a.gz_m, 0.0, 1e-12);
  // Level trim with that CG leaves the moment: the lever is the CG's offset, x_B = 0 − x_G.
  EXPECT_NEAR(h.RightingArmAt(0.0, kShipMass, cg, kRho).trim_lever_m, -cg.x(), 1e-9);
  for (double deg : {5.0, 30.0}) {
    const RightingArm f =
        h.RightingArmAt(Deg(deg), kShipMass, Eigen::Vector3d::Zero(), kRho, TrimMode::kFree);
    const RightingArm l = h.RightingArmAt(Deg(deg), kShipMass, Eigen::Vector3d::Zero(), kRho);
    EXPECT_EQ(f.trim_rad, 0.0) << deg;  // the level trim balances exactly: no search
    EXPECT_EQ(f.gz_m, l.gz_m) << deg;
  }
}

TEST(Hydrostatics, EllipsoidHalfSubmergedAtItsCentre) {
  // An ellipsoid (semi-axes a = 3, b = 1, c = 0.75 m) with its centre on the surface, at any
  // heel and trim: the plane through the centre halves it, ∇ = (2/3) π a b c. The strip model
  // halves it exactly too: the strips come in pairs at ±x with equal sections, the waterline
  // offsets at ±x are opposite, and each polygon is centrally symmetric, so a pair's wet areas
  // sum to one section; the strip volumes sum to the ellipsoid's (mean-area sections), so the
  // discretisation error is 0 and the tolerance round-off (1e-12 relative).
  // The centre of buoyancy is the half-ellipsoid's: the map p = A u, A = diag(a, b, c), takes
  // the unit ball's half u·m̂ <= 0 (m̂ = A n/|A n|, n = R^T ẑ the world's up in the body) to it,
  // and the half ball's centroid is −(3/8) m̂. Here the strips' midpoint rule along x_B errs:
  // measured up to 9.1e-4 m (3e-4 of a) at 40 strips over these poses, falling 3.2–6.2 times
  // at 80 strips (4 for a second-order error; the mean-area sections and the waterline's
  // corners make it uneven). Tolerances: 1.5e-3 m, and at least 2.5 times smaller at 80.
  const double a = 3.0, b = 1.0, c = 0.75;
  const auto body = [&](int strips) {
    StripBodyDef d;
    d.shape = HullShape::kEllipsoid;
    d.length_m = 2 * a;
    d.beam_m = 2 * b;
    d.height_m = 2 * c;
    d.strips = strips;
    return HullHydrostatics(StripBody::Create(d));
  };
  const HullHydrostatics h40 = body(40), h80 = body(80);
  const double V = 4.0 / 3.0 * kPi * a * b * c;
  EXPECT_NEAR(h40.Volume() / V, 1.0, 1e-12);
  for (double roll : {0.0, 20.0, 45.0, 80.0, 90.0, 135.0}) {
    for (double pitch : {0.0, 10.0, -25.0}) {
      const Eigen::Quaterniond q = OrientationFromEuler({Deg(roll), Deg(pitch), 0.3});
      const Buoyancy b40 = h40.At(Eigen::Vector3d(5.0, -2.0, 0.0), q, kRho, kG);
      EXPECT_NEAR(b40.volume_m3 / (V / 2), 1.0, 1e-12) << roll << " " << pitch;
      const Eigen::Vector3d n = q.inverse() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d A(a, b, c);
      const Eigen::Vector3d m = A.cwiseProduct(n).normalized();
      const Eigen::Vector3d expected = -0.375 * A.cwiseProduct(m);
      const double e40 = (b40.center_B - expected).norm();
      EXPECT_LT(e40, 1.5e-3) << roll << " " << pitch;
      const double e80 = (h80.At(Eigen::Vector3d::Zero(), q, kRho, kG).center_B - expected).norm();
      if (e40 > 1e-5) {
        EXPECT_LT(e80, 0.4 * e40) << roll << " " << pitch;
      }
      // World centre: the body one placed by the pose.
      EXPECT_NEAR((b40.center_W - (Eigen::Vector3d(5.0, -2.0, 0.0) + q * b40.center_B)).norm(), 0.0,
                  1e-12);
    }
  }
}

// The box's immersed volume and its first moments (body frame) at a pose, integrated column
// by column over a grid of nx × ny columns of the box's plan: in each column the wet part of
// [keel, deck] below the plane z_W = 0 is an interval in closed form.
struct Integrated {
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

Integrated IntegrateBox(double L, double B, double D, double keel_z_B, double heave,
                        const Eigen::Quaterniond& q, int nx, int ny) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  Integrated out;
  const double dx = L / nx, dy = B / ny;
  for (int i = 0; i < nx; ++i) {
    const double x = -0.5 * L + (i + 0.5) * dx;
    for (int j = 0; j < ny; ++j) {
      const double y = -0.5 * B + (j + 0.5) * dy;
      // z_W = heave + r31 x + r32 y + r33 z_B = 0 at z_B = z_w; wet below it (r33 > 0 here).
      const double z_w = -(heave + R(2, 0) * x + R(2, 1) * y) / R(2, 2);
      const double lo = keel_z_B, hi = std::min(keel_z_B + D, z_w);
      if (hi <= lo) continue;
      const double v = (hi - lo) * dx * dy;
      out.volume += v;
      out.moment += v * Eigen::Vector3d(x, y, 0.5 * (lo + hi));
    }
  }
  return out;
}

TEST(Hydrostatics, BoxAtHeelAndTrimAgainstAColumnIntegration) {
  // The reference box at roll 30° and pitch 15° together, floating with the ship's
  // displacement: the bilge is out along the raised side and the bow is lifted. Expected: the
  // integration above over 3600 × 800 columns (its midpoint error is O(h²) at the wet part's
  // creases: 7200 × 1600 columns moved the volume by 1.4e-7 of itself and the centre by
  // 4e-7 m). The strips clip each section exactly; their error is the midpoint rule along x_B
  // on A(x) and its moments.
  // Volume: A(x) is C¹ with |A''| <= (dh/dx)² cot φ (dA/dh is the waterline's horizontal
  // width, which grows at most at cot φ per metre of h while a corner goes under), dh/dx =
  // tan θ / cos φ the waterline's rise per metre along the hull; so |ΔV| <= L L_s²/24 ·
  // tan²θ cot φ / cos²φ = 3.9e-3 m³ (1.0e-3 of ∇), the tolerance. Measured 1.6e-3 m³.
  // Centre: the midpoint rule's error is c L_s² + O(L_s⁴), so the Richardson estimate from 36
  // and 72 strips, (4/3)(B₃₆ − B₇₂), must be the 36-strip error: it is to 0.3 % (measured
  // |B₃₆ − B| = 1.98e-3 m, then 5.0e-4, 1.25e-4 m at 72, 144 strips); tolerance 5 % of it.
  const double L = kShipL, B = kShipB, D = kShipD;
  const double phi = Deg(30), th = Deg(15);
  const Eigen::Quaterniond q = OrientationFromEuler({phi, th, 0.0});
  const HullHydrostatics h36(Box(L, B, D, kShipKG, 36)), h72(Box(L, B, D, kShipKG, 72));
  const double z = h36.FloatingHeave(kShipMass, kRho, phi, th);
  const Buoyancy s36 = h36.At({0.0, 0.0, z}, q, kRho, kG);
  const Buoyancy s72 = h72.At({0.0, 0.0, z}, q, kRho, kG);
  // FloatingHeave found the displacement (its bisection: 1e-11 m in heave).
  EXPECT_NEAR(s36.volume_m3, kShipMass / kRho, 1e-9);
  const Integrated ref = IntegrateBox(L, B, D, -kShipKG, z, q, 3600, 800);
  const double Ls = L / 36;
  const double bound =
      L * Ls * Ls / 24 * std::pow(std::tan(th), 2) / std::tan(phi) / std::pow(std::cos(phi), 2);
  EXPECT_NEAR(s36.volume_m3, ref.volume, bound);
  const Eigen::Vector3d cb = ref.moment / ref.volume;
  const Eigen::Vector3d richardson = 4.0 / 3.0 * (s36.center_B - s72.center_B);
  EXPECT_NEAR((s36.center_B - cb - richardson).norm(), 0.0, 0.05 * richardson.norm());
  EXPECT_LT(richardson.norm(), 2.5e-3);  // and the error it estimates is small: 2e-3 m
  // The buoyancy's moment about the origin is the centre's arm × ρ g ∇ ẑ.
  const Eigen::Vector3d arm = q * s36.center_B;
  EXPECT_NEAR((s36.moment_W - arm.cross(Eigen::Vector3d(0, 0, kRho * kG * s36.volume_m3))).norm(),
              0.0, 1e-9);
  EXPECT_NEAR(s36.force_W.z() / (kG * kShipMass), 1.0, 1e-10);  // ρ g ∇ = m g
}

TEST(Hydrostatics, RefusesBadInput) {
  const HullHydrostatics h(Box(kShipL, kShipB, kShipD, kShipKG, 36));
  EXPECT_THROW(h.FloatingHeave(-1.0, kRho), std::invalid_argument);
  EXPECT_THROW(h.FloatingHeave(kRho * h.Volume() * 1.01, kRho), std::invalid_argument);
  // x_B vertical: the sections lie flat and have no waterline.
  EXPECT_THROW(h.At(Eigen::Vector3d::Zero(), OrientationFromEuler({0.0, Deg(90), 0.0}), kRho, kG),
               std::invalid_argument);
  // Dry hull: no volume, the centre at the body origin.
  const Buoyancy dry = h.At({0.0, 0.0, 10.0}, Eigen::Quaterniond::Identity(), kRho, kG);
  EXPECT_EQ(dry.volume_m3, 0.0);
  EXPECT_EQ(dry.center_W, Eigen::Vector3d(0.0, 0.0, 10.0));
}

}  // namespace
}  // namespace towsim::hydro
