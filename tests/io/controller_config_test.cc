// The scenario keys of the baselines (controller.kind: los | smc; docs/configuration.md):
// every field parsed with its default, the resolved scenario reads back to the same
// parameters, bad values are rejected naming the file and key, and a short run works.
#include <gtest/gtest.h>

#include <string>

#include "handy/control/los_controller.h"
#include "handy/control/sliding_mode_controller.h"
#include "handy/io/builder.h"
#include "handy/io/input_error.h"
#include "handy/io/resolved_scenario.h"
#include "handy/io/run.h"
#include "handy/io/scenario.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

using handy::testing::TempDir;
using handy::testing::WriteFile;

std::string ScenarioText(const std::string& controller) {
  return "name: baseline\n"
         "vehicle: " +
         std::string(HANDY_SOURCE_DIR) +
         "/vehicles/rsm.yaml\n"
         "controller:\n" +
         controller +
         "trajectory: {kind: seabed_scan}\n"
         "simulation: {dt: 0.01, duration: 3}\n";
}

Scenario Load(const TempDir& dir, const std::string& controller,
              const std::vector<std::string>& overrides = {}) {
  return LoadScenario(WriteFile(dir / "s.yaml", ScenarioText(controller)), overrides);
}

std::string ErrorOf(const std::string& controller, const std::vector<std::string>& overrides = {}) {
  TempDir dir;
  try {
    BuildScenario(Load(dir, controller, overrides));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BaselinesConfig, LosDefaultsAndEveryKey) {
  TempDir dir;
  const Scenario d = Load(dir, "  kind: los\n");
  const LosParams def;
  EXPECT_EQ(ControllerKind(d.controller), "los");
  EXPECT_EQ(std::get<LosParams>(d.controller).guidance.lookahead, def.guidance.lookahead);
  EXPECT_EQ(std::get<LosParams>(d.controller).yaw_bandwidth, def.yaw_bandwidth);
  EXPECT_EQ(std::get<LosParams>(d.controller).guidance.integral, LosIntegral::kNone);

  const Scenario s = Load(dir,
                          "  kind: los\n"
                          "  tracking_point: [0.2, 0, 0.2]\n"
                          "  lookahead: 0.4\n  vertical_lookahead: 0.6\n"
                          "  speed_gain: 0.05\n  speed_lookahead: 0.2\n  measured_crab: false\n"
                          "  integral: alos\n  ilos_gain: 0.03\n  alos_gain: 0.5\n"
                          "  alos_bound: 0.2\n  vertical_integral_gain: 0.04\n"
                          "  min_speed: 0.12\n  max_speed: 0.35\n"
                          "  surge_bandwidth: 1.1\n  surge_integral: 0.12\n"
                          "  heave_bandwidth: 0.9\n  heave_integral: 0.08\n"
                          "  roll_bandwidth: 1.4\n  roll_damping: 0.8\n"
                          "  yaw_bandwidth: 1.8\n  yaw_damping: 0.9\n");
  const LosParams& p = std::get<LosParams>(s.controller);
  EXPECT_EQ(p.guidance.lookahead, 0.4);
  EXPECT_EQ(p.guidance.vertical_lookahead, 0.6);
  EXPECT_EQ(p.guidance.speed_gain, 0.05);
  EXPECT_EQ(p.guidance.speed_lookahead, 0.2);
  EXPECT_FALSE(p.guidance.measured_crab);
  EXPECT_EQ(p.guidance.integral, LosIntegral::kAdaptive);
  EXPECT_EQ(p.guidance.ilos_gain, 0.03);
  EXPECT_EQ(p.guidance.alos_gain, 0.5);
  EXPECT_EQ(p.guidance.alos_bound, 0.2);
  EXPECT_EQ(p.guidance.vertical_integral_gain, 0.04);
  EXPECT_EQ(p.guidance.min_speed, 0.12);
  EXPECT_EQ(p.guidance.max_speed, 0.35);
  EXPECT_EQ(p.surge_bandwidth, 1.1);
  EXPECT_EQ(p.surge_integral, 0.12);
  EXPECT_EQ(p.heave_bandwidth, 0.9);
  EXPECT_EQ(p.heave_integral, 0.08);
  EXPECT_EQ(p.roll_bandwidth, 1.4);
  EXPECT_EQ(p.roll_damping, 0.8);
  EXPECT_EQ(p.yaw_bandwidth, 1.8);
  EXPECT_EQ(p.yaw_damping, 0.9);

  // The resolved scenario reads back to the same parameters.
  const std::string resolved = WriteFile(dir / "resolved.yaml", ResolvedScenarioYaml(s));
  const Scenario again = LoadScenario(resolved);
  EXPECT_EQ(std::get<LosParams>(again.controller).guidance.lookahead, 0.4);
  EXPECT_EQ(std::get<LosParams>(again.controller).guidance.integral, LosIntegral::kAdaptive);
  EXPECT_EQ(std::get<LosParams>(again.controller).yaw_damping, 0.9);
}

TEST(BaselinesConfig, SmcDefaultsAndEveryKey) {
  TempDir dir;
  const Scenario s = Load(dir,
                          "  kind: smc\n  tracking_point: [0.2, 0, 0.2]\n"
                          "  surge_lambda: 0.6\n  heave_lambda: 0.7\n  roll_lambda: 1.1\n"
                          "  yaw_pole: 0.9\n  design_speed: 0.25\n  yaw_cv: 3\n"
                          "  lateral_saturation: 0.4\n  min_lateral_speed: 0.05\n"
                          "  reaching_gain: {surge: 0.05, heave: 0.06, roll: 0.2, yaw: 0.3}\n"
                          "  boundary_layer: {surge: 0.03, heave: 0.04, roll: 0.1, yaw: 0.12}\n");
  const SmcParams& p = std::get<SmcParams>(s.controller);
  EXPECT_EQ(p.surge_lambda, 0.6);
  EXPECT_EQ(p.heave_lambda, 0.7);
  EXPECT_EQ(p.roll_lambda, 1.1);
  EXPECT_EQ(p.yaw_pole, 0.9);
  EXPECT_EQ(p.design_speed, 0.25);
  EXPECT_EQ(p.yaw_cv, 3.0);
  EXPECT_EQ(p.lateral_saturation, 0.4);
  EXPECT_EQ(p.min_lateral_speed, 0.05);
  EXPECT_EQ(p.reaching_gain, Eigen::Vector4d(0.05, 0.06, 0.2, 0.3));
  EXPECT_EQ(p.boundary_layer, Eigen::Vector4d(0.03, 0.04, 0.1, 0.12));
  const Scenario again = LoadScenario(WriteFile(dir / "r.yaml", ResolvedScenarioYaml(s)));
  EXPECT_EQ(std::get<SmcParams>(again.controller).reaching_gain, p.reaching_gain);
  EXPECT_EQ(std::get<SmcParams>(again.controller).yaw_cv, 3.0);

  const Scenario d = Load(dir, "  kind: smc\n  yaw_cv: auto\n");
  EXPECT_EQ(std::get<SmcParams>(d.controller).yaw_cv, 0.0);  // auto: omega/U
  EXPECT_EQ(std::get<SmcParams>(d.controller).reaching_gain, SmcParams{}.reaching_gain);
}

TEST(BaselinesConfig, BadValuesNameTheKey) {
  EXPECT_NE(ErrorOf("  kind: los\n  lookahead: -1\n").find("controller.lookahead"),
            std::string::npos);
  EXPECT_NE(ErrorOf("  kind: los\n  integral: pid\n").find("controller.integral"),
            std::string::npos);
  EXPECT_NE(ErrorOf("  kind: los\n  min_speed: 0.5\n").find("controller.min_speed"),
            std::string::npos);
  EXPECT_NE(ErrorOf("  kind: los\n  solution: yaw\n").find("solution"), std::string::npos);
  EXPECT_NE(ErrorOf("  kind: smc\n  reaching_gain: {surge: 0}\n").find("reaching_gain.surge"),
            std::string::npos);
  EXPECT_NE(ErrorOf("  kind: smc\n  reaching_gain: {sway: 1}\n").find("sway"), std::string::npos);
  EXPECT_NE(ErrorOf("  kind: smc\n  yaw_pole: 0.625\n  yaw_cv: 50\n").find("controller.yaw_pole"),
            std::string::npos);
  EXPECT_NE(ErrorOf("  kind: los\n", {"controller.yaw_damping=-1"}).find("yaw_damping"),
            std::string::npos);
}

TEST(BaselinesConfig, ShortRunsFinish) {
  for (const char* kind : {"  kind: los\n  integral: ilos\n", "  kind: smc\n"}) {
    TempDir dir;
    const RunResult r = RunScenario(Load(dir, kind));
    EXPECT_TRUE(r.finished()) << kind << r.message;
    EXPECT_LT(r.metrics.max_abs_e_y_m, 0.01) << kind;
  }
}

}  // namespace
}  // namespace handy::io
