// The simulation step never touches the heap (fixed-size Eigen in the hot path): 1000 steps of
// Simulator::Step and a whole Simulator::Run with a reserved log, with and without saturated
// thrusters, with the plant's effects (thruster response, faults, noise, delay, a control
// period of several steps) and with the quaternion plant, make no heap call
// (testing/allocation_counter.h counts them), nor a Run streaming its samples into a sink, nor 1500
// steps through an eased junction (positions by quadrature, the LOS projection onto an easement)
// with H_p, LOS and SMC, nor the steps across a reconfiguration after a thruster failure. Each
// controller kind's Step alone is covered by the controller contract (tests/control).
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "handy/control/handy_controller.h"
#include "handy/control/los_controller.h"
#include "handy/control/reconfiguring_controller.h"
#include "handy/control/sliding_mode_controller.h"
#include "handy/sim/simulator.h"
#include "testing/allocation_counter.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

// Keeps the positive controls' allocations observable (not elided by the optimiser).
void* volatile g_sink = nullptr;

TEST(NoAllocation, CounterSeesAllocations) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  long counted = 0;
  {
    testing::AllocationWindow w;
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

/// A sink that allocates nothing: the times of the samples it is given, in a fixed array.
struct StreamedTimes final : SampleSink {
  void Put(const Sample& s) noexcept override {
    if (n < 1001) t[n] = s.t;
    ++n;
  }
  double t[1001] = {};
  long n = 0;
};

void ExpectSimulatorAllocationFree(
    std::shared_ptr<const VehicleModel> model, bool expect_saturation,
    const SimulationConfig& config = testing::PaperStart(Vector3(0.0, 0.05, 2.0))) {
  const auto scan = testing::PaperScan();
  HandyController controller(model, testing::PaperControllerParams(testing::RollCompensation()));
  SimulationConfig sc = config;
  sc.duration = 10.0;  // 1000 steps
  Simulator sim(*model, controller, *scan, sc);
  ASSERT_EQ(sim.num_steps(), 1000);
  // Simulator::Step, 1000 times.
  Sample s;
  int saturated = 0;
  long counted = 0;
  SimulationStatus st = SimulationStatus::kRunning;
  {
    testing::AllocationWindow w;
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
    testing::AllocationWindow w;
    st = sim.Run(&log);
    counted = w.count();
  }
  EXPECT_EQ(st, SimulationStatus::kFinished) << sim.message();
  EXPECT_EQ(log.size(), 1001u);
  EXPECT_EQ(counted, 0);
  // Simulator::Run streaming into a sink (a run folder's timeseries written as it goes): the
  // run itself makes no heap call; the sink here keeps the samples' times in place.
  sim.Reset();
  StreamedTimes sink;
  {
    testing::AllocationWindow w;
    st = sim.Run(sink);
    counted = w.count();
  }
  EXPECT_EQ(st, SimulationStatus::kFinished) << sim.message();
  EXPECT_EQ(sink.n, 1001);
  EXPECT_EQ(sink.t[1000], log.back().t);
  EXPECT_EQ(counted, 0);
}

TEST(NoAllocation, SimulatorStepAndRun) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  ExpectSimulatorAllocationFree(testing::RsmModel(), false);
}

TEST(NoAllocation, SimulatorStepAndRunWithThrusterLimits) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  VehicleParams p = testing::RsmParams();
  p.thrusters = LimitedRsmThrusters(2.0);
  ExpectSimulatorAllocationFree(std::make_shared<const VehicleModel>(p), true);
}

TEST(NoAllocation, SimulatorStepThroughEasedJunctions) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  SeabedScanParams p;
  p.junctions = Junctions::kEased;
  const std::shared_ptr<const PathTrajectory> scan = MakeSeabedScan(p);
  const auto model = testing::RsmModel();
  const auto path = std::make_shared<const Path>(scan->path());
  HandyController hp(model, testing::PaperControllerParams(testing::RollCompensation()));
  LosController los(model, path, LosParams{});
  SlidingModeController smc(model, SmcParams{});
  for (Controller* controller : std::initializer_list<Controller*>{&hp, &los, &smc}) {
    SimulationConfig sc = testing::PaperStart();
    sc.duration = 60.0;
    sc.tracking_point = testing::kPaperE;
    Simulator sim(*model, *controller, *scan, sc);
    Sample s;
    for (int k = 0; k < 3900; ++k) {  // to just before the first junction (40 s)
      ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning) << sim.message();
    }
    bool in_easement = false;
    long counted = 0;
    {
      testing::AllocationWindow w;
      for (int k = 0; k < 1500; ++k) {  // the entry easement (40-44 s) and into the arc
        ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning) << sim.message();
        in_easement =
            in_easement || scan->path().segments()[static_cast<size_t>(s.ref.segment)].easement;
      }
      counted = w.count();
    }
    EXPECT_TRUE(in_easement);
    EXPECT_EQ(counted, 0);
  }
}

