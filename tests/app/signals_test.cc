// SIGINT and SIGTERM (docs/configuration.md, "Interrupting a command"): a run, a study or a
// sweep stops at the next step boundary and exits 128 + the signal (130, 143), saying what was
// kept: a run or a study writes nothing (its staging folder is removed); a sweep keeps the rows
// of the runs that had finished, in its folder marked interrupted. Each process is held by the
// test hook HANDY_TEST_PAUSE (include/handy/io/interrupt.h) at a known point, signalled there,
// and let go: the signal arrives while it is running, at a point the test knows.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "testing/cli.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliProcess;
using testing::CliResult;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::TempDir;
using testing::WriteFile;

const std::string kSource = HANDY_SOURCE_DIR;

struct Signal {
  int number;
  const char* name;
};
const Signal kSignals[] = {{SIGINT, "SIGINT"}, {SIGTERM, "SIGTERM"}};

/// Starts `args` in `dir` held at `where`, sends `signal` there and lets it go on.
CliResult InterruptAt(const TempDir& dir, const std::string& where,
                      const std::vector<std::string>& args, int signal) {
  const fs::path hook = dir.path() / "hook";
  fs::create_directories(hook);
  CliProcess p(dir.path(), args, {{"HANDY_TEST_PAUSE", where + ":" + hook.string()}});
  if (!testing::WaitUntil([&] { return fs::exists(hook / "ready"); }, 300)) {
    ADD_FAILURE() << "the process never reached the hook '" << where << "': " << p.Err();
    return p.Wait();
  }
  p.Signal(signal);
  WriteFile(hook / "go", "");
  const CliResult r = p.Wait();
  fs::remove_all(hook);
  return r;
}

/// The names in a folder (without the test hook's).
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Signals, ARunStopsAtTheNextStepAndWritesNothing) {
  for (const Signal& s : kSignals) {
    TempDir dir;
    const CliResult r = InterruptAt(dir, "run",
                                    {"run", kSource + "/scenarios/paper-hp.yaml", "--out", "out/x",
                                     "--set", "simulation.duration=100", "--quiet"},
                                    s.number);
    EXPECT_EQ(r.exit_code, 128 + s.number) << s.name << "\n" << r.err;
    // Held at 1 % of its 10000 steps: it stops at the next step, t = 1.00 s.
    EXPECT_THAT(r.err, HasSubstr(std::string("handy: error: run paper-hp interrupted by ") +
                                 s.name + " at t = 1.000 s; nothing was written"))
        << s.name;
    EXPECT_EQ(Entries(dir.path()), std::vector<std::string>{}) << s.name;
  }
}

TEST(Signals, AStudyStopsAndRemovesItsStaging) {
  for (const Signal& s : kSignals) {
    TempDir dir;
    const CliResult r = InterruptAt(dir, "run",
                                    {"compare", kSource + "/studies/paper.yaml", "--out", "out/p",
                                     "--jobs", "1", "--no-plots", "--quiet"},
                                    s.number);
    EXPECT_EQ(r.exit_code, 128 + s.number) << s.name << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::string("handy: error: compare paper interrupted by ") +
                                 s.name + " (0 of 5 runs done); nothing was written"))
        << s.name;
    // out/ was created for the staging folder: both are gone.
    EXPECT_EQ(Entries(dir.path()), std::vector<std::string>{}) << s.name;
  }
}

TEST(Signals, ASweepKeepsTheRowsOfItsFinishedRunsInAFolderMarkedInterrupted) {
  for (const Signal& s : kSignals) {
    TempDir dir;
    const std::string file = WriteFile(
        dir.path() / "s.yaml", "name: short\nbase: " + kSource +
                                   "/scenarios/paper-hr.yaml\nset: {simulation.duration: 2}\n"
                                   "grid: {trajectory.speed: [0.15, 0.2, 0.25, 0.3, 0.35]}\n");
    // Held after its first run finished (one job: nothing else runs meanwhile).
    const CliResult r = InterruptAt(
        dir, "row", {"sweep", file, "--out", "out/s", "--jobs", "1", "--no-plots", "--quiet"},
        s.number);
    EXPECT_EQ(r.exit_code, 128 + s.number) << s.name << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::string("handy: error: sweep short interrupted by ") + s.name +
                                 ": out/s keeps the 1 of 5 runs that had ended"))
        << s.name;
    const fs::path out = dir.path() / "out" / "s";
    ASSERT_TRUE(fs::is_directory(out)) << s.name;
    EXPECT_EQ(Entries(dir.path() / "out"), std::vector<std::string>{"s"}) << s.name;
    const std::string csv = ReadFile(out / "runs.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;  // the header and run 0
    EXPECT_THAT(csv, HasSubstr("\n0,")) << csv;
    EXPECT_THAT(csv, HasSubstr(",finished,")) << csv;
    EXPECT_THAT(ReadFile(out / ".handy-output"), HasSubstr("state: interrupted")) << s.name;
    EXPECT_TRUE(fs::is_regular_file(out / "sweep.yaml")) << s.name;
    EXPECT_THAT(ReadFile(out / "summary.md"), HasSubstr("interrupted")) << s.name;
  }
}

}  // namespace
}  // namespace handy
