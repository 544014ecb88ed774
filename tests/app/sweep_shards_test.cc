// Shards and handy merge (docs/configuration.md, "Shards and job arrays"): 3 shards of a sweep
// run as background processes at the same time (as a job array's tasks would) and merged give
// the outputs of the sweep run in one piece (wall clock excepted); merge refuses a missing, a
// duplicated and a foreign shard, and an unfinished one, naming them; bad --shard values are
// refused. Nothing is written by a refused command.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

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
std::string SweepText(int seed) { return testing::SmallSweepText(seed); }

class SweepShards : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = WriteFile(dir_.path() / "s.yaml", SweepText(3));
    ASSERT_EQ(Cli({"sweep", file_, "--out", "out/whole", "--jobs", "1"}).exit_code, 0);
    // The 3 shards at the same time, as background processes.
    std::vector<std::unique_ptr<CliProcess>> shards;
    for (int i = 0; i < 3; ++i) {
      shards.push_back(std::make_unique<CliProcess>(
          dir_.path(), std::vector<std::string>{"sweep", file_, "--shard", std::to_string(i) + "/3",
                                                "--jobs", "1", "--no-plots", "--quiet"}));
    }
    for (auto& p : shards) {
      const CliResult r = p->Wait();
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_THAT(r.out, HasSubstr("once the 3 shards are complete: handy merge"));
    }
  }
  CliResult Cli(std::vector<std::string> args) {
    args.insert(args.end(), {"--no-plots", "--quiet"});
    return testing::RunCliIn(dir_.path(), args);
  }
  std::string Shard(int i, int n = 3) const {
    return "out/short.shard-" + std::to_string(i) + "-of-" + std::to_string(n);
  }
  /// Merge is refused with `message`, exit 2, nothing written.
  void ExpectRefused(const std::vector<std::string>& dirs, const std::string& message) {
    const auto before = FolderSnapshot(dir_.path());
    std::vector<std::string> args = {"merge"};
    args.insert(args.end(), dirs.begin(), dirs.end());
    args.insert(args.end(), {"--out", "out/merged"});
    const CliResult r = Cli(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_TRUE(FolderSnapshot(dir_.path()) == before) << "the refused merge wrote something";
  }

  TempDir dir_;
  std::string file_;
};

