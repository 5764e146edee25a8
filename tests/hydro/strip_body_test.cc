// The strip model against closed-form hydrostatics, Froude–Krylov and drag.
#include "towsim/hydro/strip_body.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace towsim::hydro {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;

StripBodyDef Box(double L, double B, double D, int strips) {
  StripBodyDef d;
  d.shape = HullShape::kBox;
  d.length_m = L;
  d.beam_m = B;
  d.height_m = D;
  d.strips = strips;
  d.crossflow_drag_coefficient = 0.0;
  d.radiation_damping = false;
  d.diffraction_inertia = false;
  return d;
}

TEST(StripBody, BoxFloatsAtArchimedesDraft) {
  // Draft T = m/(ρ L B); the body origin at the hull centre sits D/2 − T above the water.
  const StripBody box = StripBody::Create(Box(9.0, 2.0, 2.09, 36));
  const double m = 3867.97;
  const double T = m / (kRho * 9.0 * 2.0);
  EXPECT_NEAR(box.FloatingHeave(m, kRho), 2.09 / 2 - T, 1e-9);
  EXPECT_THROW(box.FloatingHeave(1e6, kRho), std::invalid_argument);
}

TEST(StripBody, EllipsoidVolumeIsExact) {
  // The strips carry the mean section area over their length: Σ = (4/3) π a b c exactly.
  StripBodyDef d = Box(2.0, 0.4, 0.3, 7);
  d.shape = HullShape::kEllipsoid;
  EXPECT_NEAR(StripBody::Create(d).Volume(), 4.0 / 3.0 * kPi * 1.0 * 0.2 * 0.15, 1e-12);
}

TEST(StripBody, FroudeKrylovOnABoxMatchesClosedForm) {
  // A restrained box (L, B, draft T) in a wave of small amplitude ζ: the linear FK heave force
  // is ρ g B ζ e^{−kT} L sin σ/σ cos(ωt) with σ = kL/2, and the pitch moment of the bottom
  // pressure 2 ρ g B ζ e^{−kT} (sin σ − σ cos σ)/k² · sin(ωt) (signs for η = ζ cos(kx + ωt)).
  // The body origin is put at the immersed centroid's height (−T/2), where the strips' horizontal
  // Froude–Krylov forces act, so they add no moment and the closed form applies as it stands.
  const double L = 10.0, B = 2.0, D = 2.0, T = 0.5, zeta = 1e-3;
  for (double lambda : {40.0, 20.0, 10.0}) {
    RegularWaveSettings ws;
    ws.height_m = 2 * zeta;
    ws.length_m = lambda;
    const RegularWave w = RegularWave::Create(ws);
    const double k = w.wave_number_radpm(), sigma = k * L / 2;
    StripBodyDef def = Box(L, B, D, 400);
    def.hull_center_B = {0.0, D / 2 - T / 2};
    const StripBody box = StripBody::Create(def);
    PlanarState s;
    s.position_W = {0.0, -T / 2};
    const double buoyancy = kRho * kG * L * B * T;
    const double heave_amp = kRho * kG * B * zeta * std::exp(-k * T) * L * std::sin(sigma) / sigma;
    const double pitch_amp = 2 * kRho * kG * B * zeta * std::exp(-k * T) *
                             (std::sin(sigma) - sigma * std::cos(sigma)) / (k * k);
    for (double t : {0.0, 0.4, 1.1}) {
      const double ph = w.frequency_radps() * t;
      const StripForces f = box.Forces(s, w, t);
      // Tolerances: the model is nonlinear in ζ (O(kζ) ~ 1e-3 relative) and midpoint strips
      // integrate the cosine with O((k dx)²/24) ~ 1e-5 relative error; 1 % of the amplitude
      // covers both with margin.
      EXPECT_NEAR(f.pressure_force_W.y() - buoyancy, heave_amp * std::cos(ph),
                  0.01 * kRho * kG * B * zeta * L)
          << "lambda " << lambda << " t " << t;
      // Nose-up moment: for η = ζ cos(kx + ωt) the bow (x > 0) sees the crest after ωt = −kx.
      EXPECT_NEAR(f.total.moment_Nm, -pitch_amp * std::sin(ph),
                  0.01 * kRho * kG * B * zeta * L * L / 4)
          << "lambda " << lambda << " t " << t;
    }
    if (lambda == 10.0) {
      // Wavelength equal to the length: the linear heave force vanishes; what is left is the
      // model's second-order (kζ ≈ 6e-4) part, below 1e-3 of the force scale ρ g B ζ L.
      EXPECT_NEAR(box.Forces(s, w, 0.3).pressure_force_W.y() - buoyancy, 0.0,
                  1e-3 * kRho * kG * B * zeta * L);
    }
  }
}

