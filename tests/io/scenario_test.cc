// Scenario files: parsing, --set overrides (present, absent-but-valid, vehicle by path,
// unknown), errors naming the file or the override, and the resolved scenario.
#include <gtest/gtest.h>

#include "handy/common/angles.h"
#include "handy/io/builder.h"
#include "handy/io/resolved_scenario.h"
#include "handy/io/run.h"
#include "handy/io/scenario.h"
#include "handy/io/yaml_reader.h"
#include "testing/cli.h"
#include "testing/fixtures.h"

namespace handy::io {
namespace {

using handy::testing::ReadFile;
using handy::testing::TempDir;
using handy::testing::WriteFile;

const std::string kDir = std::string(HANDY_SOURCE_DIR) + "/scenarios/";

std::string ErrorOf(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    const Scenario s = LoadScenario(file, overrides);
    BuildScenario(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, PaperHpHasThePaperTask) {
  const Scenario s = LoadScenario(kDir + "paper-hp.yaml");
  EXPECT_EQ(s.name, "paper-hp");
  EXPECT_EQ(ControllerKind(s.controller), "handy");
  const HandyConfig& h = std::get<HandyConfig>(s.controller);
  EXPECT_EQ(ControllerSolutionName(s.controller), "roll");
  EXPECT_FALSE(h.solution.automatic);
  EXPECT_EQ(h.solution.freed, (DofMask() << 0, 0, 0, 1, 0, 0).finished());
  EXPECT_EQ(h.params.task, (DofMask() << 1, 1, 1, 0, 0, 1).finished());
  EXPECT_EQ(h.params.tracking_point, Vector3(0.2, 0, 0.2));
  EXPECT_EQ(h.params.K, Vector6::Constant(8.0));
  EXPECT_EQ(h.params.Ki, Vector6::Constant(2.0));
  EXPECT_TRUE(std::holds_alternative<SeabedScanParams>(s.trajectory));
  EXPECT_EQ(s.vehicle.file, std::string(HANDY_SOURCE_DIR) + "/vehicles/rsm.yaml");
  EXPECT_FALSE(s.initial.nu.has_value());
  EXPECT_FALSE(s.simulation.duration.has_value());

  const BuiltScenario b = BuildScenario(s);
  // Notes section 4: E on the first point, level, nu = [U, 0, ...]; 157.70 s.
  EXPECT_EQ(b.sim.eta0,
            BodyPoseFromTrackingPoint(Vector3(0, 0, 2), Vector3::Zero(), Vector3(0.2, 0, 0.2)));
  EXPECT_EQ(b.sim.nu0, (Vector6() << 0.25, 0, 0, 0, 0, 0).finished());
  EXPECT_NEAR(b.sim.duration, 157.70, 0.005);
  EXPECT_EQ(b.controller->name(), "handy");
}

TEST(Scenario, OverridesChangeValuesAndFillAbsentKeys) {
  const Scenario s = LoadScenario(kDir + "parallel-convergence.yaml",
                                  {"trajectory.speed=0.3", "controller.tracking_point=[0.2,0,0.1]",
                                   "simulation.duration=30", "environment.current.speed=0.1",
                                   "controller.exact_H=true", "initial.attitude_deg=[0,0,10]"});
  EXPECT_EQ(std::get<StraightLineParams>(s.trajectory).speed, 0.3);
  const HandyConfig& h = std::get<HandyConfig>(s.controller);
  EXPECT_EQ(h.params.tracking_point, Vector3(0.2, 0, 0.1));
  EXPECT_EQ(*s.simulation.duration, 30.0);
  EXPECT_EQ(s.environment.current.speed, 0.1);  // environment: is absent from the file
  EXPECT_TRUE(h.params.exact_H);                // exact_H: is absent from the file
  const BuiltScenario b = BuildScenario(s);
  EXPECT_EQ(b.sim.nu0(0), 0.3);
  EXPECT_EQ(b.sim.current_ned, Vector3(0.1, 0, 0));
  EXPECT_NEAR(b.sim.eta0(5), Rad(10.0), 1e-15);
  // E is 0.5 m to starboard of the line's start, whatever the attitude.
  const Vector6 eta_E =
      TrackingPointPose(b.sim.eta0, EulerTrig(b.sim.eta0.tail<3>()), Vector3(0.2, 0, 0.1));
  EXPECT_NEAR((eta_E.head<3>() - Vector3(0, 0.5, 2)).norm(), 0.0, 1e-15);
}

TEST(Scenario, VehicleOverrideInlinesTheVehicleFile) {
  const Scenario s =
      LoadScenario(kDir + "paper-hp.yaml", {"vehicle.mass=19", "vehicle.thrusters[0].max=5"});
  EXPECT_EQ(s.vehicle.params.mass, 19.0);
  EXPECT_EQ(s.vehicle.params.thrusters[0].max_force, 5.0);
  EXPECT_EQ(s.vehicle.params.added_mass, handy::testing::RsmParams().added_mass);
  EXPECT_EQ(s.vehicle.params.weight, 19.0 * 9.81);  // weight: auto follows the new mass
}

// While a YamlFileCache lives (a sweep), a vehicle file is parsed once: the scenario's and the
// plant's vehicle read from it keep the first parse when the file changes, an override under
// vehicle. still changes its value (the file inlined, parsed as a map), and once the last cache
// is gone the file is read as it is.
TEST(Scenario, AVehicleFileIsParsedOnceWhileAYamlFileCacheLives) {
  TempDir dir;
  const std::string rsm = ReadFile(kDir + "../vehicles/rsm.yaml");
  ASSERT_NE(rsm.find("\nmass: "), std::string::npos);
  WriteFile(dir.path() / "v.yaml", rsm);
  const std::string file = WriteFile(
      dir.path() / "s.yaml", "name: s\nvehicle: v.yaml\nplant: {vehicle: v.yaml}\n" +
                                 ReadFile(kDir + "paper-hp.yaml")
                                     .substr(ReadFile(kDir + "paper-hp.yaml").find("controller:")));
  const double mass = LoadScenario(file).vehicle.params.mass;
  std::string heavier = rsm;
  heavier.replace(heavier.find("\nmass: "), 7, "\nmass: 2");  // mass 2x.. kg: another vehicle
  {
    const YamlFileCache cache;
    EXPECT_EQ(LoadScenario(file).vehicle.params.mass, mass);
    WriteFile(dir.path() / "v.yaml", heavier);
    const Scenario s = LoadScenario(file, {"name=t"});
    EXPECT_EQ(s.vehicle.params.mass, mass);  // the first parse
    ASSERT_TRUE(s.plant.vehicle.has_value());
    EXPECT_EQ(s.plant.vehicle->params.mass, mass);
    EXPECT_EQ(s.vehicle.file, (dir.path() / "v.yaml").lexically_normal().string());
    EXPECT_EQ(LoadScenario(file, {"vehicle.mass=19"}).vehicle.params.mass, 19.0);
    EXPECT_EQ(LoadScenario(file, {"plant.vehicle.mass=18"}).plant.vehicle->params.mass, 18.0);
  }
  EXPECT_GT(LoadScenario(file).vehicle.params.mass, mass);  // no cache: the file as it is
  {
    const YamlFileCache cache;  // a new period: not the last one's parse
    EXPECT_GT(LoadScenario(file).plant.vehicle->params.mass, mass);
  }
}

// The cache of parsed vehicle files is keyed by the file and its role (ParseVehicle's
// VehicleRole): a plant's thrusters may be any layout, a controller's must actuate a DOF
// independently (ValidateVehicleParams). Here every RSM thruster pushes along (1, 1, 1): the
// file read as the plant's vehicle is accepted (and cached), then the same file read as the
// controller's vehicle in the same period is still refused, as without a cache, before and
// after, and the plant's parse is still the cache's.
TEST(Scenario, TheVehicleCacheKeepsThePlantsAndTheControllersParseApart) {
  TempDir dir;
  std::string text = ReadFile(kDir + "../vehicles/rsm.yaml");
  for (const std::string from : {"direction: [1, 0, 0]", "direction: [0, 0, 1]"}) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from))
      text.replace(at, from.size(), "direction: [1, 1, 1]");
  }
  const std::string tilted = WriteFile(dir.path() / "tilted.yaml", text);
  const std::string hp = kDir + "paper-hp.yaml";
  const auto controller_error = [&] {
    try {
      LoadScenario(hp, {"vehicle=" + tilted});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted as the controller's vehicle");
  };
  const std::string refused = controller_error();  // no cache
  ASSERT_NE(refused.find("thrusters: the thrusters actuate no DOF independently"),
            std::string::npos)
      << refused;
  {
    const YamlFileCache cache;
    const Scenario plant = LoadScenario(hp, {"plant.vehicle=" + tilted});
    ASSERT_TRUE(plant.plant.vehicle.has_value());
    EXPECT_EQ(plant.plant.vehicle->file, tilted);
    EXPECT_EQ(controller_error(), refused);  // not the plant's parse
    // The cache is used: the file changed on disk, the plant's parse is still the first one.
    WriteFile(dir.path() / "tilted.yaml", ReadFile(kDir + "../vehicles/rsm.yaml"));
    const Scenario again = LoadScenario(hp, {"plant.vehicle=" + tilted});
    EXPECT_EQ(again.plant.vehicle->params.thrusters[0].direction,
              plant.plant.vehicle->params.thrusters[0].direction);
    EXPECT_EQ(again.plant.vehicle->params.thrusters[0].direction.x(),
              again.plant.vehicle->params.thrusters[0].direction.z());
    WriteFile(dir.path() / "tilted.yaml", text);
    EXPECT_EQ(controller_error(), refused);
  }
  EXPECT_EQ(controller_error(), refused);
}

// While a YamlFileCache lives (a sweep), a scenario loaded with overrides is a clone of its
// file's tree with the aliases expanded once, by the first such load: every load's overrides
// land on its own clone (none sees another's), an override of an aliased value still changes the
// path it names only, and a change of the file is seen in the next period.
TEST(Scenario, OverridesLandOnTheirOwnTreeWhileAYamlFileCacheLives) {
  TempDir dir;
  const auto text = [](int heading) {
    return "name: alias\nvehicle: " + kDir + "../vehicles/rsm.yaml\n" +
           "controller: {solution: roll}\ntrajectory: {heading_deg: &h " + std::to_string(heading) +
           "}\nenvironment: {current: {direction_deg: *h}}\n";
  };
  const std::string f = WriteFile(dir.path() / "s.yaml", text(10));
  const auto heading = [](const Scenario& s) {
    return Deg(std::get<SeabedScanParams>(s.trajectory).heading);
  };
  {
    const YamlFileCache cache;
    for (int load = 0; load < 2; ++load) {  // the tree expanded, then its clones
      const Scenario a = LoadScenario(f, {"trajectory.heading_deg=30"});
      EXPECT_DOUBLE_EQ(heading(a), 30.0) << load;
      EXPECT_EQ(a.environment.current.direction_deg, 10.0) << load;  // the alias's own value
      const Scenario b = LoadScenario(f, {"environment.current.direction_deg=20"});
      EXPECT_DOUBLE_EQ(heading(b), 10.0) << load;  // not a's override
      EXPECT_EQ(b.environment.current.direction_deg, 20.0) << load;
      const Scenario c = LoadScenario(f, {"name=c"});
      EXPECT_EQ(c.name, "c");
      EXPECT_DOUBLE_EQ(heading(c), 10.0) << load;
      EXPECT_EQ(c.environment.current.direction_deg, 10.0) << load;
      EXPECT_EQ(LoadScenario(f, {"description=d"}).name, "alias") << load;
    }
    WriteFile(dir.path() / "s.yaml", text(50));
    EXPECT_DOUBLE_EQ(heading(LoadScenario(f, {"name=m"})), 10.0);  // the period's tree
  }
  EXPECT_DOUBLE_EQ(heading(LoadScenario(f, {"name=m"})), 50.0);  // no cache: the file as it is
  {
    const YamlFileCache cache;  // a new period: not the last one's tree
    EXPECT_DOUBLE_EQ(heading(LoadScenario(f, {"name=m"})), 50.0);
    EXPECT_DOUBLE_EQ(heading(LoadScenario(f, {"name=n"})), 50.0);
  }
}

TEST(Scenario, ErrorsNameTheFileOrTheOverride) {
  const std::string hp = kDir + "paper-hp.yaml";
  EXPECT_EQ(ErrorOf(hp, {"controller.foo=1"}),
            "--set controller.foo: unknown key (valid keys under controller: kind, solution, "
            "task, tracking_point, K, Kp, Ki, exact_H, inner_loop, sliding_mode, "
            "super_twisting, bounded, blend, reconfiguration)");
  EXPECT_EQ(ErrorOf(hp, {"simulation.dt=-1"}),
            "--set simulation.dt: expected a number > 0 [s], got -1");
  EXPECT_EQ(ErrorOf(hp, {"vehicle.mass=-1"}),
            "--set vehicle.mass: expected a number > 0 [kg], got -1");
  EXPECT_EQ(ErrorOf(hp, {"simulation.metrics_from=-1"}),
            "--set simulation.metrics_from: expected a number >= 0 [s], got -1");
  EXPECT_EQ(ErrorOf(hp, {"simulation.duration=10", "simulation.metrics_from=10"}),
            "--set simulation.metrics_from: expected a time before the end of the run (10 s), "
            "got 10 s");
  EXPECT_EQ(ErrorOf(hp, {"simulation.duration=10", "simulation.metrics_from=5"}), "no error");
  EXPECT_EQ(ErrorOf(hp, {"nonsense"}),
            "--set nonsense: expected KEY=VALUE (e.g. --set trajectory.speed=0.3)");
  EXPECT_EQ(ErrorOf(hp, {"trajectory.kind=spiral"}),
            "--set trajectory.kind: expected one of seabed_scan | straight_line, got spiral");
  EXPECT_EQ(ErrorOf(hp, {"controller.tracking_point=[0.2,0,0]"})
                .rfind("--set controller.tracking_point: rule 1", 0),
            0u);
  EXPECT_EQ(ErrorOf(hp, {"controller.solution=pitch"}).rfind("--set controller.solution: ", 0), 0u);

  TempDir dir;
  const std::string vehicle = std::string(HANDY_SOURCE_DIR) + "/vehicles/rsm.yaml";
  const std::string base = "name: x\nvehicle: " + vehicle + "\ncontroller: {solution: roll}\n";
  const std::string dt = WriteFile(dir.path() / "dt.yaml", base + "simulation: {dt: -1}\n");
  EXPECT_EQ(ErrorOf(dt, {}), dt + ": simulation.dt: expected a number > 0 [s], got -1");
  const std::string zero = WriteFile(dir.path() / "zero.yaml", base + "simulation: {dt: 0}\n");
  EXPECT_EQ(ErrorOf(zero, {}), zero + ": simulation.dt: expected a number > 0 [s], got 0");
  const std::string noname = WriteFile(dir.path() / "noname.yaml", "vehicle: " + vehicle + "\n");
  EXPECT_EQ(ErrorOf(noname, {}), noname + ": name: missing required key");
  const std::string inline_bad =
      WriteFile(dir.path() / "inline.yaml",
                "name: x\ncontroller: {solution: roll}\nvehicle:\n  name: v\n  mass: 1\n"
                "  inertia: {diagonal: [1, 1, 1]}\n  added_mass: [0, 0, 0, 0, 0, 0]\n"
                "  buoyancy: 1\n  thrusters: [{name: a, position: [0, 0, 0], direction: .nan}]\n");
  EXPECT_EQ(
      ErrorOf(inline_bad, {}),
      inline_bad + ": vehicle.thrusters[0].direction: expected a list of 3 numbers, got .nan");
  // A vehicle file's error names the vehicle file and its key, and the scenario.
  const std::string bad_vehicle =
      WriteFile(dir.path() / "v.yaml",
                "name: v\nmass: -2\ninertia: {diagonal: [1, 1, 1]}\nadded_mass: [0, 0, 0, 0, 0, "
                "0]\nbuoyancy: 1\n"
                "thrusters: [{name: a, position: [0, 0, 0], direction: [1, 0, 0]}]\n");
  const std::string uses =
      WriteFile(dir.path() / "s.yaml", "name: s\nvehicle: v.yaml\ncontroller: {solution: none}\n");
  EXPECT_EQ(
      ErrorOf(uses, {}),
      bad_vehicle + ": mass: expected a number > 0 [kg], got -2 (the vehicle of " + uses + ")");
  const std::string missing = WriteFile(
      dir.path() / "m.yaml", "name: s\nvehicle: nowhere.yaml\ncontroller: {solution: none}\n");
  EXPECT_EQ(ErrorOf(missing, {}).rfind(missing + ": vehicle: expected a vehicle file", 0), 0u);
}

TEST(Scenario, ResolvedScenarioReproducesTheRunBitForBit) {
  const Scenario s = LoadScenario(kDir + "paper-hr.yaml",
                                  {"simulation.duration=40", "controller.Kp=[8,8,8,8,8,7]",
                                   "vehicle.thrusters[1].max=3", "initial.E_offset=[0,0.05,0]"});
  const RunResult first = RunScenario(s);
  ASSERT_TRUE(first.finished()) << first.message;
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "resolved.yaml", first.resolved_yaml);
  const Scenario again = LoadScenario(file);
  EXPECT_TRUE(again.vehicle.file.empty());  // the vehicle is inline
  const RunResult second = RunScenario(again);
  ASSERT_EQ(first.samples.size(), second.samples.size());
  for (size_t i = 0; i < first.samples.size(); ++i) {
    ASSERT_EQ(first.samples[i].eta, second.samples[i].eta) << "sample " << i;
    ASSERT_EQ(first.samples[i].control.u, second.samples[i].control.u) << "sample " << i;
  }
  const Metrics& a = first.metrics;
  const Metrics& b = second.metrics;
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.max_abs_e_y_m, b.max_abs_e_y_m);
  EXPECT_EQ(a.rms_e_x_m, b.rms_e_x_m);
  EXPECT_EQ(a.thrust_effort_N2s, b.thrust_effort_N2s);
  EXPECT_EQ(a.final_e_psi_deg, b.final_e_psi_deg);
  // Resolving the resolved scenario changes nothing (apart from the header comments).
  const auto body = [](const std::string& t) { return t.substr(t.find("\nname:")); };
  EXPECT_EQ(body(ResolvedScenarioYaml(again)), body(first.resolved_yaml));
}

}  // namespace
}  // namespace handy::io
