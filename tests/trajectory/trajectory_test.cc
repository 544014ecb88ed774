// Reference trajectories: the seabed scan of paper section 2.1 / docs/conventions.md section 4
// (geometry, timing, derivatives), the smooth start/stop ramps and the straight line.
#include "handy/trajectory/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/control/handy_controller.h"
#include "handy/sim/simulator.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

// Central differences with h = 1e-4 s: truncation h^2 |eta'''| / 6 ~ 1e-8 * U^3 kappa^2, round-off
// eps |eta| / h ~ 1e-11; 1e-7 covers both with margin.
constexpr double kH = 1e-4;
constexpr double kFdTol = 1e-7;

void ExpectDerivativesMatchFiniteDifferences(const Trajectory& traj,
                                             const std::vector<double>& junctions, int samples) {
  for (int n = 0; n <= samples; ++n) {
    const double t = traj.duration() * n / samples;
    bool near = false;
    for (double tj : junctions) near = near || std::abs(t - tj) < 2.0 * kH;
    if (near || t < kH || t > traj.duration() - kH) continue;
    const Reference r = traj.Evaluate(t), rp = traj.Evaluate(t + kH), rm = traj.Evaluate(t - kH);
    EXPECT_LT(((rp.eta - rm.eta) / (2 * kH) - r.eta_dot).norm(), kFdTol) << "t = " << t;
    EXPECT_LT(((rp.eta_dot - rm.eta_dot) / (2 * kH) - r.eta_ddot).norm(), kFdTol) << "t = " << t;
  }
}

TEST(Trajectory, SeabedScanLengthAndDuration) {
  const auto scan = testing::PaperScan();
  EXPECT_NEAR(scan->path().length(), 30.0 + 2.0 * kPi * 1.5, 1e-12);
  EXPECT_NEAR(scan->duration(), (30.0 + 3.0 * kPi) / 0.25, 1e-12);
  EXPECT_NEAR(scan->duration(), 157.70, 0.005);
  EXPECT_EQ(scan->path().segments().size(), 5u);  // rail, turn, rail, turn, rail
  // 15,770 steps at 0.01 s.
  const auto model = testing::RsmModel();
  HandyController controller(model, testing::PaperControllerParams(testing::RollCompensation()));
  Simulator sim(*model, controller, *scan, testing::PaperStart());
  EXPECT_EQ(sim.num_steps(), 15770);
}

TEST(Trajectory, SeabedScanRailsAndTurnsLandWhereExpected) {
  const auto scan = testing::PaperScan();
  const Path& path = scan->path();
  const auto at = [&](double s) { return path.At(s); };
  const double turn = kPi * 1.5;
  // First rail along +x from the origin, heading 0.
  EXPECT_LT((at(5.0).position - Vector2(5.0, 0.0)).norm(), 1e-12);
  EXPECT_NEAR(at(5.0).heading, 0.0, 1e-15);
  // First turn to starboard (positive yaw rate, y grows): its apex at (11.5, 1.5), heading pi/2.
  EXPECT_GT(at(10.0 + turn / 2).curvature, 0.0);
  EXPECT_LT((at(10.0 + turn / 2).position - Vector2(11.5, 1.5)).norm(), 1e-12);
  EXPECT_NEAR(at(10.0 + turn / 2).heading, kPi / 2, 1e-12);
  // Second rail at y = 3, heading pi, from x = 10 back to 0.
  EXPECT_LT((at(10.0 + turn + 5.0).position - Vector2(5.0, 3.0)).norm(), 1e-12);
  EXPECT_NEAR(at(10.0 + turn + 5.0).heading, kPi, 1e-12);
  // Second turn to port (negative yaw rate) at x < 0, apex (-1.5, 4.5).
  EXPECT_LT(at(20.0 + 1.5 * turn).curvature, 0.0);
  EXPECT_LT((at(20.0 + 1.5 * turn).position - Vector2(-1.5, 4.5)).norm(), 1e-12);
  // Third rail at y = 6, heading back to 0 (unwrapped: 0 -> pi -> 0), ending at (10, 6).
  EXPECT_LT((at(20.0 + 2 * turn + 5.0).position - Vector2(5.0, 6.0)).norm(), 1e-12);
  EXPECT_NEAR(at(20.0 + 2 * turn + 5.0).heading, 0.0, 1e-12);
  EXPECT_LT((at(path.length()).position - Vector2(10.0, 6.0)).norm(), 1e-12);
  // The reference itself: depth 2 m, roll and pitch zero, yaw tangent, at the times the
  // junctions predict.
  const std::vector<double> tj = testing::PaperScanJunctions();
  EXPECT_NEAR(tj[1], 58.85, 0.005);
  EXPECT_NEAR(tj[2], 98.85, 0.005);
  EXPECT_NEAR(tj[3], 117.70, 0.005);
  const Reference mid2 = scan->Evaluate((tj[1] + tj[2]) / 2);
  EXPECT_LT((mid2.eta - (Vector6() << 5.0, 3.0, 2.0, 0.0, 0.0, kPi).finished()).norm(), 1e-10);
  EXPECT_NEAR(mid2.eta_dot(0), -0.25, 1e-12);  // moving back along -x at U
  EXPECT_EQ(mid2.segment, 2);
}

