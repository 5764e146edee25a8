// Simulation benchmarks (Google Benchmark; built by default, not run by ctest). See
// docs/performance.md: the reference scenario as a whole, one world step, and the kernels it
// spends its time in, with sweeps showing that the cost grows linearly in strips and bodies.
//   ./build/tests/bench/towsim_bench --benchmark_filter='^BM_(?!Render)'
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "towsim/engine/adapters.h"
#include "towsim/hydro/attitude.h"
#include "towsim/hydro/catenary.h"
#include "towsim/hydro/section_radiation.h"
#include "towsim/hydro/strip_body.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/model.h"
#include "towsim/sim/simulation.h"
#include "towsim/study/runner.h"

namespace {

namespace hydro = towsim::hydro;

const std::string kReferenceScene =
    std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml";

towsim::SceneDef ReferenceScene() { return towsim::LoadSceneFile(kReferenceScene); }

// The reference cable between the towing point and the vehicle in free towing.
hydro::CatenaryParams ReferenceCable() {
  hydro::CatenaryParams p;
  p.unstretched_length_m = 26.5;
  p.axial_stiffness_N = 10000.0 * 26.5;
  p.weight_per_length_N_per_m = 0.02 * 9.80665;
  return p;
}

// --- Waves -----------------------------------------------------------------------------------

// Everything a strip asks of the wave at one point, as five single-point queries (each one
// evaluates the phase's cosine/sine and the depth decay again).
void BM_WavePointSeparateQueries(benchmark::State& state) {
  const hydro::RegularWave w = towsim::WavesOf(ReferenceScene());
  double x = 0.0, sum = 0.0;
  for (auto _ : state) {
    const double z = -1.0;
    sum += w.Elevation(x, 1.0);
    sum += w.Velocity(x, z, 1.0).x();
    sum += w.Acceleration(x, z, 1.0).y();
    sum += w.PressureGradient(x, z, 1.0).y();
    sum += w.TotalPressure(x, z, 1.0);
    x += 0.25;  // the next strip
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WavePointSeparateQueries);

// The same five quantities from one Column and Point (what StripBody::Forces does): one sincos
// and one exponential per point.
void BM_WavePointSharedColumn(benchmark::State& state) {
  const hydro::RegularWave w = towsim::WavesOf(ReferenceScene());
  double x = 0.0, sum = 0.0;
  for (auto _ : state) {
    const hydro::RegularWave::Column c = w.ColumnAt(x, 1.0);
    const hydro::RegularWave::Point p = w.PointAt(c, -1.0);
    sum += c.eta_m;
    sum += w.Velocity(p).x();
    sum += w.Acceleration(p).y();
    sum += w.PressureGradient(p).y();
    sum += w.TotalPressure(p);
    x += 0.25;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WavePointSharedColumn);

// --- Strip forces ----------------------------------------------------------------------------

// The reference hulls as the simulation builds them (radiation at the encounter frequency), and
// typical states: the ship at its draft, the vehicle in free towing 16 m down.
// The scene's ship hull with `strips` strips, as the simulation builds it: radiating at the
// encounter frequency, its sections from the 2-D radiation solver at the floating draft.
hydro::StripBody ShipWithSections(const towsim::SceneDef& scene, int strips) {
  hydro::StripBodyDef d = scene.ship.hull;
  d.strips = strips;
  d.radiation_frequency_radps = towsim::EncounterFrequencyOf(scene);
  const hydro::StripBody b = hydro::StripBody::Create(d);
  const double rho = scene.water.density_kgpm3, g = scene.simulation.gravity_mps2;
  return b.WithSectionRadiation(b.FloatingHeave(scene.ship.mass_kg, rho), rho, g);
}

struct Hulls {
  towsim::SceneDef scene = ReferenceScene();
  hydro::RegularWave waves = towsim::WavesOf(scene);
  hydro::PlanarState ship_state, vehicle_state;

  Hulls() {
    ship_state.position_W = {0.0, 0.59};
    ship_state.pitch_rad = 0.01;
    ship_state.velocity_W = {scene.ship.speed_mps, 0.05};
    ship_state.pitch_rate_radps = 0.01;
    vehicle_state.position_W = {-21.0, -16.4};
    vehicle_state.pitch_rad = 0.02;
    vehicle_state.velocity_W = {scene.ship.speed_mps, 0.01};
  }
  hydro::StripBody Ship(int strips) const { return ShipWithSections(scene, strips); }
  hydro::StripBody Vehicle(int strips) const {
    hydro::StripBodyDef d = scene.vehicle.hull;
    d.strips = strips;
    return hydro::StripBody::Create(d);
  }
};

void RunForces(benchmark::State& state, const hydro::StripBody& body, const hydro::PlanarState& s,
               const hydro::RegularWave& w) {
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(body.Forces(s, w, t));
    t += 0.01;  // the wave moves on as in a run
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(body.strips().size()));
  state.SetComplexityN(static_cast<int64_t>(body.strips().size()));
}

// Per body per step, at the reference strip counts (ship 36, vehicle 20).
void BM_ShipStripForces(benchmark::State& state) {
  const Hulls h;
  RunForces(state, h.Ship(h.scene.ship.hull.strips), h.ship_state, h.waves);
}
BENCHMARK(BM_ShipStripForces);

void BM_VehicleStripForces(benchmark::State& state) {
  const Hulls h;
  RunForces(state, h.Vehicle(h.scene.vehicle.hull.strips), h.vehicle_state, h.waves);
}
BENCHMARK(BM_VehicleStripForces);

// Strip count 10 → 640: the fitted complexity should be O(N) with a small RMS.
void BM_ShipStripForcesVsStrips(benchmark::State& state) {
  const Hulls h;
  RunForces(state, h.Ship(static_cast<int>(state.range(0))), h.ship_state, h.waves);
}
BENCHMARK(BM_ShipStripForcesVsStrips)->RangeMultiplier(2)->Range(10, 640)->Complexity();

void BM_VehicleStripForcesVsStrips(benchmark::State& state) {
  const Hulls h;
  RunForces(state, h.Vehicle(static_cast<int>(state.range(0))), h.vehicle_state, h.waves);
}
BENCHMARK(BM_VehicleStripForcesVsStrips)->RangeMultiplier(2)->Range(10, 640)->Complexity();

// --- Catenary --------------------------------------------------------------------------------

// From the solver's own initial guesses (the first step of a run).
void BM_CatenaryCold(benchmark::State& state) {
  const auto p = ReferenceCable();
  for (auto _ : state) {
    benchmark::DoNotOptimize(hydro::SolveCatenary(p, 21.0, 15.5, nullptr));
  }
}
BENCHMARK(BM_CatenaryCold);

// Warm-started from the previous solution while the ends move a little, as in every step.
void BM_CatenaryWarm(benchmark::State& state) {
  const auto p = ReferenceCable();
  hydro::CatenaryWarmStart warm;
  hydro::SolveCatenary(p, 21.0, 15.5, &warm);
  double dx = 0.0;
  for (auto _ : state) {
    dx = dx > 1e-3 ? 0.0 : dx + 1e-5;  // ends move a little each call, as in a run
    benchmark::DoNotOptimize(hydro::SolveCatenary(p, 21.0 + dx, 15.5, &warm));
  }
}
BENCHMARK(BM_CatenaryWarm);

// --- World -----------------------------------------------------------------------------------

// One full step of the reference world (three bodies, slider, cable, controller), in stage 1.
void BM_WorldStep(benchmark::State& state) {
  towsim::Simulation sim(ReferenceScene());
  for (int i = 0; i < 15000; ++i) sim.Step();  // 150 s: the controller is working
  for (auto _ : state) benchmark::DoNotOptimize(sim.Step());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldStep);

// The reference world with N strips on each hull (ship and vehicle).
void BM_WorldStepVsStrips(benchmark::State& state) {
  towsim::SceneDef scene = ReferenceScene();
  scene.ship.hull.strips = static_cast<int>(state.range(0));
  scene.vehicle.hull.strips = static_cast<int>(state.range(0));
  towsim::Simulation sim(scene);
  for (int i = 0; i < 1000; ++i) sim.Step();
  for (auto _ : state) benchmark::DoNotOptimize(sim.Step());
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_WorldStepVsStrips)->RangeMultiplier(2)->Range(10, 640)->Complexity();

// N independent submerged vehicles (strip hydrodynamics, dry-mass gravity) in one Bullet world
// with towsim's adapters, stepped together: the cost per step against the body count.
class VehicleFleet {
 public:
  VehicleFleet(const towsim::SceneDef& scene, int n)
      : model_(hydro::StripBody::Create(scene.vehicle.hull)), waves_(towsim::WavesOf(scene)) {
    world_.setGravity(btVector3(0, 0, 0));
    const double mass = scene.vehicle.mass_in_air_kg;
    hydro::PlanarState s0;
    s0.position_W = {0.0, -16.0};
    const towsim::AddedMassSplit split = towsim::SplitAddedMass(
        mass, mass * 0.25, model_.AddedMassAt(s0, scene.water.density_kgpm3), true);
    clock_action_ = std::make_unique<towsim::ClockAction>(&clock_);
    world_.addAction(clock_action_.get());
    for (int i = 0; i < n; ++i) {
      btRigidBody::btRigidBodyConstructionInfo info(
          split.bullet_mass_kg, nullptr, &marker_,
          btVector3(1, 1, 1) * split.bullet_pitch_inertia_kgm2);
      info.m_startWorldTransform.setOrigin(btVector3(-3.0 * i, 0.0, -16.0 - 0.5 * (i % 4)));
      auto body = std::make_unique<btRigidBody>(info);
      body->setLinearFactor(btVector3(1, 0, 1));
      body->setAngularFactor(btVector3(0, 1, 0));
      body->setActivationState(DISABLE_DEACTIVATION);
      body->setLinearVelocity(btVector3(scene.ship.speed_mps, 0, 0));
      world_.addRigidBody(body.get(), 0, 0);
      gravity_.push_back(std::make_unique<towsim::GravityAction>(
          body.get(), mass, scene.simulation.gravity_mps2, &impulses_));
      hydro_.push_back(std::make_unique<towsim::HydroBodyAction>(body.get(), &model_, &waves_,
                                                                 &clock_, split, &impulses_));
      world_.addAction(gravity_.back().get());
      world_.addAction(hydro_.back().get());
      bodies_.push_back(std::move(body));
    }
    world_.addAction(&impulses_);
  }
  ~VehicleFleet() {
    world_.removeAction(&impulses_);
    for (auto& a : hydro_) world_.removeAction(a.get());
    for (auto& a : gravity_) world_.removeAction(a.get());
    world_.removeAction(clock_action_.get());
    for (auto& b : bodies_) world_.removeRigidBody(b.get());
  }
  void Step(double dt) { world_.stepSimulation(dt, 0, dt); }

 private:
  hydro::StripBody model_;
  hydro::RegularWave waves_;
  towsim::SimClock clock_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  towsim::JointSolver solver_;
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &config_};
  btSphereShape marker_{0.05};
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::unique_ptr<towsim::ClockAction> clock_action_;
  std::vector<std::unique_ptr<towsim::GravityAction>> gravity_;
  std::vector<std::unique_ptr<towsim::HydroBodyAction>> hydro_;
  towsim::ImpulseBuffer impulses_;
};

void BM_WorldStepVsBodies(benchmark::State& state) {
  VehicleFleet fleet(ReferenceScene(), static_cast<int>(state.range(0)));
  for (int i = 0; i < 100; ++i) fleet.Step(0.01);
  for (auto _ : state) fleet.Step(0.01);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_WorldStepVsBodies)->RangeMultiplier(2)->Range(1, 64)->Complexity();

// --- Set-up: the 2-D section radiation solver ------------------------------------------------

// One extrapolated solve (24 and 48 panels) of the reference ship's section at its encounter
// frequency: what each distinct piercing section costs a simulation's set-up.
void BM_SectionRadiationSolve(benchmark::State& state) {
  const Hulls h;
  const hydro::Section section{hydro::SectionShape::kRectangle, 2.0, 2.09};
  const double waterline = 0.2096 - 1.045;
  const hydro::SectionContour contour = hydro::ImmersedHalfContour(section, waterline, 24);
  const double w = towsim::EncounterFrequencyOf(h.scene);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hydro::ExtrapolatedSectionRadiation(contour, w, 1025.0, 9.80665));
  }
}
BENCHMARK(BM_SectionRadiationSolve)->Unit(benchmark::kMillisecond);

