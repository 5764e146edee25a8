// Seakeeping verification: a free box barge integrated through Bullet by the engine
// adapters, against closed forms and independently computed answers — the heave natural
// period, the heave decay's damping, the floating equilibrium from any start, and the long-wave
// heave and pitch limits.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <utility>
#include <vector>

#include "towsim/engine/adapters.h"
#include "towsim/engine/contact_free_bullet.h"
#include "towsim/hydro/sections.h"

namespace towsim {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;

// The barge of every test here: 10 × 4 × 2 m, 20 strips, floating at half its depth (T = 1 m,
// 41 t), pitch gyradius L/4, body origin (CG) at the hull's centre unless a test moves it. No
// cross-flow drag: the tests that want damping say which.
constexpr double kLength = 10.0, kBeam = 4.0, kDepth = 2.0, kDraft = 1.0;
constexpr double kMass = kRho * kLength * kBeam * kDraft;
constexpr double kGyradius = 0.25 * kLength;

hydro::StripBodyDef Barge() {
  hydro::StripBodyDef d;
  d.length_m = kLength;
  d.beam_m = kBeam;
  d.height_m = kDepth;
  d.strips = 20;
  d.crossflow_drag_coefficient = 0.0;
  d.radiation_damping = false;
  return d;
}

// A level pose with the body origin at heave z.
hydro::PlanarState Level(double z) {
  hydro::PlanarState s;
  s.position_W = {0.0, z};
  return s;
}

// One hull alone in its own Bullet world, as towsim sets it up (engine/adapters.h): held
// in the x–z plane, heave always free, pitch free if asked, surge locked; Bullet's mass and
// inertia hold the added mass SplitAddedMass puts there — A33 and A55 taken once, at the pose
// `added_mass_at` — and GravityAction weighs only the dry mass. Adapters in the documented
// order: clock, gravity, hydro, impulse buffer.
class FreeHull {
 public:
  FreeHull(const hydro::StripBodyDef& def, const hydro::RegularWave& waves,
           const hydro::PlanarState& added_mass_at, const hydro::PlanarState& start,
           bool pitch_free)
      : model_(hydro::StripBody::Create(def)),
        waves_(waves),
        split_(SplitAddedMass(kMass, kMass * kGyradius * kGyradius,
                              model_.AddedMassAt(added_mass_at, kRho), false)) {
    world_.setGravity(btVector3(0, 0, 0));
    btRigidBody::btRigidBodyConstructionInfo info(
        split_.bullet_mass_kg, nullptr, &shape_,
        btVector3(1, 1, 1) * split_.bullet_pitch_inertia_kgm2);
    // Nose up is a negative rotation about +y (hydro/frames.h).
    info.m_startWorldTransform.setRotation(btQuaternion(btVector3(0, 1, 0), -start.pitch_rad));
    info.m_startWorldTransform.setOrigin(btVector3(start.position_W.x(), 0, start.position_W.y()));
    body_ = std::make_unique<btRigidBody>(info);
    body_->setLinearFactor(btVector3(0, 0, 1));
    body_->setAngularFactor(btVector3(0, pitch_free ? 1 : 0, 0));
    body_->setActivationState(DISABLE_DEACTIVATION);
    body_->setLinearVelocity(btVector3(start.velocity_W.x(), 0, start.velocity_W.y()));
    body_->setAngularVelocity(btVector3(0, -start.pitch_rate_radps, 0));
    world_.addRigidBody(body_.get(), 0, 0);
    gravity_ = std::make_unique<GravityAction>(body_.get(), kMass, kG, &impulses_);
    hydro_ = std::make_unique<HydroBodyAction>(body_.get(), &model_, &waves_, &clock_, split_,
                                               &impulses_);
    for (btActionInterface* a : Actions()) world_.addAction(a);
  }
  ~FreeHull() {
    for (btActionInterface* a : Actions()) world_.removeAction(a);
    world_.removeRigidBody(body_.get());
  }
  const hydro::StripBody& model() const { return model_; }
  const AddedMassSplit& split() const { return split_; }
  double t_s() const { return clock_.t_s; }
  hydro::PlanarState state() const { return ReadPlanarState(*body_); }
  void Step(double dt) { world_.stepSimulation(dt, 0, dt); }

