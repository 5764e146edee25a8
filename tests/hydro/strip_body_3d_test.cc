// The strip kernel in three dimensions (hydro/strip_body_3d.cc): its planar limit against the
// planar kernel, its symmetries, and its heel hydrostatics, drag and roll damping against
// closed forms.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include "towsim/hydro/attitude.h"
#include "towsim/hydro/strip_body.h"

namespace towsim::hydro {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;
constexpr double kDeg = kPi / 180.0;

// A box hull L × B × D of `strips` strips, its hull centre at z_B = `center_z`, with no drag,
// radiation or diffraction: hydrostatics (and what a test switches on) only.
StripBodyDef BareBox(double L, double B, double D, int strips, double center_z = 0.0) {
  StripBodyDef d;
  d.shape = HullShape::kBox;
  d.length_m = L;
  d.beam_m = B;
  d.height_m = D;
  d.hull_center_B = {0.0, center_z};
  d.strips = strips;
  d.crossflow_drag_coefficient = 0.0;
  d.radiation_damping = false;
  d.diffraction_inertia = false;
  return d;
}

// The reference scene's ship (scenes/paper_head_waves.yaml): a 9 × 2 × 2.09 m box of 3867.97 kg
// whose CG (the body origin) is 0.8 m above the keel, 36 strips, with its sections solved at the
// calm draft and radiating at `omega`.
StripBody ReferenceShip(double omega, double* heave_z) {
  StripBodyDef d = BareBox(9.0, 2.0, 2.09, 36, 0.245);
  d.crossflow_drag_coefficient = 1.0;
  d.radiation_damping = true;
  d.diffraction_inertia = true;
  d.radiation_frequency_radps = omega;
  const StripBody bare = StripBody::Create(d);
  *heave_z = bare.FloatingHeave(3867.97, kRho);
  return bare.WithSectionRadiation(*heave_z, kRho, kG);
}

// The reference scene's vehicle hull: the ellipsoid of 1.971 m scaled to 0.1825 m³, its wing and
// tail, with axial drag.
StripBody ReferenceVehicle() {
  StripBodyDef d;
  d.shape = HullShape::kEllipsoid;
  d.length_m = 1.971;
  d.beam_m = d.height_m = 0.42;
  d.hull_center_B = {0.0, 0.1};
  d.strips = 20;
  d.crossflow_drag_coefficient = 1.2;
  d.axial_drag_coefficient = 0.6;
  d.surge_added_mass_coefficient = 0.05;
  LiftingSurfaceDef wing;
  wing.area_m2 = 0.6;
  wing.span_m = 1.2;
  wing.center_B = {0.1, 0.0};
  LiftingSurfaceDef tail = wing;
  tail.area_m2 = 0.2;
  tail.span_m = 0.6;
  tail.center_B = {-0.9, 0.05};
  d.surfaces = {wing, tail};
  return StripBody::Create(d);
}

RegularWave ReferenceWave(double heading_rad = kPi) {
  RegularWaveSettings ws;
  ws.height_m = 0.5;
  ws.length_m = 36.0;
  ws.heading_rad = heading_rad;
  return RegularWave::Create(ws);
}

// The nose-up moment of a 3-D wrench (hydro/frames.h).
double NoseUp(const Wrench& w) { return -w.moment_W.y(); }

TEST(StripBody3d, PlanarStatesGiveThePlanarKernelsForces) {
  // On level states with y = 0 and no roll or yaw, in the long-crested sea of the planar wave,
  // the 3-D kernel's x, z force and nose-up moment are the planar kernel's, and its lateral
  // force, roll and yaw moments vanish. Only the box's Froude–Krylov part differs
  // (strip_body_3d.cc's header): by (k T)²/24 ≈ 6e-5 of itself, a force of at most ρ g B L ζ
  // e^{−kT} ≈ 4.5e4 N here, so 3 N (5 N allowed), at arms of at most L/2 in the moment. (Trimmed,
  // the planar kernel's vertical sections are off by 1/cos θ − 1 of each section's immersion;
  // TrimmedBoxDisplacesItsExactSlabVolume checks the 3-D kernel there.)
  double z0 = 0.0;
  const StripBody ship = ReferenceShip(1.75, &z0);
  const RegularWave planar_sea = ReferenceWave();
  const DirectionalSea sea = DirectionalSea::FromRegular(planar_sea);
  DirectionalSea::Column column;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    PlanarState p;
    p.position_W = {20.0 * u(rng), z0 + 0.2 * u(rng)};
    p.velocity_W = {2.572 + 0.3 * u(rng), 0.5 * u(rng)};
    p.pitch_rate_radps = 0.1 * u(rng);
    const double t = 10.0 * (u(rng) + 1.0);
    const StripForces f2 = ship.Forces(p, planar_sea, t);
    const StripForces3 f3 = ship.Forces(ToRigid(p), sea, t, &column);
    EXPECT_NEAR(f3.total.force_W.x(), f2.total.force_W.x(), 5.0) << trial;
    EXPECT_NEAR(f3.total.force_W.z(), f2.total.force_W.y(), 5.0) << trial;
    EXPECT_NEAR(NoseUp(f3.total), f2.total.moment_Nm, 4.5 * 5.0) << trial;
    EXPECT_NEAR(f3.total.force_W.y(), 0.0, 1e-9) << trial;
    EXPECT_NEAR(f3.total.moment_W.x(), 0.0, 1e-8) << trial;
    EXPECT_NEAR(f3.total.moment_W.z(), 0.0, 1e-8) << trial;
  }
}