TEST(StripBody, SubmergedBodyBuoyancyIsArchimedes) {
  // A fully submerged ellipsoid in calm water: F = ρ g V up, no moment about its centre.
  StripBodyDef d = Box(2.0, 0.4, 0.4, 20);
  d.shape = HullShape::kEllipsoid;
  const StripBody b = StripBody::Create(d);
  PlanarState s;
  s.position_W = {0.0, -10.0};
  const StripForces f = b.Forces(s, RegularWave::Calm(kRho, kG), 0.0);
  EXPECT_NEAR(f.pressure_force_W.y(), kRho * kG * b.Volume(), 1e-9);
  EXPECT_NEAR(f.pressure_force_W.x(), 0.0, 1e-9);
  EXPECT_NEAR(f.total.moment_Nm, 0.0, 1e-9);
}

TEST(StripBody, CrossflowAndAxialDrag) {
  // Submerged box sinking at w: F = ½ ρ C_D B L w² upward. Moving ahead at U: ½ ρ C_D A U² aft.
  StripBodyDef d = Box(4.0, 1.0, 0.5, 10);
  d.crossflow_drag_coefficient = 1.2;
  d.axial_drag_coefficient = 0.8;
  d.axial_reference_area_m2 = 0.3;
  const StripBody b = StripBody::Create(d);
  PlanarState s;
  s.position_W = {0.0, -20.0};
  s.velocity_W = {0.0, -0.5};
  const RegularWave calm = RegularWave::Calm(kRho, kG);
  EXPECT_NEAR(b.Forces(s, calm, 0.0).dynamic_force_W.y(), 0.5 * kRho * 1.2 * 1.0 * 4.0 * 0.25,
              1e-9);
  s.velocity_W = {2.0, 0.0};
  EXPECT_NEAR(b.Forces(s, calm, 0.0).dynamic_force_W.x(), -0.5 * kRho * 0.8 * 0.3 * 4.0, 1e-9);
}

TEST(StripBody, AddedMassOfSubmergedSpheroidByStrips) {
  // Strip theory gives each circular section ρ π r², so A33 = ρ V and A55 = ρ Σ A(x) x² dx; for
  // a spheroid of semi-axes a, r that is ρ V a²/5 (second moment of the volume along x).
  StripBodyDef d = Box(2.0, 0.5, 0.5, 400);
  d.shape = HullShape::kEllipsoid;
  const StripBody b = StripBody::Create(d);
  PlanarState s;
  s.position_W = {0.0, -10.0};
  const AddedMass a = b.AddedMassAt(s, kRho);
  const double V = b.Volume();
  EXPECT_NEAR(a.a33_kg, kRho * V, 1e-3 * kRho * V);  // midpoint areas vs mean areas: O(dx²)
  EXPECT_NEAR(a.a55_kgm2, kRho * V * 1.0 / 5.0, 1e-3 * kRho * V / 5.0);
  EXPECT_NEAR(a.a35_kgm, 0.0, 1e-9);
}

