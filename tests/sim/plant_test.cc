// The plant apart from the controller: without a response or a fault it applies the commands
// as the controller's own wrench would (bit for bit); a fault gives exactly its force from its
// time on; the forces that vary over a step enter RK4 at the stages' instants; bad faults are
// refused by key.
#include "handy/sim/plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "handy/actuation/allocator.h"
#include "handy/common/error.h"
#include "handy/sim/plant_step.h"
#include "handy/sim/rk4.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

Vector12 StartState() {
  Vector12 x;
  x << 1.0, -0.5, 2.0, 0.1, -0.05, 0.7, 0.25, 0.01, -0.02, 0.03, 0.01, -0.04;
  return x;
}

TEST(Plant, WithoutResponseOrFaultItAppliesTheCommandsAsTheAllocatorsWrench) {
  const auto model = testing::RsmModel();
  Plant plant(*model, {}, 0.01);
  EXPECT_FALSE(plant.forces_differ());
  const Vector12 x0 = StartState();
  plant.Reset(x0.head<6>(), x0.tail<6>());
  ThrustVector u(4);
  u << 1.5, -0.25, 3.0, 2.75;
  const ThrustAllocator allocator(model->params().thrusters);
  EXPECT_EQ(plant.Wrench(u), allocator.Wrench(u));  // the same arithmetic, bit for bit
  ThrustVector F;
  const EulerTrig c(x0.segment<3>(3));
  const Vector6 other = Vector6::Constant(0.5);  // not B u: shows which wrench is applied
  plant.Step(c, u, other, 0.0, Vector3::Zero(), &F);
  EXPECT_EQ(F, u);
  EXPECT_EQ(plant.state(), PlantRk4Step(*model, x0, c, allocator.Wrench(u), Vector3::Zero(), 0.01));
  // The controller's own model as the plant: its wrench is applied as given.
  Plant shared(*model, {}, 0.01, /*own_model=*/false);
  shared.Reset(x0.head<6>(), x0.tail<6>());
  shared.Step(c, u, other, 0.0, Vector3::Zero(), &F);
  EXPECT_EQ(F, u);
  EXPECT_EQ(shared.state(), PlantRk4Step(*model, x0, c, other, Vector3::Zero(), 0.01));
  // The time-varying overload with three equal wrenches is the held one, bit for bit.
  const Vector6 tau = allocator.Wrench(u);
  EXPECT_EQ(PlantRk4Step(*model, x0, c, tau, tau, tau, Vector3(0.1, 0.2, 0.0), 0.01),
            PlantRk4Step(*model, x0, c, tau, Vector3(0.1, 0.2, 0.0), 0.01));
}

TEST(Plant, AFaultGivesExactlyItsForceFromItsTimeOn) {
  const auto model = testing::RsmModel();
  // T2 stuck at 3 N from 0.05 s (a sample), T4 dead from 0.055 s (inside a step).
  Plant plant(*model, {{1, 0.05, 3.0}, {3, 0.055, 0.0}}, 0.01);
  EXPECT_TRUE(plant.forces_differ());
  const Vector12 x0 = StartState();
  plant.Reset(x0.head<6>(), x0.tail<6>());
  ThrustVector u(4), F;
  u << 1.0, 2.0, -3.0, 4.0;
  for (int k = 0; k < 20; ++k) {
    const double t = k * 0.01;
    plant.Step(EulerTrig(plant.state().segment<3>(3)), u, Vector6::Zero(), t, Vector3::Zero(), &F);
    EXPECT_EQ(F(0), 1.0);
    EXPECT_EQ(F(2), -3.0);
    EXPECT_EQ(F(1), k >= 5 ? 3.0 : 2.0) << "t = " << t;
    EXPECT_EQ(F(3), k >= 6 ? 0.0 : 4.0) << "t = " << t;
  }
  EXPECT_TRUE(plant.state().allFinite());
}

TEST(Plant, AFaultOverridesTheLagAndTheForcesEnterRk4AtTheStageInstants) {
  VehicleParams p = testing::RsmParams();
  for (Thruster& t : p.thrusters) t.time_constant = 0.02;
  const VehicleModel model(p);
  const double h = 0.01, T = 0.02;
  Plant plant(model, {{0, 0.1, -1.0}}, h);
  const Vector12 x0 = StartState();
  plant.Reset(x0.head<6>(), x0.tail<6>());
  ThrustVector u0(4), u(4), F;
  u0 << 1.0, 1.0, 2.0, 2.0;
  u << 3.0, 1.0, 5.0, 0.0;
  // First step: the thrusters start at the first command's target, u0.
  plant.Step(EulerTrig(x0.segment<3>(3)), u0, Vector6::Zero(), 0.0, Vector3::Zero(), &F);
  EXPECT_EQ(F, u0);
  // Second step, commands u: each force is u + (u0 - u) exp(-s / T) over [h, 2h]; RK4 on the
  // time-varying wrench with the generic integrator gives the same state.
  const Vector12 x1 = plant.state();
  plant.Step(EulerTrig(x1.segment<3>(3)), u, Vector6::Zero(), h, Vector3::Zero(), &F);
  const auto force_at = [&](double s) {
    ThrustVector f(4);
    for (int k = 0; k < 4; ++k) f(k) = u(k) + (u0(k) - u(k)) * std::exp(-s / T);
    return f;
  };
  EXPECT_LT((F - force_at(0.0)).norm(), 1e-15);
  const auto f = [&](double t, const Vector12& x) {
    return model.StateDerivative(x, plant.Wrench(force_at(t - h)), Vector3::Zero());
  };
  EXPECT_LT((plant.state() - Rk4Step(f, h, x1, h)).norm(), 1e-13);
  // From 0.1 s thruster T1 is stuck at -1 N whatever its lag.
  for (int k = 2; k < 15; ++k) {
    plant.Step(EulerTrig(plant.state().segment<3>(3)), u, Vector6::Zero(), k * h, Vector3::Zero(),
               &F);
    if (k >= 10) {
      EXPECT_EQ(F(0), -1.0) << k;
    } else {
      EXPECT_NE(F(0), -1.0) << k;
    }
  }
}

TEST(Plant, BadFaultsAreRefusedByKey) {
  const auto model = testing::RsmModel();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto expect_key = [&](const ThrusterFault& f, const std::string& key) {
    try {
      Plant plant(*model, {{0, 1.0, 0.0}, f}, 0.01);
      ADD_FAILURE() << key << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key);
    }
  };
  expect_key({4, 1.0, 0.0}, "faults[1].thruster");
  expect_key({-1, 1.0, 0.0}, "faults[1].thruster");
  expect_key({1, -0.5, 0.0}, "faults[1].at");
  expect_key({1, nan, 0.0}, "faults[1].at");
  expect_key({1, 1.0, std::numeric_limits<double>::infinity()}, "faults[1].force");
}

TEST(Plant, AFaultTimeJustBelowZeroIsPrintedAsItIs) {
  const auto model = testing::RsmModel();
  try {
    Plant plant(*model, {{1, -1e-9, 0.0}}, 0.01);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("got -1e-09"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace handy