TEST(StripBody3d, TrimmedBoxDisplacesItsExactSlabVolume) {
  // A box trimmed by θ in calm water: its section at station x is immersed to the depth
  // d(x) = −(z_K(x))/cos θ along z_B, z_K(x) = z_G + x sin θ − KG cos θ the keel's height there,
  // so ∇ = B ∫ d dx = B L d(0) and, d linear in x with slope −tan θ, the centre of buoyancy's
  // station is x_B = ∫ x d dx / ∫ d dx = −tan θ L²/(12 d(0)) and its height in B is the keel's
  // plus ∫ d²/2 dx / ∫ d dx. Each strip is a prism cut exactly; the N strips sum x² at their
  // midpoints, Σ x_i² Δx = (L³/12)(1 − 1/N²), so that factor goes with every L²/12 and the
  // rest is exact: 1e-9 relative. The buoyancy ρ g ∇ acts at the
  // centroid; its nose-up moment about G is ρ g ∇ (x_B cos θ − z_B sin θ), the centroid's world
  // x offset times the upward force.
  const StripBody box = StripBody::Create(BareBox(9.0, 2.0, 2.09, 36, 0.245));
  DirectionalSea::Column column;
  // z_G low enough that neither end of the keel emerges at 6° (d > 0.03 m everywhere).
  const double z_G = 0.3, KG = 0.8, L = 9.0, B = 2.0;
  for (double theta_deg : {-5.0, 2.0, 6.0}) {
    const double th = theta_deg * kDeg, c = std::cos(th), s = std::sin(th);
    RigidState st;
    st.position_W = {0.0, 0.0, z_G};
    st.orientation = OrientationFromEuler({0.0, th, 0.0});
    const StripForces3 f = box.Forces(st, DirectionalSea::Calm(kRho, kG), 0.0, &column);
    const double d0 = -(z_G - KG * c) / c;
    const double volume = B * L * d0;
    const double slope = -std::tan(th);                               // dd/dx
    const double l2_12 = L * L / 12.0 * (1.0 - 1.0 / (36.0 * 36.0));  // 36 strips
    const double x_cb = slope * l2_12 / d0;
    const double z_cb = -KG + 0.5 * (d0 * d0 + slope * slope * l2_12) / d0;
    const double moment = kRho * kG * volume * (x_cb * c - z_cb * s);
    EXPECT_NEAR(f.immersed_volume_m3, volume, 1e-9 * volume) << theta_deg;
    EXPECT_NEAR(f.total.force_W.z(), kRho * kG * volume, 1e-9 * kRho * kG * volume);
    EXPECT_NEAR(NoseUp(f.total), moment, 1e-9 * std::abs(moment)) << theta_deg;
  }
}