TEST(StripBody, DiffractionInertiaOnSubmergedStrips) {
  // A restrained, fully submerged spheroid (circular sections of radius r(x)) in a long wave:
  // the non-pressure force is each strip's 2-D added mass ρπr² per length times the fluid's
  // vertical acceleration, −ζ ω² e^{k(z−η)} cos(kx + ωt) (deep water, Wheeler), summed.
  StripBodyDef d = Box(2.0, 0.4, 0.4, 20);
  d.shape = HullShape::kEllipsoid;
  d.diffraction_inertia = true;
  const double z = -3.0;
  RegularWaveSettings ws;
  ws.height_m = 0.02;
  ws.length_m = 2000.0;  // kL ≈ 6e-3: the acceleration is uniform over the body to ~1e-5
  const RegularWave w = RegularWave::Create(ws);
  const StripBody cyl = StripBody::Create(d);
  PlanarState s;
  s.position_W = {0.0, z};
  const double t = 0.3;
  double a33 = 0.0;
  for (const Strip& st : cyl.strips()) {
    a33 += kRho * kPi * std::pow(st.section.beam_m / 2, 2) * st.length_m;
  }
  const double az = w.Acceleration(0.0, z, t).y();
  EXPECT_NEAR(az,
              -0.01 * std::pow(w.frequency_radps(), 2) *
                  std::exp(w.wave_number_radpm() * (z - w.Elevation(0, t))) *
                  std::cos(w.frequency_radps() * t),
              1e-12);
  // Cross-flow drag is off (C_D = 0), so only the inertia term remains; 1e-3 covers the
  // variation of the acceleration over the body's length (cos(kx) ≈ 1 − 2e-5).
  EXPECT_NEAR(cyl.Forces(s, w, t).dynamic_force_W.y(), a33 * az, 1e-3 * std::abs(a33 * az));
}

// The reference ship's box (9 × 2 × 2.09 m, 3867.97 kg) of `strips` strips at radiation
// frequency ω, floating, with the 2-D solver's sections; its floating heave in *z0.
StripBody ShipBoxWithSections(int strips, double omega, bool radiation_damping,
                              bool forward_speed_terms, double* z0) {
  StripBodyDef d = Box(9.0, 2.0, 2.09, strips);
  d.radiation_damping = radiation_damping;
  d.diffraction_inertia = true;
  d.radiation_frequency_radps = omega;
  d.forward_speed_terms = forward_speed_terms;
  const StripBody probe = StripBody::Create(d);
  *z0 = probe.FloatingHeave(3867.97, kRho);
  return probe.WithSectionRadiation(*z0, kRho, kG);
}

TEST(StripBody, SectionRadiationInCalmWaterIsTheSolversAddedMassAndDamping) {
  // A box with the 2-D solver's sections, heaving at w in calm water: AddedMassAt gives
  // Σ a33(ω) Δx and the dynamic force is −Σ b33(ω) Δx · w, both from
  // ExtrapolatedSectionRadiation of its one section (the wiring, not the physics, which
  // section_radiation_test.cc checks against independent solutions).
  double z0 = 0.0;
  const StripBody b = ShipBoxWithSections(18, 1.5, true, false, &z0);
  ASSERT_TRUE(b.has_section_radiation());
  const Section section{SectionShape::kRectangle, 2.0, 2.09};
  const double h = -z0;  // the section centre is the body origin
  const SectionRadiation expected = ExtrapolatedSectionRadiation(
      ImmersedHalfContour(section, h, kDefaultSectionPanels), 1.5, kRho, kG);
  PlanarState s;
  s.position_W = {0.0, z0};
  EXPECT_NEAR(b.AddedMassAt(s, kRho).a33_kg, expected.a33 * 9.0, 1e-9 * expected.a33 * 9.0);
  s.velocity_W = {0.0, 0.1};
  const StripForces f = b.Forces(s, RegularWave::Calm(kRho, kG), 0.0);
  EXPECT_NEAR(f.dynamic_force_W.y(), -expected.b33 * 9.0 * 0.1, 1e-6 * expected.b33);
  EXPECT_NEAR(f.total.moment_Nm, 0.0, 1e-6 * expected.b33);  // fore-aft symmetric
}

