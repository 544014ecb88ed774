// handy tracking-point: the best tracking point E for a task, in one command. Runs a sweep file
// whose grid is over x_E and z_E (and controller.solution), reporting the points the design
// rules forbid instead of refusing the sweep, then per solution refines the best grid point with
// NLopt and checks on a stencil that the result is a local optimum; writes the sweep's tables,
// optimum.json and optimum.md, and the heat maps. The logic is in src/io/sweep.cc and
// src/io/tracking_point_design.cc; this file translates options, prints progress and calls the
// plotting script (app/command.h).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "handy/io/sweep.h"
#include "handy/io/tracking_point_design.h"
#include "sweep_progress.h"

namespace handy::cli {
namespace {

namespace fs = std::filesystem;

struct TrackingPointCommandOptions {
  std::string sweep;
  std::string out;
  std::vector<std::string> overrides;
  std::vector<std::string> weights;
  bool force = false;
  int jobs = 2;
  bool no_refine = false;
  bool no_plots = false;
  bool quiet = false;
};

bool WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  f.close();
  if (!f) PrintError("cannot write " + path.string());
  return static_cast<bool>(f);
}

int RunTrackingPointCommand(const TrackingPointCommandOptions& o) {
  if (o.jobs < 1) {
    PrintError("--jobs: expected an integer >= 1, got " + std::to_string(o.jobs));
    return kExitBadInput;
  }
  // Everything is checked before anything runs or is written.
  io::TrackingPointStudyOptions study;
  for (const std::string& w : o.weights) io::SetTrackingPointWeight(&study.weights, w);
  study.refine = !o.no_refine;
  if (study.refine && !io::HaveTrackingPointRefinement()) {
    PrintError(
        "handy was built without NLopt (Debian: libnlopt-cxx-dev, scripts/setup.sh installs "
        "it): use --no-refine for the grid alone");
    return kExitBadInput;
  }
  const io::Sweep sweep = io::LoadSweep(o.sweep, o.overrides);
  io::CheckTrackingPointStudy(sweep);
  const std::vector<io::SweepRun> runs = io::ExpandSweep(sweep);
  io::ValidateSweep(sweep, runs, /*allow_forbidden=*/true);
  const fs::path out = o.out.empty() ? fs::path("out") / sweep.name : fs::path(o.out);

  io::SweepOptions options;
  options.jobs = o.jobs;
  options.force = o.force;
  options.report_forbidden = true;  // forbidden E: a row with status forbidden, not simulated
  SweepProgress progress(sweep.name);
  if (!o.quiet) {
    options.progress = [&progress](size_t done, size_t total, size_t failed, double elapsed) {
      progress.Update(done, total, failed, elapsed);
    };
  }
  const io::SweepResult result = io::RunSweep(sweep, runs, out, options);
  if (!o.quiet) {
    std::printf(
        "sweep %s: %zu grid runs, %zu finished, %zu failed, %zu forbidden by a design "
        "rule (not simulated) in %s\n",
        sweep.name.c_str(), result.runs.size(), result.Finished(),
        result.runs.size() - result.Finished() - result.Forbidden(), result.Forbidden(),
        Duration(result.wall_time_s).c_str());
  }

  const auto stage = [&o](const std::string& what) {
    if (!o.quiet) std::fprintf(stderr, "tracking point: %s\n", what.c_str());
  };
  const std::vector<io::TrackingPointOptimum> optima =
      io::OptimizeTrackingPoint(sweep, runs, result, study, stage);
  const std::string md = io::TrackingPointOptimumMarkdown(optima, study);
  if (!WriteFile(out / "optimum.json", io::TrackingPointOptimumJson(optima, study)) ||
      !WriteFile(out / "optimum.md", md)) {
    return kExitFailure;
  }
  if (!o.quiet) std::printf("%s", md.c_str());
  std::printf("table: %s, %s and %s\n", (out / "runs.csv").c_str(), (out / "optimum.md").c_str(),
              (out / "optimum.json").c_str());
  if (!o.no_plots) {
    if (!DrawFigures("plot_tracking_point.py", "HANDY_TRACKING_POINT_PLOT_SCRIPT", out.string(),
                     "no figure", "; the tables are written, rerun it or use --no-plots")) {
      return kExitFailure;
    }
    std::printf("figures: %s (PNG and PDF, one per solution)\n",
                (out / "figures" / "tracking_point_*.png").c_str());
  }
  return kExitOk;
}

}  // namespace

void RegisterTrackingPointCommand(CommandSet& commands) {
  auto o = std::make_shared<TrackingPointCommandOptions>();
  CLI::App* cmd = commands.Add(
      "tracking-point",
      "Find the best tracking point E: run a sweep file over x_E and z_E "
      "(controller.tracking_point[0] and [2], and controller.solution), with the points the "
      "design rules forbid reported, not simulated; refine the best grid point of each solution "
      "with NLopt for the cost weights, check it is a local optimum, compare it with Table 1's "
      "E = [0.2, 0, 0.2]; write runs.csv, optimum.md, optimum.json and heat maps.",
      [o] { return RunTrackingPointCommand(*o); });
  cmd->add_option("sweep", o->sweep, "sweep file (studies/sweep-tracking-point*.yaml)")->required();
  cmd->add_option("--out,-o", o->out, "output folder (default out/<sweep name>)");
  cmd->add_option("--set", o->overrides,
                  "override a scenario key in every run, KEY=VALUE with VALUE in YAML "
                  "(repeatable; applied last)")
      ->allow_extra_args(false);
  cmd->add_option("--weight", o->weights,
                  "a weight of the cost J, NAME=VALUE (repeatable): peak_position_mm, "
                  "rms_position_mm, peak_roll_deg, peak_yaw_error_deg, peak_thrust_N, "
                  "effort_kN2s (defaults 1, 1, 0.1, 0.1, 0.5, 1)")
      ->allow_extra_args(false);
  cmd->add_flag("--force,-f", o->force, "replace an output folder that handy wrote");
  cmd->add_option("--jobs,-j", o->jobs,
                  "grid runs simulated at the same time (threads), default 2");
  cmd->add_flag("--no-refine", o->no_refine, "the grid's best point only (no NLopt)");
  cmd->add_flag("--no-plots", o->no_plots, "do not call scripts/plot_tracking_point.py");
  cmd->add_flag("--quiet,-q", o->quiet, "print no progress and no table (paths and errors only)");
  cmd->footer(
      "Example:\n"
      "  handy tracking-point studies/sweep-tracking-point.yaml --out out/tracking-point "
      "--force\n"
      "Exit codes: 0 done, 1 I/O error or the figure failed (the tables are written), 2 bad "
      "input (nothing run or written).");
}

}  // namespace handy::cli
