// The sweep's statistics and reports (src/io/sweep_report.cc) on outcomes made by hand, no
// simulation: the statistics of a group are those of its finished runs (sample standard
// deviation), the worst run is the one with the largest peak position error, and runs.csv
// quotes what needs quoting (RFC 4180).
#include "handy/io/sweep_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace handy::io {
namespace {

// Two grid points of three samples; in point 1, run 4 failed and run 5 is forbidden.
struct Fixture {
  Sweep sweep;
  std::vector<SweepRun> runs;
  SweepResult result;
  Fixture() {
    sweep.name = "s";
    sweep.base = "/b/base.yaml";
    sweep.grid.push_back(
        {"trajectory.speed", {"0.2", "0.3"}, {"trajectory.speed"}, {{"0.2"}, {"0.3"}}});
    sweep.monte_carlo.samples = 3;
    const double e_y[6] = {0.001, 0.002, 0.006, 0.004, 0.5, 0.0};
    for (size_t i = 0; i < 6; ++i) {
      SweepRun r;
      r.index = i;
      r.point = i / 3;
      r.sample = i % 3;
      r.grid_choice = {r.point};
      r.overrides = {{"name=s-" + std::to_string(i), "name"},
                     {"trajectory.speed=" + sweep.grid[0].values[r.point], "grid.trajectory.speed"},
                     {"controller.note=a, \"b\"", "set"}};
      runs.push_back(r);
      SweepRunOutcome o;
      o.simulated = i != 5;
      o.forbidden = i == 5;
      o.status = i == 4 ? SimulationStatus::kNonFinite : SimulationStatus::kFinished;
      o.message = i == 4 ? "diverged, at t = 1 s" : "";
      o.metrics.max_abs_e_y_m = e_y[i];
      o.metrics.max_abs_e_x_m = 0.003;
      result.runs.push_back(o);
    }
  }
};

TEST(SummarizeSweep, StatisticsOfTheFinishedRunsOfEachGroup) {
  const Fixture f;
  const std::vector<SweepGroup> groups = SummarizeSweep(f.sweep, f.runs, f.result);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].label, "trajectory.speed=0.2");
  EXPECT_EQ(groups[0].runs, 3u);
  EXPECT_EQ(groups[0].finished, 3u);
  EXPECT_EQ(groups[1].finished, 1u);  // the failed and the forbidden run do not count
  EXPECT_EQ(groups[1].forbidden, 1u);
  const size_t y = SweepQuantityIndex("max_abs_e_y_mm");
  const SweepStat& s = groups[0].stats[y];
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);               // mm: (1 + 2 + 6) / 3
  EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(7.0));  // ((4 + 1 + 9) / (3 - 1))^(1/2)
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 6.0);
  EXPECT_EQ(groups[1].stats[y].count, 1u);
  EXPECT_DOUBLE_EQ(groups[1].stats[y].stddev, 0.0);  // one run: no spread
  // The worst run: the largest of the three peaks (run 2's e_y of 6 mm; in point 1 only run 3
  // finished, with e_x of 3 mm above its e_y).
  EXPECT_TRUE(groups[0].has_worst);
  EXPECT_EQ(groups[0].worst, 2u);
  EXPECT_EQ(groups[1].worst, 3u);
  const size_t xyz = SweepQuantityIndex("max_abs_e_xyz_mm");
  EXPECT_DOUBLE_EQ(groups[1].stats[xyz].max, 4.0);
}

TEST(RunsCsv, OneRowPerRunWithStatusAndQuotedFields) {
  const Fixture f;
  const std::string csv = RunsCsv(f.sweep, f.runs, f.result);
  size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 7u);  // the header and 6 rows
  EXPECT_EQ(csv.rfind("index,trajectory.speed,", 0), 0u) << csv.substr(0, 80);
  EXPECT_NE(csv.find(",failed,\"diverged, at t = 1 s\","), std::string::npos);
  EXPECT_NE(csv.find(",forbidden,"), std::string::npos);
  // The overrides joined with ';', the name left out, the quote doubled.
  EXPECT_NE(csv.find("\"trajectory.speed=0.3;controller.note=a, \"\"b\"\"\""), std::string::npos)
      << csv;
}