TEST_F(SweepShards, ThreeShardsMergedEqualTheWholeSweep) {
  // Each shard holds its runs only, index i modulo 3, and no statistics.
  const std::string csv1 = ReadFile(dir_.path() / Shard(1) / "runs.csv");
  EXPECT_THAT(csv1, HasSubstr("\n1,"));
  EXPECT_THAT(csv1, HasSubstr("\n4,"));
  EXPECT_THAT(csv1, HasSubstr("\n7,"));
  EXPECT_EQ(std::count(csv1.begin(), csv1.end(), '\n'), 4);
  EXPECT_FALSE(fs::exists(dir_.path() / Shard(1) / "summary.json"));
  EXPECT_THAT(ReadFile(dir_.path() / Shard(1) / "summary.md"), HasSubstr("shard 1 of 3"));
  // Merged in any order: the whole sweep's outputs.
  const CliResult r = Cli({"merge", Shard(2), Shard(0), Shard(1), "--out", "out/merged"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(SweepOutputsDiffer(dir_.path() / "out" / "whole", dir_.path() / "out" / "merged"), "");
  // The default folder is the sweep's name.
  const CliResult d = Cli({"merge", Shard(0), Shard(1), Shard(2)});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_THAT(d.out, HasSubstr("table: out/short/runs.csv"));
  EXPECT_EQ(SweepOutputsDiffer(dir_.path() / "out" / "whole", dir_.path() / "out" / "short"), "");
}

TEST_F(SweepShards, MergeRefusesAMissingShard) {
  ExpectRefused({Shard(0), Shard(2)},
                "handy: error: merge: shard 1/3 is missing (given: 0/3 in out/short.shard-0-of-3, "
                "2/3 in out/short.shard-2-of-3); run it with --shard 1/3");
}

TEST_F(SweepShards, MergeRefusesADuplicatedShard) {
  fs::copy(dir_.path() / Shard(1), dir_.path() / "out" / "copy");
  ExpectRefused({Shard(0), Shard(1), "out/copy", Shard(2)},
                "handy: error: out/copy: shard 1/3 is given twice: out/short.shard-1-of-3 and "
                "out/copy");
}

TEST_F(SweepShards, MergeRefusesAForeignShard) {
  // Shard 2 of the same sweep with another seed: another sweep.
  const std::string other = WriteFile(dir_.path() / "other.yaml", SweepText(4));
  ASSERT_EQ(Cli({"sweep", other, "--shard", "2/3", "--out", "out/foreign"}).exit_code, 0);
  ExpectRefused({Shard(0), Shard(1), "out/foreign"},
                "handy: error: out/foreign: a shard of another sweep than out/short.shard-0-of-3 "
                "(sweep.yaml differs: line 12 is '  seed: 4' there and '  seed: 3' for this "
                "sweep)");
  // Of another count.
  ASSERT_EQ(Cli({"sweep", file_, "--shard", "1/2"}).exit_code, 0);
  ExpectRefused({Shard(0), Shard(1), Shard(1, 2)},
                "handy: error: out/short.shard-1-of-2: shard 1/2, while out/short.shard-0-of-3 is "
                "shard 0/3: the shards of one sweep have the same count");
  // Not a sweep folder.
  WriteFile(dir_.path() / "mine" / "notes.txt", "mine\n");
  ExpectRefused({Shard(0), "mine"}, "handy: error: mine: not a folder handy wrote");
}

TEST_F(SweepShards, MergeRefusesAnUnfinishedShardNamingTheResume) {
  // Shard 1 again, killed after its first row.
  fs::remove_all(dir_.path() / Shard(1));
  const fs::path hook = dir_.path() / "hook";
  fs::create_directories(hook);
  {
    CliProcess p(dir_.path(), {"sweep", file_, "--shard", "1/3", "--jobs", "1", "--no-plots"},
                 {{"HANDY_TEST_PAUSE", "row-1:" + hook.string()}});
    ASSERT_TRUE(testing::WaitUntil([&] { return fs::exists(hook / "ready"); }, 300)) << p.Err();
    p.Signal(SIGKILL);
    p.Wait();
  }
  fs::remove_all(hook);
  ExpectRefused({Shard(0), Shard(1), Shard(2)},
                "handy: error: out/short.shard-1-of-3: shard 1/3 is not complete (2 of its 3 runs "
                "have no row: 4, 7): 'handy sweep " +
                    file_ + " --shard 1/3 --resume out/short.shard-1-of-3' completes it");
  // Completed as it says, the merge goes through.
  ASSERT_EQ(Cli({"sweep", file_, "--shard", "1/3", "--resume", Shard(1)}).exit_code, 0);
  // A resume with another shard is refused.
  const CliResult wrong = Cli({"sweep", file_, "--shard", "2/3", "--resume", Shard(1)});
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_THAT(wrong.err, HasSubstr("--resume: the folder holds shard 1/3 of the sweep, and this "
                                   "command runs shard 2/3"));
  const CliResult r = Cli({"merge", Shard(0), Shard(1), Shard(2), "--out", "out/merged"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(SweepOutputsDiffer(dir_.path() / "out" / "whole", dir_.path() / "out" / "merged"), "");
}

TEST(SweepShardOption, BadShardsAreRefusedBeforeAnything) {
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "s.yaml", SweepText(3));
  const auto before = FolderSnapshot(dir.path());
  struct Case {
    const char* shard;
    const char* message;
  };
  for (const Case& c :
       {Case{"3/2", "--shard: i must be below N: expected i/N"}, Case{"2/2", "i must be below N"},
        Case{"0/0", "--shard: N must be at least 1: expected i/N"},
        Case{"x",
             "expected i/N, shard i of N with 0 <= i < N (e.g. 0/4 .. 3/4), "
             "got 'x'"},
        Case{"-1/2", "got '-1/2'"}, Case{"1/", "got '1/'"}, Case{"1/2/3", "got '1/2/3'"}}) {
    const CliResult r =
        testing::RunCliIn(dir.path(), {"sweep", file, "--shard", c.shard, "--no-plots", "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << c.shard << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.shard;
    EXPECT_EQ(FolderSnapshot(dir.path()), before) << c.shard;
  }
}

}  // namespace
}  // namespace handy
