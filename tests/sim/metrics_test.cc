// ComputeMetrics on hand-made logs: peaks, RMS, effort with the last control excluded (a
// finished run) or counted (a failed one), attitudes wrapped; the thrust's peak and sum of
// squares, taken in plain loops, equal to Eigen's reductions bit for bit (every thruster count,
// and on the paper task's log).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "handy/common/angles.h"
#include "handy/sim/metrics.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

Sample MakeSample(double t, double ex, double ey, double ez, double epsi, double phi, double u0,
                  double u1) {
  Sample s;
  s.t = t;
  s.eta.setZero();
  s.nu.setZero();
  s.error.setZero();
  s.error << ex, ey, ez, 0, 0, epsi;
  s.eta(3) = phi;
  s.control.u.resize(2);
  s.control.u << u0, u1;
  s.force = s.control.u;  // the thrusters exert what they are commanded
  return s;
}

TEST(Metrics, PeaksRmsEffortAndFinalValues) {
  const double dt = 0.5;
  const std::vector<Sample> log = {MakeSample(0.0, 0.1, -0.2, 0.0, 0.1, 0.2, 1.0, -2.0),
                                   MakeSample(0.5, -0.3, 0.0, 0.4, -0.3, -0.1, 3.0, 0.0),
                                   MakeSample(1.0, 0.0, 0.1, 0.0, 0.05, 2 * kPi - 0.5, 100.0, 0.0)};
  const Metrics m = ComputeMetrics(log, dt);
  EXPECT_EQ(m.steps, 2);
  EXPECT_EQ(m.sim_time_s, 1.0);
  EXPECT_DOUBLE_EQ(m.max_abs_e_x_m, 0.3);
  EXPECT_DOUBLE_EQ(m.max_abs_e_y_m, 0.2);
  EXPECT_DOUBLE_EQ(m.max_abs_e_z_m, 0.4);
  EXPECT_DOUBLE_EQ(m.rms_e_x_m, std::sqrt((0.01 + 0.09) / 3.0));
  EXPECT_DOUBLE_EQ(m.rms_e_y_m, std::sqrt((0.04 + 0.01) / 3.0));
  EXPECT_DOUBLE_EQ(m.max_abs_e_psi_deg, Deg(0.3));
  // 2 pi - 0.5 rad of roll is the attitude -0.5 rad: wrapped, it does not count as 6 rad.
  EXPECT_DOUBLE_EQ(m.max_abs_phi_deg, Deg(0.5));
  // The last control (100 N) is the final state's and was never applied.
  EXPECT_DOUBLE_EQ(m.max_thruster_force_N, 3.0);
  EXPECT_DOUBLE_EQ(m.thrust_effort_N2s, dt * (1.0 + 4.0) + dt * 9.0);
  EXPECT_EQ(m.final_e_y_m, 0.1);
  EXPECT_DOUBLE_EQ(m.final_e_psi_deg, Deg(0.05));
}

TEST(Metrics, AFailedRunCountsTheStepThatDiverged) {
  // The log of a failed run ends with the step it failed on: its 100 N were applied over
  // [1, 1.5) s and drove the divergence, so they count in the peak and the effort.
  const double dt = 0.5;
  const std::vector<Sample> log = {MakeSample(0.0, 0.1, -0.2, 0.0, 0.1, 0.2, 1.0, -2.0),
                                   MakeSample(0.5, -0.3, 0.0, 0.4, -0.3, -0.1, 3.0, 0.0),
                                   MakeSample(1.0, 0.0, 0.1, 0.0, 0.05, 0.3, 100.0, 0.0)};
  const Metrics m = ComputeMetrics(log, dt, 0.0, LastSample::kApplied);
  EXPECT_DOUBLE_EQ(m.max_thruster_force_N, 100.0);
  EXPECT_DOUBLE_EQ(m.thrust_effort_N2s, dt * (1.0 + 4.0) + dt * 9.0 + dt * 1e4);
  EXPECT_DOUBLE_EQ(m.max_abs_e_x_m, 0.3);  // the errors are the same either way
}

