// The run folder: exact CSV header and row count, metrics.json keys, refusal of a non-empty
// folder, --force replacing it only after success, and no temporary folder left behind. The
// streamed run folder of handy run (RunScenarioToFolder): byte for byte the in-memory one with
// output.every 1, rows 0, N, 2N, ... and the last with output.every N, metrics that do not
// depend on N, output.max_samples refusing a run before it starts, a failed run leaving nothing.
// The rows kept in memory (RunScenarioRows, the Python module's run): the streamed rows, with
// the metrics of every sample, refused by output.max_samples as the streamed run.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "handy/io/builder.h"
#include "handy/io/run.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;
using handy::testing::ReadFile;
using handy::testing::TempDir;
using handy::testing::WriteFile;

const std::string kHp = std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hp.yaml";

RunResult ShortRun() {
  RunResult r = RunScenario(LoadScenario(kHp, {"simulation.duration=2"}));
  EXPECT_TRUE(r.finished()) << r.message;
  return r;
}

TEST(RunFolder, CsvHeaderAndRows) {
  const RunResult r = ShortRun();
  TempDir dir;
  WriteRunFolder(r, dir.path() / "run", false);
  std::ifstream csv(dir.path() / "run" / "timeseries.csv");
  std::string header, line;
  std::getline(csv, header);
  // The shared brief's header, one F_ column per thruster.
  EXPECT_EQ(header,
            "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,x_d,y_d,z_d,phi_d,theta_d,psi_d,e_x,e_y,e_z,"
            "e_phi,e_theta,e_psi,x_E,y_E,z_E,F_T1,F_T2,F_T3,F_T4,tau_X,tau_Y,tau_Z,tau_K,tau_M,"
            "tau_N,u_c,v_c,w_c,p_c,q_c,r_c,saturated");
  long rows = 0;
  size_t columns = 0;
  std::string first;
  while (std::getline(csv, line)) {
    if (rows == 0) first = line;
    ++rows;
    columns = std::count(line.begin(), line.end(), ',') + 1;
  }
  EXPECT_EQ(r.metrics.steps, 200);
  EXPECT_EQ(rows, r.metrics.steps + 1);
  EXPECT_EQ(columns, static_cast<size_t>(std::count(header.begin(), header.end(), ',') + 1));
  // First row: t = 0 and E on the first point of the path (x_E, y_E, z_E = 0, 0, 2).
  std::vector<double> v;
  std::stringstream ss(first);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
  EXPECT_EQ(v[0], 0.0);
  EXPECT_NEAR(v[25], 0.0, 1e-15);
  EXPECT_NEAR(v[26], 0.0, 1e-15);
  EXPECT_NEAR(v[27], 2.0, 1e-15);

  const nlohmann::json m = nlohmann::json::parse(ReadFile(dir.path() / "run" / "metrics.json"));
  const std::vector<std::string> keys = {"scenario",
                                         "controller",
                                         "solution",
                                         "solution_choice",
                                         "status",
                                         "message",
                                         "steps",
                                         "sim_time_s",
                                         "wall_time_s",
                                         "metrics_from_s",
                                         "steps_per_second",
                                         "max_abs_e_x_m",
                                         "max_abs_e_y_m",
                                         "max_abs_e_z_m",
                                         "rms_e_x_m",
                                         "rms_e_y_m",
                                         "rms_e_z_m",
                                         "max_abs_e_psi_deg",
                                         "max_abs_phi_deg",
                                         "max_abs_theta_deg",
                                         "max_thruster_force_N",
                                         "thrust_effort_N2s",
                                         "final_e_x_m",
                                         "final_e_y_m",
                                         "final_e_z_m",
                                         "final_e_psi_deg"};
  EXPECT_EQ(m.size(), keys.size());
  for (const auto& k : keys) EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_EQ(m["status"], "finished");
  EXPECT_EQ(m["solution"], "roll");
  EXPECT_EQ(m["solution_choice"], "");  // only "auto" says why
  EXPECT_EQ(m["steps"], 200);
  EXPECT_EQ(m["thrust_effort_N2s"].get<double>(), r.metrics.thrust_effort_N2s);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "run" / "scenario.yaml"));
}