TEST(StripBody, ForwardSpeedTermsAreStfsCouplings) {
  // With forward_speed_terms, a box moving forward at U in calm water with heave velocity ż,
  // pitch rate q and a small trim θ gets, beyond the terms without them (the hand-integrated
  // strip sums of U a33 q and −U a33 w_r, w_r = ż + x q − U θ per strip, A35 = 0 by symmetry):
  //   ΔF_z = U A33 q,  ΔM = −U A33 ż + U² A33 θ − U q Σ a33 x Δx (= 0),
  // i.e. STF's B35 = U A33, B53 = −U A33 and the U² A33 of A55 (Salvesen, Tuck & Faltinsen
  // 1970, their Table 1 without the transom terms). To first order in θ.
  double z0 = 0.0;
  const StripBody off = ShipBoxWithSections(36, 1.76, false, false, &z0);
  const StripBody on = ShipBoxWithSections(36, 1.76, false, true, &z0);
  const double a33_total = off.AddedMassAt({{0.0, z0}, 0.0, {0, 0}, 0.0}, kRho).a33_kg;
  const double U = 2.5, zdot = 0.2, q = 0.05, theta = 1e-4;
  PlanarState s;
  s.position_W = {0.0, z0};
  s.pitch_rad = theta;
  s.velocity_W = {U, zdot};
  s.pitch_rate_radps = q;
  const RegularWave calm = RegularWave::Calm(kRho, kG);
  const StripForces a = on.Forces(s, calm, 0.0), b = off.Forces(s, calm, 0.0);
  // The force is along z_B (world z to O(θ²)), and the speed u the strips use is their velocity
  // along x_B, U + ż θ + …: 8e-6 relative here, hence 2e-5.
  EXPECT_NEAR(a.total.force_W.y() - b.total.force_W.y(), U * a33_total * q,
              2e-5 * U * a33_total * q);
  // w_r at each strip uses the exact body-frame velocity, so the moment matches to O(θ², Uq θ).
  const double dm = a.total.moment_Nm - b.total.moment_Nm;
  const double expected = -U * a33_total * zdot + U * U * a33_total * theta;
  EXPECT_NEAR(dm, expected, 1e-3 * std::abs(expected));
}

TEST(StripBody, MemoryRadiationReplacesTheConstantDampingAlongTheNormal) {
  // With the memory model's exchange, a surface-piercing strip gets −μ_i along z_B instead of
  // −b33 w_rel and reports its normal velocity relative to the water; in calm water, level and
  // heaving at w, that is w on every strip, and the force and nose-up moment are −Σ μ_i Δx and
  // −Σ μ_i x_i Δx (C_D = 0 and no wave, so nothing else acts along the normal).
  double z0 = 0.0;
  const StripBody b = ShipBoxWithSections(18, 1.5, true, false, &z0);
  const size_t n = b.strips().size();
  std::vector<double> mu(n), w_rel(n, -1.0);
  double force = 0.0, moment = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Strip& s = b.strips()[i];
    mu[i] = 100.0 + 10.0 * static_cast<double>(i);
    force -= mu[i] * s.length_m;
    moment -= mu[i] * s.x_B * s.length_m;
  }
  PlanarState s;
  s.position_W = {0.0, z0};
  s.velocity_W = {0.0, 0.1};
  const RegularWave calm = RegularWave::Calm(kRho, kG);
  const Sea sea(calm);
  StripRadiationIO history_only;
  history_only.relative_velocity = w_rel;
  const StripForces f0 = b.Forces(s, sea, 0.0, &history_only);
  EXPECT_NEAR(f0.dynamic_force_W.norm(), 0.0, 1e-9);  // no constant b33 with the exchange
  for (double v : w_rel) EXPECT_NEAR(v, 0.1, 1e-12);
  StripRadiationIO with_memory;
  with_memory.force_per_length = mu;
  with_memory.relative_velocity = w_rel;
  const StripForces f = b.Forces(s, sea, 0.0, &with_memory);
  EXPECT_NEAR(f.dynamic_force_W.x(), 0.0, 1e-9);
  EXPECT_NEAR(f.dynamic_force_W.y(), force, 1e-9 * std::abs(force));
  EXPECT_NEAR(f.total.moment_Nm - f0.total.moment_Nm, moment, 1e-9 * std::abs(force));
  // Fully submerged strips have no radiation: no memory force, relative velocity 0.
  s.position_W = {0.0, -20.0};
  const StripForces deep = b.Forces(s, sea, 0.0, &with_memory);
  EXPECT_NEAR(deep.dynamic_force_W.norm(), 0.0, 1e-9);
  for (double v : w_rel) EXPECT_EQ(v, 0.0);
  // One entry per strip.
  std::vector<double> short_history(n - 1);
  StripRadiationIO bad;
  bad.relative_velocity = short_history;
  EXPECT_THROW(b.Forces(s, sea, 0.0, &bad), std::invalid_argument);
  // Sway and roll memory is the 3-D kernel's: the planar kernel refuses it.
  std::vector<double> sway(n, 0.0);
  with_memory.sway_force_per_length = sway;
  with_memory.roll_moment_per_length = sway;
  with_memory.sway_relative_velocity = sway;
  EXPECT_THROW(b.Forces(s, sea, 0.0, &with_memory), std::invalid_argument);
}

