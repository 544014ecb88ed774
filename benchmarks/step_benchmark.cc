// Speed of the hot path (Google Benchmark): the control step, the reference (also with eased
// junctions), one RK4 plant step, one closed-loop step (control + RK4 + checks), and the whole
// 15,770-step paper task without output (also with eased junctions, 16,530 steps). Figures go in
// the notes; tests never assert timings. Each benchmark warms up for 0.5 s first. Pin it to one
// core (taskset -c 1) and compare runs of the whole program: run alone (--benchmark_filter), the
// paper task was seen about 12 % slower than after the other benchmarks, with the same instruction
// count (callgrind), cause not found.
#include <benchmark/benchmark.h>

#include <memory>

#include "handy/control/handy_controller.h"
#include "handy/sim/plant_step.h"
#include "handy/sim/simulator.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

HandyControllerParams PaperParams(int solution) {
  HandyControllerParams p;
  if (solution == 1) p.freed_rotations(3) = 1.0;  // H_p: roll compensates sway
  if (solution == 2) p.freed_rotations(5) = 1.0;  // H_r: yaw compensates sway
  return p;
}

SimulationConfig PaperStart(const HandyControllerParams& p) {
  SimulationConfig sc;
  sc.eta0 = BodyPoseFromTrackingPoint(Vector3(0, 0, 2), Vector3::Zero(), p.tracking_point);
  sc.nu0 << 0.25, 0, 0, 0, 0, 0;
  sc.tracking_point = p.tracking_point;
  return sc;
}

