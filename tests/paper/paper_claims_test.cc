// The paper's closed-loop claims (sections 3.2, 4.1, 5.1) on the RSM model, through the core
// directly: both Handy solutions track the seabed scan with E; H_r pays in yaw, H_p in roll;
// without H the lateral error is never corrected (parallel convergence, Fig. 6); with H it is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "handy/common/angles.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::PeakAbs;
using testing::PeakError;

/// The paper task with Table 1's controller and the given compensation.
testing::TaskResult RunPaperTask(const DofMask& freed) {
  HandyController controller(testing::RsmModel(), testing::PaperControllerParams(freed));
  std::vector<Sample> log;
  const testing::TaskResult r =
      testing::RunPaperTask(controller, *testing::PaperScan(), Vector3::Zero(), &log);
  EXPECT_EQ(r.status, SimulationStatus::kFinished) << r.message;
  EXPECT_EQ(log.size(), 15771u);
  return r;
}

TEST(PaperClaims, BothSolutionsTrackTheSeabedScan) {
  const testing::TaskResult hp = RunPaperTask(testing::RollCompensation());
  const testing::TaskResult hr = RunPaperTask(testing::YawCompensation());
  for (const auto& [name, p] : {std::pair{"H_p", hp}, std::pair{"H_r", hr}}) {
    std::printf(
        "%s: peak |e_x| %.4f m, |e_y| %.4f m, |e_z| %.4f m, |e_psi| %.2f deg, "
        "|phi| %.2f deg, |theta| %.2f deg, |u| %.2f N\n",
        name, p.max_e[0], p.max_e[1], p.max_e[2], p.max_e_psi_deg, p.max_roll_deg, p.max_pitch_deg,
        p.peak_thrust);
    // E stays within 5 cm of the reference in x, y and z (section 5.1).
    EXPECT_LT(p.max_e[0], 0.05) << name;
    EXPECT_LT(p.max_e[1], 0.05) << name;
    EXPECT_LT(p.max_e[2], 0.05) << name;
  }
  // H_r gives up yaw to make sway: its yaw error is much larger than H_p's (Fig. 7) ...
  EXPECT_GT(hr.max_e_psi_deg, 2.0 * hp.max_e_psi_deg);
  // ... while H_p rolls into the turns and H_r stays upright.
  EXPECT_GT(hp.max_roll_deg, 5.0);
  EXPECT_LT(hr.max_roll_deg, 3.0);
}

/// The Fig. 6 set-up: straight rail of 20 m along +x, E started `offset` to starboard, 60 s.
testing::ClosedLoopRun RunParallel(const DofMask& freed, double offset) {
  const auto model = testing::RsmModel();
  const auto line = MakeStraightLine(StraightLineParams{});
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, offset, 2.0));
  sc.duration = 60.0;
  return testing::RunHandy(model, testing::PaperControllerParams(freed), *line, sc);
}

TEST(PaperClaims, WithoutHTheLateralErrorIsNeverCorrected) {
  const testing::ClosedLoopRun run = RunParallel(testing::NoCompensation(), 0.5);
  ASSERT_EQ(run.status, SimulationStatus::kFinished) << run.message;
  double min_ey = 1e300;
  for (const Sample& s : run.log) min_ey = std::min(min_ey, std::abs(s.error(1)));
  const Sample& last = run.log.back();
  std::printf("no H: min |e_y| %.4f m; final |e_x| %.2e m, |e_z| %.2e m\n", min_ey,
              std::abs(last.error(0)), std::abs(last.error(2)));
  EXPECT_GT(min_ey, 0.45);  // parallel convergence (section 3.2)
  EXPECT_LT(std::abs(last.error(0)), 0.01);
  EXPECT_LT(std::abs(last.error(2)), 0.01);
}

TEST(PaperClaims, WithHTheLateralErrorConverges) {
  for (const auto& [name, freed] : {std::pair{"H_p", testing::RollCompensation()},
                                    std::pair{"H_r", testing::YawCompensation()}}) {
    const testing::ClosedLoopRun run = RunParallel(freed, 0.1);
    ASSERT_EQ(run.status, SimulationStatus::kFinished) << name << ": " << run.message;
    double settled = -1.0;  // last time |e_y| >= 1 cm
    for (const Sample& s : run.log)
      if (std::abs(s.error(1)) >= 0.01) settled = s.t;
    std::printf(
        "%s from 0.1 m: |e_y| < 1 cm from t = %.2f s on; peak |phi| %.1f deg, "
        "peak |e_psi| %.1f deg, peak |u| %.1f N\n",
        name, settled, Deg(PeakAbs(run.log, [](const Sample& s) { return s.eta(3); })),
        Deg(PeakError(run.log, 5)),
        PeakAbs(run.log, [](const Sample& s) { return s.control.u.cwiseAbs().maxCoeff(); }));
    EXPECT_LT(settled, 30.0) << name;
    EXPECT_LT(PeakError(run.log, 1, 30.0), 0.01) << name;
  }
}

}  // namespace
}  // namespace handy