 private:
  std::array<btActionInterface*, 4> Actions() {
    return {&clock_action_, gravity_.get(), hydro_.get(), &impulses_};
  }
  hydro::StripBody model_;
  hydro::RegularWave waves_;
  AddedMassSplit split_;
  ContactFreeBullet<> bullet_;
  ContactFreeWorld& world_ = bullet_.world;
  btSphereShape shape_{0.1};
  std::unique_ptr<btRigidBody> body_;
  SimClock clock_;
  ClockAction clock_action_{&clock_};
  ImpulseBuffer impulses_;
  std::unique_ptr<GravityAction> gravity_;
  std::unique_ptr<HydroBodyAction> hydro_;
};

// Samples of a signal at a fixed step.
struct Record {
  double dt = 0.0;
  std::vector<double> x;
};

// Times of the upward zero crossings of x, linearly interpolated between samples.
std::vector<double> UpCrossings(const Record& r) {
  std::vector<double> t;
  for (size_t i = 1; i < r.x.size(); ++i) {
    if (r.x[i - 1] < 0.0 && r.x[i] >= 0.0) {
      t.push_back(r.dt * (i - 1 + r.x[i - 1] / (r.x[i - 1] - r.x[i])));
    }
  }
  return t;
}

// Values of the local maxima of x (a parabola through each peak sample and its neighbours).
std::vector<double> Maxima(const Record& r) {
  std::vector<double> peaks;
  for (size_t i = 1; i + 1 < r.x.size(); ++i) {
    const double a = r.x[i - 1], b = r.x[i], c = r.x[i + 1];
    if (b > a && b >= c) {
      const double curvature = a - 2.0 * b + c;
      const double shift = 0.5 * (a - c) / curvature;
      peaks.push_back(b - 0.25 * (a - c) * shift);
    }
  }
  return peaks;
}

// Heave of the barge about its calm equilibrium, z_eq = D/2 − T = 0, after release from
// rest `offset_m` above it (heave only), sampled every step.
Record HeaveRelease(const hydro::StripBodyDef& def, double offset_m, double dt, double seconds) {
  const hydro::PlanarState eq = Level(0.5 * kDepth - kDraft);
  hydro::PlanarState start = eq;
  start.position_W.y() += offset_m;
  FreeHull hull(def, hydro::RegularWave::Calm(kRho, kG), eq, start, false);
  Record r;
  r.dt = dt;
  r.x.push_back(offset_m);
  const long n = std::lround(seconds / dt);
  for (long i = 0; i < n; ++i) {
    hull.Step(dt);
    r.x.push_back(hull.state().position_W.y() - eq.position_W.y());
  }
  return r;
}

// A33 of the barge level at its calm draft, the value the time domain's Bullet mass holds.
double CalmA33() {
  return hydro::StripBody::Create(Barge()).AddedMassAt(Level(0.5 * kDepth - kDraft), kRho).a33_kg;
}

TEST(SeakeepingVerification, BargeHeaveNaturalPeriodIsTheClosedForm) {
  // Undamped heave (no radiation damping, no drag, calm water), released 5 cm above its draft.
  // Expected: T_n = 2π √((m + A33)/(ρ g A_wp)), A_wp = L B, with A33 the infinite-frequency
  // Lewis value StripBody::AddedMassAt gives at the calm draft — the added mass the time
  // domain applies: SplitAddedMass puts all of it into Bullet's mass (heave remainder 0), taken
  // once at that pose, so it is the same A33 whatever the heave.
  const double a33 = CalmA33();
  const double expected =
      2.0 * hydro::kPi * std::sqrt((kMass + a33) / (kRho * kG * kLength * kBeam));
  const double dt = 0.01;
  const Record r = HeaveRelease(Barge(), 0.05, dt, 8.0 * expected);
  const std::vector<double> up = UpCrossings(r);
  ASSERT_GE(up.size(), 7u);
  const double measured = (up.back() - up.front()) / (up.size() - 1);
  // Tolerance 1e-4 relative. The box's walls are vertical, so its restoring force is exactly
  // linear (the strips' bottom pressure ρ g T·B); what is left is the integrator:
  // semi-implicit Euler oscillates at (2/dt) asin(ω dt/2), (ω dt)²/24 = 1.4e-5 fast at
  // ω = 1.82 rad/s, dt = 0.01 s (measured: 1.37e-5); the crossings' interpolation errs less.
  EXPECT_NEAR(measured, expected, 1e-4 * expected) << "A33 = " << a33 << " kg";
  // And the added mass is what the Lewis form gives for B/2T = 2, σ = 1 (a33 = C33 ρ π B²/8
  // per length), not something the split changed.
  EXPECT_NEAR(a33,
              hydro::LewisHeaveCoefficient(kBeam / (2 * kDraft), 1.0) * kRho * hydro::kPi * kBeam *
                  kBeam / 8.0 * kLength,
              1e-9 * a33);
}

TEST(SeakeepingVerification, BargeHeaveDecayHasTheRadiationDampingsRatio) {
  // Radiation damping on at a fixed ω = ω_n (the natural frequency above), released 2 cm up.
  // Expected damping ratio ζ = B33 / (2 √((m + A33) ρ g A_wp)), with
  // B33 = HeaveRadiationDampingPerLength(B, T, ω_n, ρ, g) · L (every strip the same section).
  const double a33 = CalmA33();
  const double stiffness = kRho * kG * kLength * kBeam;
  const double omega_n = std::sqrt(stiffness / (kMass + a33));
  hydro::StripBodyDef def = Barge();
  def.radiation_damping = true;
  def.radiation_frequency_radps = omega_n;
  const double b33 =
      hydro::HeaveRadiationDampingPerLength(kBeam, kDraft, omega_n, kRho, kG) * kLength;
  const double zeta = b33 / (2.0 * std::sqrt((kMass + a33) * stiffness));
  const double dt = 0.002;
  const Record r = HeaveRelease(def, 0.02, dt, 4.0 * 2.0 * hydro::kPi / omega_n);
  // The release point (at rest) is the first maximum; the next ones follow every damped period.
  std::vector<double> peaks = {r.x.front()};
  for (double p : Maxima(r)) peaks.push_back(p);
  ASSERT_GE(peaks.size(), 3u);
  // Logarithmic decrement δ = ln(x_n/x_{n+1}) = 2πζ/√(1−ζ²) for each pair of successive
  // maxima, so ζ = δ/√(4π² + δ²).
  for (size_t i = 0; i + 1 < peaks.size() && i < 2; ++i) {
    const double delta = std::log(peaks[i] / peaks[i + 1]);
    const double measured = delta / std::sqrt(4.0 * hydro::kPi * hydro::kPi + delta * delta);
    // Tolerance 0.5% of ζ. The explicit damping of semi-implicit Euler decays at
    // ln(1 − 2ζω dt)/(2 dt), 1 + ζ ω dt = 1.001 times the exact rate at dt = 2 ms; b33 varies
    // with the draft as e^{−2kT}, ±1.3% over a 2 cm swing, which averages out over a cycle to
    // first order (what remains is ~1e-4); the peak parabola errs by < 1e-5.
    EXPECT_NEAR(measured, zeta, 5e-3 * zeta)
        << "peak " << i << ": " << peaks[i] << " -> " << peaks[i + 1] << " m, B33 = " << b33;
  }
}

// The barge's side profile cut by the calm surface, in exact rigid-body geometry (the hull is a
// rectangle that tilts with the body, unlike the strip model's vertical sections): its CG at
// world (0, z) with trim θ (nose up), the hull's centre at x_hull along x_B, at the CG's
// height. Returns the immersed area and its centroid relative to the CG (world axes).
struct Profile {
  double area_m2 = 0.0;
  Eigen::Vector2d centroid_W = Eigen::Vector2d::Zero();
};
Profile ImmersedProfile(double x_hull, double z, double theta) {
  // Corners in world, then the polygon clipped to z <= 0 (Sutherland–Hodgman, one plane).
  std::vector<Eigen::Vector2d> corners;
  for (const auto& [u, w] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    corners.push_back(Eigen::Vector2d(0.0, z) +
                      hydro::BodyToWorld(theta, {x_hull + 0.5 * kLength * u, 0.5 * kDepth * w}));
  }
  std::vector<Eigen::Vector2d> wet;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[(i + 1) % corners.size()];
    if (a.y() <= 0.0) wet.push_back(a);
    if ((a.y() < 0.0) != (b.y() < 0.0)) wet.push_back(a + (b - a) * (a.y() / (a.y() - b.y())));
  }
  // Shoelace area and centroid.
  Profile p;
  Eigen::Vector2d first_moment = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < wet.size(); ++i) {
    const Eigen::Vector2d& a = wet[i];
    const Eigen::Vector2d& b = wet[(i + 1) % wet.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    p.area_m2 += 0.5 * cross;
    first_moment += (a + b) * cross / 6.0;
  }
  if (p.area_m2 > 0.0) p.centroid_W = first_moment / p.area_m2 - Eigen::Vector2d(0.0, z);
  return p;
}

