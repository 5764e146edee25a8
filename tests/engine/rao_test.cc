// `towsim rao` (issue 4): the time-domain RAOs of the reference ship against the linear closed
// form of a box barge, and their long- and short-wave limits.
#include "engine/rao.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/scene_io.h"

namespace towsim {
namespace {

SceneDef Reference() {
  return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
}

TEST(Rao, LinearRegimeMatchesTheBoxClosedForm) {
  // At zero speed, without the quadratic cross-flow drag and in 5 cm waves the time-domain
  // strip model is linear, and it must reproduce BoxRao (rao.h: Froude-Krylov and the damping
  // part of diffraction on the box, uncoupled heave and pitch).
  SceneDef s = Reference();
  s.ship.speed_mps = 0.0;
  s.ship.hull.crossflow_drag_coefficient = 0.0;
  s.waves.height_m = 0.05;
  const std::vector<RaoPoint> r = ComputeRaos(s, {2.5, 3.0, 4.0, 5.0, 8.0}, {});
  ASSERT_EQ(r.size(), 5u);
  for (const RaoPoint& p : r) {
    SCOPED_TRACE("T = " + std::to_string(p.period_s) + " s");
    ASSERT_TRUE(p.ok) << p.message;
    // Heave: 3%. What the closed form leaves out is second order at 2.5 mm of wave amplitude:
    // the nonlinear pressure on the moving section, and the transient left after 20 cycles
    // (measured here: 0.3-2.9% over these periods).
    EXPECT_NEAR(p.heave_rao, p.heave_rao_closed_form, 0.03 * p.heave_rao_closed_form);
    // Pitch: 6%. The closed form also leaves out the moment of the horizontal Froude-Krylov
    // force about the CG (0.7 m above the wetted part: ~2% of F5 at T = 5 s) and the cable
    // hanging from the stern (measured differences 1.0-4.6%).
    EXPECT_NEAR(p.pitch_rao, p.pitch_rao_closed_form, 0.06 * p.pitch_rao_closed_form);
  }
}

TEST(Rao, LongWavesAreFollowedAndShortWavesFiltered) {
  // At the scene's 5 kn in its 0.5 m waves. Long waves (T = 14 s, lambda = 306 m = 34 L): the
  // ship rides the surface, heave RAO -> 1 and pitch -> the wave slope, within 5% (the closed
  // form's own residual dynamic amplification there is 1.02-1.05). Short waves (T = 2 s,
  // lambda = 6.2 m < L = 9 m): the pressure averages out along the hull, both RAOs < 0.1.
  const std::vector<RaoPoint> r = ComputeRaos(Reference(), {14.0, 2.0}, {});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].heave_rao, 1.0, 0.05);
  EXPECT_NEAR(r[0].pitch_rao, 1.0, 0.05);
  EXPECT_LT(r[1].heave_rao, 0.1);
  EXPECT_LT(r[1].pitch_rao, 0.1);
}

TEST(Rao, RefusesUnknownBodiesAndBadPeriods) {
  RaoSettings bad;
  bad.body = "tug";
  EXPECT_THROW(ComputeRaos(Reference(), {5.0}, bad), std::invalid_argument);
  EXPECT_THROW(ComputeRaos(Reference(), {-1.0}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace towsim
