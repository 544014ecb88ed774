// ReadSweepShards and WriteMergedSweep (src/io/sweep_merge.cc) at the function level: the
// shards of a sweep, given in any order, read back to every run's outcome of the sweep run in
// one piece, and written merged to its outputs; a missing, duplicated, foreign (another sweep,
// another shard count), incomplete or no shard is refused with an InputError naming the folder
// and the fault, and the merged folder may not be a shard. The command (`handy merge`, shards
// run as processes) is tests/app/sweep_shards_test.cc.
#include "handy/io/sweep_merge.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "handy/io/input_error.h"
#include "handy/io/sweep.h"
#include "handy/io/sweep_report.h"
#include "testing/cli.h"
#include "testing/sweep_outputs.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;
using handy::testing::ReadFile;
using handy::testing::RunsCsvWithoutWallClock;
using handy::testing::SweepOutputsDiffer;
using handy::testing::TempDir;
using handy::testing::WriteFile;

/// The sweep file at `file` run into `out`, whole or as shard `index` of `count`.
SweepResult RunShard(const std::string& file, const fs::path& out, size_t index, size_t count) {
  const Sweep sweep = LoadSweep(file);
  SweepOptions options;
  options.jobs = 1;
  options.shard = {index, count};
  return RunSweep(sweep, ExpandSweep(sweep), out, options);
}

/// The small sweep (8 runs of 2 s, testing::SmallSweepText) whole and in 3 shards.
class SweepMerge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    file_ = WriteFile(dir_->path() / "s.yaml", handy::testing::SmallSweepText(3));
    RunShard(file_, Whole(), 0, 1);
    for (size_t i = 0; i < 3; ++i) RunShard(file_, Shard(i), i, 3);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path Whole() { return dir_->path() / "whole"; }
  static fs::path Shard(size_t i, size_t n = 3) {
    return dir_->path() / ("shard-" + std::to_string(i) + "-of-" + std::to_string(n));
  }
  /// The InputError ReadSweepShards throws for `dirs` ("no error" when it reads them).
  static std::string Refusal(const std::vector<fs::path>& dirs) {
    try {
      ReadSweepShards(dirs);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }

  static TempDir* dir_;
  static std::string file_;
};
TempDir* SweepMerge::dir_ = nullptr;
std::string SweepMerge::file_;

TEST_F(SweepMerge, ShardsInAnyOrderReadBackToTheWholeSweepsRuns) {
  const SweepShards shards = ReadSweepShards({Shard(2), Shard(0), Shard(1)});
  EXPECT_EQ(shards.dirs, (std::vector<fs::path>{Shard(0), Shard(1), Shard(2)}));  // shard order
  ASSERT_EQ(shards.runs.size(), 8u);
  ASSERT_EQ(shards.result.runs.size(), 8u);
  EXPECT_EQ(shards.sweep.file, file_);
  EXPECT_EQ(shards.result.jobs, 3);  // one thread in each shard
  // Every run's outcome is the whole sweep's (runs.csv: status, message, every metric).
  const std::string whole_csv = ReadFile(Whole() / "runs.csv");
  EXPECT_EQ(RunsCsvWithoutWallClock(RunsCsv(shards.sweep, shards.runs, shards.result)),
            RunsCsvWithoutWallClock(whole_csv));
  size_t finished = 0;
  for (const SweepRunOutcome& o : shards.result.runs) finished += o.finished() ? 1 : 0;
  EXPECT_EQ(finished, 6u);  // the grid's last point (pitched at 85 deg, pitching) fails twice

  const fs::path merged = dir_->path() / "merged";
  WriteMergedSweep(shards, merged, /*force=*/false);
  EXPECT_EQ(SweepOutputsDiffer(Whole(), merged), "");
  EXPECT_EQ(ReadFile(merged / "sweep.yaml"), ReadFile(Shard(0) / "sweep.yaml"));
  // Written once: the folder is not replaced without force, and with force it is.
  EXPECT_THROW(WriteMergedSweep(shards, merged, /*force=*/false), InputError);
  WriteMergedSweep(shards, merged, /*force=*/true);
  EXPECT_EQ(SweepOutputsDiffer(Whole(), merged), "");
  fs::remove_all(merged);
}

