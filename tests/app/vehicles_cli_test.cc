// handy solutions / handy check on the shipped vehicles, and the scenario keys of issue 4
// (controller.solution: auto, controller.kind: open_loop) through the CLI.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

namespace {

struct Result {
  int exit_code = -1;
  std::string out;  // stdout and stderr
};

Result Cli(const std::string& args) {
  const std::string cmd = std::string(HANDY_CLI) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string V(const char* f) { return std::string(HANDY_SOURCE_DIR) + "/vehicles/" + f; }
std::string S(const char* f) { return std::string(HANDY_SOURCE_DIR) + "/scenarios/" + f; }
std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(VehiclesCli, SolutionsRsmListsHpAndHr) {
  const Result r =
      Cli("solutions " + V("rsm.yaml") + " --task surge,sway,heave,yaw --point 0.2,0,0.2");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("2 solutions:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solution 'roll': sway by roll (lever e_z = 0.2 m)"), std::string::npos);
  EXPECT_NE(r.out.find("solution 'yaw': sway by yaw (lever e_x = 0.2 m)"), std::string::npos);
}

TEST(VehiclesCli, SolutionsBlueRov2NeedsNone) {
  const Result r = Cli("solutions " + V("bluerov2.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("fully actuated for this task, no compensation needed"), std::string::npos)
      << r.out;
}

TEST(VehiclesCli, SolutionsTorpedoNeedsExactH) {
  const Result r = Cli("solutions " + V("torpedo-x4.yaml") + " --point 0.8,0,0.1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("solution 'yaw+pitch': sway by yaw (lever e_x = 0.8 m) and heave by pitch"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("0.1 q_c in the surge of E"), std::string::npos) << r.out;
}

TEST(VehiclesCli, CheckFailedVerticalSaysWhatRemains) {
  const Result r = Cli("check " + V("rsm-failed-vertical.yaml") + " --speed 0.5");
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
  const Result r = Cli("check " + V("rsm.yaml") + " --speed 0.25");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("no warnings"), std::string::npos) << r.out;
  const Result lever = Cli("check " + V("rsm.yaml") + " --point 0.2,0,0.02");
  EXPECT_NE(lever.out.find("warning: solution 'roll': roll compensates sway through the lever arm "
                           "e_z = 0.02 m"),
            std::string::npos)
      << lever.out;
}

TEST(VehiclesCli, BadInputExitsTwo) {
  EXPECT_EQ(Cli("check " + V("nope.yaml")).exit_code, 2);
  const Result task = Cli("solutions " + V("rsm.yaml") + " --task surge,swy");
  EXPECT_EQ(task.exit_code, 2);
  EXPECT_NE(task.out.find("--task: unknown DOF 'swy'"), std::string::npos) << task.out;
  EXPECT_EQ(Cli("solutions " + V("rsm.yaml") + " --point 0.2,0").exit_code, 2);
}

TEST(VehiclesCli, ScenarioSolutionAutoSaysWhich) {
  // The summary says which and why, once; metrics.json and scenario.yaml record the solution
  // picked (not "auto"), so the resolved scenario runs the same solution again.
  const std::string dir = "/tmp/handy_vehicles_cli_auto";
  const Result r = Cli("run " + S("paper-hp.yaml") +
                       " --set controller.solution=auto --set simulation.duration=2 -f -o " + dir);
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
  const Result none = Cli("run " + S("rsm-failed-vertical-sway.yaml") +
                          " --set controller.task=[surge,sway,heave,yaw]"
                          " --set controller.solution=auto -q -f -o /tmp/handy_vehicles_cli_none");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.out.find("controller.solution: no valid solution"), std::string::npos) << none.out;
  EXPECT_NE(none.out.find("heave cannot be compensated"), std::string::npos) << none.out;
}

TEST(VehiclesCli, UnusableNamedSolutionListsTheValidOnes) {
  // The torpedo has no roll thruster: roll cannot compensate (rule 2); yaw+pitch can.
  const Result r = Cli("run " + S("torpedo-x4-yaw-pitch.yaml") +
                       " --set controller.solution=roll -q -f -o /tmp/handy_vehicles_cli_roll");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("roll cannot compensate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rule 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("valid for this vehicle, task and tracking point: 'yaw+pitch'"),
            std::string::npos)
      << r.out;
}

TEST(VehiclesCli, OpenLoopScenario) {
  const Result r = Cli("run " + S("paper-hp.yaml") +
                       " --set 'controller={kind: open_loop, steps: [{t: 0, forces: [1, 1, 0, 0]},"
                       " {t: 1, forces: [2, 2, 1, 1]}]}' --set simulation.duration=2 -q -f -o "
                       "/tmp/handy_vehicles_cli_ol");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const Result bad = Cli("run " + S("paper-hp.yaml") +
                         " --set 'controller={kind: open_loop, forces: [1, 1, 0]}' -q -f -o "
                         "/tmp/handy_vehicles_cli_ol2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("controller.forces: expected 4 forces"), std::string::npos) << bad.out;
}

}  // namespace
