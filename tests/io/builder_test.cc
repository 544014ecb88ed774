// The scenario keys of the plant apart from the controller (docs/plant.md) as the builder turns
// them into the run: absent, every run is what it was; plant.vehicle of the same file is the
// nominal run bit for bit; a perturbation changes the plant and never the controller's model;
// faults by name, sensors, control_every and the sweep's per-run seed reach the Simulator; the
// timeseries gains its columns only when they are on; the resolved scenario reads back to the
// same run.
#include "handy/io/builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "handy/io/resolved_scenario.h"
#include "handy/io/run.h"
#include "handy/io/scenario.h"
#include "handy/sim/run_seed.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

using handy::testing::TempDir;
using handy::testing::WriteFile;

const std::string kHp = std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hp.yaml";
const std::string kRealPlant =
    std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hp-real-plant.yaml";

RunResult RunShort(const std::vector<std::string>& overrides, const std::string& file = kHp) {
  std::vector<std::string> all = {"simulation.duration=15"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  RunResult r = RunScenario(LoadScenario(file, all));
  EXPECT_TRUE(r.finished()) << r.message;
  return r;
}

void ExpectSameRun(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].eta, b.samples[k].eta) << k;
    ASSERT_EQ(a.samples[k].nu, b.samples[k].nu) << k;
    ASSERT_EQ(a.samples[k].control.u, b.samples[k].control.u) << k;
  }
}

TEST(PlantKeys, AbsentTheyChangeNothing) {
  const BuiltScenario b = BuildScenario(LoadScenario(kHp));
  EXPECT_EQ(b.sim.plant, nullptr);
  EXPECT_TRUE(b.sim.faults.empty());
  EXPECT_FALSE(b.sim.sensors.enabled());
  EXPECT_EQ(b.sim.control_every, 1);
  EXPECT_FALSE(b.simulator->plant().forces_differ());
  // And the defaults given explicitly are the same run (the regression pins hold the paper's).
  ExpectSameRun(RunShort({}), RunShort({"plant.perturb.mass=1", "sensors.seed=5", "sensors.delay=0",
                                        "simulation.control_every=1", "faults=[]"}));
}

TEST(PlantKeys, ThePlantOfTheSameVehicleFileIsTheNominalRunBitForBit) {
  const RunResult nominal = RunShort({});
  const RunResult apart = RunShort({"plant.vehicle=../vehicles/rsm.yaml"});
  ExpectSameRun(nominal, apart);
  const BuiltScenario b = BuildScenario(LoadScenario(kHp, {"plant.vehicle=../vehicles/rsm.yaml"}));
  ASSERT_NE(b.sim.plant, nullptr);
  EXPECT_NE(b.sim.plant.get(), b.model.get());  // its own object
}

// A plant's thrusters may be any layout (docs/plant.md): here every RSM thruster pushes along
// (1, 1, 1), so no DOF is actuated independently. The plant's vehicle file is accepted; the same
// file as the controller's vehicle is refused (the controller needs h_OB).
TEST(PlantKeys, ThePlantsVehicleFileNeedsNoIndependentlyActuatedDof) {
  const TempDir dir;
  std::string text = handy::testing::ReadFile(std::string(HANDY_SOURCE_DIR) + "/vehicles/rsm.yaml");
  for (const std::string from : {"direction: [1, 0, 0]", "direction: [0, 0, 1]"}) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from))
      text.replace(at, from.size(), "direction: [1, 1, 1]");
  }
  const std::string tilted = WriteFile(dir.path() / "tilted.yaml", text);
  const BuiltScenario b = BuildScenario(LoadScenario(kHp, {"plant.vehicle=" + tilted}));
  ASSERT_NE(b.sim.plant, nullptr);
  EXPECT_EQ(b.sim.plant->params().thrusters[0].direction.x(),
            b.sim.plant->params().thrusters[0].direction.z());
  try {
    LoadScenario(kHp, {"vehicle=" + tilted});
    ADD_FAILURE() << "the tilted layout was accepted as the controller's vehicle";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("actuate no DOF independently"), std::string::npos)
        << e.what();
  }
}

