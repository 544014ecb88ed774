// The blend of two Handy controllers (control/blend_controller.h) on the paper task with C1
// junctions and the nominal plant: a constant weight of 1 (0) is H_p (H_r) bit for bit; the
// reference law's constant blends give the front the issue measured; the balance policy
// reaches peak roll <= 10 deg and peak yaw error <= 5 deg with E within 1 cm and no more
// thrust than H_p; the applied wrench stays continuous while the weight moves; the idle
// controller's integral does not wind up; bad parameters name their key.
#include "handy/control/blend_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

struct TaskRun {
  std::vector<Sample> log;
  std::vector<double> weight;       ///< a applied at each step
  std::vector<double> blend_share;  ///< |a_k - a_(k-1)| |tau_c(first) - tau_c(second)|_inf
  double roll_deg = 0.0, yaw_deg = 0.0, e_max = 0.0, thrust = 0.0;
};

/// The paper task (docs/conventions.md section 4) with any controller, step by step so that
/// the blend's weight and the two unblended wrenches can be read before each step.
TaskRun RunTask(Controller& controller, const BlendController* blend = nullptr) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  Simulator sim(*model, controller, *scan, testing::PaperStart());
  TaskRun r;
  r.log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  double a_prev = blend ? blend->weight() : 1.0;
  for (;;) {
    double diff = 0.0;
    if (blend) {
      ControlInput in;
      in.t = sim.time();
      in.eta = sim.state().head<6>();
      in.nu = sim.state().tail<6>();
      in.ref = scan->Evaluate(in.t);
      HandyLawOutput l1, l2;
      blend->first().Law(in, in.Trig(), &l1);
      blend->second().Law(in, in.Trig(), &l2);
      diff = (l1.tau_c - l2.tau_c).cwiseAbs().maxCoeff();
    }
    Sample s;
    const SimulationStatus st = sim.Step(&s);
    r.log.push_back(s);
    if (blend) {
      r.weight.push_back(blend->weight());
      r.blend_share.push_back(std::abs(blend->weight() - a_prev) * diff);
      a_prev = blend->weight();
    }
    if (st != SimulationStatus::kRunning) {
      EXPECT_EQ(st, SimulationStatus::kFinished) << sim.message();
      break;
    }
  }
  EXPECT_EQ(r.log.size(), 15770u);  // every applied control (the final state is not logged)
  for (const Sample& s : r.log) {
    r.roll_deg = std::max(r.roll_deg, std::abs(Deg(s.eta(3))));
    r.yaw_deg = std::max(r.yaw_deg, std::abs(Deg(s.error(5))));
    r.e_max = std::max(r.e_max, s.error.head<3>().cwiseAbs().maxCoeff());
    r.thrust = std::max(r.thrust, s.control.u.cwiseAbs().maxCoeff());
  }
  return r;
}

BlendParams Constant(double a, BlendIntegration integration) {
  BlendParams p;
  p.weight = a;
  p.integration = integration;
  return p;
}

TEST(BlendController, ConstantWeightOneOrZeroIsHpOrHrBitForBit) {
  const auto model = testing::RsmModel();
  for (const BlendIntegration integration :
       {BlendIntegration::kIndependent, BlendIntegration::kWeighted}) {
    for (const auto& [a, freed] : {std::pair{1.0, testing::RollCompensation()},
                                   std::pair{0.0, testing::YawCompensation()}}) {
      HandyController single(model, testing::PaperControllerParams(freed));
      BlendController blend(model, HandyControllerParams{}, Constant(a, integration));
      const TaskRun rs = RunTask(single), rb = RunTask(blend);
      ASSERT_EQ(rs.log.size(), rb.log.size());
      for (size_t k = 0; k < rs.log.size(); ++k) {
        ASSERT_EQ(rs.log[k].eta, rb.log[k].eta) << "a = " << a << ", step " << k;
        ASSERT_EQ(rs.log[k].nu, rb.log[k].nu) << "a = " << a << ", step " << k;
        ASSERT_EQ(rs.log[k].control.u, rb.log[k].control.u) << "a = " << a << ", step " << k;
        ASSERT_EQ(rs.log[k].control.nu_c, rb.log[k].control.nu_c) << "a = " << a;
      }
    }
  }
}