TEST(RunFolder, RefusesNonEmptyFolderWithoutForce) {
  const RunResult r = ShortRun();
  TempDir dir;
  const fs::path out = dir.path() / "run";
  WriteFile(out / "keep.txt", "old");
  EXPECT_THROW(CheckOutputFolder(out, false), InputError);
  EXPECT_THROW(WriteRunFolder(r, out, false), InputError);
  EXPECT_EQ(ReadFile(out / "keep.txt"), "old");
  // With force, only a folder handy wrote (it holds the marker) is replaced.
  EXPECT_THROW(WriteRunFolder(r, out, true), InputError);
  EXPECT_EQ(ReadFile(out / "keep.txt"), "old");
  WriteFile(out / kOutputMarker, "");
  WriteRunFolder(r, out, true);
  EXPECT_FALSE(fs::exists(out / "keep.txt"));
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  // Only the run folder is left: no temporary or old siblings.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += e.path() != out;
  EXPECT_EQ(entries, 0);
  // An empty folder needs no --force.
  fs::create_directory(dir.path() / "empty");
  EXPECT_NO_THROW(WriteRunFolder(r, dir.path() / "empty", false));
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  return lines;
}

/// metrics.json without the wall-clock numbers.
nlohmann::json MetricsOf(const fs::path& run) {
  nlohmann::json m = nlohmann::json::parse(ReadFile(run / "metrics.json"));
  m.erase("wall_time_s");
  m.erase("steps_per_second");
  return m;
}

/// The scenarios whose timeseries have every optional column between them: F_cmd_ and the
/// measured state (the real plant), the quaternion, the reconfiguration count (T4's failure).
struct Streamed {
  std::string scenario;
  std::vector<std::string> overrides;
};
const std::vector<Streamed> kStreamed = {
    {"paper-hp", {"simulation.duration=2"}},
    {"paper-hp-real-plant", {"simulation.duration=3"}},
    {"paper-hp", {"simulation.duration=2", "simulation.attitude=quaternion"}},
    {"rsm-paper-t4-failure", {}},  // the switch at 21 s, to the end
};

std::string ScenarioFile(const std::string& name) {
  return std::string(HANDY_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

TEST(StreamedRunFolder, WithEveryOneIsTheInMemoryFolderByteForByte) {
  // The in-memory path (RunScenario, then WriteRunFolder) is what handy run did before its
  // timeseries was streamed; compare still takes it.
  for (const Streamed& c : kStreamed) {
    const Scenario s = LoadScenario(ScenarioFile(c.scenario), c.overrides);
    TempDir dir;
    const RunResult memory = RunScenario(s);
    ASSERT_TRUE(memory.finished()) << memory.message;
    WriteRunFolder(memory, dir.path() / "memory", false);
    const RunResult streamed = RunScenarioToFolder(s, dir.path() / "streamed", false);
    ASSERT_TRUE(streamed.finished()) << streamed.message;
    EXPECT_TRUE(streamed.samples.empty());  // none kept
    const std::string a = ReadFile(dir.path() / "memory" / "timeseries.csv");
    const std::string b = ReadFile(dir.path() / "streamed" / "timeseries.csv");
    EXPECT_EQ(Lines(b).size(), static_cast<size_t>(memory.metrics.steps) + 2) << c.scenario;
    EXPECT_TRUE(a == b) << c.scenario << ": the streamed timeseries differs";
    EXPECT_EQ(MetricsOf(dir.path() / "streamed"), MetricsOf(dir.path() / "memory")) << c.scenario;
    EXPECT_EQ(ReadFile(dir.path() / "streamed" / "scenario.yaml"),
              ReadFile(dir.path() / "memory" / "scenario.yaml"));
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "streamed" / kOutputMarker));
  }
  // The reconfiguration column counts the switch (0 before 21 s, 1 after): the streamed rows
  // read the controller's plan as the run goes.
  TempDir dir;
  RunScenarioToFolder(LoadScenario(ScenarioFile("rsm-paper-t4-failure")), dir.path() / "r", false);
  const std::vector<std::string> lines = Lines(ReadFile(dir.path() / "r" / "timeseries.csv"));
  ASSERT_EQ(lines[0].substr(lines[0].rfind(',') + 1), "reconfiguration");
  EXPECT_EQ(lines[1].substr(lines[1].rfind(',') + 1), "0");
  EXPECT_EQ(lines.back().substr(lines.back().rfind(',') + 1), "1");
}

