// The simulator (sim/simulator.h): the logged errors are those of the controller's tracking
// point E unless the configuration names another point (SimulationConfig::tracking_point);
// numerical trouble stops a simulation with a status and a message that says what and when,
// instead of writing garbage; a bad configuration is refused up front with the key named.
#include "handy/sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/control/handy_controller.h"
#include "handy/guidance/kinematic_guidance.h"
#include "handy/model/perturbation.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

/// e = eta_d - eta_E with p_E = p + R(Theta) E (paper eqs. 2-5; R from Eigen's axis rotations,
/// ZYX), angles wrapped to (-pi, pi]: the logged error written out here, not the simulator's own
/// TrackingError.
Vector6 ErrorOfPoint(const Reference& ref, const Vector6& eta, const Vector3& E) {
  const Matrix3 R =
      (Eigen::AngleAxisd(eta(5), Vector3::UnitZ()) * Eigen::AngleAxisd(eta(4), Vector3::UnitY()) *
       Eigen::AngleAxisd(eta(3), Vector3::UnitX()))
          .toRotationMatrix();
  Vector6 e;
  e.head<3>() = ref.eta.head<3>() - (eta.head<3>() + R * E);
  for (int i = 3; i < 6; ++i) e(i) = std::remainder(ref.eta(i) - eta(i), 2.0 * kPi);
  return e;
}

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
  const Vector6 at_E = ErrorOfPoint(s.ref, s.eta, E);
  EXPECT_LT((s.error - at_E).norm(), 1e-14);
  EXPECT_GT((ErrorOfPoint(s.ref, s.eta, Vector3::Zero()) - at_E).head<3>().norm(), 0.05);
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
  EXPECT_LT((s.error - ErrorOfPoint(s.ref, s.eta, Vector3::Zero())).norm(), 1e-14);

  sc.tracking_point = Vector3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  try {
    Simulator bad(*model, controller, *scan, sc);
    ADD_FAILURE() << "a NaN tracking point was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "tracking_point");
  }
}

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
  // The log ends at the last applied step (t = 1.23 s), with no NaN in it.
  ASSERT_EQ(log.size(), 124u);
  EXPECT_DOUBLE_EQ(log.back().t, 1.23);
  for (const Sample& s : log) ASSERT_TRUE(IsFinite(s)) << "t = " << s.t;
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
  std::vector<Sample> log;
  EXPECT_EQ(sim.Run(&log), SimulationStatus::kSingularAttitude);
  EXPECT_NE(sim.message().find("pitch"), std::string::npos) << sim.message();
  EXPECT_GT(std::abs(sim.state()(4)), Rad(89.0));
  EXPECT_LT(sim.time(), 0.2);
  // The log ends with the step that crossed the limit (its start, finite, below the limit).
  ASSERT_EQ(static_cast<long>(log.size()), sim.step_index());
  EXPECT_DOUBLE_EQ(log.back().t, sim.time() - sc.dt);
  EXPECT_TRUE(IsFinite(log.back()));
  EXPECT_LT(std::abs(log.back().eta(4)), Rad(89.0));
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
      EXPECT_EQ(e.key(), "eta0");  // the scenario's initial.attitude_deg (builder)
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

TEST(NumericalTrouble, EachVelocityAboveItsBoundStopsTheRunNamingIt) {
  // Every component of nu is checked, and the message names the fastest: the others start
  // below the bound of 1 (m/s or rad/s), the one at 2 or -2 is above it.
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  NanAfter controller(model->num_thrusters(), 1e300);
  const char* names[6] = {"u", "v", "w", "p", "q", "r"};
  for (int i = 0; i < 6; ++i) {
    for (double v : {2.0, -2.0}) {
      SimulationConfig sc = testing::PaperStart();
      sc.max_velocity = 1.0;
      sc.nu0 = Vector6::Constant(0.1);
      sc.nu0(i) = v;
      Simulator sim(*model, controller, *scan, sc);
      EXPECT_EQ(sim.Run(nullptr), SimulationStatus::kDiverged) << names[i] << " = " << v;
      EXPECT_NE(sim.message().find(std::string("(") + names[i] + " = "), std::string::npos)
          << sim.message();
      EXPECT_EQ(sim.step_index(), 1) << names[i];  // stopped after the first step
    }
  }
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
      EXPECT_EQ(e.key(), "dt");  // SimulationConfig's own name; the builder says simulation.dt
      EXPECT_EQ(std::string(e.what()).rfind("dt: expected a number > 0 [s], got ", 0), 0u)
          << e.what();
    }
  }
  // Non-finite initial state: refused too, naming the key.
  SimulationConfig sc = testing::PaperStart();
  sc.nu0(2) = std::numeric_limits<double>::quiet_NaN();
  try {
    Simulator sim(*model, controller, *scan, sc);
    ADD_FAILURE() << "NaN initial velocity accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "nu0");
  }
}

