// The reconfiguring controller (control/reconfiguring_controller.h) on RSM losing T4: the plan
// built at setup (the reduced tasks best first, or the task's solutions when some remain), the
// nominal controller bit for bit before the switch, the allocation on the remaining thrusters
// with the stuck wrench subtracted (eq. 11 on the reduced B), the bumpless offset (continuous
// commands at the switch, then exp(-t / transition) exactly), the integral carried on the DOFs
// controlled before and after (or reset), Reset, no allocation across the switch, bad input.
#include "handy/control/reconfiguring_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "handy/common/error.h"
#include "testing/allocation_counter.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::kHeave;
using testing::kRoll;
using testing::kSurge;
using testing::kSway;
using testing::kYaw;
using testing::Mask;

constexpr int kT4 = 3;

ReconfigurationParams Best(double delay = 0.5, double transition = 1.0,
                           IntegralTransfer integral = IntegralTransfer::kCarry) {
  ReconfigurationParams r;
  r.policy = ReconfigurationPolicy::kBest;
  r.detection_delay = delay;
  r.transition = transition;
  r.integral = integral;
  return r;
}

HandyControllerParams PaperHp() {
  return testing::PaperControllerParams(testing::RollCompensation());
}

/// A state near the paper task's at time t (E near the reference, a little off), the same for
/// every controller given the same (t, seed).
ControlInput InputAt(const Trajectory& scan, double t, unsigned seed) {
  testing::Rng rng(seed);
  ControlInput in;
  in.t = t;
  in.ref = scan.Evaluate(t);
  Vector6 eta = in.ref.eta;
  eta(kRoll) = 0.0;
  eta.head<3>() +=
      Vector3{rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05)};
  eta(kRoll) = rng.Uniform(-0.1, 0.1);
  eta(kYaw) += rng.Uniform(-0.1, 0.1);
  in.eta = eta;
  in.nu << 0.25 + rng.Uniform(-0.02, 0.02), rng.Uniform(-0.02, 0.02), rng.Uniform(-0.02, 0.02),
      rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05);
  return in;
}

TEST(ReconfiguringController, PlansTheBestReducedTaskForRsmWithoutT4) {
  ReconfiguringController c(testing::RsmModel(), PaperHp(), {{kT4, 60.0, 0.0}}, Best());
  ASSERT_EQ(c.reconfigurations().size(), 1u);
  const Reconfiguration& r = c.reconfigurations()[0];
  EXPECT_EQ(r.failed, std::vector<int>{kT4});
  EXPECT_DOUBLE_EQ(r.fault_at, 60.0);
  EXPECT_DOUBLE_EQ(r.planned_at, 60.5);
  EXPECT_TRUE(std::isnan(r.t));
  EXPECT_EQ(r.from.task, Mask({kSurge, kSway, kHeave, kYaw}));
  EXPECT_EQ(r.from.freed, Mask({kRoll}));
  // The paper task has no solution without T4 (heave cannot be compensated): reduced tasks,
  // best first, as RankedReducedTasks gives them.
  EXPECT_TRUE(r.reduced);
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].task, Mask({kSurge, kSway}));
  EXPECT_EQ(r.candidates[0].freed, Mask({kYaw}));
  EXPECT_EQ(r.candidates[1].task, Mask({kSurge, kYaw}));
  EXPECT_TRUE(r.candidates[1].freed.isZero());
  EXPECT_EQ(r.to.Describe(), "surge, sway by yaw");
  EXPECT_NE(r.reason.find("T4 stuck at 0 N from 60 s, told at 60.5 s"), std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("heave cannot be compensated"), std::string::npos) << r.reason;
  EXPECT_EQ(c.stage(), 0);
}

// RSM with a second starboard vertical thruster: losing T4 keeps the paper task's solutions,
// H_p before H_r (H_r gives up yaw), with the new B.
TEST(ReconfiguringController, KeepsTheTaskWhenSolutionsRemain) {
  VehicleParams p = testing::RsmParams();
  p.thrusters.push_back({"T5", {0.0, 0.25, 0.0}, {0, 0, 1}});  // beside T4
  ReconfiguringController c(std::make_shared<const VehicleModel>(p), PaperHp(), {{kT4, 10.0, 0.0}},
                            Best(0.0));
  const Reconfiguration& r = c.reconfigurations().at(0);
  EXPECT_FALSE(r.reduced);
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].freed, Mask({kRoll}));
  EXPECT_EQ(r.candidates[1].freed, Mask({kYaw}));
  EXPECT_EQ(r.to.task, Mask({kSurge, kSway, kHeave, kYaw}));
}

