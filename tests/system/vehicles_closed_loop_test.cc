// Closed loop for every solution of every shipped vehicle on a task it can do:
// bounded, and E tracks within a stated tolerance; where the enumeration finds no solution,
// the tool says why before any simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "handy/common/error.h"

#include "handy/actuation/actuation_analysis.h"
#include "handy/common/angles.h"
#include "handy/control/handy_controller.h"
#include "handy/guidance/solutions.h"
#include "handy/model/stability.h"
#include "handy/sim/simulator.h"
#include "testing/paper_task.h"
#include "testing/shipped_vehicles.h"

namespace handy {
namespace {

using testing::kHeave;
using testing::kPitch;
using testing::kSurge;
using testing::kSway;
using testing::kYaw;
using testing::Mask;

const DofMask kPaperTask = Mask({kSurge, kSway, kHeave, kYaw});

struct Outcome {
  SimulationStatus status;
  std::string message;
  double max_e[3] = {0, 0, 0};  // [m] |e_x|, |e_y|, |e_z| of E
  double max_e_psi_deg = 0, max_roll_deg = 0, max_pitch_deg = 0, max_force = 0;
};

Outcome Simulate(const std::string& file, const DofMask& task, const Vector3& E,
                 const std::string& solution, bool exact_H, const Trajectory& trajectory,
                 double speed, double settle = 0.0, const Vector3& offset = Vector3::Zero()) {
  const auto model = testing::ShippedModel(file);
  const ActuationAnalysis a = AnalyzeActuation(model->B());
  const SolutionSet set = EnumerateSolutions(a, task, E);
  HandyControllerParams p;
  p.tracking_point = E;
  p.task = task;
  p.freed_rotations = SelectSolution(set, solution, "controller.solution", nullptr);
  p.exact_H = exact_H;
  SimulationConfig sc;
  sc.tracking_point = E;
  const Reference r0 = trajectory.Evaluate(0.0);
  sc.eta0 = BodyPoseFromTrackingPoint(r0.eta.head<3>() + offset, Vector3(0, 0, r0.eta(5)), E);
  sc.nu0 << speed, 0, 0, 0, 0, 0;
  const testing::ClosedLoopRun run = testing::RunHandy(model, p, trajectory, sc);
  Outcome o;
  o.status = run.status;
  o.message = run.message;
  for (int i = 0; i < 3; ++i) o.max_e[i] = testing::PeakError(run.log, i, settle);
  o.max_e_psi_deg = Deg(testing::PeakError(run.log, 5, settle));
  o.max_roll_deg = Deg(testing::PeakAbs(run.log, [](const Sample& s) { return s.eta(3); }));
  o.max_pitch_deg = Deg(testing::PeakAbs(run.log, [](const Sample& s) { return s.eta(4); }));
  o.max_force =
      testing::PeakAbs(run.log, [](const Sample& s) { return s.control.u.cwiseAbs().maxCoeff(); });
  std::printf(
      "%-26s %-10s exact_H=%d: status %d, max |e| = %.4f %.4f %.4f m, |e_psi| %.2f deg, "
      "|roll| %.2f deg, |pitch| %.2f deg, |F| %.2f N %s\n",
      file.c_str(), solution.c_str(), exact_H ? 1 : 0, static_cast<int>(o.status), o.max_e[0],
      o.max_e[1], o.max_e[2], o.max_e_psi_deg, o.max_roll_deg, o.max_pitch_deg, o.max_force,
      o.message.c_str());
  return o;
}

using testing::kPaperE;
const Vector3 kTorpedoE(0.8, 0, 0.1);  // bow, just under the hull

// RSM, paper task, seabed scan at 0.25 m/s: both solutions (docs/conventions.md section 4),
// with Algorithm 1 and with the exact H, which coincide for RSM.
TEST(VehiclesClosedLoop, RsmBothSolutionsBothH) {
  const auto scan = testing::PaperScan();
  for (const char* sol : {"roll", "yaw"}) {
    const Outcome a = Simulate("rsm.yaml", kPaperTask, kPaperE, sol, false, *scan, 0.25);
    const Outcome b = Simulate("rsm.yaml", kPaperTask, kPaperE, sol, true, *scan, 0.25);
    ASSERT_EQ(a.status, SimulationStatus::kFinished) << a.message;
    ASSERT_EQ(b.status, SimulationStatus::kFinished) << b.message;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(a.max_e[i], 0.01) << sol;  // stated tolerance: 1 cm at E
      EXPECT_NEAR(a.max_e[i], b.max_e[i], 1e-9) << sol;
    }
  }
}

// BlueROV2, paper task: fully actuated, no compensation (H = diag(h_OB)); pitch, the one
// unactuated DOF, is statically stable at 0.25 m/s (critical 0.3163 m/s, derived below).
TEST(VehiclesClosedLoop, BlueRov2NoCompensation) {
  const auto model = testing::ShippedModel("bluerov2.yaml");
  const StabilityReport st = CheckStaticStability(*model, 0.25, ActuatedDofs(model->B()));
  EXPECT_TRUE(st.warnings.empty());
  // k_pitch(U) = (z_G W - z_B B) - (X_udot - Z_wdot) U^2 (model/stability.h) with the file's
  // von Benzon values: z_G = -0.085 m, W = 13.5 kg 9.82 m/s^2, z_B = -0.095 m, B = 1000 kg/m^3
  // 0.0134 m^3 9.82 m/s^2, X_udot = -6.36 kg, Z_wdot = -18.68 kg: critical U = 0.3163 m/s.
  const double W = 13.5 * 9.82, B = 1000.0 * 0.0134 * 9.82;
  const double U_critical = std::sqrt((-0.085 * W + 0.095 * B) / (-6.36 + 18.68));
  EXPECT_NEAR(st.rotations[1].critical_speed, U_critical, 1e-9);
  EXPECT_NEAR(U_critical, 0.3163, 5e-5);
  const auto scan = testing::PaperScan();
  const Outcome o = Simulate("bluerov2.yaml", kPaperTask, kPaperE, "auto", false, *scan, 0.25);
  ASSERT_EQ(o.status, SimulationStatus::kFinished) << o.message;
  for (int i = 0; i < 3; ++i) EXPECT_LT(o.max_e[i], 0.002);
  EXPECT_LT(o.max_e_psi_deg, 1.0);
  EXPECT_LT(o.max_force, 51.5);
}

// Torpedo, paper task: sway by yaw and heave by pitch at once (exact H; Algorithm 1 is not
// exact). On the scan, and on a straight line from E 0.2 m too deep and 0.2 m to starboard,
// where the heave compensation makes q_c large: Algorithm 1 then leaves e_z q_c in the surge
// of E and the surge error peaks higher than with the exact H.
TEST(VehiclesClosedLoop, TorpedoTwoCompensations) {
  const auto scan = testing::PaperScan();
  const Outcome o =
      Simulate("torpedo-x4.yaml", kPaperTask, kTorpedoE, "yaw+pitch", true, *scan, 0.25);
  ASSERT_EQ(o.status, SimulationStatus::kFinished) << o.message;
  for (int i = 0; i < 3; ++i) EXPECT_LT(o.max_e[i], 0.01);
  EXPECT_LT(o.max_force, 30.0 + 1e-9);

  const auto line = MakeStraightLine(StraightLineParams{});
  const Vector3 off(0, 0.2, 0.2);
  const Outcome ex =
      Simulate("torpedo-x4.yaml", kPaperTask, kTorpedoE, "yaw+pitch", true, *line, 0.25, 0.0, off);
  const Outcome settled =
      Simulate("torpedo-x4.yaml", kPaperTask, kTorpedoE, "yaw+pitch", true, *line, 0.25, 40.0, off);
  ASSERT_EQ(ex.status, SimulationStatus::kFinished) << ex.message;
  for (int i = 0; i < 3; ++i) EXPECT_LT(settled.max_e[i], 0.002) << i;  // converged after 40 s
  const Outcome down_exact = Simulate("torpedo-x4.yaml", kPaperTask, kTorpedoE, "yaw+pitch", true,
                                      *line, 0.25, 0.0, Vector3(0, 0, 0.2));
  const Outcome down_alg1 = Simulate("torpedo-x4.yaml", kPaperTask, kTorpedoE, "yaw+pitch", false,
                                     *line, 0.25, 0.0, Vector3(0, 0, 0.2));
  ASSERT_EQ(down_alg1.status, SimulationStatus::kFinished);
  EXPECT_LT(down_exact.max_e[0], 0.8 * down_alg1.max_e[0]);
}

// Torpedo, the other tasks it can do: heave by pitch alone (task surge, heave, yaw; exact H
// because e_z = 0.1), and sway by yaw alone (task surge, sway, yaw; Algorithm 1 exact).
TEST(VehiclesClosedLoop, TorpedoSingleCompensations) {
  const auto line = MakeStraightLine(StraightLineParams{});
  const Outcome pitch = Simulate("torpedo-x4.yaml", Mask({kSurge, kHeave, kYaw}), kTorpedoE,
                                 "pitch", true, *line, 0.25, 40.0, Vector3(0, 0, 0.2));
  ASSERT_EQ(pitch.status, SimulationStatus::kFinished) << pitch.message;
  EXPECT_LT(pitch.max_e[0], 0.002);
  EXPECT_LT(pitch.max_e[2], 0.002);
  const auto scan = testing::PaperScan();
  const Outcome yaw = Simulate("torpedo-x4.yaml", Mask({kSurge, kSway, kYaw}), kTorpedoE, "yaw",
                               false, *scan, 0.25);
  ASSERT_EQ(yaw.status, SimulationStatus::kFinished) << yaw.message;
  EXPECT_LT(yaw.max_e[0], 0.01);
  EXPECT_LT(yaw.max_e[1], 0.01);
}

// RSM with T4 failed: the paper task is refused beforehand with the reason; the tasks it can
// do run, with the tolerance on the DOFs the task controls. Heave is not controlled and the
// hull is 6.1 N buoyant: check says so before the run (the vehicle rises).
TEST(VehiclesClosedLoop, FailedVerticalRefusesPaperTaskAndRunsWhatItCan) {
  const auto model = testing::ShippedModel("rsm-failed-vertical.yaml");
  const ActuationAnalysis a = AnalyzeActuation(model->B());
  const SolutionSet paper = EnumerateSolutions(a, kPaperTask, kPaperE);
  ASSERT_TRUE(paper.solutions.empty());
  EXPECT_THROW(SelectSolution(paper, "auto", "controller.solution", nullptr), ConfigError);
  const StabilityReport st = CheckStaticStability(*model, 0.25, a.independent);
  bool heave_warning = false;
  for (const auto& w : st.warnings) heave_warning = heave_warning || w.find("heave") == 0;
  EXPECT_TRUE(heave_warning);

  const auto scan = testing::PaperScan();
  const Outcome sway = Simulate("rsm-failed-vertical.yaml", Mask({kSurge, kSway}), kPaperE, "yaw",
                                false, *scan, 0.25);
  ASSERT_EQ(sway.status, SimulationStatus::kFinished) << sway.message;
  EXPECT_LT(sway.max_e[0], 0.03);  // stated tolerance: 3 cm (T3 rolls the hull about 30 deg)
  EXPECT_LT(sway.max_e[1], 0.03);
  EXPECT_GT(sway.max_e[2], 1.0);  // heave is not controlled: the buoyant hull rises
  const auto line = MakeStraightLine(StraightLineParams{});
  const Outcome yaw = Simulate("rsm-failed-vertical.yaml", Mask({kSurge, kYaw}), kPaperE, "none",
                               false, *line, 0.25);
  ASSERT_EQ(yaw.status, SimulationStatus::kFinished) << yaw.message;
  EXPECT_LT(yaw.max_e[0], 0.01);
  EXPECT_LT(yaw.max_e_psi_deg, 1.0);
}

}  // namespace
}  // namespace handy
