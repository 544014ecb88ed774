// The baselines' Step never touches the heap: this binary replaces the global operator
// new/delete with counting versions and checks that 2000 closed-loop steps of each baseline
// (through a junction and with the integral options on) make no allocation.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "handy/control/los_controller.h"
#include "handy/control/sliding_mode_controller.h"
#include "handy/sim/simulator.h"
#include "testing/paper_task.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void* CountedAlloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return CountedAlloc(n); }
void* operator new[](std::size_t n) { return CountedAlloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace handy {
namespace {

using baselines_test::BaselineScan;
using baselines_test::kPaperE;
using testing::RsmModel;

long AllocationsOver2000Steps(Controller& controller) {
  static const auto traj = BaselineScan();
  static const auto model = RsmModel();
  SimulationConfig sc;
  sc.eta0 = BodyPoseFromTrackingPoint(Vector3(0, 0, 2), Vector3::Zero(), kPaperE);
  sc.nu0 << 0.25, 0, 0, 0, 0, 0;
  sc.current_ned = Vector3(0.035, 0.035, 0.0);
  Simulator sim(*model, controller, *traj, sc);
  Sample s;
  for (int k = 0; k < 3900; ++k) sim.Step(&s);  // to just before the first junction (t = 40 s)
  g_allocations = 0;
  g_counting = true;
  ControlOutput out;
  ControlInput in;
  for (int k = 0; k < 2000; ++k) {
    sim.Step(&s);
    in.t = s.t;
    in.eta = s.eta;
    in.nu = s.nu;
    in.ref = s.ref;
    controller.Step(in, 0.0, &out);  // the controller on its own too
  }
  g_counting = false;
  return g_allocations;
}

TEST(BaselinesNoAllocation, CounterSeesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  auto p = std::make_unique<double>(1.0);
  g_counting = false;
  EXPECT_EQ(g_allocations, 1);  // the counter itself works
  EXPECT_EQ(*p, 1.0);
}

TEST(BaselinesNoAllocation, LosIlosAlosAndSmcStepWithoutHeap) {
  const auto path = std::make_shared<const Path>(BaselineScan()->path());
  for (const LosIntegral integral :
       {LosIntegral::kNone, LosIntegral::kIntegral, LosIntegral::kAdaptive}) {
    LosParams p;
    p.guidance.integral = integral;
    LosController los(RsmModel(), path, p);
    EXPECT_EQ(AllocationsOver2000Steps(los), 0) << static_cast<int>(integral);
  }
  SlidingModeController smc(RsmModel(), SmcParams{});
  EXPECT_EQ(AllocationsOver2000Steps(smc), 0);
}

}  // namespace
}  // namespace handy