TEST(SweepSummary, MarkdownAndJsonNameTheWorstRunAndTheFailure) {
  const Fixture f;
  const std::string md = SweepSummaryMarkdown(f.sweep, f.runs, f.result);
  EXPECT_NE(md.find("trajectory.speed=0.2"), std::string::npos);
  EXPECT_NE(md.find("diverged, at t = 1 s"), std::string::npos);
  const std::string json = SweepSummaryJson(f.sweep, f.runs, f.result);
  EXPECT_NE(json.find("\"max_abs_e_xyz_mm\""), std::string::npos);
  EXPECT_NE(json.find(ReproduceCommand(f.sweep, f.runs[2]).substr(0, 20)), std::string::npos);
}

TEST(SweepPercentile, NearestRankIsAlwaysOneOfTheValues) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_EQ(SweepPercentile(x, 25.0), 1.0);  // ceil(1) = 1st
  EXPECT_EQ(SweepPercentile(x, 26.0), 2.0);  // ceil(1.04) = 2nd
  EXPECT_EQ(SweepPercentile(x, 50.0), 2.0);  // ceil(2) = 2nd: no mean of the middle two
  EXPECT_EQ(SweepPercentile(x, 95.0), 4.0);  // ceil(3.8) = 4th
  EXPECT_EQ(SweepPercentile(x, 100.0), 4.0);
  std::vector<double> y(20);
  for (size_t i = 0; i < y.size(); ++i) y[i] = static_cast<double>(i + 1);
  EXPECT_EQ(SweepPercentile(y, 5.0), 1.0);    // ceil(1) = 1st of 20
  EXPECT_EQ(SweepPercentile(y, 95.0), 19.0);  // ceil(19) = 19th
  y.back() = INFINITY;                        // one failure in 20: not at the 95th
  EXPECT_EQ(SweepPercentile(y, 95.0), 19.0);
  y[18] = INFINITY;  // two: the 95th is a failure
  EXPECT_EQ(SweepPercentile(y, 95.0), INFINITY);
  EXPECT_THROW(SweepPercentile({}, 50.0), std::invalid_argument);
  EXPECT_THROW(SweepPercentile(x, 0.0), std::invalid_argument);
}

TEST(SummarizeSweep, PercentilesCountAFailedRunAsInfiniteAndSuccessNeedsTheThreshold) {
  Fixture f;
  const size_t xyz = SweepQuantityIndex("max_abs_e_xyz_mm");
  // Without a threshold, success is finishing.
  std::vector<SweepGroup> groups = SummarizeSweep(f.sweep, f.runs, f.result);
  EXPECT_EQ(groups[0].succeeded, 3u);
  EXPECT_EQ(groups[1].succeeded, 1u);
  // Point 0: peaks 3, 3, 6 mm (e_x 3 mm above e_y 1 and 2 mm).
  EXPECT_EQ(groups[0].stats[xyz].ranked, 3u);
  EXPECT_DOUBLE_EQ(groups[0].stats[xyz].p05, 3.0);
  EXPECT_DOUBLE_EQ(groups[0].stats[xyz].p50, 3.0);
  EXPECT_DOUBLE_EQ(groups[0].stats[xyz].p95, 6.0);
  // Point 1: run 3 finished (4 mm), run 4 failed (+inf), run 5 forbidden (not ranked); the
  // failed run's 500 mm up to its failure is not used.
  EXPECT_EQ(groups[1].stats[xyz].ranked, 2u);
  EXPECT_DOUBLE_EQ(groups[1].stats[xyz].p50, 4.0);
  EXPECT_EQ(groups[1].stats[xyz].p95, INFINITY);
  EXPECT_DOUBLE_EQ(groups[1].stats[xyz].max, 4.0);  // the mean and max stay the finished runs'
  // Within 5 mm: runs 0, 1 and 3.
  f.sweep.success_max_error = 0.005;
  groups = SummarizeSweep(f.sweep, f.runs, f.result);
  EXPECT_EQ(groups[0].succeeded, 2u);
  EXPECT_EQ(groups[1].succeeded, 1u);
  const std::string json = SweepSummaryJson(f.sweep, f.runs, f.result);
  EXPECT_NE(json.find("\"success_max_error_m\": 0.005"), std::string::npos);
  EXPECT_NE(json.find("\"p95\": \"inf\""), std::string::npos);       // JSON has no infinity
  EXPECT_NE(json.find("\"success_rate\": 0.5"), std::string::npos);  // 1 of 2 not forbidden
  const std::string md = SweepSummaryMarkdown(f.sweep, f.runs, f.result);
  EXPECT_NE(md.find("2 succeeded (peak position error <= 5.0 mm)"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3.00 | 6.00 | 3.00 | 6.00 |"), std::string::npos)
      << md;  // min max median 95th
}

}  // namespace
}  // namespace handy::io
