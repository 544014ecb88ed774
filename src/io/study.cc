#include "handy/io/study.h"

#include <fmt/format.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>

#include "handy/common/error.h"
#include "handy/io/builder.h"
#include "handy/io/yaml_reader.h"

#include "batch_common.h"

namespace handy::io {
namespace {

using detail::FlowText;
using detail::KeyUnder;
using detail::Normalized;
using detail::OverrideKey;
using detail::SetOverrides;
using detail::WriteText;

namespace fs = std::filesystem;

/// One line of the validation error for run i: where the user must look.
std::string DescribeRunError(const StudyRun& run, size_t i, const InputError& e) {
  // An override: say which one (the study's set, the run's set, or the command line).
  if (const auto k = e.where() == "--set" ? OverrideOf(run.overrides, e.key()) : std::nullopt) {
    const std::string& origin = run.overrides[*k].origin;
    if (origin == "--set") {
      return fmt::format("--set {}: {} (in run {} '{}')", e.key(), e.message(), i, run.label);
    }
    return fmt::format("{} ('{}'): {}: {}", origin, run.label, e.key(), e.message());
  }
  return fmt::format("runs[{}] ('{}'): {}", i, run.label, e.what());
}

/// "12.34", or "1.23e+05" when large: the table stays readable for a diverged run.
std::string Num(double x, int decimals = 2) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  if (std::abs(x) >= 1e5) return fmt::format("{:.3g}", x);
  return fmt::format("{:.{}f}", x, decimals);
}

std::string ControllerText(const StudyRunOutcome& o) {
  if (!o.simulated) return "-";
  if (o.result.solution.empty()) return o.result.controller;
  return fmt::format("{} ({})", o.result.controller, o.result.solution);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Study LoadStudy(const std::string& path, const std::vector<std::string>& cli_overrides) {
  YamlReader r = detail::OpenBatchFile(path);
  Study study;
  study.file = path;
  study.name = detail::FolderNameAt(r, "name", "name");
  study.description = r.String("description", "");
  const fs::path dir = fs::path(path).parent_path();
  const std::string base = r.Has("base") ? detail::ScenarioFileAt(r, "base", dir) : "";
  const std::vector<std::string> study_set = SetOverrides(r, "set");
  std::set<std::string> labels;
  for (YamlReader& rr : r.MapList("runs", 1, 256)) {
    StudyRun run;
    run.label = detail::FolderNameAt(rr, "label", "label");
    if (!labels.insert(run.label).second) {
      throw rr.Error("label", "duplicate label '" + run.label + "' (each run needs its own)");
    }
    if (rr.Has("scenario")) {
      run.scenario_file = detail::ScenarioFileAt(rr, "scenario", dir);
    } else if (!base.empty()) {
      run.scenario_file = base;
    } else {
      throw rr.Error("scenario",
                     "expected a scenario file (the run has none and the study "
                     "has no base)");
    }
    const std::vector<std::string> run_set = SetOverrides(rr, "set");
    run.expect_failure = rr.Choice("expect", "finished", {"finished", "failed"}) == "failed";
    run.note = rr.String("note", "");
    rr.Done();

    // The scenario is named after the study and the run, so that metrics.json says which.
    run.overrides.push_back({"name=" + FlowText(YAML::Node(study.name + "-" + run.label)), "name"});
    for (const auto& kv : study_set) run.overrides.push_back({kv, "set"});
    for (const auto& kv : run_set) run.overrides.push_back({kv, rr.path() + ".set"});
    for (const auto& kv : cli_overrides) run.overrides.push_back({kv, "--set"});
    study.runs.push_back(std::move(run));
  }
  r.Done();
  return study;
}

std::vector<Scenario> ValidateStudy(const Study& study) {
  std::vector<Scenario> scenarios;
  std::vector<std::string> errors;
  for (size_t i = 0; i < study.runs.size(); ++i) {
    const StudyRun& run = study.runs[i];
    try {
      Scenario s = LoadScenario(run.scenario_file, OverrideTexts(run.overrides));
      // Design rules, vehicle checks: everything short of running; and the samples the run
      // will hold in memory (output.max_samples).
      CheckRunSize(s, BuildScenario(s), /*samples_in_memory=*/true);
      scenarios.push_back(std::move(s));
    } catch (const InputError& e) {
      errors.push_back(DescribeRunError(run, i, e));
    } catch (const ConfigError& e) {
      errors.push_back(fmt::format("runs[{}] ('{}'): {}", i, run.label, e.what()));
    } catch (const std::exception& e) {
      errors.push_back(fmt::format("runs[{}] ('{}'): {}", i, run.label, e.what()));
    }
  }
  if (!errors.empty()) {
    std::string text = fmt::format("{} of {} runs are invalid; nothing was run:", errors.size(),
                                   study.runs.size());
    for (const auto& line : errors) text += "\n  " + line;
    throw InputError(study.file, "", text);
  }
  return scenarios;
}

std::string StudyRunOutcome::StatusText() const {
  if (finished()) return expect_failure ? "finished (expected to fail)" : "finished";
  return expect_failure ? "failed (expected)" : "failed";
}

size_t StudyResult::Done() const noexcept {
  return static_cast<size_t>(std::count_if(runs.begin(), runs.end(), [](const StudyRunOutcome& o) {
    return !o.label.empty() && o.result.status != SimulationStatus::kInterrupted;
  }));
}

bool StudyResult::ok() const noexcept {
  return std::all_of(runs.begin(), runs.end(),
                     [](const StudyRunOutcome& o) { return o.as_expected(); });
}

StudyResult RunStudy(const Study& study, const std::vector<Scenario>& scenarios,
                     const fs::path& out_dir_in, const StudyOptions& options) {
  if (scenarios.size() != study.runs.size()) {
    throw std::invalid_argument("RunStudy: one scenario per run expected (use ValidateStudy)");
  }
  const fs::path out_dir = Normalized(out_dir_in);
  CheckOutputFolder(out_dir, options.force);  // refuse before the runs, not after
  const auto start = std::chrono::steady_clock::now();

  StagedFolder staged(out_dir, options.force);
  const fs::path& staging = staged.path();

  StudyResult result;
  result.out_dir = out_dir;
  result.runs.resize(study.runs.size());
  std::mutex log_mutex;
  auto log = [&](const std::string& line) {
    if (!options.log) return;
    std::lock_guard<std::mutex> lock(log_mutex);
    options.log(line);
  };

  // Each run builds its own model, controller and simulator, so runs share nothing mutable.
  detail::ForEachIndex(study.runs.size(), options.jobs, [&](size_t i) {
    if (options.stop && options.stop->load()) return;  // interrupted: start nothing new
    {
      const StudyRun& run = study.runs[i];
      StudyRunOutcome& o = result.runs[i];
      o.label = run.label;
      o.expect_failure = run.expect_failure;
      o.note = run.note;
      log(fmt::format("[{}/{}] {}: running", i + 1, study.runs.size(), run.label));
      try {
        RunOptions run_options;
        run_options.stop = options.stop;
        o.result = RunScenario(scenarios[i], run_options);
        o.simulated = true;
        if (o.result.status == SimulationStatus::kInterrupted) return;  // nothing to write
        if (!o.result.finished()) o.message = o.result.message;
        WriteRunFolder(o.result, staging / run.label, false);
        o.folder = run.label;
      } catch (const std::exception& e) {
        o.message = e.what();
      }
      o.result.samples.clear();
      o.result.samples.shrink_to_fit();
      log(fmt::format("[{}/{}] {}: {}{} ({:.2f} s)", i + 1, study.runs.size(), run.label,
                      o.StatusText(), o.message.empty() ? "" : ": " + o.message,
                      o.result.wall_time_s));
    }
  });
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (options.stop && options.stop->load()) {
    result.interrupted = true;
    return result;  // the staging folder is removed with `staged`: nothing is written
  }
  WriteText(staging / "comparison.md", ComparisonMarkdown(study, result));
  WriteText(staging / "comparison.json", ComparisonJson(study, result));

  staged.Commit();  // replaces the output folder only now that the new one is complete
  return result;
}

std::string ComparisonMarkdown(const Study& study, const StudyResult& result) {
  std::string md = fmt::format("# Study {}\n\n", study.name);
  if (!study.description.empty()) md += study.description + "\n\n";
  const size_t n_finished = static_cast<size_t>(std::count_if(
      result.runs.begin(), result.runs.end(), [](const auto& o) { return o.finished(); }));
  md += fmt::format(
      "Study file `{}`; {} runs, {} finished, {}; {:.1f} s in all. Errors are those of the "
      "tracking point E (e = eta_d - eta_E); peak roll and pitch are the vehicle's attitude.\n\n",
      study.file, result.runs.size(), n_finished,
      result.ok() ? "every run as expected" : "SOME RUNS FAILED", result.wall_time_s);
  md += "| run | controller | status |";
  size_t columns = 0;
  for (const MetricField& f : kMetricFields) {
    if (!(f.shown & kInTables)) continue;
    md += fmt::format(" {} |", f.Heading());
    ++columns;
  }
  md += " simulated [s] | wall time [s] |\n|---|---|---|";
  columns += 2;
  for (size_t k = 0; k < columns; ++k) md += "---:|";  // numbers right-aligned
  md += "\n";
  for (const StudyRunOutcome& o : result.runs) {
    md += fmt::format("| {} | {} | {} |", o.label, ControllerText(o), o.StatusText());
    if (!o.simulated) {
      for (size_t k = 0; k < columns; ++k) md += " - |";
      md += "\n";
      continue;
    }
    const Metrics& m = o.result.metrics;
    for (const MetricField& f : kMetricFields)
      if (f.shown & kInTables) md += fmt::format(" {} |", Num(f.Scaled(m), f.decimals));
    md += fmt::format(" {} | {} |\n", Num(m.sim_time_s), Num(o.result.wall_time_s));
  }
  std::string failures, notes;
  for (const StudyRunOutcome& o : result.runs) {
    if (!o.finished()) {
      failures += fmt::format("- **{}** {}: {}\n", o.label, o.StatusText(),
                              o.message.empty() ? "(no message)" : o.message);
    }
    if (!o.note.empty()) notes += fmt::format("- **{}**: {}\n", o.label, o.note);
  }
  if (!failures.empty())
    md += "\nFailed runs (the numbers above cover the run up to the failure):\n\n" + failures;
  if (!notes.empty()) md += "\nNotes:\n\n" + notes;
  md += "\nRuns (scenario file and overrides, in the order applied):\n\n";
  for (size_t i = 0; i < study.runs.size(); ++i) {
    const StudyRun& run = study.runs[i];
    std::string sets;
    for (const std::string& kv : ReproducingTexts(run.overrides))
      sets += (sets.empty() ? "" : ", ") + fmt::format("`{}`", kv);
    md += fmt::format("- **{}**: `{}`{}{}; folder `{}`\n", run.label, run.scenario_file,
                      sets.empty() ? "" : " with ", sets,
                      result.runs[i].folder.empty() ? "(none)" : result.runs[i].folder + "/");
  }
  return md;
}

std::string ComparisonJson(const Study& study, const StudyResult& result) {
  nlohmann::ordered_json j;
  j["study"] = study.name;
  j["description"] = study.description;
  j["study_file"] = study.file;
  j["status"] = result.ok() ? "ok" : "failed";
  j["wall_time_s"] = result.wall_time_s;
  j["runs"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < result.runs.size(); ++i) {
    const StudyRunOutcome& o = result.runs[i];
    const StudyRun& run = study.runs[i];
    nlohmann::ordered_json r;
    r["label"] = o.label;
    r["folder"] = o.folder;
    r["status"] = o.finished() ? "finished" : "failed";
    r["expected"] = o.as_expected();
    r["message"] = o.message;
    r["note"] = o.note;
    r["scenario_file"] = run.scenario_file;
    r["overrides"] = ReproducingTexts(run.overrides);
    const bool sim = o.simulated;
    const Metrics& m = o.result.metrics;
    auto num = [&](double x) { return sim ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); };
    r["controller"] = sim ? o.result.controller : "";
    r["solution"] = sim ? o.result.solution : "";
    r["steps"] = sim ? nlohmann::ordered_json(m.steps) : nlohmann::ordered_json();
    r["sim_time_s"] = num(m.sim_time_s);
    r["wall_time_s"] = num(o.result.wall_time_s);
    for (const MetricField& f : kMetricFields) r[std::string(f.key)] = num(f.Value(m));
    j["runs"].push_back(std::move(r));
  }
  return j.dump(2) + "\n";
}

}  // namespace handy::io