TEST(BlendController, ConstantBlendsReproduceTheReferenceFront) {
  // The measurement of tau_c = a tau_c(H_p) + (1 - a) tau_c(H_r), both integrating
  // fully: (peak roll, peak yaw error) = (11.5, 5.3), (7.9, 8.4), (4.7, 11.4) deg for a = 0.7,
  // 0.5, 0.3; positions within 6 mm; peak thrust between H_r's 3.8 N and H_p's 8.8 N.
  const auto model = testing::RsmModel();
  const double front[3][3] = {{0.7, 11.5, 5.3}, {0.5, 7.9, 8.4}, {0.3, 4.7, 11.4}};
  for (const auto& [a, roll, yaw] : front) {
    BlendController blend(model, HandyControllerParams{},
                          Constant(a, BlendIntegration::kIndependent));
    const TaskRun r = RunTask(blend);
    std::printf("a = %.1f: peak roll %.2f deg, yaw error %.2f deg, |e| %.2f mm, thrust %.2f N\n", a,
                r.roll_deg, r.yaw_deg, 1e3 * r.e_max, r.thrust);
    EXPECT_NEAR(r.roll_deg, roll, 0.2) << a;
    EXPECT_NEAR(r.yaw_deg, yaw, 0.2) << a;
    EXPECT_LT(r.e_max, 0.006) << a;
    EXPECT_GT(r.thrust, 3.8) << a;
    EXPECT_LT(r.thrust, 8.8) << a;
  }
}

TEST(BlendController, BalancePolicyReachesTheGoal) {
  // Goal (peak roll <= 10 deg and peak yaw error <= 5 deg, E within 1 cm, peak thrust no
  // higher than H_p's). Measured: 9.25 deg, 4.63 deg, 3.96 mm, 8.446 N (H_p: 8.553 N).
  const auto model = testing::RsmModel();
  HandyController hp(model, testing::PaperControllerParams(testing::RollCompensation()));
  const double hp_thrust = RunTask(hp).thrust;
  BlendParams p;
  p.policy = BlendPolicy::kBalance;
  BlendController blend(model, HandyControllerParams{}, p);
  const TaskRun r = RunTask(blend, &blend);
  const auto [lo, hi] = std::minmax_element(r.weight.begin(), r.weight.end());
  std::printf(
      "balance: peak roll %.2f deg, yaw error %.2f deg, |e| %.2f mm, thrust %.3f N "
      "(H_p %.3f N), weight in [%.3f, %.3f]\n",
      r.roll_deg, r.yaw_deg, 1e3 * r.e_max, r.thrust, hp_thrust, *lo, *hi);
  EXPECT_LE(r.roll_deg, 10.0);
  EXPECT_LE(r.yaw_deg, 5.0);
  EXPECT_LE(r.e_max, 0.01);
  EXPECT_LE(r.thrust, hp_thrust);
  EXPECT_NEAR(r.roll_deg, 9.25, 0.05);  // pins
  EXPECT_NEAR(r.yaw_deg, 4.63, 0.05);
  // The weight really moves between the two solutions (measured: 0.397 to 1.000).
  EXPECT_LT(*lo, 0.5);
  EXPECT_GT(*hi, 0.99);
}

