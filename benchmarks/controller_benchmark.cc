// Speed of the control step of each controller variant on the same sampled state as
// step_benchmark's BM_ControlStep: HandyController::Step (guidance, inner loop, allocation)
// with each inner loop (control/inner_loop.h) for H_p and H_r, with a bounded compensation
// (guidance/kinematic_guidance.h), and BlendController::Step (two Handy laws, one
// allocation) with each policy, and ReconfiguringController::Step before and after its
// switch (control/reconfiguring_controller.h: RSM without T4, surge and sway by yaw, three
// thrusters and the stuck wrench). Run pinned (taskset -c 1) with repetitions; figures go in
// the notes, tests never assert timings.
#include <benchmark/benchmark.h>

#include "handy/control/blend_controller.h"
#include "handy/control/handy_controller.h"
#include "handy/control/reconfiguring_controller.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

ControlInput SampledState() {
  static const auto traj = MakeSeabedScan({});
  ControlInput in;
  in.t = 45.0;
  in.ref = traj->Evaluate(in.t);
  in.eta << 10.1, 0.4, 1.8, 0.1, 0.02, 0.6;
  in.nu << 0.25, -0.02, 0.01, 0.05, 0.01, 0.16;
  return in;
}

void Loop(benchmark::State& state, Controller& ctl) {
  const ControlInput in = SampledState();
  ControlOutput out;
  for (auto _ : state) {
    ctl.Step(in, 0.01, &out);
    benchmark::DoNotOptimize(out.u.data());
    benchmark::ClobberMemory();
  }
}

void BM_InnerLoopControlStep(benchmark::State& state) {
  HandyControllerParams p;
  p.freed_rotations(state.range(0) == 1 ? 3 : 5) = 1.0;  // 1: H_p (roll), 2: H_r (yaw)
  p.inner_loop = static_cast<InnerLoop>(state.range(1));
  HandyController ctl(testing::RsmModel(), p);
  Loop(state, ctl);
}
// inner_loop: 0 feedback_linearizing, 1 sliding_mode, 2 super_twisting.
BENCHMARK(BM_InnerLoopControlStep)
    ->ArgsProduct({{1, 2}, {0, 1, 2}})
    ->ArgNames({"solution", "inner_loop"})
    ->MinWarmUpTime(0.5);

void BM_BoundedControlStep(benchmark::State& state) {
  HandyControllerParams p;
  p.freed_rotations(3) = 1.0;  // H_p, roll within 20 deg, correction within 0.1 m/s
  p.bounded.angle = 0.349;
  p.bounded.correction_speed = 0.1;
  HandyController ctl(testing::RsmModel(), p);
  Loop(state, ctl);
}
BENCHMARK(BM_BoundedControlStep)->MinWarmUpTime(0.5);

void BM_BlendControlStep(benchmark::State& state) {
  BlendParams b;
  b.policy = static_cast<BlendPolicy>(state.range(0));  // 0: constant 0.5, 1: balance
  BlendController ctl(testing::RsmModel(), HandyControllerParams{}, b);
  Loop(state, ctl);
}
BENCHMARK(BM_BlendControlStep)->Arg(0)->Arg(1)->ArgName("policy")->MinWarmUpTime(0.5);

void BM_ReconfiguringControlStep(benchmark::State& state) {
  HandyControllerParams p;
  p.freed_rotations(3) = 1.0;  // H_p before the switch
  ReconfigurationParams r;
  r.policy = ReconfigurationPolicy::kBest;
  // switched: 0, T4 fails after the sampled instant (the nominal step); 1, before it (the
  // reduced task's step, the bumpless offset decayed after the warm-up).
  const double at = state.range(0) == 0 ? 1000.0 : 0.0;
  ReconfiguringController ctl(testing::RsmModel(), p, {{3, at, 0.0}}, r);
  Loop(state, ctl);
}
BENCHMARK(BM_ReconfiguringControlStep)->Arg(0)->Arg(1)->ArgName("switched")->MinWarmUpTime(0.5);

}  // namespace
}  // namespace handy