TEST(ReconfiguringController, IsTheNominalControllerBitForBitBeforeTheSwitch) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  ReconfiguringController c(model, PaperHp(), {{kT4, 60.0, 0.0}}, Best());
  HandyController h(model, PaperHp());
  for (int k = 0; k < 200; ++k) {
    const ControlInput in = InputAt(*scan, 60.5 - 0.01 * (200 - k), k);  // up to 60.49 s
    ControlOutput a, b;
    c.Step(in, 0.01, &a);
    h.Step(in, 0.01, &b);
    ASSERT_EQ(a.u, b.u) << k;
    ASSERT_EQ(a.tau, b.tau);
    ASSERT_EQ(a.tau_c, b.tau_c);
    ASSERT_EQ(a.nu_c, b.nu_c);
    ASSERT_EQ(c.stage(), 0);
  }
  EXPECT_EQ(c.nominal().integral_state(), h.integral_state());
  EXPECT_TRUE(std::isnan(c.reconfigurations()[0].t));
}

// After the switch (hard: transition 0): u_r = B_r⁺ (tau_c - b_4 F_4) on T1..T3 (eq. 11 on the
// reduced B), T4 commanded at its stuck force, tau = B u; tau_c the reduced task's law.
TEST(ReconfiguringController, AllocatesTheRemainingThrustersWithTheStuckWrench) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  const double F4 = 3.0;
  ReconfiguringController c(model, PaperHp(), {{kT4, 60.0, F4}}, Best(0.5, 0.0));
  VehicleParams reduced = testing::RsmParams();
  reduced.thrusters.pop_back();
  HandyControllerParams p = PaperHp();
  p.task = Mask({kSurge, kSway});
  p.freed_rotations = Mask({kYaw});
  HandyController expected(std::make_shared<const VehicleModel>(reduced), p);
  const ControlInput in = InputAt(*scan, 61.0, 7);
  ControlOutput out;
  c.Step(in, 0.01, &out);
  EXPECT_EQ(c.stage(), 1);
  EXPECT_DOUBLE_EQ(c.reconfigurations()[0].t, 61.0);  // the first instant after 60.5 s
  HandyLawOutput law;
  expected.Law(in, in.Trig(), &law);
  EXPECT_LT((out.tau_c - law.tau_c).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((out.nu_c - law.guidance.nu_c).cwiseAbs().maxCoeff(), 1e-12);
  const Vector6 b4 = model->B().col(kT4);
  const ThrustVector u_r = expected.allocator().B_pinv() * (law.tau_c - b4 * F4);
  ASSERT_EQ(out.u.size(), 4);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(out.u(k), u_r(k), 1e-12) << k;
  EXPECT_EQ(out.u(kT4), F4);
  EXPECT_LT((out.tau - model->B() * out.u).cwiseAbs().maxCoeff(), 1e-12);
  // The stuck force is compensated, not ignored: with F4 = 0 the commands differ by B_r⁺ b_4 F4.
  ReconfiguringController dead(model, PaperHp(), {{kT4, 60.0, 0.0}}, Best(0.5, 0.0));
  ControlOutput d;
  dead.Step(in, 0.01, &d);
  const ThrustVector shift = expected.allocator().B_pinv() * (b4 * F4);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d.u(k) - out.u(k), shift(k), 1e-12) << k;
  EXPECT_GT(shift.cwiseAbs().maxCoeff(), 1.0);  // T3 takes most of it
}

// Bumpless: the first commands after the switch are the ones the thrusters ran (T4 at its stuck
// force), and the offset from the hard switch's commands decays as exp(-(t - t_s) / transition).
TEST(ReconfiguringController, SwitchesBumplesslyWithADecayingOffset) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  const double T = 0.8, dt = 0.01;
  ReconfiguringController soft(model, PaperHp(), {{kT4, 60.0, 0.0}}, Best(0.5, T));
  ReconfiguringController hard(model, PaperHp(), {{kT4, 60.0, 0.0}}, Best(0.5, 0.0));
  ControlOutput a, b;
  const ControlInput before = InputAt(*scan, 60.49, 1);
  soft.Step(before, dt, &a);
  hard.Step(before, dt, &b);
  ASSERT_EQ(a.u, b.u);
  const ThrustVector last = a.u;
  ThrustVector delta;
  double jump_hard = 0.0;
  for (int k = 0; k < 300; ++k) {
    const ControlInput in = InputAt(*scan, 60.5 + dt * k, 100 + k);
    soft.Step(in, dt, &a);
    hard.Step(in, dt, &b);
    ASSERT_EQ(soft.stage(), 1);
    EXPECT_EQ(a.u(kT4), 0.0);
    if (k == 0) {
      for (int i = 0; i < 3; ++i) EXPECT_EQ(a.u(i), last(i)) << i;  // no jump at all
      delta = (a.u - b.u).head(3);
      jump_hard = (b.u - last).head(3).cwiseAbs().maxCoeff();
      continue;
    }
    const double w = std::exp(-k * dt / T);
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(a.u(i) - b.u(i), delta(i) * w, 1e-9 * (1.0 + std::abs(delta(i)))) << k;
    }
  }
  // The hard switch jumps (the old allocation gave T3 and T4 half the heave each): the offset
  // is not nothing.
  EXPECT_GT(jump_hard, 0.5);
  EXPECT_GT(delta.cwiseAbs().maxCoeff(), 0.5);
}

