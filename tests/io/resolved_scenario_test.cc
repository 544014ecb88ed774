// ResolvedScenarioYaml (src/io/resolved_scenario.cc): the resolved scenario of every shipped
// scenario, and of one with every optional block and the decisions left to the builder, loads
// again, resolves to itself (its text apart from the header comments), holds the builder's
// decisions as values (the solution `auto` picked, simulation.duration, initial.nu, the vehicles
// inline) and runs the same. The header names the file, the vehicle file and each --set. That
// a run's scenario.yaml reproduces the run bit for bit is also tests/io/scenario_test.cc
// (ResolvedScenarioReproducesTheRunBitForBit); `handy run`'s folder, tests/app/cli_test.cc.
#include "handy/io/resolved_scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "handy/io/builder.h"
#include "handy/io/run.h"
#include "handy/io/scenario.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;
using handy::testing::TempDir;
using handy::testing::WriteFile;

const std::string kDir = std::string(HANDY_SOURCE_DIR) + "/scenarios/";

/// The text after the header comments (from the first key, `name:`).
std::string Body(const std::string& yaml) {
  const size_t name = yaml.find("\nname:");
  return name == std::string::npos ? yaml : yaml.substr(name + 1);
}

/// Resolves `s`, loads the text back from a file and checks that it resolves to itself and
/// holds the builder's decisions; returns the scenario loaded back.
Scenario ExpectResolvesToItself(const Scenario& s, const fs::path& dir) {
  const BuiltScenario built = BuildScenario(s);
  const std::string resolved = ResolvedScenarioYaml(s, built);
  EXPECT_EQ(resolved, ResolvedScenarioYaml(s));  // the overload that builds first
  const std::string file = WriteFile(dir / (s.name + ".resolved.yaml"), resolved);
  const Scenario again = LoadScenario(file);
  EXPECT_EQ(Body(ResolvedScenarioYaml(again)), Body(resolved)) << s.name;
  // The decisions are values: nothing is left to decide.
  EXPECT_TRUE(again.vehicle.file.empty()) << s.name;  // inline
  if (again.plant.vehicle) {
    EXPECT_TRUE(again.plant.vehicle->file.empty()) << s.name;
  }
  EXPECT_TRUE(again.initial.nu.has_value()) << s.name;
  EXPECT_TRUE(again.simulation.duration.has_value()) << s.name;
  if (again.initial.nu && again.simulation.duration) {
    EXPECT_EQ(*again.initial.nu, built.sim.nu0) << s.name;
    EXPECT_EQ(*again.simulation.duration, built.sim.duration) << s.name;
  }
  if (const auto* h = std::get_if<HandyConfig>(&again.controller)) {
    EXPECT_FALSE(h->solution.automatic) << s.name;
    EXPECT_EQ(h->solution.freed, built.solution.freed) << s.name;
  }
  EXPECT_EQ(again.vehicle.params.weight, s.vehicle.params.weight) << s.name;
  EXPECT_EQ(again.vehicle.params.buoyancy, s.vehicle.params.buoyancy) << s.name;
  return again;
}

TEST(ResolvedScenario, EveryShippedScenarioResolvesToItself) {
  const TempDir dir;
  size_t count = 0;
  for (const auto& entry : fs::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    ExpectResolvesToItself(LoadScenario(entry.path().string()), dir.path());
    ++count;
  }
  EXPECT_GE(count, 21u);  // the scenarios/ folder as shipped
}

// paper-hp-real-plant (plant vehicle inline, perturbations, faults, sensors) with every block
// and decision the shipped scenarios leave at their defaults set: solution auto, a
// reconfiguration, the plant's vehicle from a file with a mounting error, a current, a start
// offset, the quaternion plant, a window of the metrics, E given, output. Resolved, it runs the
// same (20 s of it).
TEST(ResolvedScenario, AScenarioWithEveryOptionalBlockResolvesToItselfAndRunsTheSame) {
  const TempDir dir;
  const std::vector<std::string> overrides = {
      "name=every-block",
      "controller.solution=auto",
      "controller.reconfiguration={policy: best, detection_delay: 0.5}",
      "plant.vehicle=../vehicles/rsm.yaml",
      "plant.perturb.thrusters=[{name: T1, position_offset: [0.01, 0, 0], tilt_deg: [0, 2, 0]}]",
      "plant.perturb.cg_offset=[0, 0, 0.002]",
      "environment.current={speed: 0.05, direction_deg: 30}",
      "initial.E_offset=[0, 0.05, 0]",
      "initial.attitude_deg=[0, 0, 5]",
      "simulation.attitude=quaternion",
      "simulation.metrics_from=5",
      "simulation.tracking_point=[0.2, 0, 0.2]",
      "sensors.delay=1",
      "output={every: 5, max_samples: 1000000}",
  };
  const Scenario s = LoadScenario(kDir + "paper-hp-real-plant.yaml", overrides);
  ASSERT_TRUE(s.plant.vehicle.has_value());
  EXPECT_FALSE(s.plant.vehicle->file.empty());  // from the file, resolved inline
  ASSERT_TRUE(std::get<HandyConfig>(s.controller).solution.automatic);
  const std::string resolved = ResolvedScenarioYaml(s);
  // The header: the file, its vehicle file, each --set in order.
  std::string header =
      "# Resolved scenario (every default explicit, the vehicle inline).\n# From " + kDir +
      "paper-hp-real-plant.yaml with the vehicle " + s.vehicle.file + ".\n";
  for (const std::string& o : overrides) header += "# Override: --set " + o + "\n";
  EXPECT_EQ(resolved.substr(0, header.size()), header);
  EXPECT_EQ(resolved.substr(header.size(), 5), "name:");

  const Scenario again = ExpectResolvesToItself(s, dir.path());
  EXPECT_EQ(again.output.every, 5);
  EXPECT_EQ(again.plant.perturb.thrusters.size(), 1u);
  EXPECT_EQ(again.faults.size(), s.faults.size());
  EXPECT_EQ(again.sensors.delay, 1);
  EXPECT_EQ(std::get<HandyConfig>(again.controller).reconfiguration.policy,
            std::get<HandyConfig>(s.controller).reconfiguration.policy);
  EXPECT_NE(Body(resolved).find("policy: best"), std::string::npos);
  // The same run, sample for sample (20 s of it: 2,000 steps).
  std::vector<std::string> short_run = overrides;
  short_run.push_back("simulation.duration=20");
  const Scenario first = LoadScenario(kDir + "paper-hp-real-plant.yaml", short_run);
  const RunResult a = RunScenario(first);
  const RunResult b =
      RunScenario(LoadScenario(WriteFile(dir.path() / "short.yaml", ResolvedScenarioYaml(first))));
  ASSERT_TRUE(a.finished()) << a.message;
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].eta, b.samples[k].eta) << "sample " << k;
    ASSERT_EQ(a.samples[k].force, b.samples[k].force) << "sample " << k;
    ASSERT_EQ(a.samples[k].eta_measured, b.samples[k].eta_measured) << "sample " << k;
  }
  EXPECT_EQ(a.metrics.max_abs_e_y_m, b.metrics.max_abs_e_y_m);
  EXPECT_EQ(a.metrics.thrust_effort_N2s, b.metrics.thrust_effort_N2s);
}

}  // namespace
}  // namespace handy::io
