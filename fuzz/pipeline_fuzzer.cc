// The whole pipeline on one input, capped: a scenario (no `runs:` or `base:` key) is loaded,
// built and run for at most kMaxSteps steps, and its run folder written (WriteRunFolder into the
// scratch folder, which is in memory under /dev/shm); a study (`runs:`) or a sweep (`base:`) of
// at most kMaxRuns runs is validated and run, each run cut to 200 steps by command-line
// overrides, with one job. Checked: a finished run's timeseries rows and metrics values hold only
// finite numbers (the names in them are free text), the streamed run folder (RunScenarioToFolder,
// handy run's) has the same timeseries and metrics, and every writer succeeds (an exception from
// one is a bug).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "fuzz_common.h"
#include "handy/io/builder.h"
#include "handy/io/run.h"
#include "handy/io/study.h"
#include "handy/io/sweep.h"

namespace {

using namespace handy;

constexpr long kMaxSteps = 300;
constexpr size_t kMaxRuns = 3;
const std::vector<std::string> kShortRuns = {"simulation.dt=0.02", "simulation.duration=4"};

std::string ReadFile(const fuzz::fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every cell of the CSV's rows (the lines after the header, whose column names are free text:
/// a thruster may be named "Tinf") is a finite number: none reads nan or inf.
void CheckCsvFinite(const std::string& text, const std::string& what) {
  const size_t header_end = text.find('\n');
  const std::string rows = header_end == std::string::npos ? "" : text.substr(header_end + 1);
  for (const char* bad : {"nan", "inf"}) {
    const size_t at = rows.find(bad);
    if (at == std::string::npos) continue;
    const auto row = std::count(rows.begin(), rows.begin() + static_cast<long>(at), '\n') + 1;
    fuzz::Fail(what + " holds '" + bad + "' in row " + std::to_string(row) + ":\n" +
               text.substr(0, 2000));
  }
}

/// Every value of the JSON is finite: no null (what the writer puts for NaN and infinity);
/// strings (the scenario's name, its description) may hold any text, "inf" included.
void CheckJsonFinite(const nlohmann::json& j, const std::string& what, const std::string& key,
                     const std::string& text) {
  if (j.is_structured()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      CheckJsonFinite(*it, what, j.is_object() ? it.key() : key, text);
    }
    return;
  }
  if (j.is_null()) fuzz::Fail(what + ": " + key + " is null:\n" + text.substr(0, 2000));
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    fuzz::Fail(what + ": " + key + " is not finite:\n" + text.substr(0, 2000));
  }
}

void RunOneScenario(const std::string& path) {
  io::Scenario s = io::LoadScenario(path);
  {
    const auto trajectory = io::BuildTrajectory(s);
    const double duration = s.simulation.duration.value_or(trajectory->duration());
    s.simulation.duration = std::min(duration, static_cast<double>(kMaxSteps) * s.simulation.dt);
  }
  const io::RunResult r = io::RunScenario(s);
  fuzz::Check(r.metrics.steps <= kMaxSteps + 1, "more steps than the cap");
  const fuzz::fs::path out = fuzz::Scratch() / "out" / "run";
  io::WriteRunFolder(r, out, /*force=*/true);
  if (r.finished()) {
    CheckCsvFinite(ReadFile(out / "timeseries.csv"), "the timeseries of a finished run");
    const std::string metrics = ReadFile(out / "metrics.json");
    CheckJsonFinite(nlohmann::json::parse(metrics), "metrics.json of a finished run", "", metrics);
  }
  // handy run's way, the timeseries streamed (output.every, output.max_samples): the same file
  // and metrics as the in-memory run's; a run that does not finish leaves nothing.
  const fuzz::fs::path streamed = fuzz::Scratch() / "out" / "streamed";
  const io::RunResult t = io::RunScenarioToFolder(s, streamed, /*force=*/true);
  fuzz::Check(t.status == r.status, "the streamed run ended otherwise than the in-memory one");
  if (t.finished()) {
    fuzz::Check(ReadFile(streamed / "timeseries.csv") == ReadFile(out / "timeseries.csv"),
                "the streamed timeseries differs from the in-memory one");
    for (const MetricField& f : kMetricFields) {
      const double a = f.Value(t.metrics), b = f.Value(r.metrics);
      fuzz::Check(a == b || (a != a && b != b), "a streamed metric differs: " + std::string(f.key));
    }
  } else {
    std::error_code ec;
    fuzz::fs::remove_all(streamed, ec);  // a folder of an earlier input (--force) may stay
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Guarded([&] {
    const std::string path = fuzz::WriteInput("input.yaml", data, size);
    YAML::Node root;
    try {
      root = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
    } catch (const YAML::Exception&) {
      root = YAML::Node();
    }
    const bool study = root.IsMap() && root["runs"];
    const bool sweep = root.IsMap() && root["base"] && !study;
    const fuzz::fs::path out = fuzz::Scratch() / "out" / "batch";
    if (study) {
      const io::Study st = io::LoadStudy(path, kShortRuns);
      if (st.runs.size() > kMaxRuns) return;
      const std::vector<io::Scenario> scenarios = io::ValidateStudy(st);
      io::StudyOptions options;
      options.jobs = 1;
      options.force = true;
      const io::StudyResult r = io::RunStudy(st, scenarios, out, options);
      fuzz::Check(r.runs.size() == st.runs.size(), "RunStudy lost a run");
    } else if (sweep) {
      const io::Sweep sw = io::LoadSweep(path, kShortRuns);
      if (sw.RunCount() > kMaxRuns) return;
      const std::vector<io::SweepRun> runs = io::ExpandSweep(sw);
      io::ValidateSweep(sw, runs);
      io::SweepOptions options;
      options.jobs = 1;
      options.force = true;
      const io::SweepResult r = io::RunSweep(sw, runs, out, options);
      fuzz::Check(r.runs.size() == runs.size(), "RunSweep lost a run");
    } else {
      RunOneScenario(path);
    }
  });
  return 0;
}