// The plant apart with every effect on: thruster lag, rate limit and dead band, two faults,
// sensor noise with a delay, and a control period of three plant steps.
TEST(NoAllocation, SimulatorStepAndRunWithThePlantsEffects) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  VehicleParams p = testing::RsmParams();
  p.thrusters = LimitedRsmThrusters(4.0);
  for (Thruster& t : p.thrusters) t.time_constant = 0.05;
  p.thrusters[1].rate_limit = 20.0;
  p.thrusters[2].dead_band = 0.05;
  p.thrusters[3].time_constant = 0.003;  // below dt
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
  sc.plant = std::make_shared<const VehicleModel>(p);
  sc.faults = {{0, 4.0, 0.5}, {2, 6.5, 0.0}};
  sc.sensors.eta_sigma.setConstant(0.001);
  sc.sensors.nu_sigma.setConstant(0.002);
  sc.sensors.delay = 2;
  sc.control_every = 3;
  ExpectSimulatorAllocationFree(std::make_shared<const VehicleModel>(p), true, sc);
}

// The quaternion plant (simulation.attitude: quaternion), with the plant's effects and without.
TEST(NoAllocation, SimulatorStepAndRunWithTheQuaternionPlant) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
  sc.attitude = PlantAttitude::kQuaternion;
  ExpectSimulatorAllocationFree(testing::RsmModel(), false, sc);
  VehicleParams p = testing::RsmParams();
  p.thrusters = LimitedRsmThrusters(4.0);
  for (Thruster& t : p.thrusters) t.time_constant = 0.05;
  sc.plant = std::make_shared<const VehicleModel>(p);
  sc.faults = {{0, 4.0, 0.5}};
  ExpectSimulatorAllocationFree(std::make_shared<const VehicleModel>(p), true, sc);
}

// Reconfiguration after T4's failure (control/reconfiguring_controller.h): the steps across the
// switch at 5.5 s (failure at 5 s, told 0.5 s later), with the bumpless offset decaying, make no
// heap call, in Simulator::Step and in a whole Run with a reserved log.
TEST(NoAllocation, SimulatorStepAndRunAcrossAReconfiguration) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  ReconfigurationParams r;
  r.policy = ReconfigurationPolicy::kBest;
  r.detection_delay = 0.5;
  ReconfiguringController controller(
      model, testing::PaperControllerParams(testing::RollCompensation()), {{3, 5.0, 1.0}}, r);
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
  sc.duration = 10.0;
  sc.faults = {{3, 5.0, 1.0}};
  Simulator sim(*model, controller, *scan, sc);
  Sample s;
  long counted = 0;
  SimulationStatus st = SimulationStatus::kRunning;
  {
    testing::AllocationWindow w;
    while (st == SimulationStatus::kRunning) st = sim.Step(&s);
    counted = w.count();
  }
  EXPECT_EQ(st, SimulationStatus::kFinished) << sim.message();
  EXPECT_EQ(controller.stage(), 1);
  EXPECT_DOUBLE_EQ(controller.reconfigurations()[0].t, 5.5);
  EXPECT_EQ(counted, 0);
  sim.Reset();
  EXPECT_EQ(controller.stage(), 0);
  std::vector<Sample> log;
  log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  {
    testing::AllocationWindow w;
    st = sim.Run(&log);
    counted = w.count();
  }
  EXPECT_EQ(st, SimulationStatus::kFinished) << sim.message();
  EXPECT_EQ(controller.stage(), 1);
  EXPECT_EQ(counted, 0);
}

}  // namespace
}  // namespace handy
