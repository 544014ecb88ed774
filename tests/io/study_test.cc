// Study files and handy compare: every bad study is refused before anything runs, naming the
// study file and the run; a run that fails numerically is reported as failed with its reason
// while the others complete, and the command exits non-zero; the table carries exactly each
// run's metrics.json; results do not depend on --jobs.
#include "handy/io/study.h"
#include "handy/io/output_folder.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "testing/cli.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;
using handy::testing::ReadFile;
using handy::testing::RunCli;
using handy::testing::TempDir;
using handy::testing::WriteFile;
using ::testing::HasSubstr;

const std::string kBase = std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hp.yaml";
const std::string kLine = std::string(HANDY_SOURCE_DIR) + "/scenarios/parallel-hp-0.1.yaml";

/// A study on the paper task, cut to `duration` seconds so that the tests stay short.
std::string ShortStudy(const std::string& runs, double duration = 3.0) {
  return fmt::format("name: short\nbase: {}\nset: {{simulation.duration: {}}}\nruns:\n{}", kBase,
                     duration, runs);
}

std::string LoadError(const std::string& study_text, const TempDir& dir) {
  const std::string file = WriteFile(dir.path() / "study.yaml", study_text);
  try {
    ValidateStudy(LoadStudy(file));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---- the study file itself ------------------------------------------------------------------

TEST(StudyFile, RunsAndOverridesInOrder) {
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml",
      ShortStudy("  - {label: A, set: {controller.solution: yaw, trajectory.speed: 0.2}}\n"
                 "  - label: B\n    scenario: " +
                 kLine + "\n    expect: failed\n    note: hi\n"));
  const Study s = LoadStudy(file, {"simulation.dt=0.02"});
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.name, "short");
  EXPECT_EQ(s.runs[0].scenario_file, kBase);
  EXPECT_EQ(s.runs[0].overrides,
            (std::vector<RunOverride>{{"name=short-A", "name"},
                                      {"simulation.duration=3", "set"},
                                      {"controller.solution=yaw", "runs[0].set"},
                                      {"trajectory.speed=0.2", "runs[0].set"},
                                      {"simulation.dt=0.02", "--set"}}));
  EXPECT_EQ(s.runs[1].scenario_file, kLine);
  EXPECT_TRUE(s.runs[1].expect_failure);
  EXPECT_EQ(s.runs[1].note, "hi");
  // The overrides reach the scenario, the command line's last.
  const std::vector<Scenario> sc = ValidateStudy(s);
  EXPECT_EQ(sc[0].name, "short-A");
  EXPECT_EQ(ControllerSolutionName(sc[0].controller), "yaw");
  EXPECT_DOUBLE_EQ(std::get<SeabedScanParams>(sc[0].trajectory).speed, 0.2);
  EXPECT_DOUBLE_EQ(sc[0].simulation.dt, 0.02);
  EXPECT_DOUBLE_EQ(*sc[1].simulation.duration, 3.0);
  EXPECT_TRUE(std::holds_alternative<StraightLineParams>(sc[1].trajectory));
}

TEST(StudyFile, AMapOverrideReplacesTheWholeSection) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml",
                ShortStudy("  - {label: A, set: {controller: {kind: handy, solution: none}}}\n"));
  const std::vector<Scenario> sc = ValidateStudy(LoadStudy(file));
  EXPECT_EQ(ControllerSolutionName(sc[0].controller), "none");
  // The base's tracking point is gone with its section: the default applies.
  EXPECT_EQ(std::get<HandyConfig>(sc[0].controller).params.tracking_point,
            HandyControllerParams().tracking_point);
}

struct BadStudy {
  const char* what;
  std::string text;      // the study file
  const char* expected;  // part of the message (STUDY: the study file's path)
};

class BadStudyFile : public ::testing::TestWithParam<BadStudy> {};

