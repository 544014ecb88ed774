// The progress of a sweep (app/sweep_progress.h) as a terminal shows it (one live line
// rewritten in place: runs done / total, failed, runs per second, elapsed, time left) and as a
// log gets it (today's lines, one per 5 % of the runs), fed the times it would see: nothing
// for a sweep done within a second, at most one update a second.
#include "app/sweep_progress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace handy::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// What the progress wrote into a temporary file.
std::string Written(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

TEST(SweepProgress, OnATerminalOneLiveLineWithFailedRateAndTimeLeft) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    SweepProgress p("s", f, /*tty=*/true);
    p.Update(1, 100, 0, 0.5);  // within the first second: nothing
    EXPECT_EQ(Written(f), "");
    p.Update(25, 100, 3, 2.0);
    p.Update(26, 100, 3, 2.5);  // half a second later: not shown
    p.Update(50, 100, 7, 4.0);
    p.Update(100, 100, 9, 8.0);
  }
  const std::string s = Written(f);
  std::fclose(f);
  EXPECT_EQ(s,
            "\r\033[Ksweep s: 25/100 runs (25%), 3 failed, 12.5 runs/s, 2.0 s elapsed, about 6.0 s "
            "left"
            "\r\033[Ksweep s: 50/100 runs (50%), 7 failed, 12.5 runs/s, 4.0 s elapsed, about 4.0 s "
            "left"
            "\r\033[Ksweep s: 100/100 runs (100%), 9 failed, 12.5 runs/s, 8.0 s elapsed, done\n");
}

TEST(SweepProgress, InALogTheLinesOfEvery5PercentWithoutTheLiveLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    SweepProgress p("s", f, /*tty=*/false);
    p.Update(1, 100, 1, 1.5);   // 1 %: below the first 5 %
    p.Update(5, 100, 1, 2.0);   // 5 %
    p.Update(6, 100, 1, 3.5);   // still 5 %
    p.Update(10, 100, 1, 4.0);  // 10 %
    p.Update(100, 100, 2, 9.0);
  }
  const std::string s = Written(f);
  std::fclose(f);
  EXPECT_EQ(s,
            "sweep s: 5/100 runs (5%), 2.0 s elapsed, about 38.0 s left\n"
            "sweep s: 10/100 runs (10%), 4.0 s elapsed, about 36.0 s left\n"
            "sweep s: 100/100 runs (100%), 9.0 s elapsed, done\n");
  EXPECT_THAT(s, Not(HasSubstr("\r")));
}

TEST(SweepProgress, ASweepDoneWithinASecondShowsNothing) {
  for (bool tty : {true, false}) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    {
      SweepProgress p("s", f, tty);
      p.Update(1, 2, 0, 0.2);
      p.Update(2, 2, 1, 0.4);
    }
    EXPECT_EQ(Written(f), "") << tty;
    std::fclose(f);
  }
}

}  // namespace
}  // namespace handy::cli