/// The key of the ConfigError that constructing a simulator with `sc` throws ("" if none).
std::string SimulatorErrorKey(const SimulationConfig& sc, std::string* message = nullptr) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  HandyController controller(model, WithE(Vector3(0.2, 0.0, 0.2)));
  try {
    Simulator sim(*model, controller, *scan, sc);
  } catch (const ConfigError& e) {
    if (message) *message = e.message();
    return e.key();
  }
  return "";
}

TEST(Simulator, ATinyStepIsRefusedBeforeTheStepCountOverflows) {
  SimulationConfig sc = testing::PaperStart();
  sc.dt = 1e-300;  // 157.7 s / 1e-300 does not fit in a long (UB before the check)
  std::string message;
  EXPECT_EQ(SimulatorErrorKey(sc, &message), "dt");  // the core names its own key
  EXPECT_NE(message.find("steps"), std::string::npos) << message;
  sc.dt = 1e-7;                            // 1.6e9 steps: above the default limit of 1e9
  EXPECT_EQ(SimulatorErrorKey(sc), "dt");  // the core names its own key
  sc.max_steps = 2000000000;
  EXPECT_EQ(SimulatorErrorKey(sc), "");  // the limit is the config's
  sc.dt = 0.01;
  sc.max_steps = 15770;  // the paper task exactly: allowed
  EXPECT_EQ(SimulatorErrorKey(sc), "");
  sc.max_steps = 15769;
  EXPECT_EQ(SimulatorErrorKey(sc), "dt");  // the core names its own key
}

TEST(Simulator, AStepLongerThanTheDurationIsRefused) {
  SimulationConfig sc = testing::PaperStart();
  sc.duration = 0.5;
  sc.dt = 1.0;  // one step would simulate twice the duration
  std::string message;
  EXPECT_EQ(SimulatorErrorKey(sc, &message), "dt");  // the core names its own key
  EXPECT_NE(message.find("duration"), std::string::npos) << message;
  sc.dt = 0.5;  // one step of exactly the duration is a run
  EXPECT_EQ(SimulatorErrorKey(sc), "");
}

// A stop request (SIGINT/SIGTERM through handy/io/interrupt.h) ends Run at the next step
// boundary: the steps done are logged whole, the status says interrupted and the time.
TEST(Simulator, RunStopsAtTheStepBoundaryAfterAStopRequest) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  HandyController controller(model, WithE(Vector3(0.2, 0.0, 0.2)));
  SimulationConfig sc = testing::PaperStart();
  sc.duration = 1.0;  // 100 steps: progress after every step
  std::atomic<bool> stop{false};
  {
    Simulator sim(*model, controller, *scan, sc);
    std::vector<Sample> log;
    EXPECT_EQ(sim.Run(&log, nullptr, nullptr, &stop), SimulationStatus::kFinished);
    EXPECT_EQ(log.size(), 101u);  // unset: the whole run
  }
  // Set by the progress callback after step 37: step 38 never starts.
  struct Data {
    std::atomic<bool>* stop;
    const Simulator* sim;
  };
  Simulator sim(*model, controller, *scan, sc);
  Data data{&stop, &sim};
  std::vector<Sample> log;
  const auto at_37 = [](double, void* d) {
    auto* hook = static_cast<Data*>(d);
    if (hook->sim->step_index() == 37) hook->stop->store(true);
  };
  EXPECT_EQ(sim.Run(&log, at_37, &data, &stop), SimulationStatus::kInterrupted);
  EXPECT_EQ(sim.step_index(), 37);
  EXPECT_EQ(log.size(), 37u);  // samples t_0 .. t_36, no final sample
  EXPECT_NEAR(sim.time(), 0.37, 1e-12);
  EXPECT_EQ(sim.message(), "t = 0.370 s: interrupted");
  // Set before the start: not one step.
  Simulator fresh(*model, controller, *scan, sc);
  EXPECT_EQ(fresh.Run(&log, nullptr, nullptr, &stop), SimulationStatus::kInterrupted);
  EXPECT_EQ(fresh.step_index(), 0);
}

// --- Sample and hold, sensing and the plant apart ---

/// The paper task's first `seconds` with H_p and the given configuration; the whole log.
std::vector<Sample> RunPaperStart(const SimulationConfig& config, double seconds,
                                  const VehicleModel* plant = nullptr) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  HandyController controller(model, testing::PaperControllerParams(testing::RollCompensation()));
  SimulationConfig sc = config;
  sc.duration = seconds;
  Simulator sim(plant ? *plant : *model, controller, *scan, sc);
  std::vector<Sample> log;
  log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  EXPECT_EQ(sim.Run(&log), SimulationStatus::kFinished) << sim.message();
  return log;
}

