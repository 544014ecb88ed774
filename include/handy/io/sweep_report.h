// The statistics and reports of a sweep (src/io/sweep_report.cc): the quantities summarised
// per grid point (SweepQuantities, from the metric list kMetricFields), their statistics
// (SummarizeSweep), and the files RunSweep writes: runs.csv, summary.md, summary.json. The
// sweep file, its expansion and the runs are in handy/io/sweep.h.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "handy/io/sweep.h"
#include "handy/sim/metrics.h"

namespace handy::io {

/// Statistics of one quantity over the runs of a group: mean, std, min and max over the
/// finished runs (count 0: all zero); the percentiles over every run that was to be simulated
/// (not the forbidden ones), a run that did not finish counted as +inf, so that failures are
/// not hidden (ranked 0: all zero).
struct SweepStat {
  size_t count = 0;
  double mean = 0.0;
  double stddev =
      0.0;  ///< sample standard deviation, sqrt(sum (x - mean)^2 / (n - 1)); 0 for n = 1
  double min = 0.0, max = 0.0;
  size_t ranked = 0;  ///< runs in the percentiles (finished and failed)
  /// Nearest-rank percentiles (SweepPercentile): 5th, median, 95th; +inf when the rank falls
  /// on a run that did not finish.
  double p05 = 0.0, p50 = 0.0, p95 = 0.0;
};

/// The nearest-rank p-th percentile of `sorted` (ascending, not empty; p in (0, 100]): the
/// smallest value with at least p % of the values at or below it, sorted[ceil(p n / 100) - 1].
/// Always one of the values (+inf included), so no interpolation meets an infinity.
double SweepPercentile(const std::vector<double>& sorted, double p);

/// The quantities summarised per group: the key in summary.json, the label in summary.md,
/// and the value of a run (in the unit of the key's suffix).
struct SweepQuantity {
  std::string key;    ///< summary.json key: the metric's, in the table unit ("max_abs_e_x_mm")
  std::string label;  ///< "peak e_x [mm]"
  /// The metric (kMetricFields) in its table unit; null for the peak position error.
  const MetricField* field = nullptr;
  double Value(const Metrics& m) const;
};
/// The metrics the summaries show (kInSummaries of kMetricFields, in the tables' units:
/// max_abs_e_{x,y,z}_mm, max_abs_e_psi_deg, max_abs_phi_deg, max_abs_theta_deg,
/// max_thruster_force_N), after the z peak max_abs_e_xyz_mm: the largest of the three
/// peaks, the peak of the infinity norm of E's position error, and last thrust_effort_N2s.
const std::vector<SweepQuantity>& SweepQuantities();
/// The index of a quantity in SweepQuantities() by its key.
size_t SweepQuantityIndex(std::string_view key);

/// One grid point (or the whole sweep without a grid).
struct SweepGroup {
  size_t point = 0;
  std::string label;  ///< "trajectory.speed=0.15, controller.solution=roll", or "all runs"
  size_t runs = 0, finished = 0;
  /// Finished runs whose peak position error is at most Sweep::success_max_error.
  size_t succeeded = 0;
  size_t forbidden = 0;  ///< runs whose E a design rule forbids (SweepOptions::report_forbidden)
  std::vector<SweepStat> stats;  ///< parallel to SweepQuantities()
  bool has_worst = false;        ///< false when no run finished
  size_t worst = 0;              ///< index of the finished run with the largest max_abs_e_xyz
};

std::vector<SweepGroup> SummarizeSweep(const Sweep& sweep, const std::vector<SweepRun>& runs,
                                       const SweepResult& result);

/// `handy run BASE --set 'KEY=VALUE' ... --out out/<sweep name>-<index>` for one run.
std::string ReproduceCommand(const Sweep& sweep, const SweepRun& run);

/// runs.csv: index, the grid columns, the Monte Carlo columns, status (finished, failed, or
/// forbidden with report_forbidden), message, the
/// metrics.json numbers (steps .. final_e_psi_deg, full precision), overrides (the
/// ReproducingOverrides joined with ';'). Fields holding , " or a newline are quoted (RFC 4180).
std::string RunsCsv(const Sweep& sweep, const std::vector<SweepRun>& runs,
                    const SweepResult& result);
/// The first line of runs.csv (with its newline).
std::string RunsCsvHeader(const Sweep& sweep);
/// The line of one run in runs.csv (with its newline): RunsCsv is the header and these lines
/// in index order. A sweep appends each one to its folder as the run ends (handy/io/sweep.h).
std::string RunsCsvRow(const Sweep& sweep, const SweepRun& run, const SweepRunOutcome& outcome);
/// Per group runs, finished, mean / std / min / max of SweepQuantities and the worst run with
/// its reproduction command; the failed runs' messages.
std::string SweepSummaryMarkdown(const Sweep& sweep, const std::vector<SweepRun>& runs,
                                 const SweepResult& result);
/// The same as JSON: {"sweep", "description", "sweep_file", "base", "grid_keys" ("level" last
/// with monte_carlo.levels), "monte_carlo_keys", "success_max_error_m" (null: +inf), "runs",
/// "finished", "failed", "wall_time_s", "runs_per_second", "jobs", "groups": [{"point",
/// "values", "label", "runs", "finished", "failed", "succeeded", "success_rate", "stats": {KEY:
/// {"mean", "std", "min", "max", "p05", "p50", "p95"}}, "worst": {"index", "max_abs_e_xyz_mm",
/// "overrides", "command"}}], "worst", "failures": [{"index", "message"}]}. JSON has no
/// infinity: a percentile that is +inf (a failed run) is written as the string "inf".
std::string SweepSummaryJson(const Sweep& sweep, const std::vector<SweepRun>& runs,
                             const SweepResult& result);
/// "trajectory.speed=0.15, controller.solution=roll" (the grid values of a run), or "all runs".
std::string SweepGridLabel(const Sweep& sweep, const SweepRun& run);

}  // namespace handy::io
