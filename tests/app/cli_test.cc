// The handy CLI end to end: bad inputs give "handy: error: FILE: KEY: ...", exit code 2 and no
// output folder; a numerically failing run exits 3 with the time and the variable and writes
// nothing; --force; help texts; handy matrix.
#include <gtest/gtest.h>

#include <filesystem>

#include "testing/cli.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunCli;
using testing::TempDir;
using testing::WriteFile;

const std::string kVehicle = std::string(HANDY_SOURCE_DIR) + "/vehicles/rsm.yaml";

struct BadRun {
  const char* what;
  std::vector<std::string> extra;  // arguments after "run SCENARIO --out DIR"
  const char* scenario;            // file contents ("" : scenarios/paper-hp.yaml)
  const char* expected;            // stderr after "handy: error: " (FILE replaced)
};

class BadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(BadInput, ClearMessageExitCode2NoOutput) {
  const BadRun& c = GetParam();
  TempDir dir;
  std::string scenario = "scenarios/paper-hp.yaml";
  if (std::string(c.scenario) == "missing") {
    scenario = dir / "missing.yaml";
  } else if (*c.scenario) {
    scenario = WriteFile(dir.path() / "s.yaml", c.scenario);
  }
  const std::string out = dir / "out";
  std::vector<std::string> args = {"run", scenario, "--out", out};
  args.insert(args.end(), c.extra.begin(), c.extra.end());
  const CliResult r = RunCli(args);
  EXPECT_EQ(r.exit_code, 2) << c.what << "\n" << r.err;
  std::string expected = c.expected;
  if (const size_t at = expected.find("FILE"); at != std::string::npos)
    expected.replace(at, 4, scenario);
  EXPECT_EQ(r.err, "handy: error: " + expected + "\n") << c.what;
  EXPECT_FALSE(fs::exists(out)) << c.what;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()),
            *c.scenario && std::string(c.scenario) != "missing" ? 1 : 0);
}

const std::string kBase = "name: t\nvehicle: " + kVehicle + "\ncontroller: {solution: roll}\n";
const std::string kUnknownKey = kBase + "speed: 3\n";
const std::string kDtZero = kBase + "simulation: {dt: 0}\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        BadRun{"missing file",
               {},
               "missing",
               "FILE: cannot read the file (No such file or directory)"},
        BadRun{"missing key",
               {},
               "vehicle: x.yaml\ncontroller: {solution: roll}\n",
               "FILE: name: missing required key"},
        BadRun{"unknown key",
               {},
               kUnknownKey.c_str(),
               "FILE: speed: unknown key (valid keys at the top level: name, description, vehicle, "
               "controller, trajectory, environment, initial, simulation, plant, faults, sensors, "
               "output)"},
        BadRun{"wrong type",
               {"--set", "trajectory.rails=three"},
               "",
               "--set trajectory.rails: expected an integer >= 1, got three"},
        BadRun{"negative mass",
               {"--set", "vehicle.mass=-3"},
               "",
               "--set vehicle.mass: expected a number > 0 [kg], got -3"},
        BadRun{"negative inertia",
               {"--set", "vehicle.inertia={diagonal: [0.1, 0.6, -0.6]}"},
               "",
               "--set vehicle.inertia.diagonal[2]: expected a number > 0 [kg m^2], got -0.6"},
        BadRun{"non-PD mass matrix",
               {"--set", "vehicle.added_mass=[-1.88,-18.8,-18.8,0,-0.564,25]"},
               "",
               "--set vehicle.added_mass: the mass matrix M = M_RB + M_A is not positive definite "
               "(smallest eigenvalue -24.39225); added-mass coefficients X_udot..N_rdot are "
               "usually <= 0"},
        BadRun{"dt <= 0 in the file",
               {},
               kDtZero.c_str(),
               "FILE: simulation.dt: expected a number > 0 [s], got 0"},
        BadRun{"NaN",
               {"--set", "controller.Kp=.nan"},
               "",
               "--set controller.Kp: expected a number > 0 [1/s], got .nan"},
        BadRun{"unknown --set key",
               {"--set", "controller.foo=1"},
               "",
               "--set controller.foo: unknown key (valid keys under controller: kind, solution, "
               "task, tracking_point, K, Kp, Ki, exact_H, inner_loop, sliding_mode, "
               "super_twisting, bounded, blend, reconfiguration)"}));