TEST(StripBody3d, SubmergedVehicleMatchesThePlanarKernelToRoundOff) {
  // A submerged ellipsoid with wings: the planar kernel too takes the pressure gradient at the
  // centroid of every non-rectangular section, and a submerged section's immersion does not
  // depend on the waterline, so nothing differs but the order of operations: 1e-9 relative.
  const StripBody veh = ReferenceVehicle();
  const RegularWave planar_sea = ReferenceWave();
  const DirectionalSea sea = DirectionalSea::FromRegular(planar_sea);
  DirectionalSea::Column column;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    PlanarState p;
    p.position_W = {30.0 * u(rng), -2.0 + 1.0 * u(rng)};
    p.pitch_rad = 10.0 * kDeg * u(rng);
    p.velocity_W = {2.572 + 0.3 * u(rng), 0.5 * u(rng)};
    p.pitch_rate_radps = 0.3 * u(rng);
    const double t = 10.0 * (u(rng) + 1.0);
    const StripForces f2 = veh.Forces(p, planar_sea, t);
    const StripForces3 f3 = veh.Forces(ToRigid(p), sea, t, &column);
    const double scale = kRho * kG * veh.Volume();
    EXPECT_NEAR(f3.total.force_W.x(), f2.total.force_W.x(), 1e-9 * scale) << trial;
    EXPECT_NEAR(f3.total.force_W.z(), f2.total.force_W.y(), 1e-9 * scale) << trial;
    EXPECT_NEAR(NoseUp(f3.total), f2.total.moment_Nm, 1e-9 * scale) << trial;
    EXPECT_NEAR(f3.surfaces_lift_N, f2.surfaces_lift_N, 1e-9 * scale) << trial;
    EXPECT_NEAR(f3.total.force_W.y(), 0.0, 1e-12 * scale) << trial;
    EXPECT_NEAR(f3.total.moment_W.x(), 0.0, 1e-12 * scale) << trial;
    EXPECT_NEAR(f3.total.moment_W.z(), 0.0, 1e-12 * scale) << trial;
  }
}