TEST(StreamedRunFolder, EveryNWritesRowsZeroNTwoNAndTheLast) {
  TempDir dir;
  const std::string hp = ScenarioFile("paper-hp");
  RunScenarioToFolder(LoadScenario(hp, {"simulation.duration=1"}), dir.path() / "all", false);
  for (const int every : {7, 10, 1000}) {  // 100 steps: not a multiple of 7, a multiple of 10
    const fs::path out = dir.path() / ("every" + std::to_string(every));
    const RunResult r = RunScenarioToFolder(
        LoadScenario(hp, {"simulation.duration=1", "output.every=" + std::to_string(every)}), out,
        false);
    ASSERT_TRUE(r.finished()) << r.message;
    ASSERT_EQ(r.metrics.steps, 100);
    const std::vector<std::string> all = Lines(ReadFile(dir.path() / "all" / "timeseries.csv"));
    const std::vector<std::string> some = Lines(ReadFile(out / "timeseries.csv"));
    // The header, then the samples k = 0, every, 2 every, ... < 100, then k = 100 (t_end).
    std::vector<std::string> expected = {all[0]};
    for (int k = 0; k < 100; k += every) expected.push_back(all[static_cast<size_t>(k) + 1]);
    expected.push_back(all[101]);
    EXPECT_EQ(some, expected) << "every " << every;
    EXPECT_EQ(static_cast<long>(some.size()) - 1, TimeseriesRows(100, every));
    EXPECT_EQ(some.back().substr(0, some.back().find(',')), "1");  // t = 1 s
  }
  EXPECT_EQ(TimeseriesRows(100, 7), 16);  // 0, 7, ..., 98 and 100
  EXPECT_EQ(TimeseriesRows(100, 10), 11);
  EXPECT_EQ(TimeseriesRows(100, 1), 101);
  EXPECT_EQ(TimeseriesRows(100, 1000), 2);
}

TEST(StreamedRunFolder, MetricsDoNotDependOnEvery) {
  // From every sample, not the written ones: peaks, RMS and the thrust effort of every = 1 and
  // every = 7 are equal to the last bit (with a start left out, and with the plant's effects).
  for (const Streamed& c :
       std::vector<Streamed>{{"paper-hp", {"simulation.duration=20", "simulation.metrics_from=3"}},
                             {"paper-hp-real-plant", {"simulation.duration=5"}}}) {
    TempDir dir;
    std::vector<std::string> o7 = c.overrides;
    o7.push_back("output.every=7");
    const Scenario s1 = LoadScenario(ScenarioFile(c.scenario), c.overrides);
    const RunResult one = RunScenarioToFolder(s1, dir.path() / "1", false);
    const RunResult seven =
        RunScenarioToFolder(LoadScenario(ScenarioFile(c.scenario), o7), dir.path() / "7", false);
    const RunResult memory = RunScenario(s1);
    for (const MetricField& f : kMetricFields) {
      EXPECT_EQ(f.Value(seven.metrics), f.Value(one.metrics)) << c.scenario << " " << f.key;
      EXPECT_EQ(f.Value(one.metrics), f.Value(memory.metrics)) << c.scenario << " " << f.key;
    }
    EXPECT_GT(one.metrics.thrust_effort_N2s, 0.0);
    EXPECT_EQ(seven.metrics.steps, one.metrics.steps);
    EXPECT_EQ(seven.metrics.sim_time_s, one.metrics.sim_time_s);
    nlohmann::json m1 = MetricsOf(dir.path() / "1"), m7 = MetricsOf(dir.path() / "7");
    EXPECT_EQ(m7, m1);
    EXPECT_LT(Lines(ReadFile(dir.path() / "7" / "timeseries.csv")).size(),
              Lines(ReadFile(dir.path() / "1" / "timeseries.csv")).size() / 6);
  }
}