TEST(BlendController, AppliedWrenchStaysContinuousWhileTheWeightMoves) {
  // What the weight itself adds to a step's change of the wrench is |a_k - a_(k-1)| |tau_c(H_p)
  // - tau_c(H_r)|; with |a_dot| <= weight_rate it stays far below the step changes an
  // ordinary controller makes (H_p alone: the yaw-rate reference jumps at the junctions), and
  // the step changes of the applied wrench stay within those of H_p and H_r. Without the rate
  // bound (weight_rate = inf), the weight jumps with the turn indicator and its share alone is
  // larger than any step of H_p.
  const auto model = testing::RsmModel();
  auto max_step = [](const TaskRun& r) {
    double m = 0.0;
    for (size_t k = 1; k + 1 < r.log.size(); ++k) {
      m = std::max(m, (r.log[k].control.tau - r.log[k - 1].control.tau).cwiseAbs().maxCoeff());
    }
    return m;
  };
  HandyController hp(model, testing::PaperControllerParams(testing::RollCompensation()));
  HandyController hr(model, testing::PaperControllerParams(testing::YawCompensation()));
  const double ordinary = std::max(max_step(RunTask(hp)), max_step(RunTask(hr)));
  BlendParams p;
  p.policy = BlendPolicy::kBalance;
  BlendController bumpless(model, HandyControllerParams{}, p);
  const TaskRun r = RunTask(bumpless, &bumpless);
  const double share = *std::max_element(r.blend_share.begin(), r.blend_share.end());
  p.weight_rate = std::numeric_limits<double>::infinity();
  BlendController abrupt(model, HandyControllerParams{}, p);
  const TaskRun ra = RunTask(abrupt, &abrupt);
  const double share_abrupt = *std::max_element(ra.blend_share.begin(), ra.blend_share.end());
  std::printf(
      "largest step change of the applied wrench: H_p/H_r %.4f, balance %.4f; the "
      "weight's share %.4f (rate-bounded), %.4f (unbounded)\n",
      ordinary, max_step(r), share, share_abrupt);
  // Measured: ordinary 3.128 N (the junctions), balance 3.124, share 0.134 bounded, 2.097
  // unbounded.
  EXPECT_LE(max_step(r), ordinary);
  EXPECT_LT(share, 0.05 * ordinary);
  EXPECT_GT(share_abrupt, 0.5 * ordinary);
  EXPECT_GT(share_abrupt, 10.0 * share);
}

TEST(BlendController, WeightedIntegrationDoesNotWindUpTheIdleController) {
  const auto model = testing::RsmModel();
  BlendController weighted(model, HandyControllerParams{},
                           Constant(1.0, BlendIntegration::kWeighted));
  BlendController independent(model, HandyControllerParams{},
                              Constant(1.0, BlendIntegration::kIndependent));
  RunTask(weighted);
  RunTask(independent);
  // At a = 1 H_r is idle: weighted, its integral never moves; independent, it integrates the
  // roll error H_p makes (up to 18.7 deg) and the other errors.
  EXPECT_EQ(weighted.second().integral_state(), Vector6::Zero());
  EXPECT_GT(independent.second().integral_state().cwiseAbs().maxCoeff(), 0.01);
  EXPECT_EQ(weighted.first().integral_state(), independent.first().integral_state());
}

void ExpectKey(const BlendParams& p, const std::string& key) {
  try {
    BlendController b(testing::RsmModel(), HandyControllerParams{}, p);
    ADD_FAILURE() << "no error for " << key;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
  }
}

TEST(BlendController, BadParametersNameTheKey) {
  BlendParams p;
  p.weight = 1.5;
  ExpectKey(p, "blend.weight");
  p = {};
  p.weight = std::nan("");
  ExpectKey(p, "blend.weight");
  p = {};
  p.weight_rate = 0.0;
  ExpectKey(p, "blend.weight_rate");
  p = {};
  p.second = p.first;
  ExpectKey(p, "blend.second");
  p = {};
  p.second(3) = 1.0;  // roll + yaw: two rotations
  ExpectKey(p, "blend.second");
  p = {};
  p.first(5) = 1.0;  // roll + yaw: two rotations
  ExpectKey(p, "solution");
  p = {};
  p.policy = BlendPolicy::kBalance;
  p.bound_first = 0.0;
  ExpectKey(p, "blend.bound_first_deg");
  p = {};
  p.policy = BlendPolicy::kBalance;
  p.sway_gain = std::numeric_limits<double>::infinity();
  ExpectKey(p, "blend.sway_gain");
}

}  // namespace
}  // namespace handy
