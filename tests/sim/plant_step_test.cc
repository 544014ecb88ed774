// The simulator's plant step (sim/plant_step.h): RK4 on paper eqs. (1) and (7) with the Euler
// trig of the later stages from angle addition (ShiftedEulerTrig), which equals the trig of the
// shifted angles, and the whole step equals the generic RK4 (sim/rk4.h) on the model.
#include "handy/sim/plant_step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "handy/model/vehicle_model.h"
#include "handy/sim/rk4.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

TEST(PlantStep, ShiftedTrigEqualsTheTrigOfTheShiftedAngles) {
  // The series branch (|d| <= 0.05 rad) to a few ulps, the direct branch beyond it exactly.
  testing::Rng rng(7);
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const Vector3 a = rng.Vec3(-3.2, 3.2);
    const double span = n % 4 == 0 ? 0.3 : 0.05;  // a quarter of the cases beyond the series
    const Vector3 d = rng.Vec3(-span, span);
    const EulerTrig got = ShiftedEulerTrig(EulerTrig(a), a, d);
    const EulerTrig want(Vector3(a + d));
    for (const auto& [g, w] : {std::pair{got.cphi, want.cphi},
                               {got.sphi, want.sphi},
                               {got.cth, want.cth},
                               {got.sth, want.sth},
                               {got.cpsi, want.cpsi},
                               {got.spsi, want.spsi}}) {
      worst = std::max(worst, std::abs(g - w));
    }
  }
  std::printf("shifted trig: worst difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-15);
  // A non-finite increment takes the direct branch and stays non-finite (the simulator stops).
  const Vector3 a(0.1, 0.2, 0.3);
  const EulerTrig bad = ShiftedEulerTrig(EulerTrig(a), a, Vector3(NAN, 0.0, 0.0));
  EXPECT_TRUE(std::isnan(bad.cphi));
  EXPECT_TRUE(std::isnan(bad.sphi));
}

TEST(PlantStep, PlantStepEqualsTheGenericRk4OnTheModel) {
  // PlantRk4Step (the simulator's step, with shifted stage trig) against Rk4Step on
  // StateDerivative, on random states, wrenches and currents, and with fast rotations that
  // take the direct-trig branch.
  const auto model = testing::RsmModel();
  testing::Rng rng(11);
  double worst = 0.0;
  for (int n = 0; n < 2000; ++n) {
    Vector12 x;
    x.head<6>() = rng.Pose();
    x.tail<6>() = rng.Vec6(-0.5, 0.5);
    if (n % 5 == 0) x.tail<3>() = rng.Vec3(-20.0, 20.0);  // |h w| up to 0.2 rad
    const Vector6 tau = rng.Vec6(-10.0, 10.0);
    const Vector3 vc = n % 2 ? rng.Vec3(-0.3, 0.3) : Vector3::Zero();
    const double h = 0.01;
    const auto f = [&](double, const Vector12& s) { return model->StateDerivative(s, tau, vc); };
    const Vector12 want = Rk4Step(f, 0.0, x, h);
    const Vector12 got = PlantRk4Step(*model, x, tau, vc, h);
    worst =
        std::max(worst, (got - want).cwiseAbs().maxCoeff() / (1.0 + want.cwiseAbs().maxCoeff()));
  }
  std::printf("plant step against generic RK4: worst relative difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-13);
}

// The quaternion plant's step and the Euler plant's are two RK4 discretisations of one ODE
// (eq. 7 with p_dot = R v and the attitude as q or as Theta): from the same state they agree to
// the RK4 local error, O(h^5), so halving h divides the difference by about 32 (at least 16
// here); q stays unit.
TEST(PlantStep, TheQuaternionStepIsTheEulerStepToTheLocalError) {
  const auto model = testing::RsmModel();
  testing::Rng rng(12);
  const auto difference = [&](const Vector12& x, const Vector6& tau, const Vector3& vc, double h) {
    const Vector12 euler = PlantRk4Step(*model, x, tau, vc, h);
    Vector13 xq;
    xq << x.head<3>(), QuaternionFromEuler(x.segment<3>(3)), x.tail<6>();
    const Vector13 quat = PlantRk4StepQuaternion(*model, xq, tau, tau, tau, vc, h);
    EXPECT_NEAR(quat.segment<4>(3).norm(), 1.0, 1e-15);
    const Matrix3 R_euler = RotationBodyToNed(EulerTrig(euler.segment<3>(3)));
    const Matrix3 R_quat = RotationFromQuaternion(quat.segment<4>(3));
    return std::max({(euler.head<3>() - quat.head<3>()).cwiseAbs().maxCoeff(),
                     (euler.tail<6>() - quat.tail<6>()).cwiseAbs().maxCoeff(),
                     (R_euler - R_quat).cwiseAbs().maxCoeff()});
  };
  for (int n = 0; n < 50; ++n) {
    Vector12 x;
    x.head<6>() = rng.Pose();
    x.tail<6>() = rng.Vec6(-0.5, 0.5);
    const Vector6 tau = rng.Vec6(-10.0, 10.0);
    const Vector3 vc = n % 2 ? rng.Vec3(-0.3, 0.3) : Vector3::Zero();
    const double coarse = difference(x, tau, vc, 0.02), fine = difference(x, tau, vc, 0.01);
    const double order = std::log2(coarse / fine);
    // O(h^5): 4.3 to 5.0 observed over these states (not yet asymptotic at h = 0.02 for all);
    // a wrong sign or term in either step leaves an O(h) or O(h^2) difference.
    EXPECT_GT(order, 4.0) << "state " << n << ": " << coarse << " -> " << fine;
    EXPECT_LT(order, 5.5) << "state " << n << ": " << coarse << " -> " << fine;
  }
}

}  // namespace
}  // namespace handy
