// handy compare: run a study file (several runs of one task), write each run folder, the
// comparison table and the figures. The logic is in src/io/study.cc; this file translates
// options, prints progress and calls the plotting script.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "handy/io/interrupt.h"
#include "handy/io/study.h"

namespace handy::cli {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string study;
  std::string out;
  std::vector<std::string> overrides;
  bool force = false;
  int jobs = 2;
  bool no_plots = false;
  bool quiet = false;
};

/// One line per run: status, the metrics the summaries show (kInSummaries), wall time.
void PrintTable(const io::StudyResult& r) {
  std::string header = fmt::format("{:<12} {:<26}", "run", "status");
  for (const MetricField& f : kMetricFields)
    if (f.shown & kInSummaries) header += fmt::format(" {:>9}", f.Heading());
  std::printf("%s %9s\n", header.c_str(), "wall [s]");
  for (const auto& o : r.runs) {
    if (!o.simulated) {
      std::printf("%-12s %-26s %s\n", o.label.c_str(), o.StatusText().c_str(), o.message.c_str());
      continue;
    }
    std::string row = fmt::format("{:<12} {:<26}", o.label, o.StatusText());
    for (const MetricField& f : kMetricFields) {
      if (!(f.shown & kInSummaries)) continue;
      row += fmt::format(" {:>{}.{}f}", f.Scaled(o.result.metrics),
                         std::max<size_t>(9, f.Heading().size()), f.decimals);
    }
    std::printf("%s %9.2f\n", row.c_str(), o.result.wall_time_s);
  }
}

int Compare(const CompareOptions& o) {
  if (o.jobs < 1) {
    PrintError(fmt::format("--jobs: expected an integer >= 1, got {}", o.jobs));
    return kExitBadInput;
  }
  // Everything is checked before anything runs or is written.
  const io::Study study = io::LoadStudy(o.study, o.overrides);
  const std::vector<io::Scenario> scenarios = io::ValidateStudy(study);
  const fs::path out = o.out.empty() ? fs::path("out") / study.name : fs::path(o.out);

  io::StudyOptions options;
  options.jobs = o.jobs;
  options.force = o.force;
  if (!o.quiet)
    options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  io::InstallStopHandlers();  // SIGINT, SIGTERM: stop the runs at their next step, write nothing
  options.stop = io::StopFlag();
  const io::StudyResult result = io::RunStudy(study, scenarios, out, options);
  if (result.interrupted) {
    PrintError(fmt::format("compare {} interrupted by {} ({} of {} runs done); nothing was written",
                           study.name, io::SignalName(io::StopSignal()), result.Done(),
                           study.runs.size()));
    return 128 + io::StopSignal();
  }

  if (!o.quiet) PrintTable(result);
  std::printf("table: %s and %s\n", (out / "comparison.md").c_str(),
              (out / "comparison.json").c_str());
  int code = result.ok() ? kExitOk : kExitRunFailed;
  if (!result.ok()) {
    for (const auto& r : result.runs)
      if (!r.as_expected())
        PrintError("run " + r.label + " " + r.StatusText() +
                   (r.message.empty() ? "" : ": " + r.message));
  }
  if (!o.no_plots) {
    if (!DrawFigures("plot_study.py", "HANDY_PLOT_SCRIPT", out.string(), "no figures", "")) {
      return code == kExitOk ? kExitFailure : code;
    }
    std::printf("figures: %s (PNG and PDF)\n", (out / "figures").c_str());
  }
  return code;
}

}  // namespace

void RegisterCompareCommand(CommandSet& commands) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = commands.Add(
      "compare",
      "Run a study file (several runs of one task), write each run folder as 'handy run' does, "
      "the comparison table (comparison.md, comparison.json) and the figures.",
      [o] { return Compare(*o); });
  cmd->add_option("study", o->study, "study file (studies/*.yaml), or a shipped name")
      ->required()
      ->transform(DataFile("studies"));
  cmd->add_option("--out,-o", o->out, "output folder (default out/<study name>)")
      ->check(NonEmpty("a folder path"));
  cmd->add_option("--set", o->overrides,
                  "override a scenario key in every run, KEY=VALUE with VALUE in YAML "
                  "(repeatable; applied after the study's own overrides)")
      ->allow_extra_args(false);
  cmd->add_flag("--force,-f", o->force,
                "replace an output folder that handy wrote (once all runs are done)");
  cmd->add_option("--jobs,-j", o->jobs, "runs simulated at the same time (threads), default 2");
  cmd->add_flag("--no-plots", o->no_plots, "do not call scripts/plot_study.py");
  cmd->add_flag("--quiet,-q", o->quiet, "print no progress and no table (paths and errors only)");
  cmd->footer(
      "Example:\n"
      "  handy compare studies/paper.yaml --out out/paper --force --jobs 4\n"
      "Exit codes: 0 every run as the study expects, 1 figures failed, 2 bad input (nothing "
      "run or written), 3 a run failed (the table says which and why), 130 / 143 interrupted by "
      "SIGINT / SIGTERM (nothing written).");
}

}  // namespace handy::cli