// --set under plant.vehicle. reaches a plant's vehicle given as a file (its map is inlined
// first, as for the scenario's vehicle); an error in it names the vehicle file.
TEST(PlantKeys, AnOverrideReachesThePlantsVehicleFile) {
  const TempDir dir;
  std::string text = handy::testing::ReadFile(kHp);
  const std::string rsm = std::string(HANDY_SOURCE_DIR) + "/vehicles/rsm.yaml";
  text.replace(text.find("../vehicles/rsm.yaml"), 20, rsm);
  const std::string file =
      WriteFile(dir.path() / "s.yaml", text + "plant:\n  vehicle: " + rsm + "\n");
  const BuiltScenario b = BuildScenario(LoadScenario(file, {"plant.vehicle.mass=31"}));
  ASSERT_NE(b.sim.plant, nullptr);
  EXPECT_EQ(b.sim.plant->params().mass, 31.0);
  EXPECT_NE(b.model->params().mass, 31.0);  // the controller's vehicle is untouched
  try {
    LoadScenario(file, {"plant.vehicle.mass=31", "plant.vehicle.thrusters[0].direction=[0, 0, 0]"});
    ADD_FAILURE() << "a zero thrust direction was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.vehicle.thrusters[0].direction"), std::string::npos)
        << e.what();
  }
}

TEST(PlantKeys, APerturbationChangesThePlantOnly) {
  const std::vector<std::string> perturb = {
      "plant.perturb.mass=1.02", "plant.perturb.extra_linear_damping=[-3, 0, 0, 0, 0, 0]",
      "plant.perturb.extra_added_mass={Y_rdot: -0.5}"};
  const BuiltScenario b = BuildScenario(LoadScenario(kHp, perturb));
  ASSERT_NE(b.sim.plant, nullptr);
  const BuiltScenario nominal = BuildScenario(LoadScenario(kHp));
  EXPECT_EQ(b.model->M(), nominal.model->M());  // the controller's model: the scenario's vehicle
  EXPECT_EQ(b.model->params().linear_damping, nominal.model->params().linear_damping);
  EXPECT_EQ(b.sim.plant->params().mass, nominal.model->params().mass * 1.02);
  EXPECT_EQ(b.sim.plant->params().linear_damping(0), -3.0);
  EXPECT_EQ(b.sim.plant->M_A()(1, 5), 0.5);
  EXPECT_EQ(&b.simulator->plant().model(), b.sim.plant.get());
  const RunResult a = RunShort({}), c = RunShort(perturb);
  EXPECT_GT((a.samples.back().eta - c.samples.back().eta).norm(), 1e-4);
  EXPECT_EQ(a.samples[0].control.u, c.samples[0].control.u);  // same model, same first command
}

TEST(PlantKeys, FaultsSensorsAndControlRateReachTheSimulator) {
  const BuiltScenario b = BuildScenario(LoadScenario(kRealPlant));
  ASSERT_EQ(b.sim.faults.size(), 1u);
  EXPECT_EQ(b.sim.faults[0].thruster, 3);  // T4
  EXPECT_EQ(b.sim.faults[0].at, 154.0);
  EXPECT_EQ(b.sim.faults[0].force, 3.0);
  EXPECT_EQ(b.sim.control_every, 2);
  EXPECT_EQ(b.sim.sensors.eta_sigma(3), 0.002);
  EXPECT_EQ(b.sim.sensors.nu_sigma(0), 0.005);
  EXPECT_EQ(b.sim.sensors.seed, 1u);
  ASSERT_NE(b.sim.plant, nullptr);
  EXPECT_EQ(b.sim.plant->params().thrusters[2].time_constant, 0.1);
  EXPECT_EQ(b.sim.plant->params().thrusters[2].rate_limit, 100.0);
  EXPECT_EQ(b.model->params().thrusters[2].time_constant, 0.0);  // the controller's: instant
  EXPECT_TRUE(b.simulator->plant().forces_differ());
  EXPECT_TRUE(b.simulator->sensing());
}

TEST(PlantKeys, ASweepsRunsGetTheirOwnReproducibleSeeds) {
  Scenario s = LoadScenario(kHp, {"sensors.noise.eta=0.01", "sensors.seed=9"});
  s.batch_run = 0;
  const uint64_t seed0 = BuildScenario(s).sim.sensors.seed;
  s.batch_run = 1;
  const uint64_t seed1 = BuildScenario(s).sim.sensors.seed;
  EXPECT_EQ(seed0, RunSeed(9, 0));
  EXPECT_EQ(seed1, RunSeed(9, 1));
  EXPECT_NE(seed0, seed1);
  EXPECT_EQ(BuildScenario(s).sim.sensors.seed, seed1);  // reproducible
  s.batch_run.reset();
  EXPECT_EQ(BuildScenario(s).sim.sensors.seed, 9u);  // alone: the file's seed
}

