// Airy wave kinematics against closed-form linear wave theory.
#include "towsim/hydro/waves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/irregular_waves.h"

namespace towsim::hydro {
namespace {

constexpr double kG = 9.80665;

RegularWave PaperWave() {
  RegularWaveSettings s;
  s.height_m = 0.5;
  s.length_m = 36.0;
  return RegularWave::Create(s);
}

TEST(Waves, DeepWaterDispersionMatchesPaperNumbers) {
  // Deep water: k = 2π/λ, ω = √(g k), c = √(g λ / 2π). For λ = 36 m: k = 0.17453, c = 7.4963 m/s,
  // T = 4.802 s; head seas at 5 kn: T_e = λ/(c + U) = 3.5757 s (docs/reference notes).
  const RegularWave w = PaperWave();
  EXPECT_NEAR(w.wave_number_radpm(), 2 * kPi / 36.0, 1e-12);
  EXPECT_NEAR(w.phase_speed_mps(), std::sqrt(kG * 36.0 / (2 * kPi)), 1e-12);
  EXPECT_NEAR(w.period_s(), 2 * kPi / std::sqrt(kG * 2 * kPi / 36.0), 1e-12);
  const double U = 2.572;
  EXPECT_NEAR(2 * kPi / w.encounter_frequency_radps(U), 36.0 / (w.phase_speed_mps() + U), 1e-12);
}

TEST(Waves, FiniteDepthDispersionSolvesTanhRelation) {
  // ω² = g k tanh(k h) must hold for the k returned; shallow limit k → ω/√(g h).
  for (double h : {2.0, 10.0, 50.0}) {
    const double omega = 1.2;
    const double k = WaveNumberFromFrequency(omega, h, kG);
    EXPECT_NEAR(kG * k * std::tanh(k * h), omega * omega, 1e-12) << "h = " << h;
  }
  // Long-wave expansion tanh x = x − x³/3 + …: k = ω/√(g h) · (1 + (k h)²/6 + O((kh)⁴)).
  const double k_shallow = WaveNumberFromFrequency(0.01, 1.0, kG);
  const double k0 = 0.01 / std::sqrt(kG * 1.0);
  EXPECT_NEAR(k_shallow, k0 * (1 + k0 * k0 / 6), 1e-9 * k_shallow);
  // Period given instead of length: the same wave back.
  RegularWaveSettings s;
  s.height_m = 1.0;
  s.period_s = 6.0;
  s.depth_m = 20.0;
  const RegularWave w = RegularWave::Create(s);
  EXPECT_NEAR(w.period_s(), 6.0, 1e-12);
  EXPECT_NEAR(FrequencyFromWaveNumber(w.wave_number_radpm(), 20.0, kG), 2 * kPi / 6.0, 1e-12);
}

TEST(Waves, HeadWaveTravelsTowardMinusX) {
  // η = ζa cos(kx + ωt): the crest at x = 0, t = 0 is at x = −c t later.
  const RegularWave w = PaperWave();
  const double t = 1.3;
  EXPECT_NEAR(w.Elevation(-w.phase_speed_mps() * t, t), 0.25, 1e-12);
  EXPECT_NEAR(w.Elevation(0.0, 0.0), 0.25, 1e-12);
}

TEST(Waves, KinematicsSatisfyLinearTheory) {
  // Deep water at depth z below a calm point: |u|, |w| = ζa ω e^{kz}; the surface vertical
  // velocity equals ∂η/∂t; the acceleration is ∂/∂t of the velocity; p_d = ρ g ζa e^{kz} cos θ.
  const RegularWave w = PaperWave();
  const double x = 3.0, t = 2.0, z = -5.0, dt = 1e-6;
  // Evaluate at a phase where the surface is at z ≈ 0 so stretching is negligible.
  const double k = w.wave_number_radpm(), om = w.frequency_radps();
  const double t0 = (kPi / 2 - k * x) / om;  // cos θ = 0 → η = 0
  const Vec2 v_surf = w.Velocity(x, 0.0, t0);
  const double deta_dt = (w.Elevation(x, t0 + dt) - w.Elevation(x, t0 - dt)) / (2 * dt);
  EXPECT_NEAR(v_surf.y(), deta_dt, 1e-6);
  const Vec2 v = w.Velocity(x, z, t0);
  EXPECT_NEAR(v.norm(), 0.25 * om * std::exp(k * z), 1e-9);
  const Vec2 a = w.Acceleration(x, z, t);
  const Vec2 dv = (w.Velocity(x, z, t + dt) - w.Velocity(x, z, t - dt)) / (2 * dt);
  // Stretching makes the decay depend slightly on η(t); the residual is O(kζa) of the exact value.
  EXPECT_NEAR(a.x(), dv.x(), 0.05 * 0.25 * om * om);
  EXPECT_NEAR(a.y(), dv.y(), 0.05 * 0.25 * om * om);
  const double p = w.DynamicPressure(x, z, t0);
  EXPECT_NEAR(p, 0.0, 1e-9);  // cos θ = 0
  const double p2 = w.DynamicPressure(-0.0, z, 0.0);
  EXPECT_NEAR(p2, 1025 * kG * 0.25 * std::exp(k * (z - 0.25)), 1e-6);  // Wheeler: z − η
}

TEST(Waves, TotalPressureVanishesOnTheSurface) {
  // Wheeler stretching: p = −ρ g z + ρ g η e^{k(z−η)} is exactly 0 at z = η.
  const RegularWave w = PaperWave();
  for (double t : {0.0, 0.7, 1.9, 3.3}) {
    const double eta = w.Elevation(1.0, t);
    EXPECT_NEAR(w.TotalPressure(1.0, eta, t), 0.0, 1e-9);
    EXPECT_EQ(w.TotalPressure(1.0, eta + 0.01, t), 0.0);
    EXPECT_GT(w.TotalPressure(1.0, eta - 0.01, t), 0.0);
  }
}

TEST(Waves, CalmWaterIsHydrostatic) {
  const RegularWave w = RegularWave::Calm(1000.0, 9.81);
  EXPECT_DOUBLE_EQ(w.TotalPressure(0, -2.0, 5.0), 1000.0 * 9.81 * 2.0);
  EXPECT_DOUBLE_EQ(w.PressureGradient(0, -2.0, 5.0).y(), -1000.0 * 9.81);
  EXPECT_EQ(w.Velocity(0, -2.0, 5.0), Vec2::Zero());
}

TEST(Waves, RejectsBadSettings) {
  RegularWaveSettings s;
  s.height_m = -1.0;
  s.length_m = 10;
  EXPECT_THROW(RegularWave::Create(s), std::invalid_argument);
  s.height_m = 1.0;
  s.length_m = 0.0;
  s.period_s = 0.0;
  EXPECT_THROW(RegularWave::Create(s), std::invalid_argument);
}

TEST(Waves, VelocityGradientAlongXIsTheFiniteDifference) {
  // ∂u/∂x against the central difference of the velocity in x (h = 1e-4 m), regular and
  // irregular, deep and finite depth, several headings. The difference also carries the x
  // derivative of Wheeler's stretching, e^{k(z − η(x))}, which is of second order in the wave
  // (k ζ relative: 1e-3 for these 2 mm waves), hence 2e-3 of |∂u/∂x|.
  for (double depth : {std::numeric_limits<double>::infinity(), 8.0}) {
    for (double heading : {0.0, 1.0, 2.5, kPi}) {
      RegularWaveSettings rs;
      rs.height_m = 0.002;
      rs.period_s = 4.0;
      rs.depth_m = depth;
      rs.heading_rad = heading;
      const RegularWave w = RegularWave::Create(rs);
      const std::vector<WaveComponent> comps = {{0.001, 1.3, 0.3, heading},
                                                {0.0005, 2.1, 1.1, heading + 0.4}};
      const IrregularWave iw = IrregularWave::Create(comps, depth, 1025.0, 9.80665);
      const double x = 1.7, z = -0.8, t = 3.3, h = 1e-4;
      const Vec2 fd = (w.Velocity(x + h, z, t) - w.Velocity(x - h, z, t)) / (2 * h);
      const Vec2 g = w.VelocityGradientX(w.PointAt(w.ColumnAt(x, t), z));
      EXPECT_NEAR((g - fd).norm(), 0.0, 2e-3 * fd.norm()) << depth << " " << heading;
      const Vec2 ifd = (iw.Velocity(x + h, z, t) - iw.Velocity(x - h, z, t)) / (2 * h);
      const Vec2 ig = iw.VelocityGradientX(iw.PointAt(iw.ColumnAt(x, t), z));
      EXPECT_NEAR((ig - ifd).norm(), 0.0, 2e-3 * ifd.norm()) << depth << " " << heading;
    }
  }
}

}  // namespace
}  // namespace towsim::hydro
