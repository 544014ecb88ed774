// handy run: simulate a scenario and write its run folder.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "command.h"
#include "handy/common/angles.h"
#include "handy/io/builder.h"
#include "handy/io/interrupt.h"
#include "handy/io/run.h"
#include "handy/trajectory/easement.h"

namespace handy::cli {
namespace {

struct RunCommandOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> overrides;
  bool force = false;
  bool quiet = false;
};

/// Progress on stderr once the run has taken a second: one updating line on a terminal, a
/// line every quarter otherwise.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(std::string name)
      : name_(std::move(name)),
        tty_(::isatty(::fileno(stderr)) != 0),
        start_(std::chrono::steady_clock::now()) {}
  ~ProgressPrinter() {
    if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
  }
  void Update(double fraction, double t) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 1.0) return;
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    if (tty_) {
      std::fprintf(stderr, "\r\033[Krunning %s: %3d%% (t = %.1f s)", name_.c_str(), percent, t);
      std::fflush(stderr);
      shown_ = true;
    } else if (percent >= next_quarter_) {
      std::fprintf(stderr, "running %s: %d%% (t = %.1f s)\n", name_.c_str(), percent, t);
      while (next_quarter_ <= percent) next_quarter_ += 25;
    }
  }

 private:
  std::string name_;
  bool tty_;
  bool shown_ = false;
  int next_quarter_ = 25;
  std::chrono::steady_clock::time_point start_;
};

void PrintSummary(const io::RunResult& r, const std::string& out) {
  const Metrics& m = r.metrics;
  std::printf("%s: %s (%s, solution %s), %ld steps, %.1f s simulated in %.2f s (%.0f steps/s)\n",
              r.scenario.c_str(), io::StatusName(r.status), r.controller.c_str(),
              r.solution.c_str(), m.steps, m.sim_time_s, r.wall_time_s, r.steps_per_second);
  if (!r.solution_why.empty()) std::printf("  solution: %s\n", r.solution_why.c_str());
  // The metrics the summaries show (kInSummaries of kMetricFields), four to a line.
  std::string line;
  int on_line = 0;
  for (const MetricField& f : kMetricFields) {
    if (!(f.shown & kInSummaries)) continue;
    line += fmt::format("{}{} {:.{}f} {}", on_line ? ", " : "  ", f.label, f.Scaled(m), f.decimals,
                        f.unit);
    if (++on_line == 4) {
      std::printf("%s\n", line.c_str());
      line.clear();
      on_line = 0;
    }
  }
  if (!line.empty()) std::printf("%s\n", line.c_str());
  std::printf("  output: %s\n", out.c_str());
}

/// What eased junctions make of the turns (SolveEasedTurn): the equivalent radius of the peak
/// curvature and the longer trajectory.
void PrintEasedJunctions(const io::Scenario& s) {
  const auto* scan = std::get_if<SeabedScanParams>(&s.trajectory);
  if (!scan || scan->junctions != Junctions::kEased || scan->rails < 2) return;
  const SeabedScanParams& t = *scan;
  const EasedTurn turn = SolveEasedTurn(2.0 * t.turn_radius, t.easement_length);
  std::printf(
      "  eased junctions: easements of %.3f m, peak curvature 1/%.4f m (semicircles 1/%.4f m), "
      "turns of %.3f m (semicircles %.3f m), trajectory %.2f s\n",
      t.easement_length, turn.equivalent_radius, t.turn_radius, turn.length, kPi * t.turn_radius,
      io::BuildTrajectory(s)->duration());
}

int Run(const RunCommandOptions& o) {
  const io::Scenario scenario = io::LoadScenario(o.scenario, o.overrides);
  const std::string out = o.out.empty() ? io::DefaultRunFolder(scenario).string() : o.out;
  io::CheckOutputFolder(out, o.force);  // refuse before a long run, not after
  ProgressPrinter progress(scenario.name);
  io::RunOptions run_options;
  if (!o.quiet) run_options.progress = [&](double f, double t) { progress.Update(f, t); };
  io::InstallStopHandlers();  // SIGINT, SIGTERM: stop at the next step, write nothing
  run_options.stop = io::StopFlag();
  // The timeseries is written into the staging folder as the run goes; a run that does not
  // finish leaves nothing.
  const io::RunResult result = io::RunScenarioToFolder(scenario, out, o.force, run_options);
  if (io::StopSignal() != 0) {
    PrintError(fmt::format("run {} interrupted by {} at t = {:.3f} s; nothing was written",
                           scenario.name, io::SignalName(io::StopSignal()),
                           result.metrics.sim_time_s));
    return 128 + io::StopSignal();
  }
  if (!result.finished()) {
    PrintError("run " + scenario.name + " failed: " + result.message + "; nothing was written");
    return kExitRunFailed;
  }
  if (!o.quiet) {
    PrintSummary(result, out);
    PrintEasedJunctions(scenario);
  }
  return kExitOk;
}

}  // namespace

void RegisterRunCommand(CommandSet& commands) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = commands.Add(
      "run",
      "Simulate a scenario file and write its run folder (timeseries.csv, metrics.json, and the "
      "resolved scenario.yaml that reproduces the run).",
      [o] { return Run(*o); });
  cmd->add_option("scenario", o->scenario, "scenario file (scenarios/*.yaml), or a shipped name")
      ->required()
      ->transform(DataFile("scenarios"));
  cmd->add_option("--out,-o", o->out, "output folder (default out/<scenario name>)")
      ->check(NonEmpty("a folder path"));
  cmd->add_option("--set", o->overrides,
                  "override a key, KEY=VALUE with VALUE in YAML (repeatable), e.g. "
                  "trajectory.speed=0.3 or controller.tracking_point=[0.2,0,0.1]")
      ->allow_extra_args(false);
  cmd->add_flag("--force,-f", o->force,
                "replace an output folder that handy wrote (after the run succeeded)");
  cmd->add_flag("--quiet,-q", o->quiet, "print no progress and no summary (errors only)");
  cmd->footer(
      "Example:\n"
      "  handy run scenarios/paper-hp.yaml --set trajectory.speed=0.3 --out out/hp-fast\n"
      "Exit codes: 0 done, 1 I/O error (or another command wrote the new --out meanwhile), 2 bad "
      "input, 3 the simulation failed numerically (nothing written), "
      "130 / 143 interrupted by SIGINT / SIGTERM (nothing written).");
}

}  // namespace handy::cli
