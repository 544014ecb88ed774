// Reconfiguration after a thruster failure, the whole system (scenarios/rsm-paper-t4-failure.yaml,
// docs/reconfiguration.md): RSM on the paper task with H_p loses T4 at 60 s; told 0.5 s later
// the controller switches to surge and sway of E with yaw compensating sway (the best task
// T1-T3 can do). The run ends with a finite state; the switch is logged in metrics.json and as
// the timeseries' `reconfiguration` column; what remains of the task (the horizontal position
// of E) is tracked within the bounds below; the applied wrench has no jump at the switch beyond
// an ordinary step; it holds with noise, a 50 Hz controller and a longer detection delay;
// without reconfiguration the same failure loses the track; a failure the run
// never reaches leaves the run the nominal one bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "handy/actuation/thrusters.h"
#include "handy/common/angles.h"
#include "handy/io/run.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

const std::string kScenario =
    std::string(HANDY_SOURCE_DIR) + "/scenarios/rsm-paper-t4-failure.yaml";
constexpr double kSwitch = 60.5;  // the fault at 60 s, detection_delay 0.5 s

RunResult RunT4(const std::vector<std::string>& overrides = {}) {
  RunResult r = RunScenario(LoadScenario(kScenario, overrides));
  EXPECT_TRUE(r.finished()) << r.message;
  return r;
}

/// Peak over [t0, t1] of the horizontal error of E, |(e_x, e_y)| (the task left: surge, sway).
double PeakHorizontal(const RunResult& r, double t0, double t1) {
  double peak = 0.0;
  for (const Sample& s : r.samples) {
    if (s.t >= t0 && s.t <= t1) peak = std::max(peak, s.error.head<2>().norm());
  }
  return peak;
}

/// The largest change of the applied wrench B F (the forces the thrusters exert) from one step
/// to the next, over the steps from t0 to t1.
double PeakWrenchStep(const RunResult& r, const ConfigMatrix& B, double t0, double t1) {
  double peak = 0.0;
  for (size_t k = 1; k < r.samples.size(); ++k) {
    const Sample& s = r.samples[k];
    if (s.t < t0 || s.t > t1) continue;
    const Vector6 d = B * (s.force - r.samples[k - 1].force);
    peak = std::max(peak, d.cwiseAbs().maxCoeff());
  }
  return peak;
}

TEST(Reconfiguration, RsmLosingT4KeepsSurgeAndSwayOfE) {
  const RunResult r = RunT4();
  ASSERT_TRUE(r.finished()) << r.message;
  for (const Sample& s : r.samples) {
    ASSERT_TRUE(s.eta.allFinite() && s.nu.allFinite() && s.force.allFinite()) << s.t;
  }
  // The switch: once, at the first control instant at or after 60.5 s, logged.
  ASSERT_EQ(r.reconfigurations.size(), 1u);
  const Reconfiguration& e = r.reconfigurations[0];
  EXPECT_DOUBLE_EQ(e.t, kSwitch);
  EXPECT_TRUE(e.reduced);
  EXPECT_EQ(e.to.Describe(), "surge, sway by yaw");
  std::vector<double> row;
  for (const Sample& s : r.samples) {  // the timeseries' last column
    TimeseriesRow(r, s, &row);
    ASSERT_EQ(row.back(), s.t >= kSwitch ? 1.0 : 0.0) << s.t;
  }
  // T4 is commanded at its stuck force from the switch on.
  for (const Sample& s : r.samples) {
    if (s.t >= kSwitch) {
      ASSERT_EQ(s.control.u(3), 0.0) << s.t;
    }
  }

  // What remains of the task: the horizontal position of E (docs/reconfiguration.md). Before
  // the failure H_p tracks it within 4.1 mm; in the 0.5 s before the controller is told, H_p
  // with T4 dead lets it grow to 44.5 mm. The bounds after the switch are the measured peaks
  // (55.2 mm in the 10 s after it: the vehicle yaws to compensate sway and the bumpless offset
  // decays; 9.6 mm from then to the end, the second turn included) with a margin of 1.5, so that
  // a change of the controller's numbers within rounding passes and a lost track does not.
  const double before = PeakHorizontal(r, 0.0, 60.0);
  const double undetected = PeakHorizontal(r, 60.0, kSwitch);
  const double transient = PeakHorizontal(r, kSwitch, kSwitch + 10.0);
  const double after = PeakHorizontal(r, kSwitch + 10.0, 1e9);
  std::printf(
      "horizontal error of E: before %.4f m, undetected %.4f m, switch + 10 s %.4f m, "
      "then %.4f m\n",
      before, undetected, transient, after);
  EXPECT_LT(before, 0.006);
  EXPECT_LT(undetected, 0.067);
  EXPECT_LT(transient, 0.083);
  EXPECT_LT(after, 0.0145);
  // What the vehicle cannot do any more: heave and roll are made together by T3 alone, so depth
  // is not held (the hull is 6.1 N buoyant: it rises, slower than its free rise of
  // sqrt(6.1 / 156) = 0.2 m/s, T3 pushing against it) and roll is what that leaves.
  double w_peak = 0.0, roll_peak = 0.0;
  for (const Sample& s : r.samples) {
    if (s.t < kSwitch) continue;
    w_peak = std::max(w_peak, std::abs(s.nu(2)));
    roll_peak = std::max(roll_peak, std::abs(s.eta(3)));
  }
  EXPECT_LT(r.samples.back().eta(2), 0.0);  // above its start depth of 2 m by more than 2 m
  EXPECT_LT(w_peak, 0.198);
  EXPECT_LT(roll_peak, 45.0 * kPi / 180.0);
}