TEST(StreamedRunFolder, OutputMaxSamplesRefusesARunBeforeItStarts) {
  TempDir dir;
  const std::string hp = ScenarioFile("paper-hp");
  const fs::path out = dir.path() / "out" / "run";
  // 100 steps: 101 rows. At the limit it runs; one row over, it is refused, naming the key.
  EXPECT_TRUE(RunScenarioToFolder(
                  LoadScenario(hp, {"simulation.duration=1", "output.max_samples=101"}), out, false)
                  .finished());
  fs::remove_all(dir.path() / "out");
  try {
    RunScenarioToFolder(LoadScenario(hp, {"simulation.duration=1", "output.max_samples=100"}), out,
                        false);
    ADD_FAILURE() << "101 rows over a limit of 100 were not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.max_samples");
    EXPECT_EQ(e.where(), "--set");
    EXPECT_NE(e.message().find("101 rows"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("output.every (every >= 2 fits)"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));  // nothing created, not even the staging folder
  // Decimated to fit: every 2 gives 51 rows.
  const RunResult r = RunScenarioToFolder(
      LoadScenario(hp, {"simulation.duration=1", "output.max_samples=100", "output.every=2"}), out,
      false);
  EXPECT_TRUE(r.finished());
  EXPECT_EQ(Lines(ReadFile(out / "timeseries.csv")).size(), 52u);
  // compare holds every sample of a run in memory: 101 samples over 100, whatever every is.
  const Scenario s =
      LoadScenario(hp, {"simulation.duration=1", "output.max_samples=100", "output.every=2"});
  EXPECT_NO_THROW(CheckRunSize(s, BuildScenario(s), false));
  EXPECT_THROW(CheckRunSize(s, BuildScenario(s), true), InputError);
  const Scenario fits = LoadScenario(hp, {"simulation.duration=1", "output.max_samples=101"});
  EXPECT_NO_THROW(CheckRunSize(fits, BuildScenario(fits), true));
}

TEST(StreamedRunFolder, AFailedRunWritesNothing) {
  TempDir dir;
  const RunResult r =
      RunScenarioToFolder(LoadScenario(ScenarioFile("paper-noh")), dir.path() / "noh", false);
  EXPECT_FALSE(r.finished());
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(fs::is_empty(dir.path()));  // neither the folder nor its staging folder
}

// With every 1 and 7, on the scenarios with every optional column: the rows RunScenarioRows
// keeps, written by WriteRunFolder, are the streamed timeseries.csv byte for byte, and its
// metrics are the streamed and the in-memory run's to the last bit.
TEST(RowsInMemory, AreTheStreamedRowsWithTheMetricsOfEverySample) {
  for (const Streamed& c : kStreamed) {
    for (const int every : {1, 7}) {
      std::vector<std::string> overrides = c.overrides;
      overrides.push_back("output.every=" + std::to_string(every));
      const Scenario s = LoadScenario(ScenarioFile(c.scenario), overrides);
      TempDir dir;
      const RunResult streamed = RunScenarioToFolder(s, dir.path() / "streamed", false);
      const RunResult rows = RunScenarioRows(s);
      ASSERT_TRUE(rows.finished()) << rows.message;
      EXPECT_EQ(rows.every, 1);  // the samples are the rows
      EXPECT_EQ(static_cast<long>(rows.samples.size()), TimeseriesRows(rows.metrics.steps, every))
          << c.scenario;
      EXPECT_EQ(rows.samples.back().t, rows.metrics.sim_time_s);  // t_N, the final state
      WriteRunFolder(rows, dir.path() / "rows", false);
      EXPECT_TRUE(ReadFile(dir.path() / "rows" / "timeseries.csv") ==
                  ReadFile(dir.path() / "streamed" / "timeseries.csv"))
          << c.scenario << " every " << every << ": the rows differ";
      EXPECT_EQ(MetricsOf(dir.path() / "rows"), MetricsOf(dir.path() / "streamed")) << c.scenario;
      const RunResult memory = RunScenario(s);
      for (const MetricField& f : kMetricFields)
        EXPECT_EQ(f.Value(rows.metrics), f.Value(memory.metrics)) << c.scenario << " " << f.key;
    }
  }
}

// A failed run keeps the samples 0, 7, 14, ... and its last one (the step that failed), the
// in-memory run's, with its metrics; more rows than output.max_samples is refused before the
// run, as the streamed run refuses it.
TEST(RowsInMemory, AFailedRunKeepsItsLastSampleAndMaxSamplesRefusesBeforeTheRun) {
  const Scenario noh = LoadScenario(ScenarioFile("paper-noh"), {"output.every=7"});
  const RunResult memory = RunScenario(noh);
  const RunResult rows = RunScenarioRows(noh);
  ASSERT_FALSE(rows.finished());
  EXPECT_EQ(rows.message, memory.message);
  std::vector<size_t> kept;
  for (size_t k = 0; k < memory.samples.size(); k += 7) kept.push_back(k);
  if (kept.back() + 1 != memory.samples.size()) kept.push_back(memory.samples.size() - 1);
  ASSERT_EQ(rows.samples.size(), kept.size());
  for (size_t j = 0; j < kept.size(); ++j) {
    ASSERT_EQ(rows.samples[j].t, memory.samples[kept[j]].t) << j;
    ASSERT_EQ(rows.samples[j].eta, memory.samples[kept[j]].eta) << j;
  }
  for (const MetricField& f : kMetricFields)
    EXPECT_EQ(f.Value(rows.metrics), f.Value(memory.metrics)) << f.key;

  const std::string hp = ScenarioFile("paper-hp");
  try {  // 100 steps: 101 rows over 100
    RunScenarioRows(LoadScenario(hp, {"simulation.duration=1", "output.max_samples=100"}));
    ADD_FAILURE() << "101 rows over a limit of 100 were not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.max_samples");
    EXPECT_NE(e.message().find("the run would write 101 rows"), std::string::npos) << e.what();
  }
  const RunResult fits = RunScenarioRows(
      LoadScenario(hp, {"simulation.duration=1", "output.max_samples=100", "output.every=2"}));
  EXPECT_EQ(fits.samples.size(), 51u);  // 0, 2, ..., 100
}

}  // namespace
}  // namespace handy::io