// A state turned about the world z axis by ψ0 (position, orientation and velocities).
RigidState TurnedAboutZ(const RigidState& s, double psi0) {
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(psi0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  RigidState r;
  r.position_W = Rz * s.position_W;
  r.orientation = Eigen::Quaterniond(Rz) * s.orientation;
  r.velocity_W = Rz * s.velocity_W;
  r.angular_velocity_W = Rz * s.angular_velocity_W;
  return r;
}

TEST(StripBody3d, TurningBodyAndSeaTogetherTurnsTheForces) {
  // Nothing in the physics has a preferred horizontal direction: a heeled, trimmed, yawed and
  // moving ship (and vehicle) in a sea from some heading, and the same turned about z together
  // with the sea's heading, feel the same wrench turned. Round-off in the phases of points up to
  // 30 m away (1e-15 × k x ≈ 1e-14 rad) and in the sums: 1e-9 relative allowed.
  double z0 = 0.0;
  const StripBody ship = ReferenceShip(1.75, &z0);
  const StripBody veh = ReferenceVehicle();
  RigidState s;
  s.position_W = {12.0, -7.0, z0 + 0.05};
  s.orientation = OrientationFromEuler({8.0 * kDeg, 3.0 * kDeg, 25.0 * kDeg});
  s.velocity_W = {2.3, 0.4, -0.2};
  s.angular_velocity_W = {0.05, -0.02, 0.03};
  RigidState v = s;
  v.position_W.z() = -3.0;
  for (double heading : {0.0, 0.7, kPi / 2, 2.5}) {
    for (double psi0 : {0.4, -2.0, kPi}) {
      const DirectionalSea sea = DirectionalSea::FromRegular(ReferenceWave(heading));
      const DirectionalSea turned = DirectionalSea::FromRegular(ReferenceWave(heading + psi0));
      const Eigen::Matrix3d Rz =
          Eigen::AngleAxisd(psi0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      DirectionalSea::Column column;
      for (const StripBody* body : {&ship, &veh}) {
        const RigidState& b = body == &ship ? s : v;
        const StripForces3 f = body->Forces(b, sea, 3.0, &column);
        const StripForces3 g = body->Forces(TurnedAboutZ(b, psi0), turned, 3.0, &column);
        const double scale = kRho * kG * body->Volume();
        EXPECT_LT((g.total.force_W - Rz * f.total.force_W).norm(), 1e-9 * scale);
        EXPECT_LT((g.total.moment_W - Rz * f.total.moment_W).norm(),
                  1e-9 * scale * body->def().length_m);
      }
    }
  }
}

TEST(StripBody3d, HeelToPortMirrorsHeelToStarboard) {
  // The hull is symmetric about its centre plane: in calm water, heeled by +φ and by −φ and
  // swaying by ±v, the lateral force and the roll and yaw moments change sign and the rest stays
  // (to round-off of sums of mirrored terms).
  double z0 = 0.0;
  const StripBody ship = ReferenceShip(1.75, &z0);
  const DirectionalSea calm = DirectionalSea::Calm(kRho, kG);
  DirectionalSea::Column column;
  for (double phi : {3.0, 10.0, 25.0}) {
    RigidState a;
    a.position_W = {0.0, 0.0, z0};
    a.orientation = OrientationFromEuler({phi * kDeg, 1.0 * kDeg, 0.0});
    a.velocity_W = {1.0, 0.3, -0.1};
    a.angular_velocity_W = {0.1, 0.0, 0.02};
    RigidState b = a;
    b.orientation = OrientationFromEuler({-phi * kDeg, 1.0 * kDeg, 0.0});
    b.velocity_W.y() = -a.velocity_W.y();
    b.angular_velocity_W = {-0.1, 0.0, -0.02};
    const Wrench fa = ship.Forces(a, calm, 0.0, &column).total;
    const Wrench fb = ship.Forces(b, calm, 0.0, &column).total;
    const double F = kRho * kG * ship.Volume() * 1e-10, M = F * 9.0;
    EXPECT_NEAR(fa.force_W.x(), fb.force_W.x(), F);
    EXPECT_NEAR(fa.force_W.y(), -fb.force_W.y(), F);
    EXPECT_NEAR(fa.force_W.z(), fb.force_W.z(), F);
    EXPECT_NEAR(fa.moment_W.x(), -fb.moment_W.x(), M);
    EXPECT_NEAR(fa.moment_W.y(), fb.moment_W.y(), M);
    EXPECT_NEAR(fa.moment_W.z(), -fb.moment_W.z(), M);
  }
}

TEST(StripBody3d, BoxBargeRightsWithTheWallSidedArm) {
  // A box barge heeled by φ in calm water, its centreline draft kept at the level draft T: a
  // wall-sided hull keeps its displacement, and the righting moment about the CG is
  // −ρ g ∇ GZ about x_B with the wall-sided arm GZ = sin φ (GM_T + ½ BM_T tan² φ),
  // GM_T = KB + BM_T − KG, KB = T/2, BM_T = B²/(12 T) (e.g. Biran, Ship Hydrostatics and
  // Stability, §6.4), exact until the deck edge immerses or the bilge emerges: for the
  // reference ship (T = 0.2097 m, freeboard 1.88 m) the bilge emerges first, at
  // tan φ = 2T/B = 11.9°. Every strip of a box is the same prism, cut exactly as a polygon, so
  // the strips sum the formula to round-off: 1e-9 relative. The heel is applied about the CG,
  // which moves the centreline's draft; the origin is lowered so that it stays T.
  for (const auto& [beam, height, mass, kg, max_heel] :
       {std::tuple{2.0, 2.09, 3867.97, 0.8, 11.5}, std::tuple{6.0, 4.0, 1.2e5, 1.5, 30.0}}) {
    // The keel kg below the CG.
    const StripBody box = StripBody::Create(BareBox(9.0, beam, height, 12, 0.5 * height - kg));
    const double T = mass / (kRho * 9.0 * beam);
    const double KB = 0.5 * T, BM = beam * beam / (12.0 * T), GM = KB + BM - kg;
    const double volume = mass / kRho;
    const DirectionalSea calm = DirectionalSea::Calm(kRho, kG);
    DirectionalSea::Column column;
    for (double phi_deg = 1.0; phi_deg <= max_heel; phi_deg += 1.5) {
      const double phi = phi_deg * kDeg;
      if (std::tan(phi) > std::min(2.0 * T, 2.0 * (height - T)) / beam) break;
      RigidState s;
      // The CG at height kg − T above the water, measured along the heeled z_B: the keel's
      // centre (kg below the CG along z_B) then sits T below the surface.
      s.position_W = {0.0, 0.0, (kg - T) * std::cos(phi)};
      s.orientation = OrientationFromEuler({phi, 0.0, 0.0});
      const StripForces3 f = box.Forces(s, calm, 0.0, &column);
      const double gz = std::sin(phi) * (GM + 0.5 * BM * std::pow(std::tan(phi), 2));
      const double righting = -kRho * kG * volume * gz;
      EXPECT_NEAR(f.immersed_volume_m3, volume, 1e-9 * volume) << beam << " " << phi_deg;
      EXPECT_NEAR(f.total.moment_W.x(), righting, 1e-9 * std::abs(righting) + 1e-6)
          << beam << " " << phi_deg;
      EXPECT_NEAR(f.total.force_W.z(), kRho * kG * volume, 1e-9 * kRho * kG * volume);
    }
  }
}

TEST(StripBody3d, CrossFlowDragInSwayAndHeaveOnASubmergedBox) {
  // A deeply submerged box (L × B × D) moving through still water at (0, v, w): the cross-flow
  // principle gives −½ ρ C_D |v_n| (D v, B w) L with |v_n| = √(v² + w²), the flow's whole
  // normal speed, on the height across sway and the beam across heave; buoyancy ρ g ∇ on top.
  StripBodyDef d = BareBox(4.0, 1.0, 0.5, 8);
  d.crossflow_drag_coefficient = 1.3;
  const StripBody box = StripBody::Create(d);
  RigidState s;
  s.position_W = {0.0, 0.0, -10.0};
  s.velocity_W = {0.0, 0.6, -0.8};
  DirectionalSea::Column column;
  const StripForces3 f = box.Forces(s, DirectionalSea::Calm(kRho, kG), 0.0, &column);
  const double q = 0.5 * kRho * 1.3 * 1.0 * 4.0;  // ½ ρ C_D |v_n| L with |v_n| = 1
  EXPECT_NEAR(f.total.force_W.y(), -q * 0.5 * 0.6, 1e-9);
  EXPECT_NEAR(f.total.force_W.z() - kRho * kG * 2.0, -q * 1.0 * -0.8, 1e-9);
  // The same flow from a 0.6 m/s current along −y and 0.8 m/s along +z, on a body at rest.
  s.velocity_W.setZero();
  const StripForces3 g =
      box.Forces(s, DirectionalSea::Calm(kRho, kG, Eigen::Vector3d(0.0, -0.6, 0.8)), 0.0, &column);
  EXPECT_NEAR(g.total.force_W.y(), f.total.force_W.y(), 1e-9);
  EXPECT_NEAR(g.total.force_W.z(), f.total.force_W.z(), 1e-9);
}

TEST(StripBody3d, ViscousRollDampingIsLinearPlusQuadratic) {
  // A submerged box rolling about its centre (its strips' centres on the roll axis, so no drag)
  // in still water: the only moment about x_B is −(B1 p + B2 |p| p).
  StripBodyDef d = BareBox(4.0, 1.0, 0.5, 8);
  d.roll_damping_linear_Nms = 300.0;
  d.roll_damping_quadratic_Nms2 = 2000.0;
  const StripBody box = StripBody::Create(d);
  DirectionalSea::Column column;
  for (double p : {0.2, -0.5}) {
    RigidState s;
    s.position_W = {0.0, 0.0, -10.0};
    s.angular_velocity_W = {p, 0.0, 0.0};
    const StripForces3 f = box.Forces(s, DirectionalSea::Calm(kRho, kG), 0.0, &column);
    EXPECT_NEAR(f.total.moment_W.x(), -(300.0 * p + 2000.0 * std::abs(p) * p), 1e-9);
  }
}

// A hull at its calm heave swaying at 0.3 m/s and rolling at 0.05 rad/s in calm water.
RigidState SwayingAndRolling(double heave_z) {
  RigidState st;
  st.position_W = {0.0, 0.0, heave_z};
  st.velocity_W = {0.0, 0.3, 0.0};
  st.angular_velocity_W = {0.05, 0.0, 0.0};
  return st;
}

TEST(StripBody3d, HeaveByMemoryKeepsSwayAndRollAtTheirOwnFrequency) {
  // radiation_frequency 0 (heave radiates by the memory term) with sway_roll_frequency ω: each
  // piercing strip has a∞ and no b33 in heave, and in sway and roll the 2-D solver's
  // coefficients at ω, those of the same hull radiating at ω throughout. So a hull swaying and
  // rolling at constant rates in calm water (no heave velocity: the memory term adds nothing)
  // meets the sway and roll damping of the constant-coefficient hull, to round-off; with
  // sway_roll_frequency 0 as well it meets none.
  const double omega = 1.7;
  double heave_z = 0.0;
  const StripBody constant = ReferenceShip(omega, &heave_z);
  const auto memory_hull = [&](double sway_roll) {
    StripBodyDef d = constant.def();
    d.radiation_frequency_radps = 0.0;
    d.sway_roll_frequency_radps = sway_roll;
    return StripBody::Create(d).WithSectionRadiation(heave_z, kRho, kG);
  };
  const StripBody memory = memory_hull(omega), neither = memory_hull(0.0);
  int piercing = 0;
  for (size_t i = 0; i < constant.strips().size(); ++i) {
    const SectionRadiation& c = constant.strip_section_radiation()[i];
    const SectionRadiation& m = memory.strip_section_radiation()[i];
    EXPECT_EQ(m.a22, c.a22);
    EXPECT_EQ(m.a24, c.a24);
    EXPECT_EQ(m.a44, c.a44);
    EXPECT_EQ(m.b22, c.b22);
    EXPECT_EQ(m.b24, c.b24);
    EXPECT_EQ(m.b44, c.b44);
    EXPECT_EQ(m.a33, constant.strip_section_radiation_infinite()[i].a33);
    EXPECT_EQ(m.b33, 0.0);
    if (c.b22 > 0.0) ++piercing;
  }
  EXPECT_EQ(piercing, 36);
  const RigidState st = SwayingAndRolling(heave_z);
  const DirectionalSea calm = DirectionalSea::Calm(kRho, kG);
  DirectionalSea::Column column;
  std::vector<double> mu(36, 0.0), w(36, 0.0);
  StripRadiationIO io;
  io.force_per_length = mu;
  io.relative_velocity = w;
  const StripForces3 fc = constant.Forces(st, calm, 0.0, &column);
  const StripForces3 fm = memory.Forces(st, calm, 0.0, &column, &io);
  const StripForces3 fn = neither.Forces(st, calm, 0.0, &column, &io);
  EXPECT_NEAR(fm.total.force_W.y(), fc.total.force_W.y(), 1e-9 * std::abs(fc.total.force_W.y()));
  EXPECT_NEAR(fm.total.moment_W.x(), fc.total.moment_W.x(), 1e-9 * std::abs(fc.total.moment_W.x()));
  EXPECT_LT(fc.total.force_W.y(), -100.0);  // the damping resists the sway
  EXPECT_GT(std::abs(fn.total.force_W.y() - fc.total.force_W.y()),
            0.5 * std::abs(fc.total.force_W.y()));
}

TEST(StripBody3d, SwayAndRollByMemoryApplyTheSuppliedForcesAtTheWaterline) {
  // With the sway spans of StripRadiationIO the kernel hands out each piercing strip's sway
  // velocity at its calm waterline point O relative to the water and the roll rate, and applies
  // −μ2,i along y_B at O and −μ4,i about x_B. Fed back the constant-coefficient hull's damping of
  // those velocities, μ2 = b22 v_O + b24 p and μ4 = b24 v_O + b44 p, a hull holding a∞ (the
  // memory model's) meets the sway force and roll moment of the hull radiating at ω, to
  // round-off: the memory forces act where the constant damping does.
  const double omega = 1.7;
  double heave_z = 0.0;
  const StripBody constant = ReferenceShip(omega, &heave_z);
  StripBodyDef d = constant.def();
  d.radiation_frequency_radps = 0.0;
  const StripBody memory = StripBody::Create(d).WithSectionRadiation(heave_z, kRho, kG);
  const RigidState st = SwayingAndRolling(heave_z);
  const DirectionalSea calm = DirectionalSea::Calm(kRho, kG);
  DirectionalSea::Column column;
  const size_t n = constant.strips().size();
  std::vector<double> mu(n, 0.0), w(n, 0.0), mu2(n, 0.0), mu4(n, 0.0), v_O(n, 0.0);
  StripRadiationIO io;
  io.force_per_length = mu;
  io.relative_velocity = w;
  io.sway_force_per_length = mu2;
  io.roll_moment_per_length = mu4;
  io.sway_relative_velocity = v_O;
  memory.Forces(st, calm, 0.0, &column, &io);
  EXPECT_EQ(io.roll_rate_radps, 0.05);
  for (size_t i = 0; i < n; ++i) {
    // O is the calm waterline's point on the centreline; ω × r_O = (0, −p z_O, 0) in the world.
    const double z_O = 0.0 - heave_z;  // the waterline z = 0 from the CG (the ship is level)
    EXPECT_NEAR(v_O[i], 0.3 - 0.05 * z_O, 1e-12) << i;
    const SectionRadiation& c = constant.strip_section_radiation()[i];
    mu2[i] = c.b22 * v_O[i] + c.b24 * 0.05;
    mu4[i] = c.b24 * v_O[i] + c.b44 * 0.05;
  }
  const StripForces3 fm = memory.Forces(st, calm, 0.0, &column, &io);
  const StripForces3 fc = constant.Forces(st, calm, 0.0, &column);
  EXPECT_LT(fc.total.force_W.y(), -100.0);  // the damping resists the sway
  EXPECT_NEAR(fm.total.force_W.y(), fc.total.force_W.y(), 1e-9 * std::abs(fc.total.force_W.y()));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(fm.total.moment_W[k], fc.total.moment_W[k],
                1e-9 * fc.total.moment_W.norm() + 1e-9)
        << k;
  }
  // Sway and roll by memory on top of constant sway and roll damping would count them twice.
  EXPECT_THROW(constant.Forces(st, calm, 0.0, &column, &io), std::invalid_argument);
  // One entry per strip.
  io.sway_relative_velocity = std::span<double>(v_O).first(n - 1);
  EXPECT_THROW(memory.Forces(st, calm, 0.0, &column, &io), std::invalid_argument);
}

TEST(StripBody3d, AddedMass6HasThePlanarTermsAndTheSymmetriesOfTheHull) {
  // The planar entries are the planar AddedMassAt's (with q right-handed: A35 = −a35), the
  // matrix is symmetric, and a submerged body of revolution about x_B (beam = height, no
  // surfaces) has the same added mass in sway as in heave and in yaw as in pitch (A22 = A33,
  // A66 = A55, A26 = −A35: sway at x_B = x couples to yaw with +x, heave to pitch with −x).
  StripBodyDef d = ReferenceVehicle().def();
  d.surfaces.clear();
  d.hull_center_B = {0.0, 0.0};
  const StripBody veh = StripBody::Create(d);
  PlanarState p;
  p.position_W = {0.0, -5.0};
  const AddedMass a = veh.AddedMassAt(p, kRho);
  const Eigen::Matrix<double, 6, 6> A = veh.AddedMass6At(ToRigid(p), kRho).matrix;
  EXPECT_LT((A - A.transpose()).norm(), 1e-12 * A.norm());
  EXPECT_NEAR(A(0, 0), a.a11_kg, 1e-12 * a.a11_kg);
  EXPECT_NEAR(A(2, 2), a.a33_kg, 1e-12 * a.a33_kg);
  EXPECT_NEAR(A(4, 4), a.a55_kgm2, 1e-12 * a.a33_kg);
  EXPECT_NEAR(A(2, 4), -a.a35_kgm, 1e-12 * a.a33_kg);
  EXPECT_NEAR(A(1, 1), A(2, 2), 1e-12 * a.a33_kg);
  EXPECT_NEAR(A(5, 5), A(4, 4), 1e-12 * a.a33_kg);
  EXPECT_NEAR(A(1, 5), -A(2, 4), 1e-12 * a.a33_kg);
  // The ship with its sections: sway, roll and their coupling from the solver, symmetric.
  double z0 = 0.0;
  const StripBody ship = ReferenceShip(1.75, &z0);
  RigidState s;
  s.position_W = {0.0, 0.0, z0};
  const Eigen::Matrix<double, 6, 6> S = ship.AddedMass6At(s, kRho).matrix;
  EXPECT_LT((S - S.transpose()).norm(), 1e-12 * S.norm());
  const SectionRadiation r = ship.strip_section_radiation()[0];
  EXPECT_NEAR(S(1, 1), 9.0 * r.a22, 1e-9 * S(1, 1));
  EXPECT_GT(S(3, 3), 0.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(S);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-9 * S.norm());
}

}  // namespace
}  // namespace towsim::hydro