// The rigid box's floating equilibrium (z, θ): displaced volume m/ρ and the centre of buoyancy
// straight below the CG, by Newton's method on ImmersedProfile with a finite-difference
// Jacobian, from the level pose at the mean draft.
Eigen::Vector2d RigidBoxEquilibrium(double x_hull) {
  const auto residual = [x_hull](const Eigen::Vector2d& q) {
    const Profile p = ImmersedProfile(x_hull, q.x(), q.y());
    return Eigen::Vector2d(p.area_m2 * kBeam * kRho / kMass - 1.0, p.centroid_W.x());
  };
  Eigen::Vector2d q(0.5 * kDepth - kDraft, 0.0);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = residual(q);
    if (r.norm() < 1e-14) break;
    Eigen::Matrix2d jac;
    const double h = 1e-7;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d qh = q;
      qh[j] += h;
      jac.col(j) = (residual(qh) - r) / h;
    }
    q -= jac.inverse() * r;
  }
  return q;
}

TEST(SeakeepingVerification, TrimmedBargeSettlesToOneArchimedesEquilibriumFromAnyStart) {
  // The CG 0.5 m forward of the hull's centre: the barge trims by the head. Started from four
  // poses (30 cm high, 30 cm deep, 6° nose up, 9° nose down), heave and pitch free, damped by
  // radiation (at ω_n) and cross-flow drag (C_D = 1), it must settle to one equilibrium, with
  // Archimedes' volume and the rigid box's draft and trim.
  const double x_hull = -0.5;
  hydro::StripBodyDef def = Barge();
  def.hull_center_B = {x_hull, 0.0};
  def.crossflow_drag_coefficient = 1.0;
  def.radiation_damping = true;
  def.radiation_frequency_radps = std::sqrt(kRho * kG * kLength * kBeam / (kMass + CalmA33()));
  const Eigen::Vector2d rigid = RigidBoxEquilibrium(x_hull);
  const hydro::PlanarState level = Level(0.5 * kDepth - kDraft);
  std::vector<hydro::PlanarState> settled;
  for (const auto& [dz, dtheta] : {std::pair{0.3, 0.0}, {-0.3, 0.0}, {0.0, 0.1}, {0.0, -0.15}}) {
    hydro::PlanarState start = Level(rigid.x() + dz);
    start.pitch_rad = rigid.y() + dtheta;
    FreeHull hull(def, hydro::RegularWave::Calm(kRho, kG), level, start, true);
    while (hull.t_s() < 60.0) hull.Step(0.01);
    settled.push_back(hull.state());
    const hydro::StripForces f =
        hull.model().Forces(settled.back(), hydro::RegularWave::Calm(kRho, kG), 0.0);
    SCOPED_TRACE("start dz = " + std::to_string(dz) + " m, dtheta = " + std::to_string(dtheta));
    // At rest: after 60 s (> 15 damped periods at ζ ≈ 0.3 in heave and pitch) the motion has
    // decayed by e^{-30}; 1e-6 m/s is rounding of the impulses.
    EXPECT_NEAR(settled.back().velocity_W.y(), 0.0, 1e-6);
    EXPECT_NEAR(settled.back().pitch_rate_radps, 0.0, 1e-6);
    // Archimedes: the displaced volume is m/ρ. The strips' midpoint rule integrates the
    // immersed depth exactly (it is linear along the hull), so only the equilibrium's residual
    // (force ~1e-6 of the weight, above) remains.
    EXPECT_NEAR(f.immersed_volume_m3, kMass / kRho, 1e-5 * kMass / kRho);
    // Draft: the hull's centre sits on the waterline for any trim (the immersed trapezoid's mean
    // depth is T = 1 m = D/2), in the rigid geometry (z + x_hull sin θ at the equilibrium
    // solved above, 0 to rounding) as in the strips. 1 mm: the settled residual.
    const double hull_centre_z =
        settled.back().position_W.y() + x_hull * std::sin(settled.back().pitch_rad);
    EXPECT_NEAR(hull_centre_z, rigid.x() + x_hull * std::sin(rigid.y()), 1e-3);
  }
  // One equilibrium whatever the start: all four agree to 1e-6 m and rad.
  for (const hydro::PlanarState& s : settled) {
    EXPECT_NEAR(s.position_W.y(), settled.front().position_W.y(), 1e-6);
    EXPECT_NEAR(s.pitch_rad, settled.front().pitch_rad, 1e-6);
  }
  // Trim. The hull's centre is on the waterline, so the immersed depth (from the keel, normal
  // to the hull) at ξ = x_B − x_hull is d = T − s ξ, its centroid (d − D)/2 from the CG's
  // height, and the vertical buoyancy ∝ d at that centroid has no moment about the CG when
  // cos θ (x_hull − s BM_L) + sin θ ((KG − KB) − s² BM_L/2) = 0, KG − KB = T/2, which for the
  // two geometries reads:
  //   rigid box: s = tan θ, exact integrals:  tan θ (BM_L (1 + tan²θ/2) − T/2) = x_hull;
  //   strips:    s = sin θ (depth on the world vertical), midpoint sum Σξ² = L³/12 (1 − 1/N²),
  //              cos θ + sin²θ/2 = 1 + O(θ⁴):  tan θ (BM_L (1 − 1/N²) − T/2) = x_hull.
  // So the strips trim further, by δ_N = BM_L/(N² GM_L) = 2.660e-3 (discretisation) plus
  // δ_θ = BM_L tan²θ/(2 GM_L) = 2.158e-3 (the rigid hull's finite-angle stiffening), with
  // GM_L = BM_L + KB − KG = 7.833 m: measured rigid −3.6444°, strips −3.6619°,
  // θ_strips/θ_rigid − 1 = 4.819e-3 against δ_N + δ_θ = 4.817e-3. Tolerance 5e-5 on that ratio:
  // what the first-order sum leaves out — GM_L instead of the strips' own GM_L − BM_L/N² (0.27%
  // of δ, 1.3e-5), θ instead of tan θ (2θ²/3 of δ, 1.3e-5), δ_N δ_θ (6e-6) — and the settled
  // residual (1e-6 rad, 1.6e-5).
  const double bm_l = kLength * kLength / (12.0 * kDraft);
  const double gm_l = bm_l + 0.5 * kDraft - 0.5 * kDepth;
  const double delta_n = bm_l / (def.strips * def.strips * gm_l);
  const double delta_theta = bm_l * std::pow(std::tan(rigid.y()), 2) / (2.0 * gm_l);
  EXPECT_NEAR(settled.front().pitch_rad / rigid.y() - 1.0, delta_n + delta_theta, 5e-5)
      << "strips " << settled.front().pitch_rad << " rad, rigid box " << rigid.y() << " rad";
}

