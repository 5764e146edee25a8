// Benchmarks of the dynamic lumped-mass cable: one 0.01 s world step of the cable alone
// against its segment count, and a step of the whole reference world with cable.model: lumped.
// The counter `realtime_x` is simulated seconds per wall-clock second (target: >= 100 at 20
// segments). The warm-started catenary solve is BM_CatenaryWarm in bench_main.cc.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "towsim/hydro/catenary.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/lumped_cable.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/simulation.h"

namespace {

namespace hydro = towsim::hydro;

constexpr double kStep = 0.01;  // the reference scene's simulation.dt

// The reference cable with the scene's lumped defaults: drag 1.2 / 0.008, C_a 0.2, C = 50 N s.
hydro::LumpedCableParams ReferenceLumped(int segments) {
  hydro::LumpedCableParams p;
  p.unstretched_length_m = 26.5;
  p.segments = segments;
  p.axial_stiffness_N = 265000.0;
  p.mass_per_length_kgpm = 0.02;
  p.weight_per_length_N_per_m = 0.02 * 9.80665;
  p.diameter_m = 0.005;
  p.normal_drag_coefficient = 1.2;
  p.tangential_drag_coefficient = 0.008;
  p.added_mass_coefficient = 0.2;
  p.internal_damping_Ns = 50.0;
  return p;
}

// The cable towed at 5 kn between the towing point and the vehicle, the top end heaving 0.3 m at
// the encounter period 3.58 s, started on the catenary and run 10 s before timing.
void BM_LumpedCableStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const hydro::LumpedCableParams p = ReferenceLumped(n);
  const hydro::LumpedCable cable = hydro::LumpedCable::Create(p);
  hydro::CatenaryParams cp;
  cp.unstretched_length_m = p.unstretched_length_m;
  cp.axial_stiffness_N = p.axial_stiffness_N;
  cp.weight_per_length_N_per_m = p.weight_per_length_N_per_m;
  const Eigen::Vector3d bottom0(-21.0, 0.0, -16.0), span(21.0, 0.0, 15.5);
  const hydro::CatenarySolution3d sol =
      hydro::SolveCatenary3d(cp, bottom0, bottom0 + span, nullptr);
  std::vector<Eigen::Vector3d> pts(n + 1);
  hydro::CatenaryShape3d(cp, sol, bottom0, n + 1, pts.data());
  const double u = 2.572, omega = 2.0 * hydro::kPi / 3.58;
  const Eigen::Vector3d v(u, 0.0, 0.0);
  hydro::LumpedCableState s = cable.MakeState(pts.data(), v, v, 0.0, nullptr);
  double t = 0.0;
  auto step = [&]() {
    t += kStep;
    const Eigen::Vector3d bottom = bottom0 + Eigen::Vector3d(u * t, 0.0, 0.0);
    const Eigen::Vector3d top =
        bottom0 + span + Eigen::Vector3d(u * t, 0.0, 0.3 * std::sin(omega * t));
    return cable.Advance(kStep, bottom, v, top,
                         Eigen::Vector3d(u, 0.0, 0.3 * omega * std::cos(omega * t)), nullptr, &s);
  };
  for (int i = 0; i < 1000; ++i) step();
  for (auto _ : state) benchmark::DoNotOptimize(step());
  state.counters["substeps"] = s.last_substeps;
  state.counters["realtime_x"] = benchmark::Counter(kStep * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
  state.SetComplexityN(n);
}
BENCHMARK(BM_LumpedCableStep)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Complexity();

// One step of the whole reference world with the lumped cable (20 segments), in stage 1.
void BM_WorldStepLumpedCable(benchmark::State& state) {
  towsim::SceneDef scene =
      towsim::LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
  scene.cable.model = towsim::CableModel::kLumped;
  towsim::Simulation sim(scene);
  for (int i = 0; i < 1000; ++i) sim.Step();
  for (auto _ : state) benchmark::DoNotOptimize(sim.Step());
  state.counters["realtime_x"] = benchmark::Counter(kStep * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldStepLumpedCable);

}  // namespace
