// `towsim rao`: the time-domain RAOs of the reference ship against the linear closed
// form of a box barge, and their long- and short-wave limits.
#include "towsim/study/rao.h"

#include <gtest/gtest.h>

#include <cmath>

#include "towsim/scene/scene_io.h"

namespace towsim {
namespace {

SceneDef Reference() {
  return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
}

TEST(Rao, LinearRegimeMatchesTheBoxClosedForm) {
  // At zero speed, without the quadratic cross-flow drag and in 5 cm waves the time-domain
  // strip model is linear, and it must reproduce BoxRao (rao.h: Froude-Krylov, vertical and
  // horizontal, and the damping part of diffraction on the box, uncoupled heave and pitch).
  SceneDef s = Reference();
  s.ship.speed_mps = 0.0;
  s.ship.hull.crossflow_drag_coefficient = 0.0;
  s.waves.height_m = 0.05;
  const std::vector<double> periods = {2.5, 3.0, 4.0, 5.0, 8.0};
  const std::vector<study::RaoPoint> r = study::ComputeRaos(s, periods, {});
  // The closed form has no cable. Hanging from the stern (x = −4.5 m), the vehicle at the end
  // of its cable is jerked by the stern's motion: at T = 5 s the tension varies by ±51 N about
  // 79 N, whose moment (4.5 m × 51 N = 230 N m, 5% of F5 = C55 k ζa ≈ 4.8 kN m) raises the
  // pitch's first harmonic by 4.9%, and the cable's nonlinearity (harmonics, the vehicle still
  // swinging) the half range by another 4.6%. Pitch measured 6.6%, 6.8%, 9.7%, 1.8% above BoxRao
  // at T = 3, 4, 5, 8 s, where the bare hull alone (no cable, no vehicle, in the FreeHull harness
  // of seakeeping_verification_test.cc) is within 1.2%. With the towpoint at the ship's CG the
  // cable's force passes through the CG and has no pitch moment, and the hull is fore-aft
  // symmetric about the CG (no heave-pitch coupling): pitch is compared there.
  SceneDef towed_at_cg = s;
  towed_at_cg.ship.towpoint_B = {0.0, 0.0};
  const std::vector<study::RaoPoint> rc = study::ComputeRaos(towed_at_cg, periods, {});
  ASSERT_EQ(r.size(), periods.size());
  ASSERT_EQ(rc.size(), periods.size());
  for (size_t i = 0; i < r.size(); ++i) {
    const study::RaoPoint& p = r[i];
    SCOPED_TRACE("T = " + std::to_string(p.period_s) + " s");
    ASSERT_TRUE(p.ok) << p.message;
    ASSERT_TRUE(rc[i].ok) << rc[i].message;
    // Both tolerances hold two measured contributions the closed form leaves out:
    // - the damping excitation's depth: the time domain takes the orbital velocity at the
    //   immersed centroid (e^{−kT/2}), BoxRao at the keel (e^{−kT}); at ω b33/(ρ g B) = 0.86
    //   (T = 2.5 s) that is +2.8% on both RAOs of the bare hull, +1.2% at 3 s, < 0.2% from 4 s
    //   on (the bare hull against BoxRao with e^{−kT/2} on b33: within 0.4% at every period);
    // - for heave, the cable's vertical load on the stern: the scene's heave less the bare
    //   hull's, +1.8% and +1.4% at T = 4 and 5 s, < 0.4% elsewhere (at 2.5 s the vehicle is
    //   still sinking on a slack cable).
    // Second-order terms (k ζa ≤ 0.016) and the transient after 20 cycles stay within the
    // 0.4% residual. Measured: heave +2.4, +1.2, +2.0, +1.4, +0.3%; pitch (towed at the CG)
    // +2.5, +1.2, +0.1, −0.04, −0.04% at T = 2.5, 3, 4, 5, 8 s.
    EXPECT_NEAR(p.heave_rao, p.heave_rao_closed_form, 0.03 * p.heave_rao_closed_form);
    EXPECT_NEAR(rc[i].pitch_rao, rc[i].pitch_rao_closed_form, 0.03 * rc[i].pitch_rao_closed_form);
  }
}

TEST(Rao, LongWavesAreFollowedAndShortWavesFiltered) {
  // At the scene's 5 kn in its 0.5 m waves. Long waves (T = 14 s, lambda = 306 m = 34 L): the
  // ship rides the surface, heave RAO -> 1 and pitch -> the wave slope; BoxRao gives 1.022 there
  // (the dynamic amplification 1.028 at encounter 0.50 rad/s against natural 3.0 rad/s, times
  // e^{-kT} and sin σ/σ). Short waves (T = 2 s, lambda = 6.2 m < L = 9 m): the pressure
  // averages out along the hull, both RAOs < 0.1. The depth controller is off: its schedule
  // steps the target at t = 300 s, inside the long wave's window (t = 250-376 s), and the
  // vehicle's 1.3 cm/s dive turns the tow force and drifts the ship's trim by 0.021° (7% of its
  // 0.30° amplitude) across the window, so the half range read 1.062 for a first harmonic of
  // 1.030; with the weight held at 0 the vehicle tows at one depth and the trim stays put
  // (drift 5e-6°).
  SceneDef s = Reference();
  s.controller.enabled = false;
  const std::vector<study::RaoPoint> r = study::ComputeRaos(s, {14.0, 2.0}, {});
  ASSERT_EQ(r.size(), 2u);
  // Heave 1%: twice the order k ζa = 5e-3 of the second-order terms (measured 1.0223 against
  // 1.0224).
  EXPECT_NEAR(r[0].heave_rao, r[0].heave_rao_closed_form, 0.01 * r[0].heave_rao_closed_form);
  // Pitch 1.2%: those 0.5%, and the tow force's moment at the stern, which the closed form
  // omits: +0.6% (the scene with the towpoint at the CG gives 1.0219, the bare hull −0.01%).
  // Measured 1.0283 against 1.0221.
  EXPECT_NEAR(r[0].pitch_rao, r[0].pitch_rao_closed_form, 0.012 * r[0].pitch_rao_closed_form);
  EXPECT_LT(r[1].heave_rao, 0.1);
  EXPECT_LT(r[1].pitch_rao, 0.1);
}

TEST(Rao, RefusesUnknownBodiesAndBadPeriods) {
  study::RaoSettings bad;
  bad.body = "tug";
  EXPECT_THROW(study::ComputeRaos(Reference(), {5.0}, bad), std::invalid_argument);
  EXPECT_THROW(study::ComputeRaos(Reference(), {-1.0}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace towsim
