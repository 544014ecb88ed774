// The simulator's logged errors are those of the controller's tracking point E unless the
// configuration names another point (SimulationConfig::tracking_point).
#include "handy/sim/simulator.h"

#include <gtest/gtest.h>

#include <limits>

#include "handy/common/error.h"
#include "handy/control/handy_controller.h"
#include "handy/guidance/kinematic_guidance.h"
#include "testing/closed_loop.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

HandyControllerParams WithE(const Vector3& E) {
  HandyControllerParams p = testing::PaperControllerParams(testing::RollCompensation());
  p.tracking_point = E;
  return p;
}

TEST(Simulator, LogsTheErrorsOfTheControllersTrackingPointByDefault) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  const Vector3 E(0.3, 0.0, 0.1);
  HandyController controller(model, WithE(E));
  EXPECT_EQ(controller.tracking_point(), E);
  SimulationConfig sc = testing::PaperStart();
  sc.duration = 1.0;
  Simulator sim(*model, controller, *scan, sc);
  EXPECT_EQ(sim.tracking_point(), E);
  Sample s;
  ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning);
  ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning);  // a sample off the initial pose
  const Vector6 at_E = TrackingError(s.ref, s.eta, E);
  EXPECT_EQ(s.error, at_E);
  EXPECT_GT((TrackingError(s.ref, s.eta, Vector3::Zero()) - at_E).head<3>().norm(), 0.05);
}

TEST(Simulator, AConfiguredTrackingPointWins) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  HandyController controller(model, WithE(Vector3(0.3, 0.0, 0.1)));
  SimulationConfig sc = testing::PaperStart();
  sc.duration = 1.0;
  sc.tracking_point = Vector3::Zero();  // log the body origin instead
  Simulator sim(*model, controller, *scan, sc);
  EXPECT_EQ(sim.tracking_point(), Vector3::Zero());
  Sample s;
  ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning);
  EXPECT_EQ(s.error, TrackingError(s.ref, s.eta, Vector3::Zero()));

  sc.tracking_point = Vector3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  try {
    Simulator bad(*model, controller, *scan, sc);
    ADD_FAILURE() << "a NaN tracking point was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "tracking_point");
  }
}

}  // namespace
}  // namespace handy
