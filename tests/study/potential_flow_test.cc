// The reference ship against an independent 3-D potential-flow solution: NEMOH's table of the
// box barge (tests/data/potential_flow/box_barge_nemoh.csv, made by
// scripts/potential-flow/run-nemoh-box.sh; version, mesh and convergence in its header). The
// table is not built from anything of towsim's: it solves the whole hull's 3-D radiation and
// diffraction problems with panels, where towsim sums 2-D sections along the length.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/timeseries.h"
#include "towsim/study/rao.h"

namespace towsim {
namespace {

const std::string kTable =
    std::string(TOWSIM_SOURCE_DIR) + "/tests/data/potential_flow/box_barge_nemoh.csv";

// The reference scene as the table's body: zero speed, the cable's pull at the CG (so it adds no
// pitch moment), no quadratic cross-flow drag (potential flow has none), the controller off, and
// the scene's 0.5 m waves (at most H/λ = 1/28, at 3 s: the time domain matches the linear box
// closed form to 0.5 % there). Smaller waves do not make it more linear: the vehicle hanging
// 27 m below on the stiff cable jerks the ship with a tension that does not shrink with the
// wave (at 5 cm it adds 12 % to the heave at 3 s).
SceneDef TableScene() {
  return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml",
                       {ParseOverride("ship.speed=0"), ParseOverride("ship.towpoint=[0, 0]"),
                        ParseOverride("ship.hull.crossflow_drag_coefficient=0"),
                        ParseOverride("controller.enabled=false")});
}

TEST(PotentialFlow, ZeroSpeedHeadSeaRaosMatchNemoh) {
  // Heave and pitch RAOs from time-domain runs against the table, wave periods 3–12 s, within
  // 5 % (the tolerance; measured: at most 3.6 % in heave, at 3 s near the heave
  // resonance, and 0.4 % in pitch). Strip theory has no 3-D end effects: its A33 lies between
  // 18 % below the table's (4–5 s) and 27 % above (12 s), its B33 12 % (3 s) to 7 times (12 s)
  // above (printed by StripSumsBesideTheTable). The RAOs agree all the same: the sectional a33
  // acts on the body and, as diffraction inertia, on the water, which largely cancels in the
  // response, and the damping matters only near resonance, where the two agree best.
  const Timeseries table = ReadTimeseriesCsv(kTable);
  const SceneDef s = TableScene();
  std::vector<double> periods;
  std::vector<size_t> rows;
  for (size_t i = 0; i < table.rows(); ++i) {
    const double t = table["period_s"][i];
    if (t >= 3.0 - 1e-9 && t <= 12.0 + 1e-9) periods.push_back(t), rows.push_back(i);
  }
  ASSERT_GE(periods.size(), 8u) << "the table should cover 3-12 s";
  const std::vector<study::RaoPoint> r = study::ComputeRaos(s, periods, {});
  for (size_t j = 0; j < r.size(); ++j) {
    SCOPED_TRACE("T = " + std::to_string(r[j].period_s) + " s");
    ASSERT_TRUE(r[j].ok) << r[j].message;
    const double heave = table["heave_rao_head"][rows[j]];
    const double pitch = table["pitch_rao_head"][rows[j]];
    std::printf("T = %5.2f s: heave %.4f vs %.4f (%+.1f %%), pitch %.4f vs %.4f (%+.1f %%)\n",
                r[j].period_s, r[j].heave_rao, heave, 100 * (r[j].heave_rao / heave - 1),
                r[j].pitch_rao, pitch, 100 * (r[j].pitch_rao / pitch - 1));
    EXPECT_NEAR(r[j].heave_rao, heave, 0.05 * heave);
    EXPECT_NEAR(r[j].pitch_rao, pitch, 0.05 * pitch);
  }
}

TEST(PotentialFlow, StripSumsBesideTheTable) {
  // Not a tolerance: the 3-D end effects strip theory cannot have, printed for
  // docs/seakeeping.md. Both are about the CG; the strip damping must be positive and the
  // strip sums must follow the table's trend (A33 rising with the period, as ln ω in 2-D).
  const Timeseries table = ReadTimeseriesCsv(kTable);
  const SceneDef s = TableScene();
  const std::shared_ptr<const SystemModel> model = BuildSystemModel(s);
  double last_a33 = 0.0;
  for (size_t i = 0; i < table.rows(); ++i) {
    const double t = table["period_s"][i], w = 2 * hydro::kPi / t;
    const study::StripSums x = study::ShipStripSums(*model, w);
    std::printf(
        "T = %5.2f s: A33 %6.0f vs %6.0f kg (%+.0f %%), B33 %6.0f vs %6.0f N s/m (%+.0f %%), "
        "A55 %+.0f %%, B55 %+.0f %%\n",
        t, x.a33_kg, table["A33"][i], 100 * (x.a33_kg / table["A33"][i] - 1), x.b33_Nspm,
        table["B33"][i], 100 * (x.b33_Nspm / table["B33"][i] - 1),
        100 * (x.a55_kgm2 / table["A55"][i] - 1), 100 * (x.b55_Nms / table["B55"][i] - 1));
    EXPECT_GT(x.b33_Nspm, 0.0);
    EXPECT_GT(x.a33_kg, last_a33);
    last_a33 = x.a33_kg;
  }
}

}  // namespace
}  // namespace towsim