// The memory term's table of that section (32 frequencies and infinity).
void BM_SectionRadiationTable(benchmark::State& state) {
  const hydro::Section section{hydro::SectionShape::kRectangle, 2.0, 2.09};
  const double waterline = 0.2096 - 1.045;
  const hydro::SectionContour contour = hydro::ImmersedHalfContour(section, waterline, 24);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hydro::SectionRadiationTable::Create(contour, 1025.0, 9.80665));
  }
}
BENCHMARK(BM_SectionRadiationTable)->Unit(benchmark::kMillisecond)->Iterations(3);

// --- The whole scenario ----------------------------------------------------------------------

// What `towsim run scenes/paper_head_waves.yaml --out DIR` does after start-up: load the scene,
// build the world, 40 000 steps, timeseries.csv at 10 rows/s, summary.json, scene.yaml.
void BM_ReferenceScenario(benchmark::State& state) {
  const std::string out =
      (std::filesystem::temp_directory_path() / "towsim_bench_reference").string();
  for (auto _ : state) {
    const towsim::study::RunResult r = towsim::study::RunScene(ReferenceScene(), {out, {}, {}});
    if (!r.completed) state.SkipWithError(r.message.c_str());
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_ReferenceScenario)->Unit(benchmark::kMillisecond)->Iterations(5);

// The simulation alone: the 40 000 steps, no output.
void BM_ReferenceScenarioStepsOnly(benchmark::State& state) {
  const towsim::SceneDef scene = ReferenceScene();
  const long steps = std::lround(scene.simulation.duration_s / scene.simulation.dt_s);
  for (auto _ : state) {
    towsim::Simulation sim(scene);
    for (long i = 0; i < steps; ++i) sim.Step();
    benchmark::DoNotOptimize(sim.CurrentSample());
  }
}
BENCHMARK(BM_ReferenceScenarioStepsOnly)->Unit(benchmark::kMillisecond)->Iterations(5);

// Irregular seas: the ship's strips in a JONSWAP sea of N components, and the whole
// scenario in the default 64-component sea (the memory term radiates there) and with the
// memory term alone in the regular wave.
void BM_ShipStripForcesJonswapVsComponents(benchmark::State& state) {
  const Hulls h;
  towsim::SceneDef s = h.scene;
  s.waves.type = towsim::WaveType::kJonswap;
  s.waves.spectrum_components = static_cast<int>(state.range(0));
  const hydro::Sea sea = towsim::SeaOf(s);
  const hydro::StripBody body = h.Ship(h.scene.ship.hull.strips);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(body.Forces(h.ship_state, sea, t));
    t += 0.01;
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ShipStripForcesJonswapVsComponents)->RangeMultiplier(2)->Range(8, 256)->Complexity();

void RunSteps(benchmark::State& state, const towsim::SceneDef& scene) {
  const long steps = std::lround(scene.simulation.duration_s / scene.simulation.dt_s);
  for (auto _ : state) {
    towsim::Simulation sim(scene);
    for (long i = 0; i < steps; ++i) sim.Step();
    benchmark::DoNotOptimize(sim.CurrentSample());
  }
}

void BM_ReferenceScenarioJonswapStepsOnly(benchmark::State& state) {
  towsim::SceneDef scene = ReferenceScene();
  scene.waves.type = towsim::WaveType::kJonswap;
  RunSteps(state, scene);
}
BENCHMARK(BM_ReferenceScenarioJonswapStepsOnly)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_ReferenceScenarioMemoryStepsOnly(benchmark::State& state) {
  towsim::SceneDef scene = ReferenceScene();
  scene.ship.radiation_frequency = towsim::RadiationFrequency::kMemory;
  RunSteps(state, scene);
}
BENCHMARK(BM_ReferenceScenarioMemoryStepsOnly)->Unit(benchmark::kMillisecond)->Iterations(3);

// The 3-D kernel (six degrees of freedom): the ship heeled 3 deg and yawed 5 deg in the
// reference wave from 135 deg, so every section is cut by a sloping waterline, against the
// number of strips; and in a short-crested JONSWAP sea of N components (N/8 frequencies x 8
// directions) at 36 strips. Issue 16 asks the cost linear in both.
struct Ship3d {
  towsim::SceneDef scene = ReferenceScene();
  hydro::RigidState state;
  Ship3d() {
    scene.simulation.motion = towsim::Motion::kSixDof;
    scene.waves.heading_rad = 0.75 * hydro::kPi;
    state.position_W = {0.0, 0.0, 0.59};
    state.orientation = hydro::OrientationFromEuler({0.05, 0.01, 0.09});
    state.velocity_W = {scene.ship.speed_mps, 0.02, 0.05};
    state.angular_velocity_W = {0.02, 0.01, 0.005};
  }
  hydro::StripBody Ship(int strips) const { return ShipWithSections(scene, strips); }
};

void RunForces3(benchmark::State& state, const hydro::StripBody& body, const hydro::RigidState& s,
                const hydro::DirectionalSea& sea, int64_t n) {
  hydro::DirectionalSea::Column column;
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(body.Forces(s, sea, t, &column));
    t += 0.01;
  }
  state.SetComplexityN(n);
}

