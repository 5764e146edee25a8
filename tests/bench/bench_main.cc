// Benchmarks (Google Benchmark; built by default, not run by ctest):
//   ./build/tests/bench/towsim_bench
#include <benchmark/benchmark.h>

#include "engine/runner.h"
#include "engine/simulation.h"
#include "hydro/catenary.h"
#include "hydro/strip_body.h"

namespace {

towsim::hydro::CatenaryParams ReferenceCable() {
  towsim::hydro::CatenaryParams p;
  p.unstretched_length_m = 26.5;
  p.axial_stiffness_N = 10000.0 * 26.5;
  p.weight_per_length_N_per_m = 0.02 * 9.80665;
  return p;
}

void BM_CatenaryCold(benchmark::State& state) {
  const auto p = ReferenceCable();
  for (auto _ : state) {
    benchmark::DoNotOptimize(towsim::hydro::SolveCatenary(p, 21.0, 15.5, nullptr));
  }
}
BENCHMARK(BM_CatenaryCold);

void BM_CatenaryWarm(benchmark::State& state) {
  const auto p = ReferenceCable();
  towsim::hydro::CatenaryWarmStart warm;
  towsim::hydro::SolveCatenary(p, 21.0, 15.5, &warm);
  double dx = 0.0;
  for (auto _ : state) {
    dx = dx > 1e-3 ? 0.0 : dx + 1e-5;  // ends move a little each call, as in a run
    benchmark::DoNotOptimize(towsim::hydro::SolveCatenary(p, 21.0 + dx, 15.5, &warm));
  }
}
BENCHMARK(BM_CatenaryWarm);

void BM_ShipStripForces(benchmark::State& state) {
  const towsim::SceneDef scene = towsim::DefaultScene();
  const auto body = towsim::hydro::StripBody::Create(scene.ship.hull);
  towsim::hydro::RegularWaveSettings ws;
  ws.height_m = 0.5;
  ws.length_m = 36.0;
  const auto waves = towsim::hydro::RegularWave::Create(ws);
  towsim::hydro::PlanarState s;
  s.position_W = {0.0, 0.59};
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(body.Forces(s, waves, t));
    t += 0.01;
  }
}
BENCHMARK(BM_ShipStripForces);

void BM_WorldStep(benchmark::State& state) {
  towsim::Simulation sim(towsim::DefaultScene());
  for (auto _ : state) benchmark::DoNotOptimize(sim.Step());
}
BENCHMARK(BM_WorldStep);

void BM_ReferenceScenario(benchmark::State& state) {
  const towsim::SceneDef scene = towsim::DefaultScene();
  for (auto _ : state) {
    towsim::Simulation sim(scene);
    const long steps = std::lround(scene.simulation.duration_s / scene.simulation.dt_s);
    for (long i = 0; i < steps; ++i) sim.Step();
    benchmark::DoNotOptimize(sim.CurrentSample());
  }
}
BENCHMARK(BM_ReferenceScenario)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