// The applied wrench B F has no jump at the switch beyond an ordinary step: at the switch the
// thrusters keep the commands they ran (the change is rounding), and over the 2 s after it no
// step changes the wrench more than the largest step of the nominal run before the failure
// (3.12 N, at the rail/turn junction where the paper's reference has a yaw-rate step; measured:
// 0.49 N). The hard switch (transition 0) jumps by 19.6 N: the offset is what makes it bumpless.
TEST(Reconfiguration, SwitchesBumplessly) {
  const ConfigMatrix B = ConfigurationMatrix(LoadScenario(kScenario).vehicle.params.thrusters);
  const RunResult soft = RunT4();
  const RunResult hard = RunT4({"controller.reconfiguration.transition=0"});
  const double ordinary = PeakWrenchStep(soft, B, 1.0, 59.99);
  const double at_switch = PeakWrenchStep(soft, B, kSwitch - 1e-9, kSwitch + 1e-9);
  const double soft_after = PeakWrenchStep(soft, B, kSwitch, kSwitch + 2.0);
  const double hard_jump = PeakWrenchStep(hard, B, kSwitch, kSwitch + 0.011);
  std::printf(
      "wrench steps: ordinary %.3f N, at the switch %.3g N, 2 s after %.3f N, hard %.3f N\n",
      ordinary, at_switch, soft_after, hard_jump);
  EXPECT_GT(ordinary, 1.0);  // the junction step is in the window
  EXPECT_LT(at_switch, 1e-9);
  EXPECT_LT(soft_after, ordinary);
  EXPECT_GT(hard_jump, 3.0 * ordinary);
  // The hard switch tracks no worse: the offset only shapes the transient.
  EXPECT_LT(PeakHorizontal(hard, kSwitch + 10.0, 1e9), 0.0145);
}

// Less perfect: the controller at 50 Hz on noisy measurements (2 mm, 2 mrad, 2 mm/s, 2 mrad/s),
// told 1 s after the failure. The switch is at the first control instant at or after 61 s; the
// run ends finite and E's horizontal error from 10 s after the switch stays within 1.5 times
// the 10.5 mm measured (seed 3).
TEST(Reconfiguration, HoldsWithNoiseAControllerAt50HzAndALongerDelay) {
  const RunResult r =
      RunT4({"simulation.control_every=2", "sensors={noise: {eta: 0.002, nu: 0.002}, seed: 3}",
             "controller.reconfiguration.detection_delay=1"});
  ASSERT_TRUE(r.finished()) << r.message;
  ASSERT_EQ(r.reconfigurations.size(), 1u);
  EXPECT_DOUBLE_EQ(r.reconfigurations[0].t, 61.0);
  EXPECT_EQ(r.samples.size(), 15771u);  // to the end, 157.70 s
  EXPECT_TRUE(r.logs_measured);
  for (const Sample& s : r.samples) ASSERT_TRUE(s.eta.allFinite() && s.nu.allFinite()) << s.t;
  EXPECT_LT(PeakHorizontal(r, 71.0, 1e9), 0.016);
}

