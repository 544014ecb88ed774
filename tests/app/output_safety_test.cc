// Output safety of the CLI (docs/configuration.md, "Output folders"): a name that becomes a path
// is one safe folder name; --force replaces only a folder handy wrote (its .handy-output marker)
// and never the working folder, a folder above it, a repository or /; the final rename refuses a
// folder that appeared meanwhile; stale staging folders of dead processes are removed; a bad
// output path is an error naming it before anything is simulated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "testing/cli.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliProcess;
using testing::CliResult;
using ::testing::HasSubstr;
using testing::RunCliIn;
using testing::TempDir;
using testing::WriteFile;

const std::string kSource = HANDY_SOURCE_DIR;
const std::string kScenario = kSource + "/scenarios/paper-hp.yaml";
// A short run (100 steps) and one that fails numerically at t = 0.02 s (exit 3): an output error
// reported with exit 2 on the failing one was found before the simulation started.
const std::vector<std::string> kShort = {"--set", "simulation.duration=1", "--quiet"};
const std::vector<std::string> kFailing = {"--set", "simulation.duration=1", "--set",
                                           "controller.K=1e300", "--quiet"};

std::vector<std::string> Args(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

/// Every entry under dir (not following links) with its type and a hash of its contents.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::end(it); ++it) {
    const auto type = fs::symlink_status(it->path()).type();
    std::string what = std::to_string(static_cast<int>(type));
    if (type == fs::file_type::regular)
      what += ":" + std::to_string(std::hash<std::string>{}(testing::ReadFile(it->path())));
    out[fs::relative(it->path(), dir).string()] = what;
  }
  return out;
}

/// The names in a folder.
std::set<std::string> Names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// A working folder with a docs/ and an out/ folder of the user's, as a repository checkout.
class OutputSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = dir_.path() / "work";
    WriteFile(work_ / "docs" / "index.md", "the user's docs\n");
    WriteFile(work_ / "out" / "notes.txt", "the user's notes\n");
  }
  CliResult Run(const std::vector<std::string>& args) const { return RunCliIn(work_, args); }

  TempDir dir_;
  fs::path work_;
};

