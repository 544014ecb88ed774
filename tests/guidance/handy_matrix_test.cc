// The Handy matrix of paper section 4: Algorithm 1 against eq. (22), the masked kinematic stage
// against eqs. (19)-(20), the exact H, and the design rules 1-3 of section 4.3.
#include "handy/guidance/handy_matrix.h"

#include <gtest/gtest.h>

#include <string>

#include "handy/common/error.h"
#include "handy/control/handy_controller.h"
#include "handy/kinematics/kinematics.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::HeP;
using testing::HeR;
using testing::Rng;
using testing::RsmActuated;

/// Eq. (22) written out.
Matrix6 Eq22Hp(double ez) {
  Matrix6 H = Matrix6(RsmActuated().asDiagonal());
  H(3, 1) = -1.0 / ez;
  return H;
}
Matrix6 Eq22Hr(double ex) {
  Matrix6 H = Matrix6(RsmActuated().asDiagonal());
  H(5, 1) = 1.0 / ex;
  return H;
}

/// Eqs. (19) and (20) written out.
Vector6 Eq19(const Vector6& n, double ex, double ez) {
  Vector6 c;
  c << n(0), 0.0, n(2), -(n(1) - ex * n(5)) / ez, 0.0, n(5);
  return c;
}
Vector6 Eq20(const Vector6& n, double ex, double ez) {
  Vector6 c;
  c << n(0), 0.0, n(2), n(3), 0.0, (n(1) + ez * n(3)) / ex;
  return c;
}

/// A random coordinate away from zero (either sign).
double NonZero(Rng& rng) {
  const double a = rng.Uniform(0.05, 1.0);
  return rng.Uniform(0.0, 1.0) < 0.5 ? -a : a;
}

