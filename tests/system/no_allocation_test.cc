// The control and simulation steps never touch the heap (style rule: fixed-size Eigen in the
// hot path). This test binary interposes the C allocator and the global operator new/delete,
// counts calls inside a window, and checks the window around 1000 steps stays at zero.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "handy/control/handy_controller.h"
#include "handy/sim/simulator.h"
#include "testing/closed_loop.h"
#include "testing/fixtures.h"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
void* __libc_memalign(size_t, size_t);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
inline void Count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

// The C allocator (glibc's __libc_* entry points do the work; noexcept as glibc declares them).
extern "C" {
void* malloc(size_t n) noexcept {
  Count();
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) noexcept {
  Count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) noexcept {
  Count();
  return __libc_realloc(p, n);
}
void free(void* p) noexcept {
  if (p) Count();
  __libc_free(p);
}
void* aligned_alloc(size_t alignment, size_t n) noexcept {
  Count();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) noexcept {
  Count();
  void* p = __libc_memalign(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}

// The global operator new/delete (all forms forward to the counted C allocator).
void* operator new(std::size_t n) {
  if (void* p = malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return malloc(n ? n : 1); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return malloc(n ? n : 1); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = aligned_alloc(static_cast<size_t>(a), n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free(p); }

namespace handy {
namespace {

/// Counts the heap calls made while it lives.
class AllocationWindow {
 public:
  AllocationWindow() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationWindow() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

// Keeps the positive controls' allocations observable (not elided by the optimiser).
void* volatile g_sink = nullptr;

TEST(NoAllocation, CounterSeesAllocations) {
  long counted = 0;
  {
    AllocationWindow w;
    std::vector<double>* v = new std::vector<double>(100, 1.0);
    g_sink = v;
    delete v;
    void* p = std::malloc(64);
    g_sink = p;
    std::free(p);
    counted = w.count();
  }
  EXPECT_GE(counted, 6);  // new + vector storage + delete + storage free + malloc + free
}

std::vector<Thruster> LimitedRsmThrusters(double limit) {
  std::vector<Thruster> t = testing::RsmParams().thrusters;
  for (auto& th : t) {
    th.min_force = -limit;
    th.max_force = limit;
  }
  return t;
}

/// 1000 controller steps along the paper task's reference, state evolved by the simulator
/// outside the window so that the inputs are realistic.
void ExpectControllerStepsAllocationFree(std::shared_ptr<const VehicleModel> model,
                                         bool expect_saturation) {
  const auto scan = testing::PaperScan();
  HandyController controller(model, testing::PaperControllerParams(testing::RollCompensation()));
  ControlInput in;
  in.eta = testing::PaperStart().eta0;
  in.nu = testing::PaperStart().nu0;
  ControlOutput out;
  int saturated = 0;
  long counted = 0;
  {
    AllocationWindow w;
    for (int k = 0; k < 1000; ++k) {
      in.t = 0.01 * k;
      in.ref = scan->Evaluate(in.t);
      controller.Step(in, 0.01, &out);
      saturated += out.saturated ? 1 : 0;
      // A crude plant so that the state moves: integrate the velocity reference.
      in.nu = out.nu_c;
      in.eta += 0.01 * KinematicMatrix(in.eta) * in.nu;
    }
    counted = w.count();
  }
  EXPECT_EQ(counted, 0);
  if (expect_saturation) {
    EXPECT_GT(saturated, 0) << "the redistribution path was not exercised";
  }
}

TEST(NoAllocation, HandyControllerStep) {
  ExpectControllerStepsAllocationFree(testing::RsmModel(), false);
}

TEST(NoAllocation, HandyControllerStepWithThrusterLimits) {
  VehicleParams p = testing::RsmParams();
  p.thrusters = LimitedRsmThrusters(0.5);  // tight: saturates, redistributes
  ExpectControllerStepsAllocationFree(std::make_shared<const VehicleModel>(p), true);
}

void ExpectSimulatorAllocationFree(std::shared_ptr<const VehicleModel> model,
                                   bool expect_saturation) {
  const auto scan = testing::PaperScan();
  HandyController controller(model, testing::PaperControllerParams(testing::RollCompensation()));
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
  sc.duration = 10.0;  // 1000 steps
  Simulator sim(*model, controller, *scan, sc);
  ASSERT_EQ(sim.num_steps(), 1000);
  // Simulator::Step, 1000 times.
  Sample s;
  int saturated = 0;
  long counted = 0;
  SimulationStatus st = SimulationStatus::kRunning;
  {
    AllocationWindow w;
    for (int k = 0; k < 1000 && st == SimulationStatus::kRunning; ++k) {
      st = sim.Step(&s);
      saturated += s.control.saturated ? 1 : 0;
    }
    counted = w.count();
  }
  EXPECT_EQ(st, SimulationStatus::kFinished) << sim.message();
  EXPECT_EQ(counted, 0);
  if (expect_saturation) {
    EXPECT_GT(saturated, 0);
  }
  // Simulator::Run with a reserved log.
  sim.Reset();
  std::vector<Sample> log;
  log.reserve(1001);
  {
    AllocationWindow w;
    st = sim.Run(&log);
    counted = w.count();
  }
  EXPECT_EQ(st, SimulationStatus::kFinished) << sim.message();
  EXPECT_EQ(log.size(), 1001u);
  EXPECT_EQ(counted, 0);
}

TEST(NoAllocation, SimulatorStepAndRun) {
  ExpectSimulatorAllocationFree(testing::RsmModel(), false);
}

TEST(NoAllocation, SimulatorStepAndRunWithThrusterLimits) {
  VehicleParams p = testing::RsmParams();
  p.thrusters = LimitedRsmThrusters(2.0);
  ExpectSimulatorAllocationFree(std::make_shared<const VehicleModel>(p), true);
}

}  // namespace
}  // namespace handy