TEST_F(SweepMerge, RefusesNoShardAMissingOneAndADuplicatedOne) {
  EXPECT_EQ(Refusal({}), "merge: expected the shard folders to merge");
  EXPECT_EQ(Refusal({Shard(0), Shard(2)}), "merge: shard 1/3 is missing (given: 0/3 in " +
                                               Shard(0).string() + ", 2/3 in " + Shard(2).string() +
                                               "); run it with --shard 1/3");
  const fs::path copy = dir_->path() / "copy";
  fs::copy(Shard(1), copy);
  EXPECT_EQ(
      Refusal({Shard(0), Shard(1), copy, Shard(2)}),
      copy.string() + ": shard 1/3 is given twice: " + Shard(1).string() + " and " + copy.string());
  fs::remove_all(copy);
}

TEST_F(SweepMerge, RefusesAShardOfAnotherSweepOrAnotherCount) {
  const std::string other =
      WriteFile(dir_->path() / "other.yaml", handy::testing::SmallSweepText(4));
  const fs::path foreign = dir_->path() / "foreign";
  RunShard(other, foreign, 2, 3);
  EXPECT_EQ(Refusal({Shard(0), Shard(1), foreign}),
            foreign.string() + ": a shard of another sweep than " + Shard(0).string() +
                " (sweep.yaml differs: line 12 is '  seed: 4' there and '  seed: 3' for this "
                "sweep)");
  RunShard(file_, Shard(1, 2), 1, 2);
  EXPECT_EQ(Refusal({Shard(0), Shard(1), Shard(1, 2)}),
            Shard(1, 2).string() + ": shard 1/2, while " + Shard(0).string() +
                " is shard 0/3: the shards of one sweep have the same count");
  // Not a sweep folder at all.
  const fs::path mine = dir_->path() / "mine";
  WriteFile(mine / "notes.txt", "mine\n");
  EXPECT_NE(Refusal({Shard(0), mine}).find(mine.string() + ": not a folder handy wrote"),
            std::string::npos);
  fs::remove_all(foreign);
  fs::remove_all(Shard(1, 2));
  fs::remove_all(mine);
}

// Shard 1 (runs 1, 4, 7) with the row of run 4 gone: refused, naming the run and the resume.
TEST_F(SweepMerge, RefusesAnIncompleteShardNamingItsMissingRunsAndTheResume) {
  const fs::path cut = dir_->path() / "cut";
  fs::copy(Shard(1), cut);
  std::string csv = ReadFile(cut / "runs.csv");
  const size_t row = csv.find("\n4,");
  ASSERT_NE(row, std::string::npos) << csv;
  csv.erase(row + 1, csv.find('\n', row + 1) - row);
  WriteFile(cut / "runs.csv", csv);
  EXPECT_EQ(Refusal({Shard(0), cut, Shard(2)}),
            cut.string() +
                ": shard 1/3 is not complete (1 of its 3 runs have no row: 4): "
                "'handy sweep " +
                file_ + " --shard 1/3 --resume " + cut.string() + "' completes it");
  fs::remove_all(cut);
}

TEST_F(SweepMerge, TheMergedFolderIsNotOneOfTheShards) {
  const SweepShards shards = ReadSweepShards({Shard(0), Shard(1), Shard(2)});
  const std::string before = ReadFile(Shard(1) / "runs.csv");
  try {
    WriteMergedSweep(shards, Shard(1).string() + "/", /*force=*/true);
    ADD_FAILURE() << "merged into a shard";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the merged folder cannot be one of the shards"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ReadFile(Shard(1) / "runs.csv"), before);
}

}  // namespace
}  // namespace handy::io