/// The message of the ConfigError that `f` throws ("" if none).
template <class F>
std::string RuleMessage(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(HandyMatrix, Algorithm1GivesEq22ForThePaperE) {
  const Vector3 E(0.2, 0.0, 0.2);
  EXPECT_EQ(HandyMatrixAlgorithm1(RsmActuated(), HeP(), E), Eq22Hp(0.2));
  EXPECT_EQ(HandyMatrixAlgorithm1(RsmActuated(), HeR(), E), Eq22Hr(0.2));
  EXPECT_EQ(HandyMatrix(RsmActuated(), HeP(), E), Eq22Hp(0.2));
  EXPECT_EQ(HandyMatrix(RsmActuated(), HeR(), E), Eq22Hr(0.2));
  EXPECT_DOUBLE_EQ(HandyMatrixAlgorithm1(RsmActuated(), HeP(), E)(3, 1), -5.0);
  EXPECT_DOUBLE_EQ(HandyMatrixAlgorithm1(RsmActuated(), HeR(), E)(5, 1), 5.0);
}

TEST(HandyMatrix, Algorithm1GivesEq22ForRandomE) {
  Rng rng(41);
  for (int n = 0; n < 500; ++n) {
    const double ex = NonZero(rng), ez = NonZero(rng);
    const Vector3 E(ex, 0.0, ez);
    EXPECT_EQ(HandyMatrixAlgorithm1(RsmActuated(), HeP(), E), Eq22Hp(ez));
    EXPECT_EQ(HandyMatrixAlgorithm1(RsmActuated(), HeR(), E), Eq22Hr(ex));
  }
}

TEST(HandyMatrix, MaskedKinematicStageIsEqs19And20) {
  Rng rng(42);
  for (int n = 0; n < 500; ++n) {
    const double ex = NonZero(rng), ez = NonZero(rng);
    const Vector3 E(ex, 0.0, ez);
    const Vector6 nt = rng.Vec6(-2.0, 2.0);
    const Matrix6 Ti = TrackingTransformInverse(E);
    const Vector6 hp = HandyMatrix(RsmActuated(), HeP(), E) * Ti * HeP().asDiagonal() * nt;
    const Vector6 hr = HandyMatrix(RsmActuated(), HeR(), E) * Ti * HeR().asDiagonal() * nt;
    const double scale = 1.0 + nt.norm() * (1.0 + std::abs(ex / ez) + std::abs(ez / ex));
    EXPECT_LT((hp - Eq19(nt, ex, ez)).norm(), 1e-12 * scale) << "E = " << E.transpose();
    EXPECT_LT((hr - Eq20(nt, ex, ez)).norm(), 1e-12 * scale) << "E = " << E.transpose();
  }
}

TEST(HandyMatrix, WithoutTheMaskTheKinematicStageIsNotEq19) {
  // docs/conventions.md section 2: H T⁻¹ nu~ alone keeps u_c = u~ - ez q~ (row 1 of T⁻¹),
  // which eq. (19a) does not have.
  const Vector3 E(0.2, 0.0, 0.2);
  Vector6 nt;
  nt << 0.3, -0.1, 0.05, 0.2, 0.4, -0.1;  // q~ = 0.4 != 0
  const Matrix6 Ti = TrackingTransformInverse(E);
  const Vector6 unmasked_p = HandyMatrix(RsmActuated(), HeP(), E) * Ti * nt;
  const Vector6 unmasked_r = HandyMatrix(RsmActuated(), HeR(), E) * Ti * nt;
  EXPECT_NEAR(unmasked_p(0) - Eq19(nt, 0.2, 0.2)(0), -0.2 * 0.4, 1e-15);  // -ez q~
  EXPECT_NEAR(unmasked_p(2) - Eq19(nt, 0.2, 0.2)(2), 0.2 * 0.4, 1e-15);   // +ex q~
  EXPECT_GT((unmasked_p - Eq19(nt, 0.2, 0.2)).norm(), 0.1);
  EXPECT_GT((unmasked_r - Eq20(nt, 0.2, 0.2)).norm(), 0.1);
  // The KinematicGuidance built with the mask reproduces eqs. (19)/(20); with h_E = 1 it does not.
  Reference ref;
  ref.eta << 1.0, 0.5, 2.0, 0.0, 0.0, 0.3;
  ref.eta_dot << 0.25, 0.0, 0.0, 0.0, 0.0, 0.1;
  Vector6 eta;
  eta << 0.8, 0.7, 2.1, 0.1, 0.15, 0.2;  // with pitch, so q~ != 0
  const Vector6 nu = Vector6::Constant(0.1), chi = Vector6::Constant(0.05);
  const Vector6 K = Vector6::Constant(8.0), Ki = Vector6::Constant(2.0);
  for (const auto& [h_E, eq] : {std::pair{HeP(), &Eq19}, std::pair{HeR(), &Eq20}}) {
    const Matrix6 H = HandyMatrix(RsmActuated(), h_E, E);
    GuidanceOutput masked, unmasked;
    KinematicGuidance(E, H, h_E, K, Ki).Evaluate(ref, eta, nu, chi, &masked);
    KinematicGuidance(E, H, DofMask::Ones(), K, Ki).Evaluate(ref, eta, nu, chi, &unmasked);
    EXPECT_LT((masked.nu_c - eq(masked.nu_tilde_E, 0.2, 0.2)).norm(), 1e-13);
    EXPECT_GT((unmasked.nu_c - eq(unmasked.nu_tilde_E, 0.2, 0.2)).norm(), 1e-3);
  }
}

TEST(HandyMatrix, HProducesTheVelocityOfEOnControlledDofs) {
  // What H achieves (docs/conventions.md section 2): T nu_c = nu~_E on every DOF controlled
  // at E, and nu_c = 0 on every DOF not actuated.
  Rng rng(43);
  for (int n = 0; n < 500; ++n) {
    const Vector3 E(NonZero(rng), 0.0, NonZero(rng));
    const Vector6 nt = rng.Vec6(-2.0, 2.0);
    for (const DofMask& h_E : {HeP(), HeR()}) {
      const Matrix6 H = HandyMatrix(RsmActuated(), h_E, E);
      const Vector6 nu_c = H * TrackingTransformInverse(E) * h_E.asDiagonal() * nt;
      const Vector6 nu_E = TrackingTransform(E) * nu_c;
      const double scale = 1.0 + nt.norm() / std::min(std::abs(E.x()), std::abs(E.z()));
      EXPECT_LT((h_E.cwiseProduct(nu_E - nt)).norm(), 1e-12 * scale);
      EXPECT_EQ(nu_c(1), 0.0);
      EXPECT_EQ(nu_c(4), 0.0);
    }
  }
}

TEST(HandyMatrix, ExactHEqualsAlgorithm1ForOneCompensation) {
  Rng rng(44);
  for (int n = 0; n < 500; ++n) {
    const double ex = n == 0 ? 0.2 : NonZero(rng), ez = n == 0 ? 0.2 : NonZero(rng);
    const Vector3 E(ex, 0.0, ez);
    for (const DofMask& h_E : {HeP(), HeR()}) {
      const Matrix6 exact = ExactHandyMatrix(RsmActuated(), h_E, E);
      const Matrix6 alg1 = HandyMatrixAlgorithm1(RsmActuated(), h_E, E);
      const double scale = 1.0 + alg1.norm() * (1.0 + std::abs(ex / ez) + std::abs(ez / ex));
      EXPECT_LT((exact - alg1).norm(), 1e-12 * scale) << "E = " << E.transpose();
    }
  }
}

TEST(HandyMatrix, ExactHSolvesTheTaskRowsWhereAlgorithm1DoesNot) {
  // With e_y != 0, Algorithm 1 leaves a cross term; the exact H still gives T nu_c = nu~_E on
  // the DOFs controlled at E (docs/conventions.md section 2).
  const Vector3 E(0.2, 0.1, 0.2);
  Rng rng(45);
  double alg1_worst = 0.0;
  for (int n = 0; n < 100; ++n) {
    const Vector6 nt = rng.Vec6(-1.0, 1.0);
    const Matrix6 Ti = TrackingTransformInverse(E);
    const Vector6 exact = ExactHandyMatrix(RsmActuated(), HeP(), E) * Ti * HeP().asDiagonal() * nt;
    const Vector6 alg1 =
        HandyMatrixAlgorithm1(RsmActuated(), HeP(), E) * Ti * HeP().asDiagonal() * nt;
    EXPECT_LT(HeP().cwiseProduct(TrackingTransform(E) * exact - nt).norm(), 1e-12);
    EXPECT_EQ(exact(1), 0.0);
    EXPECT_EQ(exact(4), 0.0);
    alg1_worst = std::max(alg1_worst, HeP().cwiseProduct(TrackingTransform(E) * alg1 - nt).norm());
  }
  EXPECT_GT(alg1_worst, 0.01);
}

TEST(HandyMatrix, Rule1RejectsETheOrigin) {
  const std::string msg = RuleMessage([] { HandyMatrix(RsmActuated(), HeP(), Vector3::Zero()); });
  EXPECT_NE(msg.find("rule 1"), std::string::npos) << msg;
  // And through the controller, which names the key.
  auto p = testing::PaperControllerParams(testing::RollCompensation());
  p.tracking_point.setZero();
  try {
    HandyController c(testing::RsmModel(), p);
    ADD_FAILURE() << "E = 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "tracking_point");
    EXPECT_NE(std::string(e.what()).find("rule 1"), std::string::npos) << e.what();
  }
}

TEST(HandyMatrix, Rule1RejectsEOnTheCompensatingLeverAxis) {
  // Roll produces sway at E only through e_z; yaw only through e_x (full form of rule 1).
  const std::string roll = RuleMessage([] { HandyMatrix(RsmActuated(), HeP(), {0.2, 0.0, 0.0}); });
  EXPECT_NE(roll.find("rule 1"), std::string::npos) << roll;
  EXPECT_NE(roll.find("e_z"), std::string::npos) << roll;
  const std::string yaw = RuleMessage([] { HandyMatrix(RsmActuated(), HeR(), {0.0, 0.0, 0.2}); });
  EXPECT_NE(yaw.find("rule 1"), std::string::npos) << yaw;
  EXPECT_NE(yaw.find("e_x"), std::string::npos) << yaw;
  // The other solution is fine for each of these points.
  EXPECT_NO_THROW(HandyMatrix(RsmActuated(), HeR(), {0.2, 0.0, 0.0}));
  EXPECT_NO_THROW(HandyMatrix(RsmActuated(), HeP(), {0.0, 0.0, 0.2}));
}

TEST(HandyMatrix, Rule2RejectsRotationsRequiredButNotActuated) {
  // Pitch required at E, but RSM has no pitch moment.
  DofMask h_E = HeP();
  h_E(4) = 1.0;
  const std::string pitch = RuleMessage([&] { HandyMatrix(RsmActuated(), h_E, {0.2, 0, 0.2}); });
  EXPECT_NE(pitch.find("rule 2"), std::string::npos) << pitch;
  EXPECT_NE(pitch.find("pitch"), std::string::npos) << pitch;
  // An actuated translation (heave) freed from control: only rotations may compensate.
  DofMask h_E2 = HeP();
  h_E2(2) = 0.0;
  const std::string heave = RuleMessage([&] { HandyMatrix(RsmActuated(), h_E2, {0.2, 0, 0.2}); });
  EXPECT_NE(heave.find("rule 2"), std::string::npos) << heave;
}

TEST(HandyMatrix, Rule3RejectsCompensationAboutTheSameAxis) {
  // A vehicle with sway, heave, roll, yaw but no surge, compensating surge by roll.
  const DofMask h_OB = (DofMask() << 0, 1, 1, 1, 0, 1).finished();
  const DofMask h_E = (DofMask() << 1, 1, 1, 0, 0, 1).finished();
  const std::string msg = RuleMessage([&] { HandyMatrix(h_OB, h_E, {0.2, 0.1, 0.2}); });
  EXPECT_NE(msg.find("rule 3"), std::string::npos) << msg;
  // Compensating surge by yaw instead is allowed (through e_y) ...
  const DofMask h_E_yaw = (DofMask() << 1, 1, 1, 1, 0, 0).finished();
  EXPECT_NO_THROW(HandyMatrix(h_OB, h_E_yaw, {0.2, 0.1, 0.2}));
  // ... but not with e_y = 0 (rule 1, full form).
  const std::string ey0 = RuleMessage([&] { HandyMatrix(h_OB, h_E_yaw, {0.2, 0.0, 0.2}); });
  EXPECT_NE(ey0.find("rule 1"), std::string::npos) << ey0;
}

TEST(HandyMatrix, ControlledAtEGivesThePaperMasks) {
  const DofMask task = HandyControllerParams().task;
  EXPECT_EQ(ControlledAtE(task, RsmActuated(), testing::RollCompensation()), HeP());
  EXPECT_EQ(ControlledAtE(task, RsmActuated(), testing::YawCompensation()), HeR());
  // Without compensation: every actuated DOF plus the task's sway (Fig. 6 case).
  EXPECT_EQ(ControlledAtE(task, RsmActuated(), DofMask::Zero()),
            (DofMask() << 1, 1, 1, 1, 0, 1).finished());
  // The controller resolves the same masks and H from the vehicle's B.
  const auto model = testing::RsmModel();
  const HandySolution hp =
      ResolveHandySolution(*model, testing::PaperControllerParams(testing::RollCompensation()));
  EXPECT_EQ(hp.h_OB, RsmActuated());
  EXPECT_EQ(hp.h_E, HeP());
  EXPECT_EQ(hp.H, Eq22Hp(0.2));
  const HandySolution hr =
      ResolveHandySolution(*model, testing::PaperControllerParams(testing::YawCompensation()));
  EXPECT_EQ(hr.h_E, HeR());
  EXPECT_EQ(hr.H, Eq22Hr(0.2));
}

TEST(HandyMatrix, ParseDofListRoundTrip) {
  EXPECT_EQ(ParseDofList("surge, sway,heave,yaw", "controller.task"), HeP());
  EXPECT_EQ(ParseDofList("yaw+pitch", "controller.solution"), testing::Mask({4, 5}));
  EXPECT_EQ(DofListString(HeR()), "surge, sway, heave, roll");
  try {
    ParseDofList("surge,swy", "controller.task");
    ADD_FAILURE() << "unknown DOF accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "controller.task");
    EXPECT_NE(std::string(e.what()).find("swy"), std::string::npos);
  }
}

}  // namespace
}  // namespace handy
