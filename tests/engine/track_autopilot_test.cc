// The ship's autopilot (engine/track_autopilot_action.h) on a free rigid body in Bullet: its
// heading loop against the loop's own linear transfer function (this checks the action's
// discrete loop, the wave filter, the integral and the disturbance estimate, not hydrodynamics),
// and its hold of a heading against a steady moment on a hull that is directionally unstable.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <memory>

#include "harmonic_fit.h"
#include "towsim/engine/adapters.h"
#include "towsim/engine/contact_free_bullet.h"
#include "towsim/engine/track_autopilot_action.h"
#include "towsim/hydro/attitude.h"

namespace towsim {
namespace {

constexpr double kMass = 3867.97;  // the reference ship
constexpr double kYawI = 19581.6;  // m (2.25 m)²: its yaw inertia without added mass
constexpr double kDt = 0.01;

// A yaw moment on the body from the test, M(t, ψ) [N m], and a tow's pull along x, T(t) [N].
class YawMomentAction : public btActionInterface {
 public:
  using Moment = std::function<double(double t, double yaw)>;
  using Pull = std::function<double(double t)>;
  YawMomentAction(btRigidBody* body, const SimClock* clock, ImpulseBuffer* buffer, Moment m,
                  Pull pull)
      : body_(body),
        clock_(clock),
        buffer_(buffer),
        moment_(std::move(m)),
        pull_(std::move(pull)) {}
  void updateAction(btCollisionWorld*, btScalar dt) override {
    const hydro::RigidState st = ReadRigidState(*body_);
    hydro::Wrench w;
    w.moment_W.z() = moment_(clock_->t_s, hydro::EulerFromOrientation(st.orientation).yaw_rad);
    pull_now_ = pull_ ? pull_(clock_->t_s) : 0.0;
    w.force_W.x() = pull_now_;
    buffer_->AddWrench(body_, w, dt);
  }
  /// The pull of the last update (the autopilot's update follows this action's).
  double pull_now() const { return pull_now_; }
  void debugDraw(btIDebugDraw*) override {}

 private:
  btRigidBody* body_;
  const SimClock* clock_;
  ImpulseBuffer* buffer_;
  Moment moment_;
  Pull pull_;
  double pull_now_ = 0.0;
};

// One free body with the autopilot (no tow, no track load, at rest on its track) and a moment.
class AutopilotRig {
 public:
  explicit AutopilotRig(YawMomentAction::Moment moment,
                        const std::function<void(TrackAutopilotSettings*)>& configure = {},
                        YawMomentAction::Pull pull = {}) {
    world_.setGravity(btVector3(0, 0, 0));
    btRigidBody::btRigidBodyConstructionInfo info(kMass, nullptr, &shape_,
                                                  btVector3(kYawI, kYawI, kYawI));
    body_ = std::make_unique<btRigidBody>(info);
    body_->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(body_.get(), 0, 0);
    settings_.surge_mass_kg = kMass;
    settings_.sway_mass_kg = kMass;
    settings_.yaw_inertia_kgm2 = kYawI;
    if (configure) configure(&settings_);
    moment_ = std::make_unique<YawMomentAction>(body_.get(), &clock_, &impulses_, moment,
                                                std::move(pull));
    const YawMomentAction* tow = moment_.get();
    autopilot_ = std::make_unique<TrackAutopilotAction>(
        body_.get(), settings_, &clock_, &impulses_,
        [tow] { return Eigen::Vector3d(tow->pull_now(), 0.0, 0.0); });
    for (btActionInterface* a : Actions()) world_.addAction(a);
  }
  ~AutopilotRig() {
    for (btActionInterface* a : Actions()) world_.removeAction(a);
    world_.removeRigidBody(body_.get());
  }
  AutopilotRig(const AutopilotRig&) = delete;
  AutopilotRig& operator=(const AutopilotRig&) = delete;

  const TrackAutopilotSettings& settings() const { return settings_; }
  double Yaw() const {
    return hydro::EulerFromOrientation(ReadRigidState(*body_).orientation).yaw_rad;
  }
  double t() const { return clock_.t_s; }
  double SurgeVelocity() const { return body_->getLinearVelocity().x(); }
  double X() const { return body_->getCenterOfMassPosition().x(); }
  void Step() { world_.stepSimulation(kDt, 0, kDt); }

