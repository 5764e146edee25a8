// `towsim tune`'s optimiser on the reference schedule. Each test simulates the
// 400 s scenario tens of times (about 0.6 s each), so they carry the label `tuning`.
#include "towsim/study/tuning.h"

#include <gtest/gtest.h>

#include "towsim/scene/scene_io.h"

namespace towsim {
namespace {

SceneDef Reference() {
  return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
}

TEST(Tuning, FromDetunedGainsBeatsThePapersGains) {
  const SceneDef paper = Reference();
  const study::RunMetrics paper_m =
      study::ComputeRunMetrics(paper, TimeseriesFromSamples(SimulateSamples(paper)));
  // Detuned: a third of the paper's Kp, ten times its Ki, a quarter of its Kd. That run
  // overshoots by metres (IAE 2.5 times the paper's).
  SceneDef detuned = paper;
  detuned.controller.kp = -0.015;
  detuned.controller.ki = -0.00015;
  detuned.controller.kd = -2.0;
  study::TuneSettings ts;
  ts.objective = study::Objective::kIae;
  ts.budget = 30;
  const study::TuneResult r = study::TuneGains(detuned, ts);
  EXPECT_GT(r.start_value, paper_m.iae);
  EXPECT_LT(r.best_value, paper_m.iae);
  EXPECT_LE(r.history.size(), 30u);
  // The weight stays inside its travel, to the slider's residual error: 10 um, or 1 mm with
  // single-precision Bullet (the same allowance as engine/reproduction.cc, which says why).
  const double slack = TOWSIM_BULLET_DOUBLE ? 1e-5 : 1e-3;
  for (const study::StageMetrics& s : r.best_metrics.stages)
    EXPECT_LE(s.weight_max_abs_m, 0.4 + slack);
  // The reported objective is what a fresh run of the tuned gains gives, computed as cases.csv
  // computes it: the same function on the same (deterministic) samples.
  SceneDef tuned = detuned;
  tuned.controller.kp = r.best.kp;
  tuned.controller.ki = r.best.ki;
  tuned.controller.kd = r.best.kd;
  EXPECT_EQ(study::ComputeRunMetrics(tuned, TimeseriesFromSamples(SimulateSamples(tuned))).iae,
            r.best_value);
}

TEST(Tuning, RefusesWhatItCannotTune) {
  SceneDef s = Reference();
  s.controller.ki = 0.0;
  EXPECT_THROW(study::TuneGains(s, {}), std::invalid_argument);
  s = Reference();
  s.controller.schedule.clear();
  EXPECT_THROW(study::TuneGains(s, {}), std::invalid_argument);
  s = Reference();
  study::TuneSettings ts;
  ts.algorithm = "simplex";
  EXPECT_THROW(study::TuneGains(s, ts), std::invalid_argument);
}

}  // namespace
}  // namespace towsim
