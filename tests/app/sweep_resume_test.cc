// Resuming a sweep (docs/configuration.md, "Resuming a sweep"): a sweep killed with SIGKILL
// at several points (before its first row, after some rows, in the middle of writing a row)
// keeps every row that was written, its folder is marked resumable, and `--resume DIR` runs
// only what is missing and ends with the outputs of a sweep never stopped (wall clock
// excepted). A resume of another sweep's folder, of a folder that is no sweep's, or a new
// sweep over an unfinished one are refused (exit 2, nothing changed). The processes are held
// at known points by the test hook HANDY_TEST_PAUSE (include/handy/io/interrupt.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <map>
#include <string>

#include "handy/io/output_folder.h"
#include "testing/cli.h"
#include "testing/sweep_outputs.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliProcess;
using testing::CliResult;
using testing::FolderSnapshot;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::SweepOutputsDiffer;
using testing::TempDir;
using testing::WriteFile;

/// 8 runs of 2 s (testing::SmallSweepText).
std::string SweepText(int seed = 3) { return testing::SmallSweepText(seed); }

/// The paths whose content differs between two snapshots (for a short message).
std::string Changed(const std::map<std::string, std::string>& a,
                    const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [path, what] : a)
    if (!b.count(path) || b.at(path) != what) out += " " + path;
  for (const auto& [path, what] : b)
    if (!a.count(path)) out += " +" + path;
  return out;
}

/// Lines of a file (its rows, for runs.csv; a cut last line counts).
size_t Lines(const std::string& text) {
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) +
         (!text.empty() && text.back() != '\n' ? 1 : 0);
}