// chi of eq. (14b) is carried on the DOFs controlled at E before (H_p: surge, sway, heave,
// yaw) and after (surge, sway), zeroed elsewhere; reset zeroes it.
TEST(ReconfiguringController, CarriesTheIntegralOnTheDofsControlledBeforeAndAfter) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  for (IntegralTransfer transfer : {IntegralTransfer::kCarry, IntegralTransfer::kReset}) {
    ReconfiguringController c(model, PaperHp(), {{kT4, 60.0, 0.0}}, Best(0.5, 1.0, transfer));
    ControlOutput out;
    for (int k = 0; k < 100; ++k) c.Step(InputAt(*scan, 59.0 + 0.01 * k, 3), 0.01, &out);
    const Vector6 chi = c.nominal().integral_state();
    ASSERT_GT(std::abs(chi(kHeave)), 1e-4);  // so that dropping heave and yaw is seen
    ASSERT_GT(std::abs(chi(kYaw)), 1e-4);
    c.Step(InputAt(*scan, 60.5, 4), 0.0, &out);  // the switch, dt = 0: nothing integrated
    ASSERT_EQ(c.stage(), 1);
    const Vector6 expected = transfer == IntegralTransfer::kCarry
                                 ? Vector6(chi.cwiseProduct(Mask({kSurge, kSway})))
                                 : Vector6::Zero();
    EXPECT_EQ(c.active().integral_state(), expected);
    EXPECT_EQ(c.active().guidance().h_E(), Mask({kSurge, kSway}));
  }
}

// Anti-windup after the switch, as the nominal controller's (conditional integration): chi of
// eq. (14b) stays exactly where it is at every step whose commands saturate (the allocation on
// T1..T3 past the limits, or, with a transition, the offset clamped to them), and advances by
// dt e otherwise, e = h_E (eta_d - eta_E) of the reduced task (surge and sway by yaw), taken
// from a controller built on the reduced vehicle; the commands stay within the limits, and one
// at a limit flags the step saturated. The limits are the median of the largest
// command of the same steps without limits, so that about half of them saturate.
TEST(ReconfiguringController, IntegralIsFrozenExactlyWhileSaturatedAfterTheSwitch) {
  const auto scan = testing::PaperScan();
  const double dt = 0.01;
  const int steps = 400, kBefore = 50;
  const auto input = [&](int k) {
    return InputAt(*scan, 60.0 + dt * k, 400 + static_cast<unsigned>(k));
  };
  for (double transition : {0.0, 1.0}) {
    SCOPED_TRACE("transition " + std::to_string(transition));
    std::vector<double> peaks;
    {
      ReconfiguringController free_run(testing::RsmModel(), PaperHp(), {{kT4, 60.0, 0.0}},
                                       Best(0.0, transition));
      ControlOutput out;
      for (int k = -kBefore; k < steps; ++k) {
        free_run.Step(input(k), dt, &out);
        if (k >= 0) peaks.push_back(out.u.head(3).cwiseAbs().maxCoeff());
      }
    }
    std::nth_element(peaks.begin(), peaks.begin() + steps / 2, peaks.end());
    const double limit = peaks[steps / 2];
    VehicleParams vp = testing::RsmParams();
    for (Thruster& t : vp.thrusters) {
      t.min_force = -limit;
      t.max_force = limit;
    }
    VehicleParams reduced = vp;
    reduced.thrusters.pop_back();
    HandyControllerParams p = PaperHp();
    p.task = Mask({kSurge, kSway});
    p.freed_rotations = Mask({kYaw});
    const HandyController reference(std::make_shared<const VehicleModel>(reduced), p);
    ReconfiguringController c(std::make_shared<const VehicleModel>(vp), PaperHp(),
                              {{kT4, 60.0, 0.0}}, Best(0.0, transition));
    ControlOutput out;
    // The nominal controller first, so that the offset starts from the commands it ran.
    for (int k = -kBefore; k <= 0; ++k) c.Step(input(k), dt, &out);  // the switch at k = 0
    ASSERT_EQ(c.stage(), 1);
    int saturated = 0, free = 0, at_limit = 0;
    for (int k = 1; k < steps; ++k) {
      const ControlInput in = input(k);
      const Vector6 before = c.active().integral_state();
      c.Step(in, dt, &out);
      const Vector6 after = c.active().integral_state();
      // Within the limits, and a command at one of them (held there by the allocation, or the
      // offset clamped to it) is a saturated step.
      const double peak = out.u.head(3).cwiseAbs().maxCoeff();
      ASSERT_LE(peak, limit) << "k = " << k;
      if (peak == limit) {
        ++at_limit;
        ASSERT_TRUE(out.saturated) << "k = " << k << ": a command at its limit, not flagged";
      }
      if (out.saturated) {
        ++saturated;
        ASSERT_TRUE(after == before) << "k = " << k << ": chi moved while saturated";
      } else {
        ++free;
        HandyLawOutput law;
        reference.Law(in, in.Trig(), &law);
        const Vector6 expected = before + dt * law.guidance.e;
        ASSERT_LT((after - expected).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + expected.norm()))
            << "k = " << k;
      }
    }
    std::printf(
        "transition %.1f s, limits %.2f N: %d steps saturated (%d with a command at a "
        "limit), %d free\n",
        transition, limit, saturated, at_limit, free);
    EXPECT_GT(saturated, 50);  // both branches ran
    EXPECT_GT(free, 50);
    EXPECT_GT(at_limit, 50);
  }
}