TEST_P(BadStudyFile, ClearErrorNamingTheStudyAndTheRun) {
  TempDir dir;
  const std::string message = LoadError(GetParam().text, dir);
  std::string expected = GetParam().expected;
  if (const size_t at = expected.find("STUDY"); at != std::string::npos)
    expected.replace(at, 5, (dir.path() / "study.yaml").string());
  EXPECT_THAT(message, HasSubstr(expected)) << GetParam().what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadStudyFile,
    ::testing::Values(
        BadStudy{"unknown key", ShortStudy("  - {label: A}\n") + "colour: red\n",
                 "STUDY: colour: unknown key"},
        BadStudy{"unknown key in a run", ShortStudy("  - {label: A, sett: {}}\n"),
                 "STUDY: runs[0].sett: unknown key"},
        BadStudy{"no runs", "name: x\nbase: " + kBase + "\nruns: []\n", "STUDY: runs"},
        BadStudy{"missing label", ShortStudy("  - {set: {controller.solution: yaw}}\n"),
                 "STUDY: runs[0].label"},
        BadStudy{"duplicate label", ShortStudy("  - {label: A}\n  - {label: A}\n"),
                 "STUDY: runs[1].label: duplicate label 'A'"},
        BadStudy{"label not a folder name", ShortStudy("  - {label: ../x}\n"),
                 "STUDY: runs[0].label: expected a label usable as a folder name"},
        BadStudy{"missing scenario", ShortStudy("  - {label: A, scenario: nope.yaml}\n"),
                 "STUDY: runs[0].scenario: no such scenario file: "},
        BadStudy{"missing base", "name: x\nbase: nope.yaml\nruns: [{label: A}]\n",
                 "STUDY: base: no such scenario file: "},
        BadStudy{"no scenario at all", "name: x\nruns: [{label: A}]\n",
                 "STUDY: runs[0].scenario: expected a scenario file"},
        BadStudy{"set not a map", ShortStudy("  - {label: A, set: [a, b]}\n"),
                 "STUDY: runs[0].set: expected a map of dotted keys"},
        BadStudy{"bad expect", ShortStudy("  - {label: A, expect: maybe}\n"),
                 "STUDY: runs[0].expect"},
        // Found by loading the runs' scenarios: the run and its override are named.
        BadStudy{"unknown controller",
                 ShortStudy("  - {label: A}\n  - {label: B, set: {controller.kind: lqr}}\n"),
                 "STUDY: 1 of 2 runs are invalid; nothing was run:\n  runs[1].set ('B'): "
                 "controller.kind: "},
        BadStudy{"parameter out of range",
                 ShortStudy("  - {label: A, set: {simulation.dt: -0.01}}\n"),
                 "runs[0].set ('A'): simulation.dt: expected a number > 0"},
        BadStudy{"study-level override out of range",
                 "name: x\nbase: " + kBase + "\nset: {controller.Kp: -8}\nruns: [{label: A}]\n",
                 "set ('A'): controller.Kp: "},
        BadStudy{"a design rule of H (build time)",
                 ShortStudy("  - {label: A, set: {controller.tracking_point: [0.2, 0, 0]}}\n"),
                 "runs[0].set ('A'): controller.tracking_point: rule 1"},
        BadStudy{"every bad run is listed",
                 ShortStudy("  - {label: A, set: {controller.kind: lqr}}\n  - {label: B}\n"
                            "  - {label: C, set: {simulation.dt: 0}}\n"),
                 "2 of 3 runs are invalid"}));

TEST(StudyFile, CommandLineOverrideErrorsNameTheOverride) {
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "s.yaml", ShortStudy("  - {label: A}\n"));
  try {
    ValidateStudy(LoadStudy(file, {"simulation.dt=-1"}));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set simulation.dt: expected a number > 0"));
    EXPECT_THAT(e.what(), HasSubstr("(in run 0 'A')"));
  }
}

// ---- running ----------------------------------------------------------------------------------

/// Pitch started at 85 deg and pitching up at 1 rad/s (RSM has no pitch actuation): the run
/// crosses the simulator's 89 deg limit (the Euler-angle singularity) at t = 0.11 s, a
/// numerical failure inside the study.
const std::string kFailingRun =
    "  - {label: tips-over, set: {initial.attitude_deg: [0, 85, 0], initial.nu: [0, 0, 0, 0, 1, "
    "0]}}\n";

nlohmann::json ReadJson(const fs::path& file) { return nlohmann::json::parse(ReadFile(file)); }

