// Thrust allocation (paper eq. 11) with limits.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "handy/actuation/allocator.h"
#include "handy/actuation/thrusters.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

using testing::Rng;

/// A redundant 8-thruster layout (rank 6, two spare thrusters): four horizontal vectored
/// thrusters at 45 deg and four vertical ones at the corners (a BlueROV2-Heavy-like frame).
std::vector<Thruster> EightThrusters(double limit) {
  const double s = std::sqrt(0.5);
  std::vector<Thruster> t = {
      {"FL", {0.15, -0.10, 0.0}, {s, s, 0.0}},   {"FR", {0.15, 0.10, 0.0}, {s, -s, 0.0}},
      {"RL", {-0.15, -0.10, 0.0}, {s, -s, 0.0}}, {"RR", {-0.15, 0.10, 0.0}, {s, s, 0.0}},
      {"VFL", {0.12, -0.22, 0.0}, {0, 0, 1}},    {"VFR", {0.12, 0.22, 0.0}, {0, 0, 1}},
      {"VRL", {-0.12, -0.22, 0.0}, {0, 0, 1}},   {"VRR", {-0.12, 0.22, 0.0}, {0, 0, 1}}};
  for (auto& th : t) {
    th.min_force = -limit;
    th.max_force = limit;
  }
  return t;
}

TEST(Allocator, AllocationReproducesWrenchesInRange) {
  Rng rng(33);
  const auto rsm = testing::RsmModel();
  for (const auto& thrusters : {rsm->params().thrusters, EightThrusters(1.0)}) {
    std::vector<Thruster> unlimited = thrusters;
    for (auto& t : unlimited) {
      t.min_force = -std::numeric_limits<double>::infinity();
      t.max_force = std::numeric_limits<double>::infinity();
    }
    const ThrustAllocator alloc(unlimited);
    EXPECT_FALSE(alloc.has_limits());
    for (int n = 0; n < 500; ++n) {
      ThrustVector u_any(alloc.num_thrusters());
      for (Eigen::Index k = 0; k < u_any.size(); ++k) u_any(k) = rng.Uniform(-20.0, 20.0);
      const Vector6 tau = alloc.B() * u_any;  // in range(B) by construction
      ThrustVector u;
      EXPECT_FALSE(alloc.Allocate(tau, &u));
      EXPECT_LT((alloc.B() * u - tau).norm(), 1e-11 * (1.0 + tau.norm()));
      // Minimum norm: never more than the force vector that made tau.
      EXPECT_LE(u.norm(), u_any.norm() + 1e-12);
    }
  }
}

TEST(Allocator, RsmAllocationDropsSwayAndPitch) {
  // u = B⁺ tau gives the least-squares wrench: the sway and pitch parts are lost (section 2.4).
  const auto rsm = testing::RsmModel();
  const ThrustAllocator alloc(rsm->params().thrusters);
  Vector6 tau;
  tau << 3.0, 5.0, -2.0, 0.4, 0.7, -0.6;
  ThrustVector u;
  alloc.Allocate(tau, &u);
  Vector6 expected = tau;
  expected(1) = expected(4) = 0.0;
  EXPECT_LT((alloc.B() * u - expected).norm(), 1e-12);
}

TEST(Allocator, LimitsAreRespectedAndSaturationFlagged) {
  Rng rng(34);
  const double L = 5.0;
  for (const auto& thrusters : {testing::RsmParams().thrusters, EightThrusters(L)}) {
    std::vector<Thruster> limited = thrusters;
    for (auto& t : limited) {
      t.min_force = -L;
      t.max_force = 0.8 * L;  // asymmetric on purpose
    }
    const ThrustAllocator alloc(limited);
    EXPECT_TRUE(alloc.has_limits());
    int saturated = 0, free = 0;
    for (int n = 0; n < 1000; ++n) {
      // Forces up to 8 N, moments up to 1.5 N m: about the limits, so both paths occur.
      Vector6 tau = rng.Vec6(-1.0, 1.0);
      tau.head<3>() *= 8.0;
      tau.tail<3>() *= 1.5;
      const ThrustVector unconstrained = alloc.B_pinv() * tau;
      const bool needs_limits =
          (unconstrained.array() > 0.8 * L).any() || (unconstrained.array() < -L).any();
      ThrustVector u;
      const bool flagged = alloc.Allocate(tau, &u);
      EXPECT_EQ(flagged, needs_limits);
      EXPECT_LE(u.maxCoeff(), 0.8 * L);
      EXPECT_GE(u.minCoeff(), -L);
      if (!needs_limits) {
        EXPECT_LT((u - unconstrained).norm(), 1e-12);
      }
      (flagged ? saturated : free) += 1;
    }
    // Both paths were exercised.
    EXPECT_GT(saturated, 50);
    EXPECT_GT(free, 50);
  }
}

TEST(Allocator, RedistributionKeepsTheWrenchExactWhenFeasible) {
  // One thruster with a tight limit, the other seven with ample room: the clamped thruster's
  // share must move to the others without changing the wrench (two spare DOFs of thrust).
  Rng rng(35);
  std::vector<Thruster> thrusters = EightThrusters(60.0);
  for (int tight = 0; tight < 8; ++tight) {
    std::vector<Thruster> t = thrusters;
    t[static_cast<size_t>(tight)].min_force = -0.5;
    t[static_cast<size_t>(tight)].max_force = 0.5;
    const ThrustAllocator alloc(t);
    int redistributed = 0;
    for (int n = 0; n < 300; ++n) {
      const Vector6 tau = rng.Vec6(-5.0, 5.0);
      ThrustVector u;
      const bool flagged = alloc.Allocate(tau, &u);
      EXPECT_LE(std::abs(u(tight)), 0.5);
      EXPECT_LE(u.cwiseAbs().maxCoeff(), 60.0);
      EXPECT_LT((alloc.B() * u - tau).norm(), 1e-10 * (1.0 + tau.norm()))
          << "thruster " << tight << " sample " << n;
      if (flagged) {
        ++redistributed;
        EXPECT_EQ(std::abs(u(tight)), 0.5);  // held at its limit
      }
    }
    EXPECT_GT(redistributed, 100) << "thruster " << tight;
  }
}

TEST(Allocator, InfeasibleWrenchStaysWithinLimits) {
  // RSM has no spare thruster: a surge demand beyond 2 x max cannot be met, but the forces
  // must still respect the limits, and what can be given is given.
  std::vector<Thruster> t = testing::RsmParams().thrusters;
  for (auto& th : t) {
    th.min_force = -4.0;
    th.max_force = 4.0;
  }
  const ThrustAllocator alloc(t);
  Vector6 tau = Vector6::Zero();
  tau(0) = 20.0;
  ThrustVector u;
  EXPECT_TRUE(alloc.Allocate(tau, &u));
  EXPECT_DOUBLE_EQ(u(0), 4.0);
  EXPECT_DOUBLE_EQ(u(1), 4.0);
  EXPECT_NEAR(u(2), 0.0, 1e-12);
  EXPECT_NEAR(u(3), 0.0, 1e-12);
}

}  // namespace
}  // namespace handy
