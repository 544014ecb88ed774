// A sweep's run against its simulation alone (Google Benchmark), on the paper mission
// (scenarios/paper-hp.yaml, 15,770 steps): BM_SweepRun is one run as `handy sweep` runs it
// (RunSweepRun: the scenario loaded with the run's overrides, built, simulated, its metrics
// accumulated; the base and vehicle files parsed once, as RunSweep holds a YamlFileCache),
// BM_MissionSimulation the same mission's Simulator::Run(nullptr) alone, built once. The ratio
// of the two, minus 1, is the per-run overhead of a sweep; BM_MissionBuiltAndSimulated builds
// the mission anew each time (from a scenario loaded once), the overhead without the loading and
// the metrics. Pin it to one core (taskset -c 1).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "handy/io/builder.h"
#include "handy/io/sweep.h"
#include "handy/io/yaml_reader.h"
#include "handy/sim/metrics.h"

namespace handy::io {
namespace {

const std::string kBase = std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hp.yaml";

/// A sweep of one paper mission (its only Monte Carlo key drawn in [8, 8]: Table 1's K).
Sweep PaperMissionSweep() {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "handy-sweep-benchmark.yaml";
  std::ofstream(file) << "name: paper-mission\nbase: " << kBase
                      << "\nmonte_carlo:\n  samples: 1\n  seed: 1\n  uniform:\n"
                         "    controller.K: [8, 8]\n";
  Sweep sweep = LoadSweep(file.string());
  std::filesystem::remove(file);
  return sweep;
}

void BM_SweepRun(benchmark::State& state) {
  const Sweep sweep = PaperMissionSweep();
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  const YamlFileCache files;
  const SweepOptions options;
  for (auto _ : state) {
    const SweepRunOutcome o = RunSweepRun(sweep, runs[0], options);
    if (!o.finished()) state.SkipWithError(o.message.c_str());
    benchmark::DoNotOptimize(o.metrics.max_abs_e_x_m);
  }
}
BENCHMARK(BM_SweepRun)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.5);

void BM_MissionSimulation(benchmark::State& state) {
  const BuiltScenario b = BuildScenario(LoadScenario(kBase));
  Simulator& sim = *b.simulator;
  for (auto _ : state) {
    sim.Reset();
    if (sim.Run(nullptr) != SimulationStatus::kFinished) state.SkipWithError(sim.message().c_str());
    benchmark::DoNotOptimize(sim.state());
  }
}
BENCHMARK(BM_MissionSimulation)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.5);

// The same with the metrics accumulated at every step, as a sweep run does (MetricsAccumulator).
void BM_MissionSimulationWithMetrics(benchmark::State& state) {
  const BuiltScenario b = BuildScenario(LoadScenario(kBase));
  Simulator& sim = *b.simulator;
  Sample s;
  for (auto _ : state) {
    sim.Reset();
    MetricsAccumulator metrics(b.sim.dt, 0.0);
    SimulationStatus st = SimulationStatus::kRunning;
    while (st == SimulationStatus::kRunning) {
      st = sim.Step(&s);
      metrics.Add(s);
    }
    if (st != SimulationStatus::kFinished) state.SkipWithError(sim.message().c_str());
    benchmark::DoNotOptimize(metrics.Finish().max_abs_e_x_m);
  }
}
BENCHMARK(BM_MissionSimulationWithMetrics)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.5);

// The mission built anew each time, as a sweep run builds it, but from a scenario loaded once:
// the part of a sweep run's overhead that is not loading nor the metrics.
void BM_MissionBuiltAndSimulated(benchmark::State& state) {
  const Scenario scenario = LoadScenario(kBase);
  for (auto _ : state) {
    const BuiltScenario b = BuildScenario(scenario);
    if (b.simulator->Run(nullptr) != SimulationStatus::kFinished) state.SkipWithError("failed");
    benchmark::DoNotOptimize(b.simulator->state());
  }
}
BENCHMARK(BM_MissionBuiltAndSimulated)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.5);

// Loaded and built anew each time (the run's overrides, files cached), then Simulator::Run: a
// sweep run without its metrics.
void BM_MissionLoadedBuiltAndSimulated(benchmark::State& state) {
  const Sweep sweep = PaperMissionSweep();
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  const YamlFileCache files;
  for (auto _ : state) {
    const BuiltScenario b =
        BuildScenario(LoadScenario(sweep.base, OverrideTexts(runs[0].overrides)));
    if (b.simulator->Run(nullptr) != SimulationStatus::kFinished) state.SkipWithError("failed");
    benchmark::DoNotOptimize(b.simulator->state());
  }
}
BENCHMARK(BM_MissionLoadedBuiltAndSimulated)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.5);

// The loading alone: the run's scenario with its overrides, the files parsed once.
void BM_SweepRunLoading(benchmark::State& state) {
  const Sweep sweep = PaperMissionSweep();
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  const YamlFileCache files;
  for (auto _ : state) {
    const Scenario scenario = LoadScenario(sweep.base, OverrideTexts(runs[0].overrides));
    benchmark::DoNotOptimize(scenario.controller);
  }
}
BENCHMARK(BM_SweepRunLoading)->Unit(benchmark::kMicrosecond)->MinWarmUpTime(0.5);

}  // namespace
}  // namespace handy::io