// Steady-state heave and pitch amplitudes of the barge (heave and pitch free, surge held) in a
// regular wave of period T and amplitude ζa at zero speed, and the wave's k.
struct Response {
  double heave_m = 0.0, pitch_rad = 0.0, k = 0.0;
};
Response LongWaveResponse(double period_s, double amplitude_m) {
  hydro::RegularWaveSettings ws;
  ws.period_s = period_s;
  ws.height_m = 2.0 * amplitude_m;
  ws.density_kgpm3 = kRho;
  ws.gravity_mps2 = kG;
  const hydro::RegularWave wave = hydro::RegularWave::Create(ws);
  hydro::StripBodyDef def = Barge();
  def.radiation_damping = true;
  def.radiation_frequency_radps = wave.frequency_radps();
  // Started on the quasi-static response: heave with the surface at x = 0 (η = ζa at t = 0) and
  // pitch with its slope (0 at t = 0, turning nose down at −k ω ζa), so that little transient
  // is left to decay.
  const hydro::PlanarState level = Level(0.5 * kDepth - kDraft);
  hydro::PlanarState start = level;
  start.position_W.y() += amplitude_m;
  start.pitch_rate_radps = -wave.wave_number_radpm() * wave.frequency_radps() * amplitude_m;
  FreeHull hull(def, wave, level, start, true);
  const double dt = 0.01;
  // Two periods to settle, two measured.
  while (hull.t_s() < 2.0 * period_s) hull.Step(dt);
  double z_min = 1e9, z_max = -1e9, pitch_min = 1e9, pitch_max = -1e9;
  while (hull.t_s() < 4.0 * period_s) {
    hull.Step(dt);
    z_min = std::min(z_min, hull.state().position_W.y());
    z_max = std::max(z_max, hull.state().position_W.y());
    pitch_min = std::min(pitch_min, hull.state().pitch_rad);
    pitch_max = std::max(pitch_max, hull.state().pitch_rad);
  }
  return {0.5 * (z_max - z_min), 0.5 * (pitch_max - pitch_min), wave.wave_number_radpm()};
}