TEST(RunStudy, AFailedRunIsReportedAndTheOthersComplete) {
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml", ShortStudy("  - {label: H_p}\n" + kFailingRun +
                                        "  - {label: H_r, set: {controller.solution: yaw}}\n"));
  const Study study = LoadStudy(file);
  const StudyResult r = RunStudy(study, ValidateStudy(study), dir.path() / "out", {});
  ASSERT_EQ(r.runs.size(), 3u);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.runs[0].finished());
  EXPECT_TRUE(r.runs[2].finished());
  EXPECT_FALSE(r.runs[1].finished());
  EXPECT_TRUE(r.runs[1].simulated);
  EXPECT_THAT(r.runs[1].message, HasSubstr("t = "));
  EXPECT_THAT(r.runs[1].message, HasSubstr("pitch"));

  const nlohmann::json j = ReadJson(dir.path() / "out" / "comparison.json");
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["runs"][1]["status"], "failed");
  EXPECT_EQ(j["runs"][1]["expected"], false);
  EXPECT_EQ(j["runs"][1]["message"], r.runs[1].message);
  EXPECT_EQ(j["runs"][0]["status"], "finished");
  // The failed run's folder is written too, its timeseries ending where it stopped.
  const nlohmann::json m = ReadJson(dir.path() / "out" / "tips-over" / "metrics.json");
  EXPECT_EQ(m["status"], "failed");
  EXPECT_LT(m["sim_time_s"].get<double>(), 3.0);
  const std::string md = ReadFile(dir.path() / "out" / "comparison.md");
  EXPECT_THAT(md, HasSubstr("| tips-over | handy (roll) | failed |"));
  EXPECT_THAT(md, HasSubstr("- **tips-over** failed: " + r.runs[1].message));
  EXPECT_THAT(md, HasSubstr("SOME RUNS FAILED"));
}

TEST(RunStudy, AnExpectedFailureIsNotAnError) {
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml",
      ShortStudy("  - {label: A}\n  - {label: tips-over, expect: failed, note: on purpose, "
                 "set: {initial.attitude_deg: [0, 85, 0], initial.nu: [0, 0, 0, 0, 1, 0]}}\n"));
  const Study study = LoadStudy(file);
  const StudyResult r = RunStudy(study, ValidateStudy(study), dir.path() / "out", {});
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.runs[1].StatusText(), "failed (expected)");
  const std::string md = ReadFile(dir.path() / "out" / "comparison.md");
  EXPECT_THAT(md, HasSubstr("failed (expected)"));
  EXPECT_THAT(md, HasSubstr("- **tips-over**: on purpose"));
  EXPECT_EQ(ReadJson(dir.path() / "out" / "comparison.json")["status"], "ok");
}

TEST(RunStudy, TableCarriesEachRunsMetricsAndJobsDoNotMatter) {
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml",
      ShortStudy(
          "  - {label: H_p}\n  - {label: H_r, set: {controller.solution: yaw}}\n"
          "  - {label: no-H, set: {controller.solution: none, initial.E_offset: [0, 0.2, 0]}}\n",
          6.0));
  const Study study = LoadStudy(file);
  const std::vector<Scenario> scenarios = ValidateStudy(study);
  StudyOptions one, three;
  one.jobs = 1;
  three.jobs = 3;
  RunStudy(study, scenarios, dir.path() / "one", one);
  RunStudy(study, scenarios, dir.path() / "three", three);

  const nlohmann::json table = ReadJson(dir.path() / "three" / "comparison.json");
  const std::string md = ReadFile(dir.path() / "three" / "comparison.md");
  ASSERT_EQ(table["runs"].size(), 3u);
  for (const auto& row : table["runs"]) {
    const std::string label = row["label"];
    const nlohmann::json m = ReadJson(dir.path() / "three" / label / "metrics.json");
    EXPECT_EQ(row["folder"], label);
    EXPECT_EQ(m["scenario"], "short-" + label);
    for (const char* key :
         {"max_abs_e_x_m", "max_abs_e_y_m", "max_abs_e_z_m", "rms_e_x_m", "rms_e_y_m", "rms_e_z_m",
          "max_abs_e_psi_deg", "max_abs_phi_deg", "max_abs_theta_deg", "max_thruster_force_N",
          "thrust_effort_N2s", "sim_time_s", "wall_time_s", "steps"}) {
      EXPECT_EQ(row[key], m[key]) << label << " " << key;
    }
    EXPECT_EQ(row["controller"], m["controller"]);
    EXPECT_EQ(row["solution"], m["solution"]);
    // The Markdown row shows the same numbers, errors in mm.
    const std::string cells = fmt::format(
        "| {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | "
        "{:.2f} | {:.1f} | {:.2f} |",
        1e3 * m["max_abs_e_x_m"].get<double>(), 1e3 * m["max_abs_e_y_m"].get<double>(),
        1e3 * m["max_abs_e_z_m"].get<double>(), 1e3 * m["rms_e_x_m"].get<double>(),
        1e3 * m["rms_e_y_m"].get<double>(), 1e3 * m["rms_e_z_m"].get<double>(),
        m["max_abs_e_psi_deg"].get<double>(), m["max_abs_phi_deg"].get<double>(),
        m["max_abs_theta_deg"].get<double>(), m["max_thruster_force_N"].get<double>(),
        m["thrust_effort_N2s"].get<double>(), m["sim_time_s"].get<double>());
    EXPECT_THAT(md, HasSubstr("| " + label + " | handy (" + m["solution"].get<std::string>() +
                              ") | finished" + " " + cells))
        << md;
    // --jobs 1 and --jobs 3 give the same runs, bit for bit.
    EXPECT_EQ(ReadFile(dir.path() / "one" / label / "timeseries.csv"),
              ReadFile(dir.path() / "three" / label / "timeseries.csv"))
        << label;
  }
  // The no-H run keeps its lateral offset; the others close it.
  EXPECT_GT(table["runs"][2]["max_abs_e_y_m"].get<double>(), 0.19);
}