void ExpectSameRun(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].eta, b[k].eta) << "sample " << k;
    ASSERT_EQ(a[k].nu, b[k].nu) << "sample " << k;
    ASSERT_EQ(a[k].control.u, b[k].control.u) << "sample " << k;
    ASSERT_EQ(a[k].force, b[k].force) << "sample " << k;
  }
}

TEST(Simulator, ControlEveryNHoldsTheOutputOverNPlantSteps) {
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));  // off the path: u varies
  sc.control_every = 5;
  const std::vector<Sample> log = RunPaperStart(sc, 2.0);
  ASSERT_EQ(log.size(), 201u);
  int changes = 0;
  for (size_t k = 1; k + 1 < log.size(); ++k) {
    if (k % 5 != 0) {
      EXPECT_EQ(log[k].control.u, log[k - 1].control.u) << "step " << k;
      EXPECT_EQ(log[k].control.tau, log[k - 1].control.tau) << "step " << k;
    } else {
      changes += log[k].control.u != log[k - 1].control.u ? 1 : 0;
    }
  }
  EXPECT_EQ(changes, 39);  // every control instant gives a new output
  // The controller runs on the sampled state at t_k with a period of 5 dt: its output at a
  // control instant is the one a fresh controller with the same integral gives there.
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  HandyController ctl(model, testing::PaperControllerParams(testing::RollCompensation()));
  Simulator sim(*model, ctl, *scan, sc);
  Sample s;
  for (int k = 0; k < 10; ++k) ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning);
  const Vector6 chi = ctl.integral_state();  // after two control instants: chi = 5 dt (e_0 + e_5)
  HandyController probe(model, testing::PaperControllerParams(testing::RollCompensation()));
  ControlInput in{0.0, sc.eta0, sc.nu0, scan->Evaluate(0.0)};
  ControlOutput out;
  probe.Step(in, 0.05, &out);
  in = ControlInput{0.05, log[5].eta, log[5].nu, scan->Evaluate(0.05)};
  probe.Step(in, 0.05, &out);
  EXPECT_EQ(probe.integral_state(), chi);
  ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning);  // step 10, a control instant
  in = ControlInput{0.1, s.eta, s.nu, scan->Evaluate(0.1)};
  probe.Step(in, 0.05, &out);
  EXPECT_EQ(out.u, s.control.u);
}

TEST(Simulator, DelayActsOnTheMeasurementOfKPeriodsBefore) {
  for (int every : {1, 3}) {
    SCOPED_TRACE("control_every " + std::to_string(every));
    SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
    sc.control_every = every;
    sc.sensors.delay = 4;
    const std::vector<Sample> log = RunPaperStart(sc, 1.5);
    for (size_t k = 0; k + 1 < log.size(); ++k) {
      const long j = static_cast<long>(k) / every;    // control instant of step k
      const long from = std::max(0L, j - 4) * every;  // the step it measured at
      ASSERT_EQ(log[k].eta_measured, log[static_cast<size_t>(from)].eta) << "step " << k;
      ASSERT_EQ(log[k].nu_measured, log[static_cast<size_t>(from)].nu) << "step " << k;
    }
    // And the controller acted on it: its output is the one computed from that measurement.
    EXPECT_NE(log[40].control.u,
              RunPaperStart(testing::PaperStart(Vector3(0.0, 0.05, 2.0)), 1.5)[40].control.u);
  }
}

TEST(Simulator, NoiseSameSeedSameRunDifferentSeedsDiffer) {
  SimulationConfig sc = testing::PaperStart();
  sc.sensors.eta_sigma << 0.002, 0.002, 0.002, 0.001, 0.001, 0.001;
  sc.sensors.nu_sigma << 0.005, 0.005, 0.005, 0.002, 0.002, 0.002;
  sc.sensors.seed = 11;
  const std::vector<Sample> a = RunPaperStart(sc, 3.0), b = RunPaperStart(sc, 3.0);
  ExpectSameRun(a, b);
  for (size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k].eta_measured, b[k].eta_measured);
  sc.sensors.seed = 12;
  const std::vector<Sample> c = RunPaperStart(sc, 3.0);
  EXPECT_NE(a[1].eta_measured, c[1].eta_measured);
  EXPECT_NE(a.back().eta, c.back().eta);  // the noise reaches the plant through the controller
  // The logged state is the true one: the measured one differs from it by the noise.
  EXPECT_NE(a[10].eta, a[10].eta_measured);
  EXPECT_LT((a[10].eta - a[10].eta_measured).cwiseAbs().maxCoeff(), 0.02);
}

