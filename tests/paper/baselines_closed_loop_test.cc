// Closed-loop claims of paper section 5.2 for the baselines on the project's task
// (docs/conventions.md section 4), measured against the Handy controller H_r run here:
// E within 10 cm of the reference in x, y, z over the whole task; peak thrust at most H_r's;
// yaw deflection in the turns within a factor 3 of H_r's. Under a constant current of 0.05 m/s
// at 45 deg to the rails, with integral action on, the error of E falls below 1 cm over the last
// 5 s of each rail after the first.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "handy/control/handy_controller.h"
#include "handy/control/los_controller.h"
#include "handy/control/sliding_mode_controller.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::PaperScan;
using testing::RsmModel;
using testing::RunPaperTask;
using testing::TaskResult;

const Vector3 kCurrent(0.05 * std::cos(kPi / 4.0), 0.05 * std::sin(kPi / 4.0), 0.0);

const PathTrajectory& Scan() {
  static const auto traj = PaperScan();
  return *traj;
}

const TaskResult& HandyR() {
  static const TaskResult r = [] {
    HandyControllerParams p;
    p.freed_rotations(5) = 1.0;  // H_r: yaw compensates sway (the paper's comparison)
    HandyController h(RsmModel(), p);
    return RunPaperTask(h, Scan());
  }();
  return r;
}

std::unique_ptr<Controller> MakeLos(LosIntegral integral) {
  LosParams p;
  p.guidance.integral = integral;
  return std::make_unique<LosController>(RsmModel(), std::make_shared<const Path>(Scan().path()),
                                         p);
}
std::unique_ptr<Controller> MakeSmc() {
  return std::make_unique<SlidingModeController>(RsmModel(), SmcParams{});
}

struct Case {
  const char* name;
  std::unique_ptr<Controller> (*make)();
};
const Case kCases[] = {
    {"LOS", [] { return MakeLos(LosIntegral::kNone); }},
    {"ILOS", [] { return MakeLos(LosIntegral::kIntegral); }},
    {"ALOS", [] { return MakeLos(LosIntegral::kAdaptive); }},
    {"SMC", [] { return MakeSmc(); }},
};

void PrintResult(const char* name, const TaskResult& r) {
  std::printf(
      "%-5s e_max = [%.4f %.4f %.4f] m, e_psi %.2f deg (turns %.2f), roll %.2f deg, "
      "pitch %.2f deg, peak thrust %.3f N, effort %.1f N^2 s, rail ends:",
      name, r.max_e[0], r.max_e[1], r.max_e[2], r.max_e_psi_deg, r.max_e_psi_turns_deg,
      r.max_roll_deg, r.max_pitch_deg, r.peak_thrust, r.effort);
  for (double e : r.rail_end_error) std::printf(" %.4f", e);
  std::printf(" m\n");
}

TEST(BaselinesClosedLoop, PaperTaskAsWellAsHr) {
  const TaskResult& hr = HandyR();
  ASSERT_EQ(hr.status, SimulationStatus::kFinished);
  PrintResult("H_r", hr);
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const auto controller = c.make();
    const TaskResult r = RunPaperTask(*controller, Scan());
    PrintResult(c.name, r);
    ASSERT_EQ(r.status, SimulationStatus::kFinished);
    for (int i = 0; i < 3; ++i) EXPECT_LT(r.max_e[i], 0.10) << "axis " << i;
    EXPECT_LE(r.peak_thrust, hr.peak_thrust);
    EXPECT_LE(r.max_e_psi_turns_deg, 3.0 * hr.max_e_psi_turns_deg);
    EXPECT_GE(r.max_e_psi_turns_deg, hr.max_e_psi_turns_deg / 3.0);
    EXPECT_LT(r.max_roll_deg, 5.0);  // roll is regulated, not used
  }
}

TEST(BaselinesClosedLoop, IntegralActionRemovesTheCurrentOnEachRail) {
  const Case with_integral[] = {kCases[1], kCases[2], kCases[3]};
  for (const Case& c : with_integral) {
    SCOPED_TRACE(c.name);
    const auto controller = c.make();
    const TaskResult r = RunPaperTask(*controller, Scan(), kCurrent);
    PrintResult(c.name, r);
    ASSERT_EQ(r.status, SimulationStatus::kFinished);
    ASSERT_EQ(r.rail_end_error.size(), 2u);
    for (double e : r.rail_end_error) EXPECT_LT(e, 0.01);
  }
}

TEST(BaselinesClosedLoop, ResetRepeatsTheRunExactly) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const auto controller = c.make();
    const TaskResult a = RunPaperTask(*controller, Scan(), kCurrent);
    const TaskResult b = RunPaperTask(*controller, Scan(), kCurrent);  // Simulator resets it
    EXPECT_EQ(a.max_e[1], b.max_e[1]);
    EXPECT_EQ(a.effort, b.effort);
  }
}

}  // namespace
}  // namespace handy
