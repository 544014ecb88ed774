// The quaternion plant (simulation.attitude: quaternion, docs/plant.md) against the Euler plant it
// may replace:
//  - on the paper task with H_p, the two plants are two RK4 discretisations of one closed loop:
//    the position of E differs by O(dt^4) (observed order between 3.5 and 4.5 over dt = 0.01,
//    0.005, 0.0025) and the quaternion stays unit to 1e-12;
//  - at full thrust on the two stern thrusters RSM pitches over (surge past the Munk limit): the
//    Euler plant stops at the J2 singularity after about 4.6 s, the quaternion plant runs the
//    60 s with a finite state and a unit quaternion; a controller that uses J2 still stops
//    there, with a message naming the controller's singularity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "handy/control/controller.h"
#include "handy/control/handy_controller.h"
#include "handy/sim/simulator.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

/// Constant commands u (wrench B u, eq. 9); says whether it uses J2 as told (to test the
/// simulator's check).
class ConstantThrust final : public Controller {
 public:
  ConstantThrust(const VehicleModel& model, const ThrustVector& u, bool uses_j2)
      : u_(u), tau_(model.B() * u), uses_j2_(uses_j2) {}
  std::string_view name() const noexcept override { return "constant"; }
  void Reset() noexcept override {}
  void Step(const ControlInput&, double, ControlOutput* out) noexcept override {
    out->u = u_;
    out->tau = tau_;
    out->tau_c = tau_;
  }
  bool uses_euler_rates() const noexcept override { return uses_j2_; }

 private:
  ThrustVector u_;
  Vector6 tau_;
  bool uses_j2_;
};

double LargestNormError(const std::vector<Sample>& log) {
  double worst = 0.0;
  for (const Sample& s : log) worst = std::max(worst, std::abs(s.quaternion.norm() - 1.0));
  return worst;
}

TEST(QuaternionPlant, PaperTaskConvergesToTheEulerPlantAtFourthOrder) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  const auto run = [&](PlantAttitude attitude, double dt) {
    SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.0, 2.0), dt);
    sc.attitude = attitude;
    HandyController c(model, testing::PaperControllerParams(testing::RollCompensation()));
    testing::ClosedLoopRun r = testing::RunClosedLoop(*model, c, *scan, sc);
    EXPECT_EQ(r.status, SimulationStatus::kFinished) << r.message;
    return r;
  };
  std::vector<double> difference;
  for (const double dt : {0.01, 0.005, 0.0025}) {
    const testing::ClosedLoopRun euler = run(PlantAttitude::kEuler, dt);
    const testing::ClosedLoopRun quat = run(PlantAttitude::kQuaternion, dt);
    ASSERT_EQ(euler.log.size(), quat.log.size());
    EXPECT_LT(LargestNormError(quat.log), 1e-12) << "dt " << dt;
    double d = 0.0;
    for (size_t k = 0; k < euler.log.size(); ++k) {
      d = std::max(d, (euler.log[k].eta_E.head<3>() - quat.log[k].eta_E.head<3>()).norm());
    }
    std::printf("dt = %.4f s: largest |p_E(Euler) - p_E(quaternion)| = %.3e m\n", dt, d);
    difference.push_back(d);
  }
  for (size_t i = 0; i + 1 < difference.size(); ++i) {
    const double order = std::log2(difference[i] / difference[i + 1]);
    std::printf("observed order %.2f\n", order);
    EXPECT_GT(order, 3.5);
    EXPECT_LT(order, 4.5);
  }
}

TEST(QuaternionPlant, FullThrustPitchesOverWithoutASingularity) {
  const auto model = testing::RsmModel();
  const auto scan = testing::PaperScan();
  ThrustVector u(4);
  u << 10.0, 10.0, 0.0, 0.0;
  SimulationConfig sc = testing::PaperStart();
  sc.nu0.setZero();
  sc.duration = 60.0;
  {  // The Euler plant stops at the singularity of its own J2.
    ConstantThrust open_loop(*model, u, false);
    const testing::ClosedLoopRun euler = testing::RunClosedLoop(*model, open_loop, *scan, sc);
    EXPECT_EQ(euler.status, SimulationStatus::kSingularAttitude) << euler.message;
    EXPECT_NE(euler.message.find("Euler-angle singularity"), std::string::npos) << euler.message;
    ASSERT_FALSE(euler.log.empty());
    EXPECT_GT(euler.log.back().t, 4.0);
    EXPECT_LT(euler.log.back().t, 5.0);
  }
  sc.attitude = PlantAttitude::kQuaternion;
  {  // The quaternion plant has none: the 60 s run to the end, through pitch ±90 deg.
    ConstantThrust open_loop(*model, u, false);
    const testing::ClosedLoopRun quat = testing::RunClosedLoop(*model, open_loop, *scan, sc);
    EXPECT_EQ(quat.status, SimulationStatus::kFinished) << quat.message;
    ASSERT_EQ(quat.log.size(), 6001u);
    for (const Sample& s : quat.log) ASSERT_TRUE(IsFinite(s)) << "t = " << s.t;
    EXPECT_LT(LargestNormError(quat.log), 1e-12);
    double max_pitch = 0.0;
    for (const Sample& s : quat.log) max_pitch = std::max(max_pitch, std::abs(s.eta(4)));
    EXPECT_GT(max_pitch, Rad(89.0));  // it went through the Euler plant's limit
    // Yaw and roll stay continuous: no step jumps by more than the motion allows, except at the
    // instants pitch passes ±90 deg, where the Euler angles of one attitude turn by 180 deg.
    int flips = 0;
    for (size_t k = 1; k < quat.log.size(); ++k) {
      const double jump = std::abs(quat.log[k].eta(5) - quat.log[k - 1].eta(5));
      if (jump > 0.5) ++flips;
      EXPECT_LT(jump, kPi + 0.1);
    }
    std::printf("full thrust, quaternion plant: peak |pitch| %.3f deg, %d yaw flips\n",
                Deg(max_pitch), flips);
  }
  {  // A controller that uses J2 still stops there: its own singularity, named.
    ConstantThrust uses_j2(*model, u, true);
    const testing::ClosedLoopRun r = testing::RunClosedLoop(*model, uses_j2, *scan, sc);
    EXPECT_EQ(r.status, SimulationStatus::kSingularAttitude);
    EXPECT_NE(r.message.find("the controller's J2"), std::string::npos) << r.message;
  }
}

}  // namespace
}  // namespace handy