TEST(Metrics, AWindowFromSkipsTheStart) {
  // From t = 0.5 s: the first sample (e_y = -0.2, 2 N) no longer counts; the final values and
  // the step count are the whole run's.
  const double dt = 0.5;
  const std::vector<Sample> log = {MakeSample(0.0, 0.1, -0.2, 0.0, 0.1, 0.2, 1.0, -2.0),
                                   MakeSample(0.5, -0.3, 0.0, 0.4, -0.3, -0.1, 3.0, 0.0),
                                   MakeSample(1.0, 0.0, 0.1, 0.0, 0.05, 0.3, 100.0, 0.0)};
  const Metrics m = ComputeMetrics(log, dt, 0.5);
  EXPECT_EQ(m.from_s, 0.5);
  EXPECT_EQ(m.steps, 2);
  EXPECT_DOUBLE_EQ(m.max_abs_e_x_m, 0.3);
  EXPECT_DOUBLE_EQ(m.max_abs_e_y_m, 0.1);
  EXPECT_DOUBLE_EQ(m.rms_e_y_m, std::sqrt(0.01 / 2.0));
  EXPECT_DOUBLE_EQ(m.max_abs_phi_deg, Deg(0.3));
  EXPECT_DOUBLE_EQ(m.max_thruster_force_N, 3.0);
  EXPECT_DOUBLE_EQ(m.thrust_effort_N2s, dt * 9.0);
  EXPECT_EQ(m.final_e_y_m, 0.1);
  // A window from 0 is the whole run.
  const Metrics all = ComputeMetrics(log, dt, 0.0);
  EXPECT_DOUBLE_EQ(all.max_abs_e_y_m, 0.2);
  EXPECT_DOUBLE_EQ(all.max_thruster_force_N, 3.0);
}

// Forces over twelve decades with random signs: a sum of their squares in another order than
// Eigen's differs in its last bits (a changed order fails here, checked).
ThrustVector RandomForces(Eigen::Index n, std::mt19937_64& gen) {
  std::uniform_real_distribution<double> decade(-6.0, 6.0), unit(-1.0, 1.0);
  ThrustVector f(n);
  for (Eigen::Index k = 0; k < n; ++k) f(k) = unit(gen) * std::pow(10.0, decade(gen));
  return f;
}

TEST(Metrics, ThrustPeakAndEffortAreEigensBitForBit) {
  // One applied sample with dt = 1: the effort is its sum of squares itself.
  std::mt19937_64 gen(7);
  for (Eigen::Index n = 1; n <= kMaxThrusters; ++n) {
    for (int trial = 0; trial < 200; ++trial) {
      Sample s = MakeSample(0.0, 0, 0, 0, 0, 0, 0, 0);
      s.force = RandomForces(n, gen);
      MetricsAccumulator acc(1.0, 0.0);
      acc.Add(s);
      const Metrics m = acc.Finish(LastSample::kApplied);
      ASSERT_EQ(m.thrust_effort_N2s, s.force.squaredNorm()) << n << " thrusters, trial " << trial;
      ASSERT_EQ(m.max_thruster_force_N, s.force.cwiseAbs().maxCoeff()) << n << " thrusters";
    }
  }
}

TEST(Metrics, PaperTaskThrustEqualsEigensReductions) {
  // The accumulator on the paper task's log (H_p, 15,770 steps) against the thrust peak and
  // effort written with Eigen's reductions, as the metrics were computed before: the same bits.
  const auto model = testing::RsmModel();
  const testing::ClosedLoopRun run =
      testing::RunHandy(model, testing::PaperControllerParams(testing::RollCompensation()),
                        *testing::PaperScan(), testing::PaperStart());
  ASSERT_EQ(run.status, SimulationStatus::kFinished);
  const double dt = testing::PaperStart().dt;
  double peak = 0.0, effort = 0.0;
  for (size_t i = 0; i + 1 < run.log.size(); ++i) {  // the last sample's control not applied
    peak = std::max(peak, run.log[i].force.cwiseAbs().maxCoeff());
    effort += dt * run.log[i].force.squaredNorm();
  }
  const Metrics m = ComputeMetrics(run.log, dt);
  EXPECT_EQ(m.max_thruster_force_N, peak);
  EXPECT_EQ(m.thrust_effort_N2s, effort);
  EXPECT_GT(effort, 0.0);
  // Each sample's sum of squares itself (one applied sample, dt = 1): a sum in another order
  // can round to the same total over the run, not on every sample.
  for (size_t i = 0; i < run.log.size(); ++i) {
    MetricsAccumulator one(1.0, 0.0);
    one.Add(run.log[i]);
    ASSERT_EQ(one.Finish(LastSample::kApplied).thrust_effort_N2s, run.log[i].force.squaredNorm())
        << "sample " << i;
  }
}

TEST(Metrics, EmptyLogGivesZeros) {
  const Metrics m = ComputeMetrics({}, 0.01);
  EXPECT_EQ(m.steps, 0);
  EXPECT_EQ(m.thrust_effort_N2s, 0.0);
}

}  // namespace
}  // namespace handy
