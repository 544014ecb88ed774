// Numerical trouble stops a simulation with a status and a message that says what and when,
// instead of writing garbage; a bad configuration is refused up front with the key named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "handy/common/error.h"
#include "handy/sim/simulator.h"
#include "testing/closed_loop.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

/// Zero thrust until t_bad, then NaN: a controller gone wrong.
class NanAfter final : public Controller {
 public:
  NanAfter(int n_thrusters, double t_bad) : n_(n_thrusters), t_bad_(t_bad) {}
  std::string_view name() const noexcept override { return "nan_after"; }
  void Reset() noexcept override {}
  void Step(const ControlInput& in, double, ControlOutput* out) noexcept override {
    const double v = in.t >= t_bad_ ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    out->u = ThrustVector::Constant(n_, v);
    out->tau.setZero();
    out->tau_c.setZero();
  }

 private:
  int n_;
  double t_bad_;
};

TEST(NumericalTrouble, NonFiniteThrustStopsWithTheTime) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  NanAfter controller(model->num_thrusters(), 1.234);
  Simulator sim(*model, controller, *scan, testing::PaperStart());
  std::vector<Sample> log;
  log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  EXPECT_EQ(sim.Run(&log), SimulationStatus::kNonFinite);
  // The first step with t >= 1.234 is t = 1.24 (step 124).
  EXPECT_NE(sim.message().find("t = 1.240 s"), std::string::npos) << sim.message();
  EXPECT_EQ(sim.step_index(), 124);
  EXPECT_TRUE(sim.state().allFinite());  // the bad thrust was never applied
}

TEST(NumericalTrouble, NonFiniteStateStops) {
  // A controller that reports finite forces but a NaN wrench poisons the state; the check
  // after the step catches it.
  class BadWrench final : public Controller {
   public:
    std::string_view name() const noexcept override { return "bad_wrench"; }
    void Reset() noexcept override {}
    void Step(const ControlInput&, double, ControlOutput* out) noexcept override {
      out->u = ThrustVector::Zero(4);
      out->tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  } controller;
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  Simulator sim(*model, controller, *scan, testing::PaperStart());
  EXPECT_EQ(sim.Run(nullptr), SimulationStatus::kNonFinite);
  EXPECT_NE(sim.message().find("t = 0.010 s"), std::string::npos) << sim.message();
  EXPECT_NE(sim.message().find("non-finite"), std::string::npos) << sim.message();
}

TEST(NumericalTrouble, PitchPastTheLimitStopsAtTheSingularity) {
  // No thrust, pitched up to 85 deg and pitching at 1 rad/s: the 89 deg limit (J2 of eq. 2c is
  // singular at 90 deg) is crossed within about 0.07 s.
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  NanAfter controller(model->num_thrusters(), 1e300);  // never NaN: zero thrust
  SimulationConfig sc = testing::PaperStart();
  sc.eta0(4) = Rad(85.0);
  sc.nu0 << 0, 0, 0, 0, 1.0, 0;
  Simulator sim(*model, controller, *scan, sc);
  EXPECT_EQ(sim.Run(nullptr), SimulationStatus::kSingularAttitude);
  EXPECT_NE(sim.message().find("pitch"), std::string::npos) << sim.message();
  EXPECT_GT(std::abs(sim.state()(4)), Rad(89.0));
  EXPECT_LT(sim.time(), 0.2);
}

TEST(NumericalTrouble, InitialPitchBeyondTheLimitIsAConfigError) {
  // Started beyond 89 deg, the run would stop after its first step: refused up front instead.
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  NanAfter controller(model->num_thrusters(), 1e300);
  for (double deg : {89.5, -95.0}) {
    SimulationConfig sc = testing::PaperStart();
    sc.eta0(4) = Rad(deg);
    try {
      Simulator sim(*model, controller, *scan, sc);
      ADD_FAILURE() << "initial pitch " << deg << " deg accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "initial.attitude_deg");
      EXPECT_NE(std::string(e.what()).find("initial pitch"), std::string::npos) << e.what();
    }
  }
  SimulationConfig sc = testing::PaperStart();
  sc.eta0(4) = Rad(88.0);  // within the limit: accepted
  EXPECT_NO_THROW(Simulator(*model, controller, *scan, sc));
}

TEST(NumericalTrouble, DivergingStateStops) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  NanAfter controller(model->num_thrusters(), 1e300);
  SimulationConfig sc = testing::PaperStart();
  sc.max_velocity = 0.2;  // the initial 0.25 m/s already counts as diverged
  Simulator sim(*model, controller, *scan, sc);
  EXPECT_EQ(sim.Run(nullptr), SimulationStatus::kDiverged);
  EXPECT_NE(sim.message().find("diverged"), std::string::npos) << sim.message();
}

TEST(NumericalTrouble, BadTimeStepIsAConfigError) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  NanAfter controller(model->num_thrusters(), 1e300);
  for (double dt : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity()}) {
    SimulationConfig sc = testing::PaperStart();
    sc.dt = dt;
    try {
      Simulator sim(*model, controller, *scan, sc);
      ADD_FAILURE() << "dt = " << dt << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "simulation.dt");
      EXPECT_NE(std::string(e.what()).find("simulation.dt"), std::string::npos) << e.what();
    }
  }
  // Non-finite initial state: refused too, naming the key.
  SimulationConfig sc = testing::PaperStart();
  sc.nu0(2) = std::numeric_limits<double>::quiet_NaN();
  try {
    Simulator sim(*model, controller, *scan, sc);
    ADD_FAILURE() << "NaN initial velocity accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "initial.nu");
  }
}

}  // namespace
}  // namespace handy