// Without reconfiguration (the controller not told), H_p keeps allocating to the dead T4: the
// track is lost and T3 is driven to thousands of newtons.
TEST(Reconfiguration, WithoutItTheSameFailureLosesTheTrack) {
  const RunResult r = RunT4({"controller.reconfiguration.policy=off"});
  EXPECT_FALSE(r.logs_reconfiguration);
  EXPECT_GT(PeakHorizontal(r, kSwitch + 10.0, 1e9), 0.3);  // measured 0.47 m
  double thrust = 0.0;
  for (const Sample& s : r.samples) thrust = std::max(thrust, s.force.cwiseAbs().maxCoeff());
  EXPECT_GT(thrust, 100.0);  // measured 2588 N
}

// Told of a failure the run never reaches, the controller is the nominal one: the run is the
// run without reconfiguration bit for bit (the extra column aside).
TEST(Reconfiguration, AFailureAfterTheEndChangesNothing) {
  const RunResult told = RunT4({"faults[0].at=1000"});
  const RunResult plain = RunT4({"faults[0].at=1000", "controller.reconfiguration.policy=off"});
  ASSERT_EQ(told.samples.size(), plain.samples.size());
  for (size_t k = 0; k < told.samples.size(); ++k) {
    const Sample &a = told.samples[k], &b = plain.samples[k];
    ASSERT_EQ(a.eta, b.eta) << a.t;
    ASSERT_EQ(a.nu, b.nu) << a.t;
    ASSERT_EQ(a.control.u, b.control.u) << a.t;
    ASSERT_EQ(a.force, b.force) << a.t;
  }
  ASSERT_EQ(told.reconfigurations.size(), 1u);
  EXPECT_TRUE(std::isnan(told.reconfigurations[0].t));
  EXPECT_EQ(MetricsJson(told).find("\"reconfigurations\": []") != std::string::npos, true);
}

// The switch in the run folder: metrics.json's reconfigurations and the timeseries' last column.
TEST(Reconfiguration, IsLoggedInTheRunFolder) {
  const RunResult r = RunT4();
  handy::testing::TempDir dir;
  WriteRunFolder(r, dir.path() / "run", false);
  std::ifstream csv(dir.path() / "run" / "timeseries.csv");
  std::string header, line;
  std::getline(csv, header);
  ASSERT_GE(header.size(), 16u);
  EXPECT_EQ(header.substr(header.size() - 16), ",reconfiguration");
  while (std::getline(csv, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const std::string last = line.substr(line.rfind(',') + 1);
    ASSERT_EQ(last, t >= kSwitch ? "1" : "0") << line;
  }
  const nlohmann::json m =
      nlohmann::json::parse(handy::testing::ReadFile(dir.path() / "run" / "metrics.json"));
  ASSERT_EQ(m["reconfigurations"].size(), 1u);
  const nlohmann::json& e = m["reconfigurations"][0];
  EXPECT_EQ(e["t"], kSwitch);
  EXPECT_EQ(e["failed"], nlohmann::json::array({"T4"}));
  EXPECT_EQ(e["fault_at"], 60.0);
  EXPECT_EQ(e["from"]["task"], "surge, sway, heave, yaw");
  EXPECT_EQ(e["from"]["solution"], "roll");
  EXPECT_EQ(e["to"]["task"], "surge, sway");
  EXPECT_EQ(e["to"]["solution"], "yaw");
  EXPECT_EQ(e["reduced_task"], true);
  EXPECT_EQ(e["candidates"].size(), 2u);
  EXPECT_NE(e["reason"].get<std::string>().find("T4 stuck at 0 N from 60 s, told at 60.5 s"),
            std::string::npos);
}

}  // namespace
}  // namespace handy::io