TEST(RunStudy, ANonEmptyOutputFolderIsRefusedBeforeRunning) {
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "s.yaml", ShortStudy("  - {label: A}\n"));
  const fs::path out = dir.path() / "out";
  WriteFile(out / "keep.txt", "mine");
  const Study study = LoadStudy(file);
  EXPECT_THROW(RunStudy(study, ValidateStudy(study), out, {}), InputError);
  EXPECT_EQ(ReadFile(out / "keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(out / "A"));
  // Force replaces only a folder handy wrote: not this one...
  StudyOptions force;
  force.force = true;
  EXPECT_THROW(RunStudy(study, ValidateStudy(study), out, force), InputError);
  EXPECT_EQ(ReadFile(out / "keep.txt"), "mine");
  // ...but once it holds handy's marker, it is replaced, and no temporary folder is left beside.
  WriteFile(out / kOutputMarker, "");
  RunStudy(study, ValidateStudy(study), out, force);
  EXPECT_FALSE(fs::exists(out / "keep.txt"));
  EXPECT_TRUE(fs::exists(out / "A" / "timeseries.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

// ---- the command ------------------------------------------------------------------------------

TEST(CompareCommand, BadStudyExitsTwoAndWritesNothing) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml",
                ShortStudy("  - {label: A}\n  - {label: B, set: {controller.kind: lqr}}\n"));
  const std::string out = dir / "out";
  const auto r = RunCli({"compare", file, "--out", out, "--no-plots"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("handy: error: " + file + ": 1 of 2 runs are invalid"));
  EXPECT_THAT(r.err, HasSubstr("runs[1].set ('B'): controller.kind"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(r.out, "");
}

TEST(CompareCommand, FailedRunExitsNonZeroAndTheTableSaysWhy) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml", ShortStudy("  - {label: A}\n" + kFailingRun));
  const std::string out = dir / "out";
  const auto r = RunCli({"compare", file, "--out", out, "--no-plots", "--jobs", "2"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("handy: error: run tips-over failed: t = "));
  EXPECT_THAT(r.out, HasSubstr("table: " + out + "/comparison.md"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "A" / "metrics.json"));
  EXPECT_THAT(ReadFile(fs::path(out) / "comparison.md"), HasSubstr("| tips-over |"));
}

TEST(CompareCommand, JobsMustBePositive) {
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "s.yaml", ShortStudy("  - {label: A}\n"));
  const auto r = RunCli({"compare", file, "--out", dir / "out", "--jobs", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--jobs: expected an integer >= 1, got 0"));
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

}  // namespace
}  // namespace handy::io