 private:
  std::vector<btActionInterface*> Actions() {
    return {&clock_action_, moment_.get(), autopilot_.get(), &impulses_};
  }
  TrackAutopilotSettings settings_;
  ContactFreeBullet<> bullet_;
  ContactFreeWorld& world_ = bullet_.world;
  btSphereShape shape_{0.1};
  std::unique_ptr<btRigidBody> body_;
  SimClock clock_;
  ClockAction clock_action_{&clock_, kDt};
  ImpulseBuffer impulses_;
  std::unique_ptr<YawMomentAction> moment_;
  std::unique_ptr<TrackAutopilotAction> autopilot_;
};

// The heading's response to a yaw moment at s = iω, from the loop as the header states it:
//   I s² ψ = M − D̂ − C(s) F(s) ψ,  D̂ = M/(1 + s τ)  (the estimate low-passes what pushed),
//   C = (I/τ_ψ²)(2 τ_ψ s + 1 + 1/(T_i s)),  F = ω_f²/(s + ω_f)²,
// so ψ/M = (s τ/(1 + s τ)) / (I s² + C F).
std::complex<double> HeadingPerMoment(const TrackAutopilotSettings& s, double omega) {
  const std::complex<double> jw(0.0, omega);
  const double tau = s.time_constant_s, tp = s.heading_time_constant_s;
  const double wf = TrackAutopilotAction::kHeadingFilterRatio / tp;
  const double ti = TrackAutopilotAction::kHeadingIntegralRatio * tp;
  const double I = s.yaw_inertia_kgm2;
  const std::complex<double> C = (I / (tp * tp)) * (2.0 * tp * jw + 1.0 + 1.0 / (ti * jw));
  const std::complex<double> F = (wf * wf) / ((jw + wf) * (jw + wf));
  return (jw * tau / (1.0 + jw * tau)) / (I * jw * jw + C * F);
}

// A yaw moment at a wave frequency: the heading moves nearly as a free body's, M/(I ω²), changed
// by the share the loop's transfer function says. Expected from HeadingPerMoment; 0.5 % allows
// the loop's one-step lags (ω dt = 1.6e-2 rad of phase on a 5–10 % reaction) and the filter's
// semi-implicit Euler (measured: 0.08 %). At the reference's encounter frequencies (1.63 rad/s
// with the waves at 135°, 1.31 rad/s abeam) the filtered loop, past its crossover with the
// filter's lag, adds 5.0 % and 9.7 % to the free amplitude.
TEST(TrackAutopilot, WaveFrequencyYawIsTheLoopsTransferFunction) {
  for (const double omega : {1.63, 1.31}) {
    const double M0 = 500.0;
    AutopilotRig rig([&](double t, double) { return M0 * std::sin(omega * t); });
    std::vector<double> t, yaw;
    const double period = 2.0 * hydro::kPi / omega;
    const double start = 500.0, end = start + 40.0 * period;  // transients: e^(−500/60)
    while (rig.t() < end - 0.5 * kDt) {
      rig.Step();
      if (rig.t() >= start) {
        t.push_back(rig.t());
        yaw.push_back(rig.Yaw());
      }
    }
    const double expected = M0 * std::abs(HeadingPerMoment(rig.settings(), omega));
    const double measured = std::abs(HarmonicAt(t, yaw, omega));
    const double free = M0 / (kYawI * omega * omega);
    std::printf("omega %.2f: yaw amplitude %.6f rad, loop %.6f, free %.6f (%+.2f %%)\n", omega,
                measured, expected, free, 100.0 * (measured / free - 1.0));
    EXPECT_NEAR(measured / expected, 1.0, 5e-3) << omega;
    EXPECT_NEAR(measured / free, 1.0, 0.10) << omega;  // free to 10 % (9.6 % predicted abeam)
  }
}

// A hull with no directional stability: a steady yaw moment of 100 N m that grows with the
// heading by 66 N m/rad (the waves' mean moment on the reference box abeam, measured by
// averaging the 3-D kernel on the fixed track over 300 s), switched on at t = 0. The heading
// loop's stiffness I/τ_ψ² (544 N m/rad at 6 s) holds it below the static deflection
// 100/(544 − 66) rad = 12°, and its integral (and the estimate) bring it back to the course.
TEST(TrackAutopilot, HoldsTheHeadingOfAnUnstableHullAgainstASteadyMoment) {
  AutopilotRig rig([](double, double yaw) { return 100.0 + 66.0 * yaw; });
  double peak = 0.0;
  while (rig.t() < 600.0 - 0.5 * kDt) {
    rig.Step();
    peak = std::max(peak, std::abs(rig.Yaw()));
  }
  const double K = kYawI / std::pow(rig.settings().heading_time_constant_s, 2);
  std::printf("peak %.3f deg (static %.3f deg), at 600 s %.2e deg\n", peak / hydro::kPi * 180,
              100.0 / (K - 66.0) / hydro::kPi * 180, rig.Yaw() / hydro::kPi * 180);
  EXPECT_LT(peak, 100.0 / (K - 66.0));
  EXPECT_LT(std::abs(rig.Yaw()), 1e-3 * hydro::kPi / 180.0);  // 0.001°: the modes' e^(−600/60)
}

TEST(TrackAutopilot, FeedsTheWavesMeanLoadForwardFromTheFirstStep) {
  // Waves not ramped in, their mean surge load (the added resistance, −36 N) differing from the
  // calm one (0), and the ship's calm-water forces at the start 0: the first command is
  // −L_waves − (F_calm − L_calm) = +36 N, so the body, pushed by nothing else, gains
  // 36 N · dt / m in the first step (Bullet's integration of the buffer's impulse, to rounding).
  // The estimate used to start at the t = 0 forces less L(0), which cancelled the load: no push.
  AutopilotRig rig([](double, double) { return 0.0; },
                   [](TrackAutopilotSettings* s) {
                     s->calm_load = Eigen::Vector3d::Zero();
                     s->wave_mean_load = Eigen::Vector3d(-36.0, 0.0, 0.0);
                     s->initial_disturbance = Eigen::Vector3d::Zero();
                     s->wave_ramp_s = 0.0;
                   });
  rig.Step();
  // To the rounding of Bullet's scalar: 1e-12 relative in double, 1e-6 in single precision.
  const double expected = 36.0 * kDt / kMass;
  EXPECT_NEAR(rig.SurgeVelocity(), expected, (TOWSIM_BULLET_DOUBLE ? 1e-12 : 1e-6) * expected);
}

// The tow's pull in waves: T(t) = −T0 + A sin(ω_e t) (aft) on a body that the autopilot holds at
// rest on its track (U = 0), with nothing else acting. The estimate then sees nothing else push (D̂
// = 0), so the loop as the header states it is M s² x = (1 − H) T − M (2 s/τ + 1/τ²) x:
//   v/T = s (1 − H)/(M (s + 1/τ)²),  1 − H = s²/(s² + 2 ζ ω_c s + ω_c²),  ω_c = ω_e/6.
// What the ship feels of the wave pull is that, against a free body's A/(M ω) (the pull
// balanced at once would leave 0). Expected from the transfer function; 0.5 % allows the
// one-step lags and the filter's semi-implicit Euler as in the heading test (measured: −0.13 %).
// Predicted, the body surges 1.37 % more than a free one would: |1 − H| = 36/|35 − 6i| = 1.014
// at ω_e (ω_e/ω_c = 6), with a lead of 9.7°, and the loops' share ω²/(ω² + 1/τ²) is 1 − 9e-5;
// measured 1.24 %. A pull balanced at once would leave the body still, −100 % of it.
TEST(TrackAutopilot, LeavesTheTowsWaveFrequencyPullToTheShip) {
  const double omega = 1.757;  // the reference's encounter frequency
  const double T0 = 900.0, A = 350.0;
  AutopilotRig rig([](double, double) { return 0.0; },
                   [omega](TrackAutopilotSettings* s) { s->encounter_frequency_radps = omega; },
                   [=](double t) { return -T0 + A * std::sin(omega * t); });
  std::vector<double> t, v;
  const double period = 2.0 * hydro::kPi / omega;
  const double start = 500.0, end = start + 40.0 * period;  // transients: e^(−500/60)
  double x_peak = 0.0, x_mean = 0.0;
  while (rig.t() < end - 0.5 * kDt) {
    rig.Step();
    x_peak = std::max(x_peak, std::abs(rig.X()));
    if (rig.t() >= start) {
      t.push_back(rig.t());
      v.push_back(rig.SurgeVelocity());
      x_mean += rig.X();
    }
  }
  x_mean /= static_cast<double>(t.size());
  const std::complex<double> s(0.0, omega);
  const double wc = omega / TrackAutopilotAction::kPullFilterRatio;
  const double zeta = TrackAutopilotAction::kPullFilterDamping;
  const double tau = rig.settings().time_constant_s;
  const std::complex<double> high = s * s / (s * s + 2.0 * zeta * wc * s + wc * wc);
  const double expected = A * std::abs(s * high / (kMass * (s + 1.0 / tau) * (s + 1.0 / tau)));
  const double measured = std::abs(HarmonicAt(t, v, omega));
  const double free = A / (kMass * omega);
  std::printf(
      "surge velocity amplitude %.6f m/s, loop %.6f, free %.6f (%+.2f %%); |x| <= %.3f m, mean x "
      "over the fit %.2e m\n",
      measured, expected, free, 100.0 * (measured / free - 1.0), x_peak, x_mean);
  EXPECT_NEAR(measured / expected, 1.0, 5e-3);
  EXPECT_NEAR(measured / free, 1.0, 0.05);  // a free body's to 5 % (+1.37 % predicted)
  // The steady pull T0 is balanced: over the fitted window the body oscillates about its track
  // (T0 τ²/M = 840 m if it were left to the loops). What remains of the start (from rest, the
  // sinusoid gives a free body a drift of A/(M ω); here the peak |x| in the first seconds) has
  // decayed with the loops' e^(−t/τ) (1 + t/τ): 2.2e-3 of it at 500 s, less over the window
  // that follows (measured: the window's mean 2e-4 of the peak).
  EXPECT_LT(std::abs(x_mean), 2.2e-3 * x_peak + 1e-4);
}

// A step of the pull, as when the vehicle changes depth: 1 − H has a double zero at s = 0, so the
// step leaves no lasting push. Before the loops react the body moves by ΔT/M times the double
// integral of the high-pass's step response, (1/ω_c²) times the low-pass's step response, whose
// overshoot is 1 + e^(−π ζ/√(1 − ζ²)) = 1.163 at ζ = 0.5: at most 1.163 ΔT/(M ω_c²) (0.35 m
// for 100 N; the loops only reduce it), and it passes ΔT/(M ω_c²) = 0.30 m, where the
// low-pass's response settles, but for what the loops take off (measured 0.28 m: 0.8 of that
// is the lower bound; a pull balanced at once would leave the body still). Balanced through a
// 60 s loop alone it would be ΔT τ²/M = 93 m. After 600 s the track loops (τ = 60 s) have
// brought it back.
TEST(TrackAutopilot, BalancesASlowStepOfThePull) {
  const double omega = 1.757, dT = 100.0;
  AutopilotRig rig([](double, double) { return 0.0; },
                   [omega](TrackAutopilotSettings* s) { s->encounter_frequency_radps = omega; },
                   [=](double t) { return t < 50.0 ? -900.0 : -900.0 - dT; });
  double peak = 0.0;
  while (rig.t() < 650.0 - 0.5 * kDt) {
    rig.Step();
    peak = std::max(peak, std::abs(rig.X()));
  }
  const double wc = omega / TrackAutopilotAction::kPullFilterRatio;
  const double bound = 1.163 * dT / (kMass * wc * wc);
  std::printf("peak %.4f m (bound %.4f m), at 650 s %.2e m\n", peak, bound, rig.X());
  EXPECT_LT(peak, bound);
  EXPECT_GT(peak, 0.8 * bound / 1.163);
  EXPECT_LT(std::abs(rig.X()), 0.02 * bound);  // e^(−600/60) (1 + 600/60) of the peak: 5e-4
}

TEST(TrackAutopilot, ReleasesThePullsWavePartAfterTheWavesRampIn) {
  // 0 through the waves' ramp, then the ramp's own ½ (1 − cos) over as long again; 1 at once
  // without a ramp.
  EXPECT_EQ(TrackAutopilotAction::PullRelease(10.0, 28.8), 0.0);
  EXPECT_EQ(TrackAutopilotAction::PullRelease(28.8, 28.8), 0.0);
  EXPECT_NEAR(TrackAutopilotAction::PullRelease(43.2, 28.8), 0.5, 1e-15);
  EXPECT_EQ(TrackAutopilotAction::PullRelease(57.6, 28.8), 1.0);
  EXPECT_EQ(TrackAutopilotAction::PullRelease(0.0, 0.0), 1.0);
}

}  // namespace
}  // namespace towsim