TEST(StripBody, LiftingSurfaceForceActsAtItsCentreOnlyUnderWater) {
  // A submerged box with one fin: the fin adds ComputeLiftingSurfaceForce at its centre (in calm
  // water the fin sees the body's velocity), its lift and its nose-up moment about the origin;
  // a fin above the surface adds nothing.
  const StripBodyDef bare = Box(4.0, 1.0, 0.5, 10);
  StripBodyDef finned = bare;
  LiftingSurfaceDef fin;
  fin.area_m2 = 0.5;
  fin.span_m = 1.0;
  fin.center_B = {-1.5, 0.2};
  fin.incidence_rad = 0.1;
  fin.zero_lift_drag = 0.01;
  finned.surfaces.push_back(fin);
  PlanarState s;
  s.position_W = {0.0, -20.0};
  s.velocity_W = {2.0, 0.1};
  const RegularWave calm = RegularWave::Calm(kRho, kG);
  const StripForces without = StripBody::Create(bare).Forces(s, calm, 0.0);
  const StripForces with = StripBody::Create(finned).Forces(s, calm, 0.0);
  const LiftingSurfaceForce expected =
      ComputeLiftingSurfaceForce(fin, 0.0, s.velocity_W, Eigen::Vector2d::Zero(), kRho);
  ASSERT_GT(std::abs(expected.lift_N), 1.0);
  EXPECT_NEAR((with.dynamic_force_W - without.dynamic_force_W - expected.force_W).norm(), 0.0,
              1e-9 * expected.force_W.norm());
  EXPECT_NEAR(with.surfaces_lift_N, expected.lift_N, 1e-9 * std::abs(expected.lift_N));
  EXPECT_NEAR(with.total.moment_Nm - without.total.moment_Nm,
              NoseUpMoment(fin.center_B, expected.force_W), 1e-9 * expected.force_W.norm());
  // The fin's centre 30 m above the body origin is in the air.
  finned.surfaces[0].center_B = {-1.5, 30.0};
  const StripForces dry = StripBody::Create(finned).Forces(s, calm, 0.0);
  EXPECT_EQ(dry.surfaces_lift_N, 0.0);
  EXPECT_EQ(dry.dynamic_force_W, without.dynamic_force_W);
  EXPECT_EQ(dry.total.moment_Nm, without.total.moment_Nm);
}

TEST(StripBody, PlateAddedMassLimits) {
  // Long plate: the 2-D value ρ π c²/4 per unit span; slender plate: ρ π b² c/4.
  const double c = 0.5;
  EXPECT_NEAR(PlateAddedMass(c * 1000.0, 1000.0, kRho) / 1000.0, kRho * kPi * c * c / 4, 1e-3);
  const double b = 0.01;
  EXPECT_NEAR(PlateAddedMass(b * c, b, kRho), kRho * kPi * b * b * c / 4, 1e-4 * kRho * b * b);
}

TEST(StripBody, RejectsBadDefinitions) {
  StripBodyDef d = Box(0.0, 1.0, 1.0, 10);
  EXPECT_THROW(StripBody::Create(d), std::invalid_argument);
  d = Box(1.0, 1.0, 1.0, 1);
  EXPECT_THROW(StripBody::Create(d), std::invalid_argument);
  d = Box(1.0, 1.0, 1.0, 10);
  d.surfaces.push_back({});
  EXPECT_THROW(StripBody::Create(d), std::invalid_argument);
}

}  // namespace
}  // namespace towsim::hydro