TEST(PlantKeys, TheTimeseriesGainsItsColumnsOnlyWhenOn) {
  const RunResult nominal = RunShort({});
  EXPECT_EQ(TimeseriesHeader(nominal).find("F_cmd_"), std::string::npos);
  EXPECT_EQ(TimeseriesHeader(nominal).find("_meas"), std::string::npos);
  const RunResult lag = RunShort({"vehicle.thrusters[0].time_constant=0.2"});
  EXPECT_NE(TimeseriesHeader(lag).find("F_T4,F_cmd_T1,F_cmd_T2,F_cmd_T3,F_cmd_T4,tau_X"),
            std::string::npos);
  EXPECT_EQ(TimeseriesHeader(lag).find("_meas"), std::string::npos);
  const RunResult noisy = RunShort({"sensors.noise.nu=0.001"});
  EXPECT_EQ(TimeseriesHeader(noisy).find("F_cmd_"), std::string::npos);
  const std::string h = TimeseriesHeader(noisy);
  EXPECT_EQ(h.substr(h.size() - 13), "q_meas,r_meas");
  std::vector<double> row;
  TimeseriesRow(noisy, noisy.samples[10], &row);
  EXPECT_EQ(row.back(), noisy.samples[10].nu_measured(5));
  EXPECT_NE(row.back(), noisy.samples[10].nu(5));
  EXPECT_EQ(TimeseriesHeader(nominal).find("q_w"), std::string::npos);
}

// simulation.attitude: quaternion reaches the plant; the run is the Euler plant's to the RK4
// error (the paper task's first 50 s, through the first turn: the first rail alone keeps the
// attitude exactly level, where both plants give the same numbers), the timeseries ends with
// the unit quaternion, and the resolved scenario reads back to the same run.
TEST(PlantKeys, TheQuaternionPlantIsChosenByItsKey) {
  const BuiltScenario b = BuildScenario(LoadScenario(kHp, {"simulation.attitude=quaternion"}));
  EXPECT_EQ(b.sim.attitude, PlantAttitude::kQuaternion);
  EXPECT_EQ(BuildScenario(LoadScenario(kHp)).sim.attitude, PlantAttitude::kEuler);
  const RunResult euler = RunShort({"simulation.duration=50"});
  const RunResult quat = RunShort({"simulation.duration=50", "simulation.attitude=quaternion"});
  ASSERT_EQ(euler.samples.size(), 5001u);
  ASSERT_EQ(euler.samples.size(), quat.samples.size());
  double d = 0.0;
  for (size_t k = 0; k < euler.samples.size(); ++k) {
    d = std::max(d, (euler.samples[k].eta_E - quat.samples[k].eta_E).head<3>().norm());
  }
  EXPECT_GT(d, 0.0);  // another integrator
  EXPECT_LT(d, 1e-7);
  const std::string h = TimeseriesHeader(quat);
  EXPECT_EQ(h.substr(h.size() - 16), ",q_w,q_x,q_y,q_z");
  std::vector<double> row;
  TimeseriesRow(quat, quat.samples[100], &row);
  EXPECT_NEAR(
      Vector4(row[row.size() - 4], row[row.size() - 3], row[row.size() - 2], row.back()).norm(),
      1.0, 1e-12);
  const Scenario s = LoadScenario(kHp, {"simulation.duration=5", "simulation.attitude=quaternion"});
  const std::string yaml = ResolvedScenarioYaml(s, BuildScenario(s));
  EXPECT_NE(yaml.find("attitude: quaternion"), std::string::npos);
  TempDir dir;
  const RunResult again = RunScenario(LoadScenario(WriteFile(dir.path() / "r.yaml", yaml)));
  ExpectSameRun(RunScenario(s), again);
}

TEST(PlantKeys, TheResolvedScenarioReadsBackToTheSameRun) {
  const Scenario s = LoadScenario(kRealPlant, {"simulation.duration=8"});
  const BuiltScenario b = BuildScenario(s);
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "resolved.yaml", ResolvedScenarioYaml(s, b));
  const RunResult again = RunScenario(LoadScenario(file));
  const RunResult first = RunScenario(s);
  ASSERT_TRUE(first.finished()) << first.message;
  ExpectSameRun(first, again);
}

}  // namespace
}  // namespace handy::io
