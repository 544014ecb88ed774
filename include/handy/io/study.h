// Study files (studies/*.yaml) and `handy compare`: several runs of one task side by side,
// each written as `handy run` writes it, plus a comparison table (comparison.md and
// comparison.json). The format is documented in docs/configuration.md ("Study files") and
// docs/figures.md.
//
//   Study study = LoadStudy("studies/paper.yaml", {"trajectory.speed=0.2"});
//   std::vector<Scenario> scenarios = ValidateStudy(study);   // every run, before any runs
//   StudyResult r = RunStudy(study, scenarios, "out/paper", {.jobs = 2, .force = true});
//   // r.ok(): every run ended as its study entry expects (finished, unless `expect: failed`)
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "handy/io/run.h"
#include "handy/io/run_override.h"
#include "handy/io/scenario.h"

namespace handy::io {

/// One `runs:` entry.
struct StudyRun {
  std::string label;          ///< unique; the run's folder name under the output folder
  std::string scenario_file;  ///< the run's `scenario:` or the study's `base:` (resolved path)
  /// The overrides in the order they apply: the scenario name ("name"), the study's `set:`
  /// ("set"), the run's `set:` ("runs[i].set"), then the command line's ("--set"; last wins).
  std::vector<RunOverride> overrides;
  bool expect_failure = false;  ///< `expect: failed`: the run is meant to stop early
  std::string note;             ///< `note:` shown under the table
};

struct Study {
  std::string name;
  std::string description;
  std::string file;  ///< the study file as the user gave it
  std::vector<StudyRun> runs;
};

/// Reads a study file strictly (unknown keys, missing or duplicate labels, labels that are
/// not folder names, missing scenario files are errors) and appends the command line's
/// overrides to every run. Throws InputError naming the study file and the key.
Study LoadStudy(const std::string& path, const std::vector<std::string>& cli_overrides = {});

/// Loads and builds every run's scenario (so that unknown controllers, out-of-range
/// parameters and design-rule violations are found before anything runs). Throws one
/// InputError listing every bad run ("STUDY: runs[i] (LABEL): ...", one per line).
std::vector<Scenario> ValidateStudy(const Study& study);

struct StudyOptions {
  int jobs = 2;        ///< runs simulated at the same time (threads), >= 1
  bool force = false;  ///< replace an existing non-empty output folder
  /// Called (from any thread, serialised) with one line of progress per run; may be empty.
  std::function<void(const std::string& line)> log;
  /// When set (a signal, handy/io/interrupt.h), no new run starts and the running ones stop at
  /// their next step; RunStudy then writes nothing (StudyResult::interrupted). May be null.
  const std::atomic<bool>* stop = nullptr;
};

/// What became of one run.
struct StudyRunOutcome {
  std::string label;
  std::string folder;  ///< run folder relative to the output folder; empty when none was written
  bool simulated = false;  ///< false: the run could not start (message says why)
  RunResult result;        ///< samples released once written; metrics kept
  std::string message;     ///< why it failed (the simulator's message or the exception)
  bool expect_failure = false;
  std::string note;

  bool finished() const noexcept { return simulated && result.finished(); }
  /// The run ended as the study expects.
  bool as_expected() const noexcept { return finished() != expect_failure; }
  /// "finished", "failed", "failed (expected)" or "finished (expected to fail)".
  std::string StatusText() const;
};

struct StudyResult {
  std::filesystem::path out_dir;
  std::vector<StudyRunOutcome> runs;  ///< in the study's order
  double wall_time_s = 0.0;           ///< [s] the whole study
  /// StudyOptions::stop was set: nothing was written (the staging folder is removed).
  bool interrupted = false;
  /// Runs that ended (finished or failed, not interrupted or not started).
  size_t Done() const noexcept;

  bool ok() const noexcept;
};

/// Runs every scenario (jobs at a time), then writes out_dir/<label>/ for each simulated run
/// (a failed one too: its timeseries ends where it stopped), comparison.md and
/// comparison.json. Everything is written into a temporary sibling folder that replaces
/// out_dir at the end, so an error leaves no half-written output. Refuses a non-empty
/// out_dir without force before running anything (InputError).
StudyResult RunStudy(const Study& study, const std::vector<Scenario>& scenarios,
                     const std::filesystem::path& out_dir, const StudyOptions& options);

/// The table (Markdown): per run status, peak and RMS errors of E [mm], peak yaw error, roll
/// and pitch [deg], peak thrust [N], thrust effort [N^2 s], simulated and wall time [s]; the
/// failures' reasons and the notes below it.
std::string ComparisonMarkdown(const Study& study, const StudyResult& result);
/// The same as JSON: {"study", "description", "study_file", "status", "wall_time_s",
/// "runs": [{"label", "folder", "status", "expected", "message", "note", "scenario_file",
/// "overrides", "controller", "solution", and the metrics.json numbers}]}.
std::string ComparisonJson(const Study& study, const StudyResult& result);

}  // namespace handy::io
