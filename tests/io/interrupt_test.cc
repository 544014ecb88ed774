// The stop flag and the test hook (src/io/interrupt.cc) at the function level: the flag and the
// signal it records are set by the first SIGINT or SIGTERM after InstallStopHandlers, which
// leaves the process running; the handler is then reset to the default action, so a second
// signal of the same kind ends the process; the test hook holds the process at its place only,
// once, after writing FOLDER/ready, until FOLDER/go exists. Each case that raises a signal or
// reads the hook (once per process) runs in a child process of its own (a death test); the
// commands stopped by real signals are tests/app/signals_test.cc.
#include "handy/io/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "testing/cli.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;

/// The handler installed for `signal` now.
void (*HandlerOf(int signal))(int) {
  struct sigaction now;
  ::sigaction(signal, nullptr, &now);
  return now.sa_handler;
}

TEST(SignalName, NamesTheTwoStopSignalsAndNumbersTheOthers) {
  EXPECT_EQ(SignalName(SIGINT), "SIGINT");
  EXPECT_EQ(SignalName(SIGTERM), "SIGTERM");
  EXPECT_EQ(SignalName(SIGUSR1), "signal " + std::to_string(SIGUSR1));
  EXPECT_EQ(SignalName(0), "signal 0");
}

TEST(StopFlag, IsClearUntilASignalComes) {
  ASSERT_NE(StopFlag(), nullptr);
  EXPECT_FALSE(StopFlag()->load());
  EXPECT_EQ(StopSignal(), 0);
}

// Exit code 0 when every check holds in the child, else the number of the first that failed.
int FirstSignalSetsTheFlagAndResetsTheHandler(int signal) {
  if (StopFlag()->load() || StopSignal() != 0) return 1;
  InstallStopHandlers();
  if (HandlerOf(SIGINT) == SIG_DFL || HandlerOf(SIGTERM) == SIG_DFL) return 2;
  if (StopFlag()->load()) return 3;  // installing sets nothing
  ::raise(signal);                   // handled synchronously: the process goes on
  if (!StopFlag()->load()) return 4;
  if (StopSignal() != signal) return 5;
  if (HandlerOf(signal) != SIG_DFL) return 6;  // SA_RESETHAND: the next one is the default
  const int other = signal == SIGINT ? SIGTERM : SIGINT;
  if (HandlerOf(other) == SIG_DFL) return 7;  // the other signal's handler stays
  return 0;
}

TEST(StopHandlersDeathTest, TheFirstSigintSetsTheFlagAndTheProcessGoesOn) {
  EXPECT_EXIT(std::_Exit(FirstSignalSetsTheFlagAndResetsTheHandler(SIGINT)),
              ::testing::ExitedWithCode(0), "");
}

TEST(StopHandlersDeathTest, TheFirstSigtermSetsTheFlagAndTheProcessGoesOn) {
  EXPECT_EXIT(std::_Exit(FirstSignalSetsTheFlagAndResetsTheHandler(SIGTERM)),
              ::testing::ExitedWithCode(0), "");
}

TEST(StopHandlersDeathTest, ASecondSignalOfTheSameKindEndsTheProcess) {
  for (const int signal : {SIGINT, SIGTERM}) {
    EXPECT_EXIT(
        {
          InstallStopHandlers();
          ::raise(signal);
          ::raise(signal);  // the default action: the process ends here
          std::_Exit(0);
        },
        ::testing::KilledBySignal(signal), "")
        << SignalName(signal);
  }
}

// The hook "run:FOLDER" with FOLDER/go already there: TestPause at another place returns at
// once and writes nothing; at "run" it writes FOLDER/ready with the process id, returns once go
// exists, and a second TestPause("run") holds nothing (the ready file is not written again).
int HookHoldsOnlyItsPlaceOnce(const fs::path& folder) {
  ::setenv(kTestPauseVariable, ("run:" + folder.string()).c_str(), 1);
  std::ofstream(folder / "go") << "go\n";
  if (TestPauseSet("row") || TestPauseSet("commit") || TestPauseSet("ru")) return 1;
  if (!TestPauseSet("run")) return 2;
  TestPause("row");
  if (fs::exists(folder / "ready")) return 3;
  TestPause("run");
  std::string pid;
  std::ifstream(folder / "ready") >> pid;
  if (pid != std::to_string(::getpid())) return 4;
  fs::remove(folder / "ready");
  TestPause("run");
  if (fs::exists(folder / "ready")) return 5;
  return 0;
}

TEST(TestPauseDeathTest, HoldsOnlyAtItsPlaceAndOnlyOnce) {
  const handy::testing::TempDir dir;
  EXPECT_EXIT(std::_Exit(HookHoldsOnlyItsPlaceOnce(dir.path())), ::testing::ExitedWithCode(0), "");
}

// Malformed or absent: no place is held.
int HookWithoutAColonHoldsNothing() {
  ::setenv(kTestPauseVariable, "run", 1);
  return TestPauseSet("run") || TestPauseSet("") ? 1 : 0;
}

TEST(TestPauseDeathTest, AValueWithoutAFolderHoldsNothing) {
  EXPECT_EXIT(std::_Exit(HookWithoutAColonHoldsNothing()), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace handy::io