void BM_ControlStep(benchmark::State& state) {
  auto model = testing::RsmModel();
  HandyController ctl(model, PaperParams(static_cast<int>(state.range(0))));
  auto traj = MakeSeabedScan({});
  ControlInput in;
  in.t = 45.0;
  in.ref = traj->Evaluate(in.t);
  in.eta << 10.1, 0.4, 1.8, 0.1, 0.02, 0.6;
  in.nu << 0.25, -0.02, 0.01, 0.05, 0.01, 0.16;
  ControlOutput out;
  for (auto _ : state) {
    ctl.Step(in, 0.01, &out);
    benchmark::DoNotOptimize(out.u.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ControlStep)->Arg(1)->Arg(2)->ArgName("solution")->MinWarmUpTime(0.5);

void BM_ReferenceEvaluate(benchmark::State& state) {
  auto traj = MakeSeabedScan({});
  double t = 0.0;
  for (auto _ : state) {
    Reference r = traj->Evaluate(t);
    benchmark::DoNotOptimize(r);
    t += 0.01;
    if (t > 157.0) t = 0.0;
  }
}
BENCHMARK(BM_ReferenceEvaluate)->MinWarmUpTime(0.5);

SeabedScanParams EasedScan() {
  SeabedScanParams p;
  p.junctions = Junctions::kEased;
  return p;
}

// Eased junctions: in an easement the position is a 7-point Gauss-Legendre rule (7 sincos).
void BM_ReferenceEvaluateEased(benchmark::State& state) {
  auto traj = MakeSeabedScan(EasedScan());
  const bool in_easement = state.range(0) == 1;
  double t = in_easement ? 40.0 : 0.0;
  for (auto _ : state) {
    Reference r = traj->Evaluate(t);
    benchmark::DoNotOptimize(r);
    t += 0.01;
    if (in_easement ? t > 44.0 : t > 165.0) t = in_easement ? 40.0 : 0.0;
  }
}
BENCHMARK(BM_ReferenceEvaluateEased)->Arg(0)->Arg(1)->ArgName("easement_only")->MinWarmUpTime(0.5);

void BM_PlantRk4Step(benchmark::State& state) {
  auto model = testing::RsmModel();
  Vector12 x;
  x << 10.1, 0.4, 1.8, 0.1, 0.02, 0.6, 0.25, -0.02, 0.01, 0.05, 0.01, 0.16;
  Vector6 tau;
  tau << 1.2, 0.0, 6.0, 0.1, 0.0, 0.05;
  const Vector3 vc = Vector3::Zero();
  for (auto _ : state) {
    Vector12 y = PlantRk4Step(*model, x, tau, vc, 0.01);  // the simulator's step, trig included
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK(BM_PlantRk4Step)->MinWarmUpTime(0.5);

// The quaternion plant's RK4 step (simulation.attitude: quaternion) from the same state.
void BM_PlantRk4StepQuaternion(benchmark::State& state) {
  auto model = testing::RsmModel();
  Vector13 x;
  x << 10.1, 0.4, 1.8, QuaternionFromEuler(Vector3(0.1, 0.02, 0.6)), 0.25, -0.02, 0.01, 0.05, 0.01,
      0.16;
  Vector6 tau;
  tau << 1.2, 0.0, 6.0, 0.1, 0.0, 0.05;
  const Vector3 vc = Vector3::Zero();
  for (auto _ : state) {
    Vector13 y = PlantRk4StepQuaternion(*model, x, tau, tau, tau, vc, 0.01);
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK(BM_PlantRk4StepQuaternion)->MinWarmUpTime(0.5);

void BM_ClosedLoopStep(benchmark::State& state) {
  auto model = testing::RsmModel();
  const auto params = PaperParams(static_cast<int>(state.range(0)));
  HandyController ctl(model, params);
  auto traj = MakeSeabedScan({});
  Simulator sim(*model, ctl, *traj, PaperStart(params));
  Sample s;
  for (auto _ : state) {
    if (sim.Step(&s) != SimulationStatus::kRunning) {
      state.PauseTiming();
      sim.Reset();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_ClosedLoopStep)->Arg(1)->Arg(2)->ArgName("solution")->MinWarmUpTime(0.5);

// The same closed-loop step (H_p) with the quaternion plant.
void BM_ClosedLoopStepQuaternionPlant(benchmark::State& state) {
  auto model = testing::RsmModel();
  const auto params = PaperParams(1);
  HandyController ctl(model, params);
  auto traj = MakeSeabedScan({});
  SimulationConfig sc = PaperStart(params);
  sc.attitude = PlantAttitude::kQuaternion;
  Simulator sim(*model, ctl, *traj, sc);
  Sample s;
  for (auto _ : state) {
    if (sim.Step(&s) != SimulationStatus::kRunning) {
      state.PauseTiming();
      sim.Reset();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_ClosedLoopStepQuaternionPlant)->MinWarmUpTime(0.5);

// The closed-loop step with the plant's effects: range 0 nominal (as BM_ClosedLoopStep), 1
// every thruster with a lag of 0.1 s, 2 noise on every DOF of eta and nu, 3 both (the issue's
// bound: at most 1.3x the nominal step of the same run). H_p.
void BM_ClosedLoopStepWithPlantEffects(benchmark::State& state) {
  VehicleParams vp = testing::RsmParams();
  const bool lag = (state.range(0) & 1) != 0, noise = (state.range(0) & 2) != 0;
  if (lag)
    for (Thruster& t : vp.thrusters) t.time_constant = 0.1;
  auto model = std::make_shared<const VehicleModel>(vp);
  const auto params = PaperParams(1);
  HandyController ctl(model, params);
  auto traj = MakeSeabedScan({});
  SimulationConfig sc = PaperStart(params);
  if (noise) {
    sc.sensors.eta_sigma << 0.01, 0.01, 0.01, 0.002, 0.002, 0.002;
    sc.sensors.nu_sigma << 0.005, 0.005, 0.005, 0.001, 0.001, 0.001;
  }
  Simulator sim(*model, ctl, *traj, sc);
  Sample s;
  for (auto _ : state) {
    if (sim.Step(&s) != SimulationStatus::kRunning) {
      state.PauseTiming();
      sim.Reset();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_ClosedLoopStepWithPlantEffects)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->ArgName("effects")
    ->MinWarmUpTime(0.5);

// The whole paper task with `scan`'s junctions, the solution from the benchmark's argument.
void RunPaperTask(benchmark::State& state, const SeabedScanParams& scan) {
  auto model = testing::RsmModel();
  const auto params = PaperParams(static_cast<int>(state.range(0)));
  HandyController ctl(model, params);
  auto traj = MakeSeabedScan(scan);
  Simulator sim(*model, ctl, *traj, PaperStart(params));
  for (auto _ : state) {
    sim.Reset();
    const SimulationStatus st = sim.Run(nullptr);
    if (st != SimulationStatus::kFinished) state.SkipWithError(sim.message().c_str());
    benchmark::DoNotOptimize(sim.state());
  }
  state.counters["steps"] = static_cast<double>(sim.num_steps());
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(sim.num_steps()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_PaperTask(benchmark::State& state) { RunPaperTask(state, {}); }
BENCHMARK(BM_PaperTask)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("solution")
    ->Unit(benchmark::kMillisecond)
    ->MinWarmUpTime(0.5);

// The paper task with eased junctions (16,530 steps).
void BM_PaperTaskEased(benchmark::State& state) { RunPaperTask(state, EasedScan()); }
BENCHMARK(BM_PaperTaskEased)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("solution")
    ->Unit(benchmark::kMillisecond)
    ->MinWarmUpTime(0.5);

}  // namespace
}  // namespace handy
