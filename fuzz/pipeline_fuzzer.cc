// The whole pipeline on one input, capped: a scenario (no `runs:` or `base:` key) is loaded,
// built and run for at most kMaxSteps steps, and its run folder written (WriteRunFolder into the
// scratch folder, which is in memory under /dev/shm); a study (`runs:`) or a sweep (`base:`) of
// at most kMaxRuns runs is validated and run, each run cut to 200 steps by command-line
// overrides, with one job. Checked: a finished run's timeseries and metrics hold only finite
// numbers, the streamed run folder (RunScenarioToFolder, handy run's) has the same timeseries and
// metrics, and every writer succeeds (an exception from one is a bug).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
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

/// The text has no nan or inf number (CSV cells, JSON values: JSON writes them as null).
void CheckFinite(const std::string& text, const std::string& what) {
  for (const char* bad : {"nan", "inf", "null"}) {
    fuzz::Check(text.find(bad) == std::string::npos,
                what + " holds '" + bad + "':\n" + text.substr(0, 2000));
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
    CheckFinite(ReadFile(out / "timeseries.csv"), "the timeseries of a finished run");
    CheckFinite(ReadFile(out / "metrics.json"), "metrics.json of a finished run");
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