// The controller acts on the measurement: a second controller fed the logged measurements
// (and computing its own trig from them) gives the same commands; without a delay the
// simulator hands over the measured attitude's trig from the true one's (ShiftedEulerTrig).
TEST(Simulator, TheControllerActsOnTheMeasurement) {
  for (int delay : {0, 2}) {
    SCOPED_TRACE("delay " + std::to_string(delay));
    SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
    sc.sensors.eta_sigma << 0.01, 0.01, 0.01, 0.01, 0.01, 0.01;
    sc.sensors.nu_sigma << 0.005, 0.005, 0.005, 0.002, 0.002, 0.002;
    sc.sensors.delay = delay;
    const std::vector<Sample> log = RunPaperStart(sc, 3.0);
    const auto model = testing::RsmModel();
    const auto scan = testing::PaperScan();
    HandyController probe(model, testing::PaperControllerParams(testing::RollCompensation()));
    ControlOutput out;
    double worst = 0.0;
    for (size_t k = 0; k + 1 < log.size(); ++k) {
      const ControlInput in{log[k].t, log[k].eta_measured, log[k].nu_measured, log[k].ref};
      probe.Step(in, sc.dt, &out);
      worst = std::max(worst, (out.u - log[k].control.u).cwiseAbs().maxCoeff());
    }
    if (delay == 0) {
      EXPECT_LT(worst, 1e-9);  // the trig differs from sincos by rounding only
    } else {
      EXPECT_EQ(worst, 0.0);  // the controller's own trig: bit for bit
    }
  }
}

TEST(Simulator, APlantOfTheSameVehicleReproducesTheNominalRunBitForBit) {
  const SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
  const std::vector<Sample> nominal = RunPaperStart(sc, 20.0);
  SimulationConfig apart = sc;
  apart.plant = std::make_shared<const VehicleModel>(testing::RsmParams());  // its own object
  ExpectSameRun(nominal, RunPaperStart(apart, 20.0));
  // A heavier plant changes the run; the controller keeps its model (the RSM it was built on).
  VehicleParams heavy = testing::RsmParams();
  heavy.mass *= 1.2;
  apart.plant = std::make_shared<const VehicleModel>(heavy);
  const std::vector<Sample> perturbed = RunPaperStart(apart, 20.0);
  EXPECT_NE(perturbed.back().eta, nominal.back().eta);
  EXPECT_EQ(perturbed[0].control.u, nominal[0].control.u);  // same model, same first command
}

TEST(Simulator, APerturbedPlantChangesOnlyThePlant) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  HandyController controller(model, testing::PaperControllerParams(testing::RollCompensation()));
  VehiclePerturbation d;
  d.mass = 1.02;  // the weight with it: 2 % heavier than neutral
  d.inertia = 1.1;
  d.quadratic_damping.setConstant(0.8);
  d.extra_linear_damping << -2.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
  sc.duration = 5.0;
  sc.plant =
      std::make_shared<const VehicleModel>(Perturb(testing::RsmParams(), d), VehicleRole::kPlant);
  Simulator sim(*model, controller, *scan, sc);
  ASSERT_EQ(sim.Run(nullptr), SimulationStatus::kFinished) << sim.message();
  // The plant moved with the perturbed vehicle, the controller kept the scenario's.
  EXPECT_EQ(&sim.plant().model(), sc.plant.get());
  EXPECT_EQ(&controller.model(), model.get());
  EXPECT_EQ(controller.model().params().mass, testing::RsmParams().mass);
  EXPECT_EQ(controller.model().M(), VehicleModel(testing::RsmParams()).M());
  EXPECT_EQ(sim.plant().model().params().mass, testing::RsmParams().mass * 1.02);
  EXPECT_NE(sim.plant().model().M(), controller.model().M());
  EXPECT_EQ(sim.plant().model().params().linear_damping(0), -2.0);
  EXPECT_EQ(controller.model().params().linear_damping(0), 0.0);
  EXPECT_EQ(controller.model().params().quadratic_damping, testing::RsmParams().quadratic_damping);
  // And the run is not the nominal one.
  SimulationConfig nominal = sc;
  nominal.plant = nullptr;
  Simulator reference(*model, controller, *scan, nominal);
  ASSERT_EQ(reference.Run(nullptr), SimulationStatus::kFinished) << reference.message();
  EXPECT_GT((reference.state() - sim.state()).norm(), 1e-3);
}

TEST(Simulator, ControlEveryBelowOneIsAConfigError) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  HandyController controller(model, testing::PaperControllerParams(testing::RollCompensation()));
  for (int every : {0, -3}) {
    SimulationConfig sc = testing::PaperStart();
    sc.control_every = every;
    try {
      Simulator sim(*model, controller, *scan, sc);
      ADD_FAILURE() << "control_every " << every << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "control_every");
    }
  }
}

}  // namespace
}  // namespace handy
