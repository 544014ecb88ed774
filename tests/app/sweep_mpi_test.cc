// `mpirun -n N handy sweep` on localhost (docs/configuration.md, "MPI"): 2 ranks, and 3 ranks
// oversubscribed with 2 threads each, write the outputs of the threaded sweep with --jobs 1
// (wall clock excepted); bad input under mpirun is one error, exit 2, nothing written; a
// rank killed mid-sweep ends the job with the finished rows on disk, and --resume (under
// mpirun too) completes the outputs. Skipped when handy was built without MPI. mpirun runs
// as root only when allowed: the tests set OMPI_ALLOW_RUN_AS_ROOT and its confirmation, as
// OpenMPI documents for containers and CI machines. A rank bound to one core (-n 1 too) runs
// one thread by default, and rank 0 warns once when --jobs asks for more.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "testing/ci.h"
#include "testing/cli.h"
#include "testing/sweep_outputs.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliProcess;
using testing::CliResult;
using testing::FolderSnapshot;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ReadFile;
using testing::SweepOutputsDiffer;
using testing::TempDir;
using testing::WriteFile;

const std::string kSource = HANDY_SOURCE_DIR;

#ifdef HANDY_MPIEXEC
const std::string kMpiexec = HANDY_MPIEXEC;
#else
const std::string kMpiexec;
#endif

/// 16 runs of 2 s of different lengths of work (testing::SmallSweepText, 4 draws).
const std::string kSweep = testing::SmallSweepText(5, 4);

/// Running as root is allowed the way OpenMPI's mpirun asks for it.
const std::vector<std::pair<std::string, std::string>> kRoot = {
    {"OMPI_ALLOW_RUN_AS_ROOT", "1"}, {"OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1"}};

class SweepMpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kMpiexec.empty()) {
      HANDY_SKIP_OR_FAIL_IN_CI("handy was built without MPI (libopenmpi-dev, scripts/setup.sh)");
    }
    file_ = WriteFile(dir_.path() / "s.yaml", kSweep);
    const CliResult r = testing::RunCliIn(
        dir_.path(), {"sweep", file_, "--out", "out/ref", "--jobs", "1", "--no-plots", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  /// mpirun MPI_ARGS handy HANDY_ARGS in the test folder, with `env` added.
  CliResult Mpirun(const std::vector<std::string>& mpi_args,
                   const std::vector<std::string>& handy_args,
                   std::vector<std::pair<std::string, std::string>> env = {}) {
    std::vector<std::string> args = mpi_args;
    args.push_back(HANDY_CLI);
    args.insert(args.end(), handy_args.begin(), handy_args.end());
    env.insert(env.end(), kRoot.begin(), kRoot.end());
    CliProcess p(dir_.path(), args, env, kMpiexec);
    return p.Wait();
  }
  fs::path Out(const std::string& name) const { return dir_.path() / "out" / name; }

  TempDir dir_;
  std::string file_;
};

TEST_F(SweepMpi, TwoAndThreeRanksWriteTheOutputsOfTheThreadedSweep) {
  const CliResult two = Mpirun({"-n", "2"}, {"sweep", file_, "--out", "out/two", "--no-plots"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_THAT(two.out, HasSubstr("sweep short: 16 runs, 12 finished, 4 failed"));
  EXPECT_THAT(two.out, HasSubstr("with 2 jobs"));  // one thread per rank by default
  EXPECT_EQ(SweepOutputsDiffer(Out("ref"), Out("two")), "");
  const CliResult three =
      Mpirun({"-n", "3", "--oversubscribe"},
             {"sweep", file_, "--out", "out/three", "--jobs", "2", "--quiet", "--no-plots"});
  ASSERT_EQ(three.exit_code, 0) << three.err;
  EXPECT_EQ(SweepOutputsDiffer(Out("ref"), Out("three")), "");
  EXPECT_THAT(ReadFile(Out("three") / "summary.json"), HasSubstr("\"jobs\": 6,"));
}

TEST_F(SweepMpi, ARankBoundToOneCoreRunsOneThreadAndMoreAreWarnedOf) {
  // `--bind-to core` (OpenMPI's default for one or two ranks) leaves each rank one CPU: the
  // default is then one thread, even for the one process of -n 1 (2 without mpirun).
  const CliResult one =
      Mpirun({"-n", "1", "--bind-to", "core"}, {"sweep", file_, "--out", "out/one", "--no-plots"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_THAT(one.out, HasSubstr("with 1 job "));
  EXPECT_THAT(one.err, Not(HasSubstr("warning")));
  EXPECT_EQ(SweepOutputsDiffer(Out("ref"), Out("one")), "");
  // Two threads asked for on each one-core rank: rank 0 warns, once; the outputs are the same.
  const CliResult two =
      Mpirun({"-n", "2", "--bind-to", "core"},
             {"sweep", file_, "--out", "out/two", "--jobs", "2", "--quiet", "--no-plots"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const std::string warning = "handy: warning: --jobs 2 threads on the 1 CPU this rank may use";
  EXPECT_THAT(two.err, HasSubstr(warning));
  EXPECT_EQ(two.err.find(warning), two.err.rfind(warning)) << two.err;
  EXPECT_EQ(SweepOutputsDiffer(Out("ref"), Out("two")), "");
  EXPECT_THAT(ReadFile(Out("two") / "summary.json"), HasSubstr("\"jobs\": 4,"));
}

TEST_F(SweepMpi, BadInputIsRefusedByRankZeroAndNothingIsWritten) {
  const std::string bad =
      WriteFile(dir_.path() / "bad.yaml",
                "name: bad\nbase: " + kSource +
                    "/scenarios/paper-hr.yaml\ngrid: {trajectory.speed: [0.2, -0.1]}\n");
  const auto before = FolderSnapshot(dir_.path());
  const CliResult r = Mpirun({"-n", "2"}, {"sweep", bad, "--no-plots", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("bad.yaml: grid.trajectory.speed"));
  // Said once, by rank 0.
  EXPECT_EQ(r.err.find("grid.trajectory.speed"), r.err.rfind("grid.trajectory.speed")) << r.err;
  EXPECT_TRUE(FolderSnapshot(dir_.path()) == before);
  // A --resume of a complete folder: nothing to run on any rank.
  const CliResult done = Mpirun({"-n", "2"}, {"sweep", file_, "--resume", "out/ref", "--quiet"});
  EXPECT_EQ(done.exit_code, 0) << done.err;
  EXPECT_THAT(done.out, HasSubstr("out/ref is complete (16 runs); nothing to run"));
}

TEST_F(SweepMpi, ARankKilledMidSweepLeavesTheRowsAndResumeCompletesThem) {
  // Rank 1 is held once its first run ended, before it sends the row; killed there, it takes
  // the job down (mpirun aborts the other ranks).
  const fs::path hook = dir_.path() / "hook";
  fs::create_directories(hook);
  std::vector<std::string> args = {"-n",    "2",     HANDY_CLI,    "sweep",  file_,
                                   "--out", "out/k", "--no-plots", "--quiet"};
  auto env = kRoot;
  env.emplace_back("HANDY_TEST_PAUSE", "mpi-worker-row:" + hook.string());
  CliProcess p(dir_.path(), args, env, kMpiexec);
  ASSERT_TRUE(testing::WaitUntil([&] { return fs::exists(hook / "ready"); }, 300)) << p.Err();
  const int rank1 = std::stoi(ReadFile(hook / "ready"));
  ASSERT_GT(rank1, 0);
  ::kill(rank1, SIGKILL);
  const CliResult r = p.Wait();
  EXPECT_NE(r.exit_code, 0) << r.err;
  // What rank 0 had written stays, marked resumable; rank 1's run is not in it.
  const std::string marker = ReadFile(Out("k") / ".handy-output");
  EXPECT_THAT(marker, HasSubstr("resumable: yes"));
  const std::string csv = ReadFile(Out("k") / "runs.csv");
  const size_t rows = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  EXPECT_LT(rows, 16u);
  const CliResult resumed =
      Mpirun({"-n", "2"}, {"sweep", file_, "--resume", "out/k", "--no-plots"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("resumed out/k: " + std::to_string(rows) + " of 16 runs"));
  EXPECT_EQ(SweepOutputsDiffer(Out("ref"), Out("k")), "");
}

}  // namespace
}  // namespace handy