TEST(SeakeepingVerification, LongWavesAreFollowedInHeaveAtZeroSpeed) {
  // A 30 s wave (λ = 1405 m = 140 L), 10 cm amplitude, zero speed. Expected: the linear heave
  // of a box in relative-motion strip theory (study/rao.h, BoxRao), written out here:
  // |F3 / (C33 − (m + A33) ω² + i ω B33)|, F3 = (ρ g B + i ω b33) L ζa e^{−kT} sin σ/σ,
  // σ = kL/2, with b33 at the wave's ω as the model takes it. In this limit it is ζa times the
  // dynamic amplification 1/(1 − (ω/ω_n)²) = 1.0135 and the Smith factor e^{−kT} = 0.9955.
  const double amplitude = 0.1, period = 30.0;
  const Response r = LongWaveResponse(period, amplitude);
  const double omega = 2.0 * hydro::kPi / period;
  const double b33 = hydro::HeaveRadiationDampingPerLength(kBeam, kDraft, omega, kRho, kG);
  const double sigma = 0.5 * r.k * kLength;
  const std::complex<double> f3 = std::complex<double>(kRho * kG * kBeam, omega * b33) * kLength *
                                  std::exp(-r.k * kDraft) * std::sin(sigma) / sigma;
  const std::complex<double> z3(kRho * kG * kBeam * kLength - (kMass + CalmA33()) * omega * omega,
                                omega * b33 * kLength);
  const double expected = std::abs(f3 / z3);
  // Tolerance 1e-3 of the RAO: the time domain's second-order terms (the pressure on the
  // moving, Wheeler-stretched waterline) are of order k ζa = 4.5e-4; the start's transient
  // (1.3% of ζa, decaying at ζ ≈ 0.08 over two periods) is below 1e-5. It resolves the two
  // factors above (1.3% and 0.45%).
  EXPECT_NEAR(r.heave_m / amplitude, expected, 1e-3 * expected);
}