TEST(Cli, NumericallyFailingRunExits3WithTimeAndVariable) {
  TempDir dir;
  const CliResult r = RunCli(
      {"run", "scenarios/paper-hp.yaml", "--out", dir / "out", "--set", "controller.K=1e300"});
  EXPECT_EQ(r.exit_code, 3);
  // Why t = 0.020 s: at t = 0 E starts on the reference with chi = 0, so nu_c = nu exactly and
  // K (nu_c - nu) = 0: a finite step. At t = 0.01 s round-off leaves nu_c - nu of order 1e-17,
  // times K = 1e300 a wrench of order 1e283 whose RK4 step overflows (C(nu) nu squares the
  // velocity): the state at t = 0.02 s is the first non-finite one. (The exact step depends on
  // that round-off: a pin of this run, not a law.)
  EXPECT_EQ(r.err,
            "handy: error: run paper-hp failed: t = 0.020 s: the state became non-finite "
            "(x = -nan); nothing was written\n");
  EXPECT_TRUE(fs::is_empty(dir.path()));
  // A large step diverges instead; also stops, says when, and writes nothing.
  const CliResult big =
      RunCli({"run", "scenarios/paper-hp.yaml", "--out", dir / "out", "--set", "simulation.dt=2"});
  EXPECT_EQ(big.exit_code, 3);
  EXPECT_NE(big.err.find("failed: t = "), std::string::npos) << big.err;
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Cli, RunWritesFolderAndRefusesToOverwriteWithoutForce) {
  TempDir dir;
  const std::string out = dir / "hp";
  const std::vector<std::string> args = {"run",   "scenarios/paper-hp.yaml", "--out", out,
                                         "--set", "simulation.duration=5"};
  const CliResult first = RunCli(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("paper-hp: finished"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("output: " + out), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("peak thrust"), std::string::npos);
  for (const char* f : {"timeseries.csv", "metrics.json", "scenario.yaml"})
    EXPECT_TRUE(fs::is_regular_file(fs::path(out) / f)) << f;

  const CliResult again = RunCli(args);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.err, "handy: error: " + out +
                           ": the output folder is not empty; use --force to replace it\n");

  // A failing run with --force leaves the old folder as it was.
  const std::string before = testing::ReadFile(fs::path(out) / "metrics.json");
  std::vector<std::string> failing = args;
  failing.insert(failing.end(), {"--force", "--set", "controller.K=1e300"});
  EXPECT_EQ(RunCli(failing).exit_code, 3);
  EXPECT_EQ(testing::ReadFile(fs::path(out) / "metrics.json"), before);

  std::vector<std::string> forced = args;
  forced.insert(forced.end(), {"--force", "--quiet", "--set", "simulation.duration=6"});
  const CliResult replaced = RunCli(forced);
  EXPECT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_EQ(replaced.out, "");  // --quiet
  EXPECT_NE(testing::ReadFile(fs::path(out) / "metrics.json").find("\"steps\": 600"),
            std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);

  // The resolved scenario reproduces the run's metrics exactly (wall time aside).
  const std::string out2 = dir / "again";
  ASSERT_EQ(
      RunCli({"run", (fs::path(out) / "scenario.yaml").string(), "--out", out2, "-q"}).exit_code,
      0);
  const auto strip = [](std::string t) {
    for (const char* key : {"\"wall_time_s\"", "\"steps_per_second\""}) {
      const size_t a = t.find(key);
      t.erase(a, t.find('\n', a) - a);
    }
    return t;
  };
  EXPECT_EQ(strip(testing::ReadFile(fs::path(out2) / "metrics.json")),
            strip(testing::ReadFile(fs::path(out) / "metrics.json")));
  EXPECT_EQ(testing::ReadFile(fs::path(out2) / "timeseries.csv"),
            testing::ReadFile(fs::path(out) / "timeseries.csv"));
}

TEST(Cli, HelpSaysWhatEachCommandDoesWithAnExample) {
  for (const char* cmd : {"run", "matrix"}) {
    const CliResult r = RunCli({cmd, "--help"});
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << cmd << r.out;
    EXPECT_NE(r.out.find(std::string("handy ") + cmd + " "), std::string::npos) << cmd;
  }
  const CliResult top = RunCli({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  const CliResult none = RunCli({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err.rfind("handy: error: ", 0), 0u) << none.err;
}

TEST(Cli, MatrixShowsTheHandyMatrixOfEq22) {
  const CliResult hp =
      RunCli({"matrix", "--vehicle", "vehicles/rsm.yaml", "--task", "surge,sway,heave,yaw",
              "--compensate", "roll", "--point", "0.2,0,0.2"});
  ASSERT_EQ(hp.exit_code, 0) << hp.err;
  EXPECT_NE(hp.out.find("h_OB, actuated at O_B (eq. 23): [1 0 1 1 0 1]"), std::string::npos)
      << hp.out;
  EXPECT_NE(hp.out.find("h_E,  controlled at E  (eq. 23): [1 1 1 0 0 1]"), std::string::npos);
  // H_p: the roll row takes -1/e_z = -5 from the sway column (eq. 22).
  EXPECT_NE(hp.out.find("    roll         0        -5         0         1         0         0"),
            std::string::npos)
      << hp.out;
  const CliResult hr = RunCli({"matrix", "--scenario", "scenarios/paper-hr.yaml"});
  ASSERT_EQ(hr.exit_code, 0) << hr.err;
  EXPECT_NE(hr.out.find("     yaw         0         5         0         0         0         1"),
            std::string::npos)
      << hr.out;
  // A design rule broken: E on the roll axis's plane (e_z = 0) cannot make sway by rolling.
  const CliResult bad = RunCli(
      {"matrix", "--vehicle", "vehicles/rsm.yaml", "--compensate", "roll", "--point", "0.2,0,0"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("handy: error: no Handy matrix for this task: rule 1"), std::string::npos)
      << bad.err;
  const CliResult bad_point = RunCli(
      {"matrix", "--vehicle", "vehicles/rsm.yaml", "--compensate", "roll", "--point", "0.2,zero"});
  EXPECT_EQ(bad_point.exit_code, 2);
  EXPECT_EQ(bad_point.err,
            "handy: error: --point: expected three numbers ex,ey,ez [m], got '0.2,zero'\n");
}

}  // namespace
}  // namespace handy