TEST(Trajectory, SeabedScanDerivativesMatchFiniteDifferences) {
  const auto scan = testing::PaperScan();
  ExpectDerivativesMatchFiniteDifferences(*scan, testing::PaperScanJunctions(), 3000);
  // In a turn the reference has speed U and yaw rate ±U/R, centripetal acceleration U^2/R.
  const Reference r = scan->Evaluate(50.0);
  EXPECT_NEAR(r.eta_dot.head<2>().norm(), 0.25, 1e-12);
  EXPECT_NEAR(r.eta_dot(5), 0.25 / 1.5, 1e-12);
  EXPECT_NEAR(r.eta_ddot.head<2>().norm(), 0.25 * 0.25 / 1.5, 1e-12);
}

TEST(Trajectory, SeabedScanIsContinuousAtJunctions) {
  const auto scan = testing::PaperScan();
  const double d = 1e-9;
  for (double tj : testing::PaperScanJunctions()) {
    const Reference a = scan->Evaluate(tj - d), b = scan->Evaluate(tj + d);
    EXPECT_LT((b.eta - a.eta).norm(), 1e-8) << "t = " << tj;              // position and yaw
    EXPECT_LT((b.eta_dot.head<3>() - a.eta_dot.head<3>()).norm(), 1e-8);  // velocity
    // The yaw rate jumps by U/R (plain semicircles; docs/conventions.md section 4).
    EXPECT_NEAR(std::abs(b.eta_dot(5) - a.eta_dot(5)), 0.25 / 1.5, 1e-9) << "t = " << tj;
  }
}

TEST(Trajectory, RampStartsAndStopsAtRest) {
  SeabedScanParams p;
  p.ramp_time = 10.0;
  const auto scan = MakeSeabedScan(p);
  const double L = 30.0 + 3.0 * kPi;
  EXPECT_NEAR(scan->duration(), L / 0.25 + 10.0, 1e-12);
  EXPECT_LT(scan->Evaluate(0.0).eta_dot.norm(), 1e-15);
  EXPECT_LT(scan->Evaluate(scan->duration()).eta_dot.norm(), 1e-15);
  EXPECT_LT(scan->Evaluate(0.0).eta_ddot.norm(), 1e-15);
  EXPECT_LT((scan->Evaluate(scan->duration()).eta.head<2>() - Vector2(10.0, 6.0)).norm(), 1e-12);
  // Holds the end afterwards.
  EXPECT_LT((scan->Evaluate(scan->duration() + 5.0).eta.head<2>() - Vector2(10.0, 6.0)).norm(),
            1e-12);
  double s, sd, sdd;
  scan->ArcLength(5.0, &s, &sd, &sdd);
  EXPECT_GT(sd, 0.0);
  EXPECT_LT(sd, 0.25);
  // Full speed between the ramps, and the ramps join it smoothly (C2 in arc length).
  scan->ArcLength(10.0 - 1e-9, &s, &sd, &sdd);
  double s2, sd2, sdd2;
  scan->ArcLength(10.0 + 1e-9, &s2, &sd2, &sdd2);
  EXPECT_NEAR(s, s2, 1e-8);
  EXPECT_NEAR(sd, sd2, 1e-8);
  EXPECT_NEAR(sdd, sdd2, 1e-7);
  EXPECT_NEAR(sd2, 0.25, 1e-8);
  // Junction times move by half the ramp (the ramp covers U Ta / 2 in Ta); the ramp ends are
  // only C2 (sigma''' jumps), so keep the finite differences off them too.
  std::vector<double> junctions = {10.0, scan->duration() - 10.0};
  for (double tj : testing::PaperScanJunctions()) junctions.push_back(tj + 5.0);
  ExpectDerivativesMatchFiniteDifferences(*scan, junctions, 3000);
}

TEST(Trajectory, StraightLine) {
  StraightLineParams p;
  p.length = 20.0;
  p.heading = 0.6;
  p.start = Vector2(1.0, -2.0);
  p.depth = 3.0;
  const auto line = MakeStraightLine(p);
  EXPECT_NEAR(line->duration(), 80.0, 1e-12);
  for (double t : {0.0, 13.7, 40.0, 79.9}) {
    const Reference r = line->Evaluate(t);
    const Vector2 expected = p.start + 0.25 * t * Vector2(std::cos(0.6), std::sin(0.6));
    EXPECT_LT((r.eta.head<2>() - expected).norm(), 1e-12);
    EXPECT_EQ(r.eta(2), 3.0);
    EXPECT_EQ(r.eta(5), 0.6);
    EXPECT_EQ(r.eta(3), 0.0);
    EXPECT_EQ(r.eta(4), 0.0);
    EXPECT_LT(r.eta_ddot.norm(), 1e-15);
    EXPECT_NEAR(r.eta_dot.head<2>().norm(), 0.25, 1e-15);
  }
  // A constant-speed reference carries on along the final tangent after the end.
  const Reference after = line->Evaluate(90.0);
  EXPECT_LT((after.eta.head<2>() - (p.start + 22.5 * Vector2(std::cos(0.6), std::sin(0.6)))).norm(),
            1e-12);
  EXPECT_NEAR(after.eta_dot.head<2>().norm(), 0.25, 1e-15);
}

TEST(Trajectory, BadParametersAreRejected) {
  StraightLineParams p;
  p.speed = 0.0;
  try {
    MakeStraightLine(p);
    ADD_FAILURE() << "zero speed accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "speed");
  }
  SeabedScanParams s;
  s.turn_radius = -1.0;
  EXPECT_THROW(MakeSeabedScan(s), ConfigError);
  s = SeabedScanParams{};
  s.ramp_time = 1000.0;  // ramps longer than the path
  EXPECT_THROW(MakeSeabedScan(s), ConfigError);
}

}  // namespace
}  // namespace handy
