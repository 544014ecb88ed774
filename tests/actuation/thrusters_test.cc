// Thruster configuration matrix (paper eqs. 9-10), its Moore-Penrose pseudo-inverse (eq. 11)
// and the actuated DOFs h_OB (eq. 23).
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <vector>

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

TEST(Thrusters, RsmConfigurationIsEq10) {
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

TEST(Thrusters, ColumnsAreDirectionAndMoment) {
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

TEST(Thrusters, PseudoInverseSatisfiesPenroseIdentities) {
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

TEST(Thrusters, ActuatedDofsOfOtherLayouts) {
  EXPECT_EQ(ActuatedDofs(ConfigurationMatrix(EightThrusters(1.0))), DofMask::Ones());
  // One surge thruster on the centre line: surge only.
  EXPECT_EQ(ActuatedDofs(ConfigurationMatrix({{"T", {-0.3, 0, 0}, {1, 0, 0}}})),
            (DofMask() << 1, 0, 0, 0, 0, 0).finished());
  // Off the centre line it couples surge and yaw: neither alone is in range(B).
  EXPECT_EQ(ActuatedDofs(ConfigurationMatrix({{"T", {-0.3, 0.2, 0}, {1, 0, 0}}})), DofMask::Zero());
}

}  // namespace
}  // namespace handy
