// Thruster configuration matrix (paper eqs. 9-10), its Moore-Penrose pseudo-inverse (eq. 11),
// the actuated DOFs h_OB (eq. 23) and thrust allocation with limits.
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

ConfigMatrix RandomConfig(Rng& rng, int n) {
  ConfigMatrix B(6, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 6; ++i) B(i, j) = rng.Uniform(-1.0, 1.0);
  return B;
}

void ExpectPenrose(const ConfigMatrix& B, double tol) {
  const AllocationMatrix P = PseudoInverse(B);
  ASSERT_EQ(P.rows(), B.cols());
  ASSERT_EQ(P.cols(), 6);
  const Eigen::MatrixXd Bd = B, Pd = P;
  EXPECT_LT((Bd * Pd * Bd - Bd).norm(), tol);
  EXPECT_LT((Pd * Bd * Pd - Pd).norm(), tol * (1.0 + Pd.norm()));
  const Eigen::MatrixXd BP = Bd * Pd, PB = Pd * Bd;
  EXPECT_LT((BP - BP.transpose()).norm(), tol);
  EXPECT_LT((PB - PB.transpose()).norm(), tol);
  // The pseudo-inverse is unique: an independent (orthogonal-decomposition) one must agree.
  const Eigen::MatrixXd ref =
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(Bd).pseudoInverse();
  EXPECT_LT((Pd - ref).norm(), tol * (1.0 + ref.norm()));
}

TEST(Actuation, RsmConfigurationIsEq10) {
  const auto model = testing::RsmModel();
  const double R = 0.2;
  Eigen::Matrix<double, 6, 4> eq10;
  eq10 << 1, 1, 0, 0,  //
      0, 0, 0, 0,      //
      0, 0, 1, 1,      //
      0, 0, -R, R,     //
      0, 0, 0, 0,      //
      R, -R, 0, 0;
  ASSERT_EQ(model->B().cols(), 4);
  EXPECT_EQ(Eigen::MatrixXd(model->B()), Eigen::MatrixXd(eq10));  // exactly, entry by entry
  EXPECT_EQ(ActuatedDofs(model->B()), testing::RsmActuated());
}

TEST(Actuation, ColumnsAreDirectionAndMoment) {
  // Column k = [d_k; r_k x d_k], with d normalised (docs/conventions.md section 3).
  Rng rng(31);
  std::vector<Thruster> t;
  for (int k = 0; k < 7; ++k)
    t.push_back({"T" + std::to_string(k), rng.Vec3(-1, 1), rng.Vec3(-1, 1)});
  const ConfigMatrix B = ConfigurationMatrix(t);
  for (int k = 0; k < 7; ++k) {
    const Vector3 d = t[static_cast<size_t>(k)].direction.normalized();
    EXPECT_LT((B.col(k).head<3>() - d).norm(), 1e-15);
    EXPECT_LT((B.col(k).tail<3>() - t[static_cast<size_t>(k)].position.cross(d)).norm(), 1e-15);
  }
}

TEST(Actuation, PseudoInverseSatisfiesPenroseIdentities) {
  ExpectPenrose(testing::RsmModel()->B(), 1e-12);
  ExpectPenrose(ConfigurationMatrix(EightThrusters(1.0)), 1e-12);
  Rng rng(32);
  for (int n = 1; n <= kMaxThrusters; ++n) {
    // Random B is well conditioned (cond ~ 10-100); B⁺ from (B Bᵀ)⁺ squares it.
    for (int trial = 0; trial < 5; ++trial) ExpectPenrose(RandomConfig(rng, n), 1e-9);
  }
  // Rank-deficient: repeated and zero columns.
  for (int trial = 0; trial < 20; ++trial) {
    ConfigMatrix B = RandomConfig(rng, 8);
    B.col(3) = B.col(0);
    B.col(5) = -2.0 * B.col(1);
    B.col(7).setZero();
    ExpectPenrose(B, 1e-9);
  }
}

TEST(Actuation, ActuatedDofsOfOtherLayouts) {
  EXPECT_EQ(ActuatedDofs(ConfigurationMatrix(EightThrusters(1.0))), DofMask::Ones());
  // One surge thruster on the centre line: surge only.
  EXPECT_EQ(ActuatedDofs(ConfigurationMatrix({{"T", {-0.3, 0, 0}, {1, 0, 0}}})),
            (DofMask() << 1, 0, 0, 0, 0, 0).finished());
  // Off the centre line it couples surge and yaw: neither alone is in range(B).
  EXPECT_EQ(ActuatedDofs(ConfigurationMatrix({{"T", {-0.3, 0.2, 0}, {1, 0, 0}}})), DofMask::Zero());
}

TEST(Actuation, AllocationReproducesWrenchesInRange) {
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

TEST(Actuation, RsmAllocationDropsSwayAndPitch) {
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

TEST(Actuation, LimitsAreRespectedAndSaturationFlagged) {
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

TEST(Actuation, RedistributionKeepsTheWrenchExactWhenFeasible) {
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

TEST(Actuation, InfeasibleWrenchStaysWithinLimits) {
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
