// No heap allocation in the step loop: this executable replaces the global operator
// new/delete and Bullet's allocation hooks with counting versions, builds the reference world,
// and counts what Simulation::Step() and CurrentSample() allocate once it is warm. Its own
// executable, so that the replacement touches no other test.
#include <LinearMath/btAlignedAllocator.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "towsim/scene/scene_io.h"
#include "towsim/sim/simulation.h"

namespace {

std::atomic<long> g_new_calls{0};     // operator new, every form
std::atomic<long> g_bullet_calls{0};  // btAlignedAlloc and friends

void* CountedNew(std::size_t n) {
  ++g_new_calls;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

void* CountedAlignedNew(std::size_t n, std::align_val_t a) {
  ++g_new_calls;
  const std::size_t align = static_cast<std::size_t>(a);
  // aligned_alloc wants a size that is a multiple of the alignment.
  if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align + (n == 0 ? align : 0))) {
    return p;
  }
  throw std::bad_alloc();
}

void* BulletAlloc(std::size_t n) {
  ++g_bullet_calls;
  return std::malloc(n);
}
void BulletFree(void* p) { std::free(p); }

// Counts allocations from construction to the call of count().
class AllocationCounter {
 public:
  AllocationCounter() : new_at_start_(g_new_calls), bullet_at_start_(g_bullet_calls) {}
  long news() const { return g_new_calls - new_at_start_; }
  long bullet() const { return g_bullet_calls - bullet_at_start_; }

 private:
  long new_at_start_;
  long bullet_at_start_;
};

// Bullet's allocations go through these from the start of the program (before any Bullet
// object exists, so every block is freed by the function that allocated it).
const bool kBulletHooked = [] {
  btAlignedAllocSetCustom(&BulletAlloc, &BulletFree);
  return true;
}();

}  // namespace

void* operator new(std::size_t n) { return CountedNew(n); }
void* operator new[](std::size_t n) { return CountedNew(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return CountedNew(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) { return CountedAlignedNew(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return CountedAlignedNew(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace towsim {
namespace {

// The counters see what they are meant to see; otherwise the test below could not fail.
TEST(CountingAllocator, SeesOperatorNewAndBulletsAllocator) {
  ASSERT_TRUE(kBulletHooked);
  const AllocationCounter count;
  auto* v = new std::vector<double>(100);
  void* b = btAlignedAlloc(64, 16);
  btAlignedFree(b);
  delete v;
  EXPECT_EQ(count.news(), 2);  // the vector object and its buffer
  EXPECT_EQ(count.bullet(), 1);
}

SceneDef ReferenceScene() {
  return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
}

// Steps `scene` to `until_s` and checks that, after a first second of warm-up, no step and no
// sample allocates (operator new or Bullet's allocator) and every step succeeds.
void ExpectNoAllocationWhileStepping(const SceneDef& scene, double until_s) {
  Simulation sim(scene);
  const long steps = std::lround(until_s / scene.simulation.dt_s);
  const long warm_up = std::lround(1.0 / scene.simulation.dt_s);
  double sum = 0.0;  // keeps the samples from being optimised away
  for (long i = 0; i < warm_up; ++i) {
    ASSERT_TRUE(sim.Step().ok());
    sum += sim.CurrentSample().vehicle_z_m + sim.CurrentSample().tension_towpoint_N;
  }
  const AllocationCounter count;
  long failed = 0;
  for (long i = warm_up; i < steps; ++i) {
    if (!sim.Step().ok()) ++failed;
    sum += sim.CurrentSample().vehicle_z_m + sim.CurrentSample().tension_towpoint_N;
  }
  const long news = count.news(), bullet = count.bullet();
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(news, 0) << "operator new calls in " << steps - warm_up << " steps";
  EXPECT_EQ(bullet, 0) << "btAlignedAlloc calls in " << steps - warm_up << " steps";
  EXPECT_NEAR(sim.time_s(), until_s, 1e-9);
  EXPECT_TRUE(std::isfinite(sum));
}

// The whole reference run, 400 s: after the first second every step and every sample is made
// without a single allocation — through the start of control at 100 s (the slider's limit row
// appears), the stage changes at 200 and 300 s, the weight at its stops.
TEST(NoAllocation, StepAndCurrentSampleOfTheReferenceRun) {
  const SceneDef scene = ReferenceScene();
  ExpectNoAllocationWhileStepping(scene, scene.simulation.duration_s);
}

// The same with the dynamic lumped-mass cable (cable.model: lumped): its nodes, sub-steps and
// wave sampling allocate nothing either, over 150 s through the start of control at 100 s.
TEST(NoAllocation, StepAndCurrentSampleWithTheLumpedCable) {
  SceneDef scene = ReferenceScene();
  scene.cable.model = CableModel::kLumped;
  ExpectNoAllocationWhileStepping(scene, 150.0);
}

// Irregular seas: the JONSWAP sea's summed field and the ship's radiation memory
// (its ring buffer and kernels are allocated when the world is built) allocate nothing either,
// over 120 s through the start of control at 100 s.
TEST(NoAllocation, StepAndCurrentSampleInAJonswapSea) {
  SceneDef scene = ReferenceScene();
  scene.waves.type = WaveType::kJonswap;
  ExpectNoAllocationWhileStepping(scene, 120.0);
}

// Six degrees of freedom (simulation.motion: 6dof): the 3-D kernel's section clips, the
// 6 x 6 added-mass split, the autopilot and the 3-D catenary allocate nothing per step either,
// over 120 s of the reference run through the start of control at 100 s; and in a
// short-crested JONSWAP sea from 135 deg with the lumped cable in a cross current, where the
// 3-D sea's sum, the cable's 3-D nodes and the memory term's heave, sway and roll histories are
// in the loop.
TEST(NoAllocation, StepAndCurrentSampleInSixDegreesOfFreedom) {
  SceneDef scene = ReferenceScene();
  scene.simulation.motion = Motion::kSixDof;
  ExpectNoAllocationWhileStepping(scene, 120.0);
}

TEST(NoAllocation, StepAndCurrentSampleInSixDegreesOfFreedomInAShortCrestedSea) {
  SceneDef scene = ReferenceScene();
  scene.simulation.motion = Motion::kSixDof;
  scene.waves.type = WaveType::kJonswap;
  scene.waves.directions = 4;
  scene.waves.heading_rad = 0.75 * hydro::kPi;  // 135 deg: from the starboard bow
  scene.waves.ramp_time_s = 20.0;
  scene.current.velocity_mps = Eigen::Vector3d(0.0, 0.2, 0.0);
  scene.cable.model = CableModel::kLumped;
  ExpectNoAllocationWhileStepping(scene, 30.0);
}

}  // namespace
}  // namespace towsim
