// The open-loop controller: rest is conserved exactly with W = B and r_G = r_B; thrust steps
// give a finite response that is reproducible bit for bit; bad forces are rejected with the
// key. (Its Step is allocation-free: the controller contract, controller_contract_test.cc.)
#include "handy/control/open_loop_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "handy/common/error.h"
#include "handy/sim/simulator.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

ThrustVector Forces(std::initializer_list<double> f) {
  ThrustVector u(static_cast<Eigen::Index>(f.size()));
  Eigen::Index i = 0;
  for (double v : f) u(i++) = v;
  return u;
}

// RSM made exactly neutral: W = B, r_B = r_G, so g(eta) = 0 at every attitude.
VehicleParams NeutralRsm() {
  VehicleParams p = testing::RsmParams();
  p.buoyancy = p.weight;
  p.r_B = p.r_G;
  return p;
}

std::vector<Sample> Simulate(const VehicleModel& model, Controller& c, const SimulationConfig& sc) {
  const auto line = MakeStraightLine(StraightLineParams{});
  Simulator sim(model, c, *line, sc);
  std::vector<Sample> log;
  log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  EXPECT_EQ(sim.Run(&log), SimulationStatus::kFinished) << sim.message();
  return log;
}

TEST(OpenLoop, RestIsConservedExactly) {
  const VehicleModel model(NeutralRsm());
  OpenLoopController c(model.params().thrusters, Forces({0, 0, 0, 0}));
  SimulationConfig sc;
  sc.duration = 20.0;
  sc.eta0 << 1.0, -2.0, 3.0, 0.3, -0.2, 1.0;  // any pose: nothing acts on the vehicle
  const std::vector<Sample> log = Simulate(model, c, sc);
  ASSERT_EQ(log.size(), 2001u);
  for (const Sample& s : log) {
    ASSERT_TRUE((s.eta.array() == sc.eta0.array()).all()) << "t = " << s.t;
    ASSERT_TRUE((s.nu.array() == 0.0).all()) << "t = " << s.t;
  }
  EXPECT_EQ(c.name(), "open_loop");
}

TEST(OpenLoop, StepsAreHeldAndReproducibleBitForBit) {
  const VehicleModel model(testing::RsmParams());
  const std::vector<ThrustStep> steps = {
      {1.0, Forces({4, 4, 0, 0})}, {3.0, Forces({4, 2, 3, -3})}, {6.0, Forces({0, 0, 6, 6})}};
  SimulationConfig sc;
  sc.duration = 10.0;
  OpenLoopController a(model.params().thrusters, steps), b(model.params().thrusters, steps);
  const std::vector<Sample> ra = Simulate(model, a, sc), rb = Simulate(model, b, sc);
  ASSERT_EQ(ra.size(), rb.size());
  for (size_t k = 0; k < ra.size(); ++k) {
    ASSERT_TRUE((ra[k].eta.array() == rb[k].eta.array()).all()) << k;
    ASSERT_TRUE((ra[k].nu.array() == rb[k].nu.array()).all()) << k;
    ASSERT_TRUE(ra[k].eta.allFinite() && ra[k].nu.allFinite()) << k;
    // The forces applied are the last step's with t_i <= t (zero before the first).
    const double t = ra[k].t;
    const ThrustVector expected = t < 1.0   ? Forces({0, 0, 0, 0})
                                  : t < 3.0 ? steps[0].forces
                                  : t < 6.0 ? steps[1].forces
                                            : steps[2].forces;
    ASSERT_TRUE((ra[k].control.u.array() == expected.array()).all()) << "t = " << t;
    ASSERT_LT((ra[k].control.tau - model.B() * expected).norm(), 1e-15);
  }
  // The response is not trivial: the vehicle moved forward, turned and rolled.
  EXPECT_GT(ra.back().eta(0), 1.0);
  EXPECT_GT(std::abs(ra.back().eta(5)), 0.05);
  EXPECT_GT(std::abs(ra[599].eta(3)), 1e-3);
}

TEST(OpenLoop, ConstantSurgeThrustReachesTheDragSpeed) {
  // Neutral RSM with r_G = r_B = 0, T1 = T2 = 5 N: no moment, X = 10 N against
  // X_uu u|u| = -20.4 u^2, so the surge speed tends to sqrt(10 / 20.4) = 0.7001 m/s (time
  // constant about 0.7 s). (With the CG below the origin, a surge force pitches the hull
  // through M_RB, and without restoring moment the Munk moment then takes over.)
  VehicleParams p = NeutralRsm();
  p.r_G.setZero();
  p.r_B.setZero();
  const VehicleModel model(p);
  OpenLoopController c(model.params().thrusters, Forces({5, 5, 0, 0}));
  SimulationConfig sc;
  sc.duration = 40.0;
  const std::vector<Sample> log = Simulate(model, c, sc);
  EXPECT_NEAR(log.back().nu(0), std::sqrt(10.0 / 20.4), 1e-9);
  EXPECT_LT(log.back().nu.tail<5>().cwiseAbs().maxCoeff(), 1e-12);
}

TEST(OpenLoop, BadForcesNameTheKey) {
  std::vector<Thruster> t = testing::RsmParams().thrusters;
  t[1].max_force = 20.0;
  auto key_of = [](auto&& make) {
    try {
      make();
    } catch (const ConfigError& e) {
      return e.key() + " | " + e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of([&] { OpenLoopController(t, Forces({1, 2, 3})); }).substr(0, 8), "forces |");
  const std::string over = key_of([&] { OpenLoopController(t, Forces({0, 25, 0, 0})); });
  EXPECT_EQ(over.rfind("forces[1] | ", 0), 0u) << over;  // the core's own key; io adds controller.
  EXPECT_NE(over.find("outside the thruster's limits"), std::string::npos) << over;
  EXPECT_NE(over.find("(thruster T2)"), std::string::npos) << over;
  const std::string nan = key_of([&] { OpenLoopController(t, Forces({0, NAN, 0, 0})); });
  EXPECT_EQ(nan.rfind("forces[1] | ", 0), 0u) << nan;
  EXPECT_NE(nan.find("(thruster T2)"), std::string::npos) << nan;
  const std::string order = key_of([&] {
    OpenLoopController(
        t, std::vector<ThrustStep>{{2.0, Forces({0, 0, 0, 0})}, {1.0, Forces({0, 0, 0, 0})}});
  });
  EXPECT_EQ(order.rfind("steps[1].t | ", 0), 0u) << order;
  const std::string count = key_of([&] {
    OpenLoopController(t,
                       std::vector<ThrustStep>{{0.0, Forces({0, 0, 0, 0})}, {1.0, Forces({0, 0})}});
  });
  EXPECT_EQ(count.rfind("steps[1].forces | ", 0), 0u) << count;
  EXPECT_EQ(key_of([&] { OpenLoopController(t, std::vector<ThrustStep>{}); }).rfind("steps | ", 0),
            0u);
}

}  // namespace
}  // namespace handy