TEST(SeakeepingVerification, LongWavesAreFollowedInPitchAtZeroSpeed) {
  // The run of the heave test above (30 s, 10 cm, zero speed, heave and pitch free, surge held),
  // its pitch. Expected: the box's linear pitch in the same strip theory (study/rao.h, BoxRao),
  // written out here, per unit wave slope k ζa: |F5 / (C55 − (I55 + A55) ω² + i ω B55)| / k with
  //   F5 = (ρ g B + i ω b33) 2 e^{−kT} (sin σ − σ cos σ)/k²   (vertical pressure and damping)
  //        + ρ g B k L (sin σ/σ) ∫_{−T}^0 (z − z_G) e^{kz} dz  (horizontal Froude–Krylov),
  // C55 = ρ g V GM_L, GM_L = L²/(12 T) + T/2 − KG = 8.333 + 0.5 − 1 = 7.833 m, B55 = b33 L³/12,
  // A55 the strips' value at the calm draft (the one in Bullet's inertia), z_G = KG − T = 0.
  // In this limit it is 1 times the dynamic amplification 1/(1 − (I55 + A55) ω²/C55) = 1.0131
  // and the Smith-type factor |F5|/(k ζa C55) = 0.9956: 1.00844. Without the horizontal
  // Froude–Krylov moment (ρ g V (KB − KG) k ζa, −6% of the vertical one) it would be 1.0729.
  const double amplitude = 0.1, period = 30.0;
  const Response r = LongWaveResponse(period, amplitude);
  const double omega = 2.0 * hydro::kPi / period, k = r.k;
  const double b33 = hydro::HeaveRadiationDampingPerLength(kBeam, kDraft, omega, kRho, kG);
  const double sigma = 0.5 * k * kLength, smith = std::exp(-k * kDraft);
  const double kg = 0.5 * kDepth, z_g = kg - kDraft;
  const double depth_moment =
      -1.0 / (k * k) + smith * (kDraft / k + 1.0 / (k * k)) - z_g * (1.0 - smith) / k;
  const std::complex<double> f5 =
      std::complex<double>(kRho * kG * kBeam, omega * b33) * 2.0 * smith *
          (std::sin(sigma) - sigma * std::cos(sigma)) / (k * k) +
      kRho * kG * kBeam * k * depth_moment * kLength * std::sin(sigma) / sigma;
  const double gm_l = kLength * kLength / (12.0 * kDraft) + 0.5 * kDraft - kg;
  const double c55 = kRho * kG * kLength * kBeam * kDraft * gm_l;
  const double a55 =
      hydro::StripBody::Create(Barge()).AddedMassAt(Level(0.5 * kDepth - kDraft), kRho).a55_kgm2;
  const std::complex<double> z5(c55 - (kMass * kGyradius * kGyradius + a55) * omega * omega,
                                omega * b33 * kLength * kLength * kLength / 12.0);
  const double expected = std::abs(f5 / z5) / k;
  // Tolerance 1e-3, as for heave: the time domain's second-order terms are of order
  // k ζa = 4.5e-4. The strips' midpoint sums give C55 and the vertical moment the same
  // BM_L (1 − 1/N²), which cancels in their ratio, leaving 1/N² (ω/ω_n)² = 3.5e-5; the
  // horizontal force taken at the section's centroid errs by O((kT)²) = 2e-5; the start's
  // transient is below 1e-5 after two periods. Measured: 1.008409 against 1.008441 (−3.2e-5).
  EXPECT_NEAR(r.pitch_rad / (k * amplitude), expected, 1e-3 * expected);
}
}  // namespace
}  // namespace towsim