TEST(ReconfiguringController, ResetReturnsToTheControllerAsBuilt) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  ReconfiguringController c(model, PaperHp(), {{kT4, 60.0, 0.0}}, Best(0.0));
  ControlOutput first, out, again;
  c.Step(InputAt(*scan, 59.0, 9), 0.01, &first);
  c.Step(InputAt(*scan, 61.0, 9), 0.01, &out);
  ASSERT_EQ(c.stage(), 1);
  c.Reset();
  EXPECT_EQ(c.stage(), 0);
  EXPECT_TRUE(std::isnan(c.reconfigurations()[0].t));
  EXPECT_TRUE(c.nominal().integral_state().isZero());
  c.Step(InputAt(*scan, 59.0, 9), 0.01, &again);
  EXPECT_EQ(again.u, first.u);
  EXPECT_EQ(c.stage(), 0);
}

TEST(ReconfiguringController, NoAllocationAcrossTheSwitch) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  ReconfiguringController c(model, PaperHp(), {{kT4, 60.0, 2.0}}, Best(0.5, 1.0));
  std::vector<ControlInput> inputs;
  for (int k = 0; k < 200; ++k) inputs.push_back(InputAt(*scan, 59.5 + 0.01 * k, k));
  ControlOutput out;
  long counted = 0;
  {
    testing::AllocationWindow w;
    for (const ControlInput& in : inputs) c.Step(in, 0.01, &out);
    counted = w.count();
  }
  EXPECT_EQ(c.stage(), 1);
  EXPECT_EQ(counted, 0);
}

void ExpectError(const std::vector<ThrusterFailure>& failures, const ReconfigurationParams& r,
                 const std::string& key, const std::string& words) {
  try {
    ReconfiguringController c(testing::RsmModel(), PaperHp(), failures, r);
    ADD_FAILURE() << "no error for " << key;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
  }
}

TEST(ReconfiguringController, BadInputNamesTheKey) {
  ExpectError({{kT4, 60.0, 0.0}}, ReconfigurationParams{}, "reconfiguration.policy",
              "expected best");
  ExpectError({}, Best(), "reconfiguration.policy", "faults: is empty");
  ExpectError({{7, 60.0, 0.0}}, Best(), "faults[0].thruster", "index in [0, 4)");
  ExpectError({{kT4, 60.0, 0.0}, {kT4, 70.0, 1.0}}, Best(), "faults[1].thruster", "T4 fails twice");
  ReconfigurationParams negative = Best();
  negative.detection_delay = -1.0;
  ExpectError({{kT4, 60.0, 0.0}}, negative, "detection_delay", "expected");
  // T4 alone makes heave and roll only together: nothing is actuated on its own.
  ExpectError({{0, 10.0, 0.0}, {1, 20.0, 0.0}, {2, 30.0, 0.0}}, Best(), "faults[2]",
              "cannot be controlled");
  ExpectError({{0, 10.0, 0.0}, {1, 20.0, 0.0}, {2, 30.0, 0.0}, {3, 40.0, 0.0}}, Best(), "faults[2]",
              "cannot be controlled");
}

}  // namespace
}  // namespace handy
