// The rows of a sweep folder read back (src/io/sweep_folder.cc), on outcomes made by hand (no
// simulation): every row reads back to the outcome it was written from, bit for bit, so that
// a resumed sweep writes the same files as one never stopped; a cut last line is a damaged
// tail (redone), while a row of another sweep, a row whose text is not what handy writes, a
// wrong header or a run given twice are refused with the line named. (A number changed by
// hand into another valid number is not detectable: the rows carry no checksum.)
#include "io/sweep_folder.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "handy/io/input_error.h"
#include "handy/io/sweep_report.h"

namespace handy::io::detail {
namespace {

using ::testing::HasSubstr;

// One grid key of two values, two Monte Carlo samples (one drawn number): four runs. Run 1
// failed numerically (metrics up to its failure), run 2 could not start (no metrics), run 3
// has a message with a comma, a quote and a line break.
struct Fixture {
  Sweep sweep;
  std::vector<SweepRun> runs;
  std::vector<SweepRunOutcome> outcomes;
  Fixture() {
    sweep.name = "s";
    sweep.base = "/b/base.yaml";
    sweep.grid.push_back(
        {"controller.solution", {"roll", "yaw"}, {"controller.solution"}, {{"roll"}, {"yaw"}}});
    sweep.monte_carlo.samples = 2;
    sweep.monte_carlo.uniform.push_back({"trajectory.speed", {0.1}, {0.3}, false});
    for (size_t i = 0; i < 4; ++i) {
      SweepRun r;
      r.index = i;
      r.point = i / 2;
      r.sample = i % 2;
      r.grid_choice = {r.point};
      r.draws = {0.1 + 0.2 * std::sqrt(static_cast<double>(i) / 7.0)};  // full 17 digits
      r.overrides = {
          {"name=s-" + std::to_string(i), "name"},
          {"controller.solution=" + sweep.grid[0].values[r.point], "grid.controller.solution"},
          {"trajectory.speed=" + fmt::format("{}", r.draws[0]), "monte_carlo.uniform.x"}};
      runs.push_back(r);
      SweepRunOutcome o;
      o.simulated = i != 2;
      o.status = i == 1 ? SimulationStatus::kNonFinite : SimulationStatus::kFinished;
      o.message = i == 1 ? "diverged at t = 1 s" : i == 2 ? "cannot build" : "";
      if (i == 3) o.message = "a, \"b\"\nc";
      o.metrics.steps = 1000 + static_cast<long>(i);
      o.metrics.sim_time_s = 10.0 / 3.0;
      o.metrics.max_abs_e_x_m = 1.0 / (3.0 + static_cast<double>(i));
      o.metrics.rms_e_y_m = 1e-300;
      o.metrics.final_e_psi_deg = -0.0;
      o.metrics.thrust_effort_N2s = std::numeric_limits<double>::infinity();
      o.wall_time_s = 0.123456789;
      o.steps_per_second = 1.5e6;
      outcomes.push_back(o);
    }
  }
  std::string Row(size_t i) const { return RunsCsvRow(sweep, runs[i], outcomes[i]); }
};

TEST(ParseSweepRows, EveryRowReadsBackToItsOutcomeBitForBit) {
  const Fixture f;
  // In the order the runs ended, not by index.
  const std::string text = RunsCsvHeader(f.sweep) + f.Row(3) + f.Row(0) + f.Row(2) + f.Row(1);
  const SweepRows rows = ParseSweepRows(f.sweep, f.runs, text, "runs.csv");
  EXPECT_EQ(rows.rows, 4u);
  EXPECT_FALSE(rows.damaged_tail);
  EXPECT_EQ(rows.good_bytes, text.size());
  for (size_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(rows.outcomes[i]) << i;
    const SweepRunOutcome& o = *rows.outcomes[i];
    EXPECT_EQ(o.simulated, f.outcomes[i].simulated) << i;
    EXPECT_EQ(o.finished(), f.outcomes[i].finished()) << i;
    EXPECT_EQ(o.message, f.outcomes[i].message) << i;
    EXPECT_EQ(RunsCsvRow(f.sweep, f.runs[i], o), f.Row(i)) << i;
    if (!o.simulated) continue;
    EXPECT_EQ(o.metrics.steps, f.outcomes[i].metrics.steps);
    for (const MetricField& m : kMetricFields) {
      const double a = m.Value(o.metrics), b = m.Value(f.outcomes[i].metrics);
      EXPECT_EQ(std::signbit(a), std::signbit(b)) << m.key;
      EXPECT_TRUE(a == b) << m.key << ": " << a << " != " << b;
    }
    EXPECT_EQ(o.metrics.sim_time_s, 10.0 / 3.0);
    EXPECT_EQ(o.wall_time_s, 0.123456789);
  }
  // The same table as RunsCsv once sorted: what a resume writes is what the sweep writes.
  SweepResult result;
  for (size_t i = 0; i < 4; ++i) result.runs.push_back(*rows.outcomes[i]);
  SweepResult direct;
  direct.runs = f.outcomes;
  EXPECT_EQ(RunsCsv(f.sweep, f.runs, result), RunsCsv(f.sweep, f.runs, direct));
  EXPECT_EQ(SweepSummaryJson(f.sweep, f.runs, result), SweepSummaryJson(f.sweep, f.runs, direct));
}

TEST(ParseSweepRows, ACutLastLineIsADamagedTailWhoseRunIsMissing) {
  const Fixture f;
  const std::string good = RunsCsvHeader(f.sweep) + f.Row(0) + f.Row(1);
  // Cut at every byte of the last row (run 3, whose message holds a quoted line break): never
  // an error, never a row.
  const std::string last = f.Row(3);
  for (size_t cut = 1; cut < last.size(); ++cut) {
    const SweepRows rows = ParseSweepRows(f.sweep, f.runs, good + last.substr(0, cut), "runs.csv");
    EXPECT_TRUE(rows.damaged_tail) << cut;
    EXPECT_EQ(rows.rows, 2u) << cut;
    EXPECT_EQ(rows.good_bytes, good.size()) << cut;
    EXPECT_FALSE(rows.outcomes[3]) << cut;
  }
  // Only the header: no row, no damage.
  const SweepRows none = ParseSweepRows(f.sweep, f.runs, RunsCsvHeader(f.sweep), "runs.csv");
  EXPECT_EQ(none.rows, 0u);
  EXPECT_FALSE(none.damaged_tail);
}

TEST(ParseSweepRows, ARowOfAnotherSweepOrNotAsWrittenOrTwiceIsRefusedNamingTheLine) {
  const Fixture f;
  const std::string head = RunsCsvHeader(f.sweep) + f.Row(0);
  auto message = [&](const std::string& text) {
    try {
      ParseSweepRows(f.sweep, f.runs, text, "d/runs.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  // A number not in the text handy writes: the steps as a decimal, a double with more digits
  // than the shortest round trip needs (the same double: only its text differs).
  std::string decimal = f.Row(1);
  decimal.replace(decimal.find(",1001,"), 6, ",1001.0,");
  EXPECT_THAT(message(head + decimal),
              HasSubstr("d/runs.csv: line 3 is not a row of this sweep (a metric that is not a "
                        "number)"));
  std::string longer = f.Row(1);
  const std::string third = fmt::format(",{},", 10.0 / 3.0);
  longer.replace(longer.find(third), third.size(), ",3.33333333333333348,");
  ASSERT_EQ(std::stod("3.33333333333333348"), 10.0 / 3.0);
  EXPECT_THAT(message(head + longer),
              HasSubstr("d/runs.csv: line 3 is not a row of this sweep (it is not the row "
                        "handy writes for run 1)"));
  // Run 3's row with run 1's grid value (as a row of another sweep would be).
  std::string other = f.Row(3);
  other.replace(other.find(",yaw,"), 5, ",roll,");
  EXPECT_THAT(message(head + other), HasSubstr("it is not the row handy writes for run 3"));
  EXPECT_THAT(message(head + f.Row(0)), HasSubstr("line 3 is not a row of this sweep (run 0 has "
                                                  "a row already)"));
  EXPECT_THAT(message(head + "7" + f.Row(1).substr(1)), HasSubstr("index '7' (expected 0 to 3)"));
  EXPECT_THAT(message(head + "1,yaw\n"), HasSubstr("2 fields, expected 25"));
  std::string status = f.Row(0);
  status.replace(status.find(",finished,"), 10, ",done,");
  EXPECT_THAT(message(head + status), HasSubstr("status 'done'"));
  EXPECT_THAT(message("index,x\n" + f.Row(0)), HasSubstr("the header is not this sweep's"));
  // A complete line in the middle that is broken is not a cut: refused.
  EXPECT_THAT(message(head + "garbage\n" + f.Row(1)), HasSubstr("line 3 is not a row"));
}

}  // namespace
}  // namespace handy::io::detail