class SweepResume : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = WriteFile(dir_.path() / "s.yaml", SweepText());
    // The reference: the same sweep never stopped.
    const CliResult r = Cli({"sweep", file_, "--out", "out/ref", "--jobs", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  CliResult Cli(std::vector<std::string> args) {
    args.insert(args.end(), {"--no-plots", "--quiet"});
    return testing::RunCliIn(dir_.path(), args);
  }
  /// Starts the sweep into out/s held at `where`, kills it there with SIGKILL.
  void KillAt(const std::string& where, const std::vector<std::string>& extra = {}) {
    const fs::path hook = dir_.path() / "hook";
    fs::create_directories(hook);
    std::vector<std::string> args = {"sweep", file_, "--out", "out/s", "--no-plots", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    CliProcess p(dir_.path(), args, {{"HANDY_TEST_PAUSE", where + ":" + hook.string()}});
    ASSERT_TRUE(testing::WaitUntil([&] { return fs::exists(hook / "ready"); }, 300))
        << "the sweep never reached '" << where << "': " << p.Err();
    p.Signal(SIGKILL);
    const CliResult r = p.Wait();
    EXPECT_EQ(r.exit_code, 128 + SIGKILL) << r.err;
    fs::remove_all(hook);
  }
  fs::path Out() const { return dir_.path() / "out" / "s"; }
  fs::path Ref() const { return dir_.path() / "out" / "ref"; }
  /// Resumes out/s and checks it ends as the reference.
  void ResumeAndCompare(size_t rows_before) {
    const CliResult r = testing::RunCliIn(
        dir_.path(), {"sweep", file_, "--resume", "out/s", "--jobs", "2", "--no-plots"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out,
                HasSubstr("sweep short: resumed out/s: " + std::to_string(rows_before) +
                          " of 8 runs were done, " + std::to_string(8 - rows_before) + " run now"));
    EXPECT_EQ(SweepOutputsDiffer(Ref(), Out()), "");
    EXPECT_THAT(ReadFile(Out() / io::kOutputMarker), HasSubstr("state: complete"));
    EXPECT_THAT(ReadFile(Out() / io::kOutputMarker), ::testing::Not(HasSubstr("resumable")));
  }
  void ExpectResumable() {
    const std::string marker = ReadFile(Out() / io::kOutputMarker);
    EXPECT_THAT(marker, HasSubstr("state: running"));
    EXPECT_THAT(marker, HasSubstr("resumable: yes"));
    EXPECT_TRUE(fs::is_regular_file(Out() / "sweep.yaml"));
    EXPECT_FALSE(fs::exists(Out() / "summary.json"));
  }

  TempDir dir_;
  std::string file_;
};

TEST_F(SweepResume, KilledBeforeItsFirstRowThenResumed) {
  KillAt("sweep-start");
  ExpectResumable();
  EXPECT_EQ(Lines(ReadFile(Out() / "runs.csv")), 1u);  // the header only
  ResumeAndCompare(0);
}

TEST_F(SweepResume, KilledAfterThreeRowsKeepsThemThenResumed) {
  KillAt("row-3", {"--jobs", "1"});
  ExpectResumable();
  const std::string csv = ReadFile(Out() / "runs.csv");
  EXPECT_EQ(Lines(csv), 4u);  // header and runs 0, 1, 2: every finished row is on disk
  EXPECT_EQ(csv.back(), '\n');
  ResumeAndCompare(3);
}

TEST_F(SweepResume, KilledInTheMiddleOfARowThatRowIsRedone) {
  KillAt("half-row", {"--jobs", "1"});
  ExpectResumable();
  const std::string csv = ReadFile(Out() / "runs.csv");
  EXPECT_EQ(Lines(csv), 2u);  // the header and half of run 0's row
  ASSERT_NE(csv.back(), '\n');
  EXPECT_THAT(csv.substr(csv.find('\n') + 1), ::testing::StartsWith("0,0,0,0,auto,"));
  ResumeAndCompare(0);
}

TEST_F(SweepResume, KilledTwiceTheSecondTimeAfterTheCutLineWasRedone) {
  // The cut line is cut off the file before the resume appends: killed again, the folder
  // still reads back (a cut line left in the middle would be refused as no row).
  KillAt("half-row", {"--jobs", "1"});
  const fs::path hook = dir_.path() / "hook";
  fs::create_directories(hook);
  CliProcess p(dir_.path(),
               {"sweep", file_, "--resume", "out/s", "--jobs", "1", "--no-plots", "--quiet"},
               {{"HANDY_TEST_PAUSE", "row-2:" + hook.string()}});
  ASSERT_TRUE(testing::WaitUntil([&] { return fs::exists(hook / "ready"); }, 300)) << p.Err();
  p.Signal(SIGKILL);
  EXPECT_EQ(p.Wait().exit_code, 128 + SIGKILL);
  const std::string csv = ReadFile(Out() / "runs.csv");
  EXPECT_EQ(Lines(csv), 3u) << csv;  // the header, runs 0 and 1
  EXPECT_EQ(csv.back(), '\n');
  ResumeAndCompare(2);
}

TEST_F(SweepResume, InterruptedBySigintThenResumed) {
  const fs::path hook = dir_.path() / "hook";
  fs::create_directories(hook);
  CliProcess p(dir_.path(),
               {"sweep", file_, "--out", "out/s", "--jobs", "1", "--no-plots", "--quiet"},
               {{"HANDY_TEST_PAUSE", "row-2:" + hook.string()}});
  ASSERT_TRUE(testing::WaitUntil([&] { return fs::exists(hook / "ready"); }, 300)) << p.Err();
  p.Signal(SIGINT);
  WriteFile(hook / "go", "");
  const CliResult r = p.Wait();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_THAT(ReadFile(Out() / io::kOutputMarker), HasSubstr("state: interrupted"));
  EXPECT_THAT(ReadFile(Out() / io::kOutputMarker), HasSubstr("resumable: yes"));
  EXPECT_THAT(ReadFile(Out() / "summary.md"), HasSubstr("--resume out/s"));
  ResumeAndCompare(2);
}

TEST_F(SweepResume, AResumeOfACompleteFolderChangesNothing) {
  const auto before = FolderSnapshot(Ref());
  const CliResult r = Cli({"sweep", file_, "--resume", "out/ref"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("sweep short: out/ref is complete (8 runs); nothing to run"));
  EXPECT_EQ(Changed(before, FolderSnapshot(Ref())), "");
}

TEST_F(SweepResume, BadResumesAreRefusedAndChangeNothing) {
  KillAt("row-3", {"--jobs", "1"});
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::string other = WriteFile(dir_.path() / "other.yaml", SweepText(4));
  WriteFile(dir_.path() / "mine" / "notes.txt", "the user's\n");
  const auto before = FolderSnapshot(dir_.path());
  const Case cases[] = {
      // Another sweep's folder (the seed differs): its sweep.yaml says which line.
      {{"sweep", other, "--resume", "out/s"},
       "handy: error: out/s: --resume: the folder holds another sweep (its sweep.yaml differs: "
       "line 12 is '  seed: 3' there and '  seed: 4' for this sweep); nothing was changed"},
      // The same sweep with a --set more is another sweep.
      {{"sweep", file_, "--resume", "out/s", "--set", "trajectory.speed=0.3"},
       "--resume: the folder holds another sweep"},
      {{"sweep", file_, "--resume", "out/none"},
       "handy: error: out/none: --resume: no such folder"},
      {{"sweep", file_, "--resume", "mine"},
       "handy: error: mine: --resume: not a folder handy wrote (no .handy-output marker)"},
      // A new sweep over the unfinished one: refused, naming --resume.
      {{"sweep", file_, "--out", "out/s"},
       "handy: error: out/s: the folder holds an unfinished sweep (its marker says resumable): "
       "'--resume out/s' completes it, --force starts it over"},
      {{"sweep", file_, "--resume", "out/s", "--force"}, "--force excludes --resume"},
      {{"sweep", file_, "--resume", "out/s", "--out", "out/s"}, "--out excludes --resume"},
  };
  for (const Case& c : cases) {
    const CliResult r = Cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[3] << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args[3];
    EXPECT_EQ(Changed(before, FolderSnapshot(dir_.path())), "") << c.args[3];
  }
  // A changed row in runs.csv is not a cut line: refused, naming the line.
  std::string csv = ReadFile(Out() / "runs.csv");
  csv.replace(csv.find(",finished,"), 10, ",finishes,");
  WriteFile(Out() / "runs.csv", csv);
  const auto changed = FolderSnapshot(dir_.path());
  const CliResult r = Cli({"sweep", file_, "--resume", "out/s"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("out/s/runs.csv: line 2 is not a row of this sweep (status "
                               "'finishes'"));
  EXPECT_EQ(Changed(changed, FolderSnapshot(dir_.path())), "");
}

TEST_F(SweepResume, ResumableFoldersAreNeverRemovedAsStale) {
  KillAt("row-3", {"--jobs", "1"});
  const auto kept = FolderSnapshot(Out());
  // A staging-named folder of a dead process marked resumable (as a sweep's never is, but
  // the rule is the marker's): left alone, while a plain stale one goes.
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ::waitpid(dead, nullptr, 0);
  const fs::path resumable = dir_.path() / "out" / (".x.partial-" + std::to_string(dead));
  const fs::path stale = dir_.path() / "out" / (".y.partial-" + std::to_string(dead));
  fs::create_directories(resumable);
  fs::create_directories(stale);
  io::WriteOutputMarker(resumable, "running", /*resumable=*/true);
  io::WriteOutputMarker(stale, "writing");
  // Another command writing beside them cleans up.
  ASSERT_EQ(Cli({"sweep", file_, "--out", "out/t", "--jobs", "2"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(resumable));
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(Changed(kept, FolderSnapshot(Out())), "");
  ResumeAndCompare(3);
}

}  // namespace
}  // namespace handy
