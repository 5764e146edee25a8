// The reference scenario against the paper's Section 5 (items 1-9), plus the window
// tools the check is built on. Label `reproduction` in ctest.
#include "towsim/study/reproduction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "towsim/hydro/frames.h"
#include "towsim/scene/scene_io.h"
#include "towsim/study/runner.h"

namespace towsim {
namespace {

namespace fs = std::filesystem;
using hydro::kPi;

// A uniformly sampled series v(t) = f(t) on [0, T].
template <class F>
void Uniform(double T, double dt, F f, std::vector<double>* t, std::vector<double>* v) {
  for (long i = 0; i * dt <= T + 1e-9; ++i) {
    t->push_back(i * dt);
    v->push_back(f(i * dt));
  }
}

TEST(BandAmplitude, KeepsASinusoidAndRemovesATrend) {
  // 0.05 m at a 4 s period riding on a 0.01 m/s drift, sampled at 0.1 s like the runner.
  std::vector<double> t, v;
  Uniform(
      100.0, 0.1, [](double x) { return 0.05 * std::sin(2 * kPi * x / 4.0) + 0.01 * x; }, &t, &v);
  // The window [t - 2, t + 2] holds 41 samples for a 40-sample period: one sample of the
  // sinusoid stays in the moving mean, at most 0.05/41 = 1.2 mm; the linear trend is removed
  // exactly by the centred window. The window's peak may also fall between samples: the
  // sampled sinusoid reaches at least cos(pi * 0.1/4) = 0.997 of its amplitude.
  EXPECT_NEAR(study::BandAmplitude(t, v, 20, 80, 4.0), 0.05, 0.0015);
  // Without the drift removal the half range is dominated by the trend: 0.3 m + 0.05 m.
  EXPECT_GT(0.5 * (v[800] - v[200]), 0.25);
}

TEST(BandAmplitude, SlowOscillationIsRemoved) {
  // A 0.2 m oscillation of period P = 60 s, averaged over T = 3.6 s, leaves the residual
  // A (1 - sinc(pi T / P)) ~ A (pi T / P)^2 / 6 = 0.2 * 0.0355 / 6 = 1.2 mm at its peaks.
  // Half the range of that residual is the same 1.2 mm; 2 mm leaves room for sampling.
  std::vector<double> t, v;
  Uniform(
      200.0, 0.1, [](double x) { return 0.2 * std::sin(2 * kPi * x / 60.0); }, &t, &v);
  EXPECT_LT(study::BandAmplitude(t, v, 20, 180, 3.6), 2e-3);
}

TEST(Reproduction, RefusesARunTooShortForThePapersWindows) {
  std::vector<double> t, v;
  Uniform(
      10.0, 0.1, [](double) { return 0.0; }, &t, &v);
  std::vector<std::vector<double>> cols;
  for (size_t i = 0; i < SampleColumnNames().size(); ++i) cols.push_back(i == 0 ? t : v);
  const Timeseries ts(SampleColumnNames(), cols);
  EXPECT_THROW(study::EvaluateReproduction(ts, 3.58), std::runtime_error);
}

// One full run of scenes/paper_head_waves.yaml (about 0.6 s), shared by the tests below.
class ReferenceRun : public ::testing::Test {
 protected:
  static Timeseries Run(const SceneDef& scene, const std::string& name) {
    // One directory per test as well as per run: ctest runs each test in a process of its own,
    // two at a time, and two tests that both ran the shared run into one directory read each
    // other's half-written timeseries.csv (seen under the sanitizers: "the run covers 247.8 s").
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir =
        fs::temp_directory_path() / ("towsim_test_reproduction_" + test + "_" + name);
    fs::remove_all(dir);
    const study::RunResult r = study::RunScene(scene, {dir.string(), {}, {}});
    EXPECT_TRUE(r.completed) << r.message;
    return ReadTimeseriesCsv((dir / "timeseries.csv").string());
  }
  static SceneDef Scene() {
    return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
  }
  static const study::Reproduction& Result() {
    static const study::Reproduction r = [] {
      const SceneDef s = Scene();
      return study::EvaluateReproduction(Run(s, "dt"), 2 * kPi / EncounterFrequencyOf(s));
    }();
    return r;
  }
};

TEST_F(ReferenceRun, PapersItemsHold) {
  const study::Reproduction& r = Result();
  ASSERT_EQ(r.items.size(), 9u);
  for (const study::ReproductionItem& item : r.items) {
    SCOPED_TRACE("item " + std::to_string(item.number) + ": " + item.what + ": " + item.towsim);
    if (item.number == 7) {
      // Known deviation, explained in docs/reproduction.md: in the reduced-order model the
      // towing point's heave reaches the vehicle mostly as surge and pitch, and its depth
      // oscillation at the encounter period shrinks with depth. If this starts to hold, the
      // model changed: update docs/reproduction.md and make this an EXPECT_TRUE.
      EXPECT_FALSE(item.holds);
    } else {
      EXPECT_TRUE(item.holds);
    }
  }
}

// The "the paper's items unchanged" in six degrees of freedom (simulation.motion: 6dof),
// in head seas as the reference scene is: with the ship's surge free under the autopilot (the
// default; its stage means move by up to 1.5 % against the planar run's, docs/six-dof.md) and
// imposed (the paper's ship moved in heave and pitch only). Every item's verdict is the planar
// run's, item 7's known deviation included (measured: the same nine verdicts in both).
TEST_F(ReferenceRun, PapersItemsHoldAsInThePlanarRunInSixDegreesOfFreedom) {
  const study::Reproduction& planar = Result();
  for (const SurgeModel surge : {SurgeModel::kAutopilot, SurgeModel::kImposed}) {
    SceneDef six = Scene();
    six.simulation.motion = Motion::kSixDof;
    six.ship.surge = surge;
    const std::string name = surge == SurgeModel::kAutopilot ? "6dof_free" : "6dof_imposed";
    const study::Reproduction r =
        study::EvaluateReproduction(Run(six, name), 2 * kPi / EncounterFrequencyOf(six));
    ASSERT_EQ(r.items.size(), planar.items.size()) << name;
    for (size_t i = 0; i < r.items.size(); ++i) {
      SCOPED_TRACE(name + ", item " + std::to_string(r.items[i].number) + ": " + r.items[i].what +
                   ": " + r.items[i].towsim + " (planar: " + planar.items[i].towsim + ")");
      EXPECT_EQ(r.items[i].holds, planar.items[i].holds);
    }
  }
}

TEST_F(ReferenceRun, HalvingTheTimeStepChangesStageMeansByLessThanOnePercent) {
  SceneDef fine = Scene();
  fine.simulation.dt_s /= 2;
  const study::Reproduction f =
      study::EvaluateReproduction(Run(fine, "dt_half"), 2 * kPi / EncounterFrequencyOf(fine));
  const study::Reproduction& c = Result();
  ASSERT_EQ(f.windows.size(), c.windows.size());
  for (size_t i = 0; i < c.windows.size(); ++i) {
    SCOPED_TRACE(c.windows[i].name);
    const auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
    EXPECT_LT(rel(f.windows[i].depth_mean_m, c.windows[i].depth_mean_m), 0.01);
    EXPECT_LT(rel(f.windows[i].tension_top_mean_N, c.windows[i].tension_top_mean_N), 0.01);
    // The weight rests at 0 in free towing: compare it there to the travel limit instead.
    const double w_ref = i == 0 ? 0.4 : std::fabs(c.windows[i].weight_mean_m);
    EXPECT_LT(std::fabs(f.windows[i].weight_mean_m - c.windows[i].weight_mean_m) / w_ref, 0.01);
  }
}

}  // namespace
}  // namespace towsim