void BM_Ship3dStripForcesVsStrips(benchmark::State& state) {
  const Ship3d h;
  const int strips = static_cast<int>(state.range(0));
  RunForces3(state, h.Ship(strips), h.state, towsim::Sea3Of(h.scene), strips);
}
BENCHMARK(BM_Ship3dStripForcesVsStrips)->RangeMultiplier(2)->Range(10, 640)->Complexity();

void BM_Ship3dStripForcesVsComponents(benchmark::State& state) {
  Ship3d h;
  h.scene.waves.type = towsim::WaveType::kJonswap;
  h.scene.waves.directions = 8;
  h.scene.waves.spectrum_components = static_cast<int>(state.range(0)) / 8;
  const hydro::DirectionalSea sea = towsim::Sea3Of(h.scene);
  RunForces3(state, h.Ship(36), h.state, sea, sea.size());
}
BENCHMARK(BM_Ship3dStripForcesVsComponents)->RangeMultiplier(2)->Range(16, 512)->Complexity();

// Six degrees of freedom (docs/six-dof.md): the reference run's 40 000 steps with free bodies,
// the 3-D kernel and the autopilot; issue 16 asks for 1000x real time (0.4 s).
void BM_ReferenceScenarioSixDofStepsOnly(benchmark::State& state) {
  towsim::SceneDef scene = ReferenceScene();
  scene.simulation.motion = towsim::Motion::kSixDof;
  RunSteps(state, scene);
}
BENCHMARK(BM_ReferenceScenarioSixDofStepsOnly)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same with the radiation memory (`ship.radiation_frequency: memory`, the default in
// irregular seas): in 6-DOF the ship's strips convolve heave, sway and roll histories.
void BM_ReferenceScenarioSixDofMemoryStepsOnly(benchmark::State& state) {
  towsim::SceneDef scene = ReferenceScene();
  scene.simulation.motion = towsim::Motion::kSixDof;
  scene.ship.radiation_frequency = towsim::RadiationFrequency::kMemory;
  RunSteps(state, scene);
}
BENCHMARK(BM_ReferenceScenarioSixDofMemoryStepsOnly)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