TEST_F(OutputSafety, AHostileNameWithForceLeavesTheTreeUntouched) {
  const auto before = Snapshot(dir_.path());
  for (const char* name :
       {"../docs", "..", ".", "../..", "a/b", "/tmp/x", "-rf", ".hidden", "tab\tname"}) {
    const CliResult r =
        Run(Args({"run", kScenario, "--set", std::string("name=") + name, "--force"}, kShort));
    EXPECT_EQ(r.exit_code, 2) << "name '" << name << "'\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr("--set name: expected a name usable as a folder name"))
        << "name '" << name << "'";
    EXPECT_EQ(Snapshot(dir_.path()), before) << "name '" << name << "'";
  }
  // The same from the file: the error names the file and the key.
  const std::string scenario =
      WriteFile(dir_.path() / "dot.yaml", "name: .\nvehicle: " + kSource +
                                              "/vehicles/rsm.yaml\ncontroller: {solution: roll}\n"
                                              "simulation: {duration: 1}\n");
  const auto with_file = Snapshot(dir_.path());
  const CliResult r = Run({"run", scenario, "--force", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(scenario + ": name: expected a name usable as a folder name"));
  EXPECT_EQ(Snapshot(dir_.path()), with_file);
}

TEST_F(OutputSafety, ForceReplacesOnlyAFolderHandyWrote) {
  // The user's own folder: not replaced, even with --force; the message names it.
  const auto before = Snapshot(dir_.path());
  for (const char* command : {"run", "compare", "sweep"}) {
    const std::string input = std::string(command) == "run"       ? kScenario
                              : std::string(command) == "compare" ? kSource + "/studies/paper.yaml"
                                                                  : kSource +
                                                                        "/studies/"
                                                                        "sweep-hr-speed-current."
                                                                        "yaml";
    const CliResult r = Run({command, input, "--out", "docs", "--force", "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr("handy: error: docs: --force replaces only a folder handy wrote"))
        << command;
    EXPECT_EQ(Snapshot(dir_.path()), before) << command;
  }
  // A folder handy wrote is replaced with --force, with what the user added to it.
  ASSERT_EQ(Run(Args({"run", kScenario, "--out", "out/hp"}, kShort)).exit_code, 0);
  EXPECT_TRUE(fs::is_regular_file(work_ / "out" / "hp" / ".handy-output"));
  WriteFile(work_ / "out" / "hp" / "extra.txt", "added\n");
  const CliResult again = Run(Args({"run", kScenario, "--out", "out/hp", "--force"}, kShort));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(fs::exists(work_ / "out" / "hp" / "extra.txt"));
  EXPECT_TRUE(fs::is_regular_file(work_ / "out" / "hp" / "metrics.json"));
  EXPECT_EQ(testing::ReadFile(work_ / "out" / "notes.txt"), "the user's notes\n");
}

TEST_F(OutputSafety, ForceNeverReplacesTheWorkingFolderItsParentsARepositoryOrTheRoot) {
  // Even a folder that carries handy's marker.
  WriteFile(work_ / ".handy-output", "written by handy\n");
  WriteFile(dir_.path() / ".handy-output", "written by handy\n");
  WriteFile(dir_.path() / "repo" / ".git" / "HEAD", "ref: refs/heads/main\n");
  WriteFile(dir_.path() / "repo" / ".handy-output", "written by handy\n");
  const auto before = Snapshot(dir_.path());
  const std::vector<std::string> outs = {
      ".", "..", "./", "../work", "/", work_.string(), (dir_.path() / "repo").string(), "docs/.."};
  for (const std::string& out : outs) {
    const CliResult r = Run(Args({"run", kScenario, "--out", out, "--force"}, kFailing));
    EXPECT_EQ(r.exit_code, 2) << "--out " << out << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr("refusing to write over")) << "--out " << out;
    EXPECT_EQ(Snapshot(dir_.path()), before) << "--out " << out;
  }
}

TEST_F(OutputSafety, BadOutputPathsAreNamedBeforeTheSimulation) {
  WriteFile(work_ / "file.txt", "a file\n");
  fs::create_directory_symlink(work_ / "nowhere", work_ / "dangling");
  const auto before = Snapshot(dir_.path());
  struct Case {
    std::string out, fragment;
  };
  for (const Case& c :
       {Case{"file.txt/x", "file.txt is not a folder"},
        Case{"file.txt/x/y", "file.txt is not a folder"},
        Case{"file.txt", "file.txt: the output path exists and is not a folder"},
        Case{"dangling", "dangling: a symbolic link to"},
        Case{"dangling/x", "dangling is a symbolic link to"}, Case{"/proc/handy-out", "/proc"}}) {
    // Without --force and with it: the run would fail numerically (exit 3) if it started.
    for (const bool force : {false, true}) {
      std::vector<std::string> args = Args({"run", kScenario, "--out", c.out}, kFailing);
      if (force) args.push_back("--force");
      const CliResult r = Run(args);
      EXPECT_EQ(r.exit_code, 2) << "--out " << c.out << "\n" << r.err;
      EXPECT_THAT(r.err, HasSubstr(c.fragment)) << "--out " << c.out;
      EXPECT_EQ(Snapshot(dir_.path()), before) << "--out " << c.out;
    }
  }
}

TEST_F(OutputSafety, OfTwoWritersOfTheSameNewFolderTheSecondToCommitFails) {
  // Writer A is held by the test hook after its checks and its staging, just before the final
  // rename; writer B writes the same new folder meanwhile; then A goes on.
  const fs::path hook = dir_.path() / "hook";
  fs::create_directory(hook);
  CliProcess a(work_,
               Args({"run", kScenario, "--out", "out/x", "--set", "simulation.duration=2"}, kShort),
               {{"HANDY_TEST_PAUSE", "commit:" + hook.string()}});
  ASSERT_TRUE(testing::WaitUntil([&] { return fs::exists(hook / "ready"); }, 120))
      << "writer A never reached the hook: " << a.Err();
  const CliResult b = Run(Args({"run", kScenario, "--out", "out/x"}, kShort));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto b_wrote = Snapshot(work_ / "out" / "x");
  WriteFile(hook / "go", "");
  const CliResult ra = a.Wait();
  // The loser is not bad input (exit 2 is for what is found before anything runs): exit 1,
  // naming the path.
  EXPECT_EQ(ra.exit_code, 1) << ra.err;
  EXPECT_THAT(ra.err, HasSubstr("handy: error: out/x: the output folder appeared while"));
  // B's folder is whole (100 steps, not A's 200), and A left no staging folder behind.
  EXPECT_EQ(Snapshot(work_ / "out" / "x"), b_wrote);
  EXPECT_THAT(testing::ReadFile(work_ / "out" / "x" / "metrics.json"),
              HasSubstr("\"steps\": 100,"));
  EXPECT_EQ(Names(work_ / "out"), (std::set<std::string>{"x", "notes.txt"}));
}

TEST_F(OutputSafety, StaleStagingFoldersOfDeadProcessesAreRemoved) {
  // The PID of a process that has ended (reaped, so not alive).
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ::waitpid(dead, nullptr, 0);
  const std::string live = std::to_string(::getpid());
  const fs::path out = work_ / "out";
  for (const std::string& stale :
       {".x.partial-" + std::to_string(dead), ".y.old-" + std::to_string(dead)}) {
    WriteFile(out / stale / ".handy-output", "state: staging\n");
    WriteFile(out / stale / "timeseries.csv", "t\n0\n");
  }
  WriteFile(out / "y" / ".handy-output", "state: complete\n");  // .y.old-DEAD's replacement
  // Kept: a live process's staging, a folder without handy's marker, a name handy never uses,
  // and a replaced folder whose replacement is not there (it may be the only copy).
  WriteFile(out / (".x.partial-" + live) / ".handy-output", "state: staging\n");
  WriteFile(out / (".w.old-" + std::to_string(dead)) / ".handy-output", "state: complete\n");
  WriteFile(out / (".z.partial-" + std::to_string(dead)) / "mine.txt", "no marker\n");
  WriteFile(out / (".x.partial-" + std::to_string(dead) + "b") / ".handy-output", "other\n");
  const CliResult r = Run(Args({"run", kScenario, "--out", "out/x"}, kShort));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Names(out),
            (std::set<std::string>{
                "x", "y", "notes.txt", ".x.partial-" + live, ".w.old-" + std::to_string(dead),
                ".z.partial-" + std::to_string(dead), ".x.partial-" + std::to_string(dead) + "b"}));
}

}  // namespace
}  // namespace handy
