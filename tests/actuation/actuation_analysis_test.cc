// B of every shipped vehicle against a hand derivation (RSM's against paper eq. 10), and the
// actuation analysis: independent DOFs, fixed combinations, unactuated DOFs.
#include "handy/actuation/actuation_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "handy/actuation/thrusters.h"
#include "handy/guidance/solutions.h"
#include "testing/fixtures.h"
#include "testing/shipped_vehicles.h"

namespace handy {
namespace {

using testing::kHeave;
using testing::kPitch;
using testing::kRoll;
using testing::kSurge;
using testing::kSway;
using testing::kYaw;
using testing::LoadShipped;
using testing::Mask;

constexpr double kTol = 1e-12;

TEST(ShippedB, RsmMatchesEquation10) {
  // Paper eq. (10) with R = 0.2 m: columns T1..T4.
  const double R = 0.2;
  Eigen::Matrix<double, 6, 4> B10;
  B10 << 1, 1, 0, 0,  //
      0, 0, 0, 0,     //
      0, 0, 1, 1,     //
      0, 0, -R, R,    //
      0, 0, 0, 0,     //
      R, -R, 0, 0;
  const ConfigMatrix B = ConfigurationMatrix(LoadShipped("rsm.yaml").thrusters);
  ASSERT_EQ(B.cols(), 4);
  EXPECT_LT((B - B10).cwiseAbs().maxCoeff(), kTol) << B;
}

TEST(ShippedB, RsmFailedVerticalIsEquation10WithoutT4) {
  // T4 removed: the first three columns of eq. (10).
  const double R = 0.2;
  Eigen::Matrix<double, 6, 3> B3;
  B3 << 1, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, -R, 0, 0, 0, R, -R, 0;
  const ConfigMatrix B = ConfigurationMatrix(LoadShipped("rsm-failed-vertical.yaml").thrusters);
  ASSERT_EQ(B.cols(), 3);
  EXPECT_LT((B - B3).cwiseAbs().maxCoeff(), kTol) << B;
}

TEST(ShippedB, BlueRov2ByHand) {
  // Horizontal thruster k at (x, y, 0) with direction (c, s, 0), c, s = ±1/√2:
  // [c, s, 0, 0, 0, x s - y c]; vertical at (0, y, z) along +z: [0, 0, 1, y, 0, 0].
  const double a = 0.156, b = 0.111, h = std::sqrt(0.5), yv = 0.218;
  Eigen::Matrix<double, 6, 6> Bh;
  Bh.setZero();
  const double xs[4] = {a, a, -a, -a}, ys[4] = {b, -b, b, -b};
  const double cs[4] = {h, h, -h, -h}, ss[4] = {-h, h, -h, h};
  for (int k = 0; k < 4; ++k) {
    Bh(0, k) = cs[k];
    Bh(1, k) = ss[k];
    Bh(5, k) = xs[k] * ss[k] - ys[k] * cs[k];
  }
  Bh(2, 4) = 1.0;
  Bh(3, 4) = yv;
  Bh(2, 5) = 1.0;
  Bh(3, 5) = -yv;
  const ConfigMatrix B = ConfigurationMatrix(LoadShipped("bluerov2.yaml").thrusters);
  ASSERT_EQ(B.cols(), 6);
  EXPECT_LT((B - Bh).cwiseAbs().maxCoeff(), 1e-9) << B;
  // The yaw lever of every horizontal thruster is (a + b)/√2 = 0.1888 m.
  EXPECT_NEAR(std::abs(B(5, 0)), (a + b) * h, 1e-9);
}

TEST(ShippedB, TorpedoCrossByHand) {
  // All four along +x at x = -0.75: top/bottom at z = ∓d give M = z = ∓d, port/starboard at
  // y = ∓d give N = -y = ±d (column [1, 0, 0, 0, z, -y]).
  const double d = 0.095;
  Eigen::Matrix<double, 6, 4> Bh;
  Bh << 1, 1, 1, 1,  //
      0, 0, 0, 0,    //
      0, 0, 0, 0,    //
      0, 0, 0, 0,    //
      -d, d, 0, 0,   //
      0, 0, d, -d;
  const ConfigMatrix B = ConfigurationMatrix(LoadShipped("torpedo-x4.yaml").thrusters);
  ASSERT_EQ(B.cols(), 4);
  EXPECT_LT((B - Bh).cwiseAbs().maxCoeff(), kTol) << B;
}

TEST(ActuationAnalysis, RsmSurgeHeaveRollYawIndependentSwayPitchNot) {
  const ActuationAnalysis a = AnalyzeActuation(ConfigurationMatrix(testing::RsmParams().thrusters));
  EXPECT_EQ(a.rank, 4);
  EXPECT_EQ(a.independent, Mask({kSurge, kHeave, kRoll, kYaw}));
  EXPECT_EQ(a.unactuated, Mask({kSway, kPitch}));
  EXPECT_TRUE(a.coupled.isZero());
  EXPECT_TRUE(a.combinations.empty());
  EXPECT_NE(a.Report().find("not actuated: sway and pitch"), std::string::npos) << a.Report();
}

TEST(ActuationAnalysis, FailedVerticalCouplesHeaveAndRoll) {
  const ActuationAnalysis a =
      AnalyzeActuation(ConfigurationMatrix(LoadShipped("rsm-failed-vertical.yaml").thrusters));
  EXPECT_EQ(a.rank, 3);
  EXPECT_EQ(a.independent, Mask({kSurge, kYaw}));
  EXPECT_EQ(a.coupled, Mask({kHeave, kRoll}));
  EXPECT_EQ(a.unactuated, Mask({kSway, kPitch}));
  ASSERT_EQ(a.combinations.size(), 1u);
  // T3 alone at y = -R: Z = u3, K = -R u3, so K = -0.2 Z.
  EXPECT_EQ(a.combinations[0].pivot, kHeave);
  EXPECT_NEAR(a.combinations[0].coefficients(kHeave), 1.0, kTol);
  EXPECT_NEAR(a.combinations[0].coefficients(kRoll), -0.2, kTol);
  EXPECT_EQ(a.combinations[0].description, "heave and roll only together: K = -0.2 Z");
}

TEST(ActuationAnalysis, BlueRov2AllButPitch) {
  const ActuationAnalysis a =
      AnalyzeActuation(ConfigurationMatrix(LoadShipped("bluerov2.yaml").thrusters));
  EXPECT_EQ(a.rank, 5);
  EXPECT_EQ(a.independent, Mask({kSurge, kSway, kHeave, kRoll, kYaw}));
  EXPECT_EQ(a.unactuated, Mask({kPitch}));
  EXPECT_TRUE(a.combinations.empty());
}

TEST(ActuationAnalysis, BlueRov2WithOriginAtCgCouplesSurgeAndPitch) {
  // von Benzon's frame: horizontal thrusters 0.085 m below the origin. Their column gains
  // K = -0.085 d_y and M = +0.085 d_x; the vertical pair still gives K alone, so sway stays
  // independent, but surge comes only with pitch: M = 0.085 X.
  VehicleParams p = LoadShipped("bluerov2.yaml");
  for (int k = 0; k < 4; ++k) p.thrusters[static_cast<size_t>(k)].position.z() = 0.085;
  const ActuationAnalysis a = AnalyzeActuation(ConfigurationMatrix(p.thrusters));
  EXPECT_EQ(a.rank, 5);
  EXPECT_EQ(a.independent, Mask({kSway, kHeave, kRoll, kYaw}));
  EXPECT_EQ(a.coupled, Mask({kSurge, kPitch}));
  ASSERT_EQ(a.combinations.size(), 1u);
  EXPECT_NEAR(a.combinations[0].coefficients(kPitch), 0.085, 1e-9);
  EXPECT_EQ(a.combinations[0].description, "surge and pitch only together: M = 0.085 X");
  // Then the paper task at E = [0.2, 0, 0.2] has no solution: surge is missing, roll is about
  // the surge axis (rule 3) and yaw would need the lever e_y = 0 (rule 1).
  const SolutionSet set =
      EnumerateSolutions(a, (DofMask() << 1, 1, 1, 0, 0, 1).finished(), Vector3(0.2, 0, 0.2));
  EXPECT_TRUE(set.solutions.empty());
  ASSERT_EQ(set.reasons.size(), 1u);
  EXPECT_NE(set.reasons[0].find("surge cannot be compensated"), std::string::npos);
  EXPECT_NE(set.reasons[0].find("yaw: rule 1"), std::string::npos) << set.reasons[0];
}

TEST(ActuationAnalysis, TorpedoSurgePitchYaw) {
  const ActuationAnalysis a =
      AnalyzeActuation(ConfigurationMatrix(LoadShipped("torpedo-x4.yaml").thrusters));
  EXPECT_EQ(a.rank, 3);
  EXPECT_EQ(a.independent, Mask({kSurge, kPitch, kYaw}));
  EXPECT_EQ(a.unactuated, Mask({kSway, kHeave, kRoll}));
}

TEST(ActuationAnalysis, TwoCombinationsInEchelonForm) {
  // One thruster along (0, 1, 1) at the origin and one along +z at (0, 0.5, 0):
  // columns [0,1,1,0,0,0] and [0,0,1,0.5,0,0]. Nothing is independent; range(B) has two
  // combinations: with pivots sway and heave, roll follows as K = -0.5 Y + 0.5 Z.
  std::vector<Thruster> t = {{"a", {0, 0, 0}, {0, 1, 1}}, {"b", {0, 0.5, 0}, {0, 0, 1}}};
  const ActuationAnalysis a = AnalyzeActuation(ConfigurationMatrix(t));
  EXPECT_EQ(a.rank, 2);
  EXPECT_TRUE(a.independent.isZero());
  EXPECT_EQ(a.coupled, Mask({kSway, kHeave, kRoll}));
  ASSERT_EQ(a.combinations.size(), 2u);
  EXPECT_EQ(a.combinations[0].pivot, kSway);
  EXPECT_EQ(a.combinations[1].pivot, kHeave);
  // Every combination lies in range(B): B B⁺ c = c.
  const ConfigMatrix B = ConfigurationMatrix(t);
  const Matrix6 P = B * PseudoInverse(B);
  for (const auto& c : a.combinations) {
    EXPECT_LT((P * c.coefficients - c.coefficients).norm(), 1e-9) << c.description;
  }
  EXPECT_NEAR(a.combinations[0].coefficients(kRoll), -0.5, 1e-12);
  EXPECT_NEAR(a.combinations[1].coefficients(kRoll), 0.5, 1e-12);
}

TEST(ActuationAnalysis, RandomLayoutsRangeDecomposes) {
  // For random axis-aligned layouts: independent + combinations span exactly range(B)
  // (dimension count) and every combination is in range(B).
  testing::Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng.Uniform(0, 7.999));
    std::vector<Thruster> t;
    for (int k = 0; k < n; ++k) {
      Vector3 d = Vector3::Zero();
      d(static_cast<int>(rng.Uniform(0, 2.999))) = rng.Uniform(0, 1) < 0.5 ? -1.0 : 1.0;
      Vector3 r;
      for (int i = 0; i < 3; ++i) r(i) = rng.Uniform(0, 1) < 0.4 ? 0.0 : rng.Uniform(-0.5, 0.5);
      t.push_back({"t" + std::to_string(k), r, d});
    }
    const ConfigMatrix B = ConfigurationMatrix(t);
    const ActuationAnalysis a = AnalyzeActuation(B);
    EXPECT_EQ(static_cast<int>(a.independent.sum()) + static_cast<int>(a.combinations.size()),
              a.rank);
    const Matrix6 P = B * PseudoInverse(B);
    for (const auto& c : a.combinations) {
      EXPECT_LT((P * c.coefficients - c.coefficients).norm(), 1e-8);
      for (int k = 0; k < 6; ++k) {
        if (a.independent(k) != 0.0) {
          EXPECT_EQ(c.coefficients(k), 0.0);
        }
      }
    }
    EXPECT_EQ(a.independent + a.coupled + a.unactuated, DofMask::Ones());
  }
}

}  // namespace
}  // namespace handy
