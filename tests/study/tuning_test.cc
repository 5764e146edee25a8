// `towsim tune`'s optimiser on the reference schedule. Each test simulates the
// 400 s scenario tens of times (about 0.6 s each), so they carry the label `tuning`. Robust
// tuning over seeds runs a short irregular scene instead, sized for CI's sanitizer build.
#include "towsim/study/tuning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

// Robust tuning, sized for CI: 60 s of a JONSWAP sea of 6 components with a noisy 2 Hz depth
// sensor (15 mm, about 0.05 % of a 300 kPa full scale), one step of the target at 10 s; the
// paper's gains as the start. The ship's radiation damping at the peak's encounter frequency
// (1.75 rad/s) instead of the memory term halves the run's cost (0.12 s in Release).
SceneDef ShortIrregularSea() {
  SceneDef s = Reference();
  s.simulation.duration_s = 60.0;
  s.waves.type = WaveType::kJonswap;
  s.waves.spectrum_components = 6;
  s.ship.radiation_frequency = RadiationFrequency::kFixed;
  s.ship.radiation_frequency_radps = 1.75;
  s.sensor.depth.noise_std_m = 0.015;
  s.sensor.depth.sample_period_s = 0.5;
  s.controller.schedule = {{10.0, -14.5}};
  return s;
}

TEST(RobustTuning, BeatsThePapersGainsOnSeedsItDidNotTuneOn) {
  const SceneDef scene = ShortIrregularSea();
  study::TuneSettings ts;
  ts.seeds = {1, 2};
  ts.holdout = {101, 102};
  ts.budget = 6;
  const study::TuneResult r = study::TuneGains(scene, ts);
  ASSERT_EQ(r.history.front().over_seeds.runs.size(), 2u);
  ASSERT_EQ(r.start_holdout.runs.size(), 2u);
  ASSERT_EQ(r.best_holdout.runs.size(), 2u);
  EXPECT_LE(r.history.size(), 6u);
  // The seeds change the runs: each seed's sea and sensor noise gives its own IAE.
  const study::SeedRuns& start = r.history.front().over_seeds;
  EXPECT_NE(start.runs[0].value, start.runs[1].value);
  EXPECT_NE(r.start_holdout.runs[0].value, r.start_holdout.runs[1].value);
  EXPECT_NE(r.start_holdout.runs[0].value, start.runs[0].value);
  // The objective is the mean over the tuning seeds; worst is their largest.
  EXPECT_EQ(r.start_value, (start.runs[0].value + start.runs[1].value) / 2.0);
  EXPECT_EQ(start.worst, std::max(start.runs[0].value, start.runs[1].value));
  EXPECT_LT(r.best_value, r.start_value);
  // On the held-out seeds the tuned gains beat the paper's mean, by the reported percentage.
  EXPECT_TRUE(r.start_holdout.ok && r.best_holdout.ok);
  EXPECT_LT(r.best_holdout.mean, r.start_holdout.mean);
  EXPECT_GT(r.holdout_improvement_pct, 0.0);
  EXPECT_DOUBLE_EQ(r.holdout_improvement_pct,
                   100.0 * (1.0 - r.best_holdout.mean / r.start_holdout.mean));
  // A held-out run is the run a fresh simulation of that seed gives (deterministic).
  EXPECT_EQ(study::RunOverSeeds(scene, r.best, {102}, ts.objective).runs[0].value,
            r.best_holdout.runs[1].value);
}

TEST(RobustTuning, WorstCaseIsTheLargestSeedsObjective) {
  SceneDef scene = ShortIrregularSea();
  scene.simulation.duration_s = 30.0;
  study::TuneSettings ts;
  ts.seeds = {3, 4};
  ts.aggregate = study::Aggregate::kWorst;
  ts.budget = 2;
  const study::TuneResult r = study::TuneGains(scene, ts);
  for (const study::TuneEvaluation& e : r.history) {
    EXPECT_EQ(e.value, std::max(e.over_seeds.runs[0].value, e.over_seeds.runs[1].value));
  }
  EXPECT_TRUE(std::isnan(r.holdout_improvement_pct));  // nothing held out
}

TEST(RobustTuning, RefusesSeedsThatChangeNothingOrAreBothTunedAndHeldOut) {
  study::TuneSettings ts;
  ts.seeds = {1, 2};
  // The reference scene: a regular wave and an ideal sensor.
  try {
    study::TuneGains(Reference(), ts);
    ADD_FAILURE() << "seeds of a regular sea were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waves.type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sensor.depth.noise_std"), std::string::npos);
  }
  ts.seeds.clear();
  ts.holdout = {5};
  EXPECT_THROW(study::TuneGains(Reference(), ts), std::invalid_argument);
  // Either one makes the seeds matter.
  SceneDef noisy = Reference();
  noisy.sensor.depth.noise_std_m = 0.01;
  EXPECT_TRUE(study::SeedsMatter(noisy));
  SceneDef pm = Reference();
  pm.waves.type = WaveType::kPiersonMoskowitz;
  EXPECT_TRUE(study::SeedsMatter(pm));
  pm.waves.enabled = false;
  EXPECT_FALSE(study::SeedsMatter(pm));
  // A seed both tuned on and held out.
  ts.seeds = {1, 2, 3};
  ts.holdout = {3, 4};
  EXPECT_THROW(study::TuneGains(ShortIrregularSea(), ts), std::invalid_argument);
  // Without --seeds the tuning runs the scene's own seeds: holding out the same seed is refused.
  SceneDef own = ShortIrregularSea();
  own.waves.seed = own.sensor.depth.seed = 5;
  ts.seeds = {};
  ts.holdout = {5};
  EXPECT_THROW(study::TuneGains(own, ts), std::invalid_argument);
}

TEST(RobustTuning, WithSeedSetsTheSeaAndTheSensor) {
  const SceneDef s = study::WithSeed(Reference(), 7);
  EXPECT_EQ(s.waves.seed, 7);
  EXPECT_EQ(s.sensor.depth.seed, 7);
}

TEST(RobustTuning, ParsesSeedLists) {
  EXPECT_EQ(study::ParseSeeds("1:8"), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(study::ParseSeeds("101:101"), (std::vector<int>{101}));
  EXPECT_EQ(study::ParseSeeds("5,3,9"), (std::vector<int>{5, 3, 9}));
  EXPECT_EQ(study::ParseSeeds("1:3,10"), (std::vector<int>{1, 2, 3, 10}));
  EXPECT_EQ(study::ParseSeeds("0,2147483647"), (std::vector<int>{0, 2147483647}));
  for (const char* bad : {"", "8:1", "a", "1:", ":3", "-1", "1:2:3", "1,,2", "1,", " 1",
                          "2147483648", "99999999999999999999", "1:20000", "1,1", "1:3,2"}) {
    EXPECT_THROW(study::ParseSeeds(bad), std::invalid_argument) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace towsim
