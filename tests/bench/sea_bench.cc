// The 3-D sea's cost against the planar one's: one "step" evaluates N vertical lines (a column
// each) and three heights per line (the strip kernels' pattern), at a new time each step. The
// counter `ns_per_component_point` divides the step's time by components × points, so a cost
// linear in the components shows as a flat counter over the component counts (Google Benchmark
// prints it with an "s" suffix; the number is nanoseconds). Hydro only: its
// own executable, so it builds without the simulation's layers.
#include <benchmark/benchmark.h>

#include <limits>
#include <vector>

#include "towsim/hydro/directional_sea.h"
#include "towsim/hydro/irregular_waves.h"

namespace {

namespace hydro = towsim::hydro;

constexpr int kLines = 64;  // vertical lines per step (a hull of 64 strips)
constexpr double kHeights[] = {-6.0, -2.0, -0.5};
constexpr double kDeep = std::numeric_limits<double>::infinity();

hydro::SpectrumSettings Sea(int components) {
  hydro::SpectrumSettings s;
  s.hs_m = 3.0;
  s.tp_s = 9.0;
  s.components = components;
  s.heading_rad = 150.0 * hydro::kPi / 180.0;
  return s;
}

void Report(benchmark::State& state, int components) {
  const double points = kLines * 3.0;
  state.counters["ns_per_component_point"] =
      benchmark::Counter(points * components * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

// The planar IrregularWave on y = 0.
void BM_PlanarSea(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const hydro::IrregularWave sea =
      hydro::IrregularWave::Create(hydro::DiscretiseSpectrum(Sea(n)), kDeep, 1025.0, 9.80665);
  double t = 0.0, sink = 0.0;
  for (auto _ : state) {
    t += 0.01;
    for (int i = 0; i < kLines; ++i) {
      const hydro::IrregularWave::Column c = sea.ColumnAt(i * 1.5, t);
      for (double z : kHeights) {
        const hydro::IrregularWave::Point p = sea.PointAt(c, z);
        sink += p.velocity.x() + p.dynamic_pressure_Pa;
      }
    }
    benchmark::DoNotOptimize(sink);
  }
  Report(state, n);
}
BENCHMARK(BM_PlanarSea)->Arg(16)->Arg(64)->Arg(256);

// The 3-D sea, short-crested (N_f × 8 directions), on lines spread over x and y; one Column
// per line kept by the caller (allocated once).
void BM_DirectionalSea(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  hydro::DirectionalSpectrumSettings d;
  d.spectrum = Sea(n / 8);
  d.directions = 8;
  d.spreading = 2.0;
  const hydro::DirectionalSea sea = hydro::DirectionalSea::ShortCrested(d, kDeep, 1025.0, 9.80665);
  std::vector<hydro::DirectionalSea::Column> columns(kLines);
  double t = 0.0, sink = 0.0;
  for (auto _ : state) {
    t += 0.01;
    for (int i = 0; i < kLines; ++i) {
      sea.ColumnAt(i * 1.5, 0.3 * i, t, &columns[i]);
      for (double z : kHeights) {
        const hydro::DirectionalSea::Point p = sea.PointAt(columns[i], z);
        sink += p.velocity.x() + p.dynamic_pressure_Pa;
      }
    }
    benchmark::DoNotOptimize(sink);
  }
  Report(state, n);
}
BENCHMARK(BM_DirectionalSea)->Arg(16)->Arg(64)->Arg(256)->Arg(512);

}  // namespace
