// handy solutions / handy check on the shipped vehicles, and the scenario keys
// controller.solution: auto and controller.kind: open_loop, through the CLI (each run in a
// temporary folder of its own, removed afterwards).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "testing/cli.h"
#include "testing/csv.h"

namespace {

using handy::testing::ReadFile;
using handy::testing::TempDir;

struct Result {
  int exit_code = -1;
  std::string out;  // stdout and stderr
};

/// `handy ARGS...` (no shell: each argument as given).
Result Cli(const std::vector<std::string>& args) {
  const handy::testing::CliResult r = handy::testing::RunCli(args);
  return {r.exit_code, r.out + r.err};
}

std::string V(const char* f) { return std::string(HANDY_SOURCE_DIR) + "/vehicles/" + f; }
std::string S(const char* f) { return std::string(HANDY_SOURCE_DIR) + "/scenarios/" + f; }

using Csv = handy::testing::NumericCsv;
using handy::testing::ReadNumericCsv;

TEST(VehiclesCli, SolutionsRsmListsHpAndHr) {
  const Result r =
      Cli({"solutions", V("rsm.yaml"), "--task", "surge,sway,heave,yaw", "--point", "0.2,0,0.2"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("2 solutions:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solution 'roll': sway by roll (lever e_z = 0.2 m)"), std::string::npos);
  EXPECT_NE(r.out.find("solution 'yaw': sway by yaw (lever e_x = 0.2 m)"), std::string::npos);
}

TEST(VehiclesCli, SolutionsBlueRov2NeedsNone) {
  const Result r = Cli({"solutions", V("bluerov2.yaml")});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("fully actuated for this task, no compensation needed"), std::string::npos)
      << r.out;
}

TEST(VehiclesCli, SolutionsTorpedoNeedsExactH) {
  const Result r = Cli({"solutions", V("torpedo-x4.yaml"), "--point", "0.8,0,0.1"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("solution 'yaw+pitch': sway by yaw (lever e_x = 0.8 m) and heave by pitch"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("0.1 q_c in the surge of E"), std::string::npos) << r.out;
}

TEST(VehiclesCli, CheckFailedVerticalSaysWhatRemains) {
  const Result r = Cli({"check", V("rsm-failed-vertical.yaml"), "--speed", "0.5"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("heave and roll only together: K = -0.2 Z"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("does not apply"), std::string::npos);
  EXPECT_NE(r.out.find("no valid solution"), std::string::npos);
  EXPECT_NE(r.out.find("  - surge, sway (solution: yaw)"), std::string::npos);
  EXPECT_NE(r.out.find("  - surge, yaw (solution: none)"), std::string::npos);
  EXPECT_NE(r.out.find("warning: pitch is not actuated and not statically stable at 0.5 m/s"),
            std::string::npos);
  EXPECT_NE(r.out.find("above 0.368 m/s"), std::string::npos);
}

TEST(VehiclesCli, CheckRsmAtPaperSpeedHasNoWarning) {
  const Result r = Cli({"check", V("rsm.yaml"), "--speed", "0.25"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("no warnings"), std::string::npos) << r.out;
  const Result lever = Cli({"check", V("rsm.yaml"), "--point", "0.2,0,0.02"});
  EXPECT_NE(lever.out.find("warning: solution 'roll': roll compensates sway through the lever arm "
                           "e_z = 0.02 m"),
            std::string::npos)
      << lever.out;
}

TEST(VehiclesCli, BadInputExitsTwo) {
  EXPECT_EQ(Cli({"check", V("nope.yaml")}).exit_code, 2);
  const Result task = Cli({"solutions", V("rsm.yaml"), "--task", "surge,swy"});
  EXPECT_EQ(task.exit_code, 2);
  EXPECT_NE(task.out.find("--task: unknown DOF 'swy'"), std::string::npos) << task.out;
  EXPECT_EQ(Cli({"solutions", V("rsm.yaml"), "--point", "0.2,0"}).exit_code, 2);
}

TEST(VehiclesCli, ScenarioSolutionAutoSaysWhich) {
  // The summary says which and why, once; metrics.json and scenario.yaml record the solution
  // picked (not "auto"), so the resolved scenario runs the same solution again.
  const TempDir tmp;
  const std::string dir = tmp / "auto";
  const Result r = Cli({"run", S("paper-hp.yaml"), "--set", "controller.solution=auto", "--set",
                        "simulation.duration=2", "-o", dir});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const std::string why = "auto picked 'roll' (2 valid: 'roll' and 'yaw'";
  const size_t at = r.out.find(why);
  EXPECT_NE(at, std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(why, at + 1), std::string::npos) << "said twice:\n" << r.out;
  EXPECT_NE(r.out.find("solution roll)"), std::string::npos) << r.out;
  const std::string metrics = ReadFile(dir + "/metrics.json");
  EXPECT_NE(metrics.find("\"solution\": \"roll\""), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"solution_choice\": \"" + why), std::string::npos) << metrics;
  EXPECT_NE(ReadFile(dir + "/scenario.yaml").find("solution: roll"), std::string::npos);
  const Result none = Cli({"run", S("rsm-failed-vertical-sway.yaml"), "--set",
                           "controller.task=[surge,sway,heave,yaw]", "--set",
                           "controller.solution=auto", "-q", "-o", tmp / "none"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(tmp / "none")) << "a refused run wrote its folder";
  EXPECT_NE(none.out.find("controller.solution: no valid solution"), std::string::npos) << none.out;
  EXPECT_NE(none.out.find("heave cannot be compensated"), std::string::npos) << none.out;
}

TEST(VehiclesCli, UnusableNamedSolutionListsTheValidOnes) {
  // The torpedo has no roll thruster: roll cannot compensate (rule 2); yaw+pitch can.
  const TempDir tmp;
  const Result r = Cli({"run", S("torpedo-x4-yaw-pitch.yaml"), "--set", "controller.solution=roll",
                        "-q", "-o", tmp / "roll"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(tmp / "roll"));
  EXPECT_NE(r.out.find("roll cannot compensate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rule 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("valid for this vehicle, task and tracking point: 'yaw+pitch'"),
            std::string::npos)
      << r.out;
}

TEST(VehiclesCli, OpenLoopScenario) {
  // The steps' forces are applied from their time on (zero-order hold at 0.01 s), tau = B u
  // with RSM's B of eq. (10), and they move the vehicle: forward, and up less than buoyancy
  // alone would (T3 + T4 push down against B - W = 6.09 N).
  const TempDir tmp;
  const Result r = Cli({"run", S("paper-hp.yaml"), "--set",
                        "controller={kind: open_loop, steps: [{t: 0, forces: [1, 1, 0, 0]},"
                        " {t: 1, forces: [2, 2, 1, 1]}]}",
                        "--set", "simulation.duration=2", "-q", "-o", tmp / "ol"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Csv csv = ReadNumericCsv(tmp / "ol/timeseries.csv");
  const std::vector<double> t = csv.Column("t");
  ASSERT_EQ(t.size(), 201u);
  const double R = 0.2;                        // Table 1's thruster lever
  for (size_t k = 0; k + 1 < t.size(); ++k) {  // the last sample's control is not applied
    const double F[4] = {t[k] < 1.0 - 1e-9 ? 1.0 : 2.0, t[k] < 1.0 - 1e-9 ? 1.0 : 2.0,
                         t[k] < 1.0 - 1e-9 ? 0.0 : 1.0, t[k] < 1.0 - 1e-9 ? 0.0 : 1.0};
    const char* names[4] = {"F_T1", "F_T2", "F_T3", "F_T4"};
    for (int i = 0; i < 4; ++i) ASSERT_EQ(csv.Column(names[i])[k], F[i]) << "t = " << t[k];
    ASSERT_NEAR(csv.Column("tau_X")[k], F[0] + F[1], 1e-12) << "t = " << t[k];
    ASSERT_NEAR(csv.Column("tau_Z")[k], F[2] + F[3], 1e-12);
    ASSERT_NEAR(csv.Column("tau_K")[k], -R * F[2] + R * F[3], 1e-12);
    ASSERT_NEAR(csv.Column("tau_N")[k], R * F[0] - R * F[1], 1e-12);
    ASSERT_EQ(csv.Column("tau_Y")[k], 0.0);
    ASSERT_EQ(csv.Column("tau_M")[k], 0.0);
  }
  const std::vector<double> x = csv.Column("x"), u = csv.Column("u");
  EXPECT_GT(x.back() - x.front(), 0.25);  // started at 0.25 m/s and pushed forward
  EXPECT_GT(u[150], u[90]);               // the second step pushes harder
  const Result bad =
      Cli({"run", S("paper-hp.yaml"), "--set", "controller={kind: open_loop, forces: [1, 1, 0]}",
           "-q", "-o", tmp / "ol2"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("controller.forces: expected 4 forces"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(tmp / "ol2"));
}

}  // namespace
