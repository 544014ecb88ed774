// What eased junctions change on the paper task (docs/trajectory.md; the same runs as
// studies/paper-eased.yaml): H_p, H_r, LOS and SMC on the seabed scan with the paper's
// semicircles and with sin^2 easements of 1 m (same rails, spacing and speed). Measured: with
// semicircles the reference's yaw rate jumps at each rail/turn junction and every controller
// answers with a step of thrust (a thrust rate of 69 to 782 N/s within one step); with eased
// junctions the thrust rate stays under 2 N/s there, as it is away from them. H_p's peak thrust
// (at the first junction) falls from 8.55 N to 5.22 N and its peak yaw error from 0.44 to
// 0.20 deg; the other peaks change by less than 1.1 mm, 1.4 deg and 2 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "handy/control/handy_controller.h"
#include "handy/control/los_controller.h"
#include "handy/control/sliding_mode_controller.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::RsmModel;
using testing::RunPaperTask;
using testing::TaskResult;

constexpr double kWindow = 2.0;  // [s] either side of a rail/turn junction

std::shared_ptr<PathTrajectory> Scan(bool eased) {
  SeabedScanParams p;
  if (eased) p.junctions = Junctions::kEased;
  return std::shared_ptr<PathTrajectory>(MakeSeabedScan(p).release());
}

struct JunctionRun {
  TaskResult task;
  double peak_thrust_near = 0.0;  ///< [N] max |u_k| within kWindow of a junction
  double peak_rate_near = 0.0;    ///< [N/s] max |u_k(i+1) - u_k(i)| / dt there
  double peak_rate_away = 0.0;    ///< [N/s] the same elsewhere, after the first second
};

/// The times where a rail meets a turn (an arc or an easement), either way.
std::vector<double> RailTurnJunctions(const PathTrajectory& traj) {
  std::vector<double> t;
  const auto& segs = traj.path().segments();
  for (size_t i = 1; i < segs.size(); ++i) {
    if (segs[i - 1].Turns() != segs[i].Turns()) t.push_back(segs[i].s_begin / 0.25);
  }
  return t;
}

JunctionRun RunTask(const std::string& name, bool eased) {
  const auto traj = Scan(eased);
  std::unique_ptr<Controller> c;
  if (name == "H_p" || name == "H_r") {
    HandyControllerParams p;
    p.freed_rotations(name == "H_p" ? 3 : 5) = 1.0;
    c = std::make_unique<HandyController>(RsmModel(), p);
  } else if (name == "LOS") {
    c = std::make_unique<LosController>(RsmModel(), std::make_shared<const Path>(traj->path()),
                                        LosParams{});
  } else {
    c = std::make_unique<SlidingModeController>(RsmModel(), SmcParams{});
  }
  std::vector<Sample> log;
  JunctionRun r;
  r.task = RunPaperTask(*c, *traj, Vector3::Zero(), &log);
  const std::vector<double> tj = RailTurnJunctions(*traj);
  const auto near = [&](double t) {
    return std::any_of(tj.begin(), tj.end(), [&](double x) { return std::abs(t - x) <= kWindow; });
  };
  for (size_t k = 0; k + 1 < log.size(); ++k) {  // the last sample's control is not applied
    const Sample& s = log[k];
    if (near(s.t))
      r.peak_thrust_near = std::max(r.peak_thrust_near, s.control.u.cwiseAbs().maxCoeff());
    if (k + 2 < log.size()) {
      const double rate =
          (log[k + 1].control.u - s.control.u).cwiseAbs().maxCoeff() / (log[k + 1].t - s.t);
      if (near(s.t) || near(log[k + 1].t)) {
        r.peak_rate_near = std::max(r.peak_rate_near, rate);
      } else if (s.t > 1.0) {
        r.peak_rate_away = std::max(r.peak_rate_away, rate);
      }
    }
  }
  std::printf(
      "%-3s %-5s e_max = [%.2f %.2f %.2f] mm, e_psi %.2f deg, peak thrust %.2f N (near the "
      "junctions %.2f N), thrust rate near the junctions %.1f N/s, elsewhere %.1f N/s\n",
      name.c_str(), eased ? "eased" : "arc", 1e3 * r.task.max_e[0], 1e3 * r.task.max_e[1],
      1e3 * r.task.max_e[2], r.task.max_e_psi_deg, r.task.peak_thrust, r.peak_thrust_near,
      r.peak_rate_near, r.peak_rate_away);
  return r;
}

TEST(EasedJunctions, NoThrustStepAtTheJunctions) {
  for (const char* name : {"H_p", "H_r", "LOS", "SMC"}) {
    SCOPED_TRACE(name);
    const JunctionRun arc = RunTask(name, false), eased = RunTask(name, true);
    ASSERT_EQ(arc.task.status, SimulationStatus::kFinished);
    ASSERT_EQ(eased.task.status, SimulationStatus::kFinished);
    // Semicircles: a step of thrust (69 N/s for H_r, 782 N/s for H_p: 0.7 to 7.8 N in 0.01 s).
    EXPECT_GT(arc.peak_rate_near, 50.0);
    EXPECT_GT(arc.peak_rate_near, 20.0 * arc.peak_rate_away);
    // Eased: under 2 N/s, no more than 1.2 times what the same run needs away from them.
    EXPECT_LT(eased.peak_rate_near, 2.0);
    EXPECT_LT(eased.peak_rate_near, 1.2 * eased.peak_rate_away + 0.1);
    // The tracking of E is no worse than 1.1 mm on any axis, the yaw error lower.
    for (int i = 0; i < 3; ++i) EXPECT_LT(eased.task.max_e[i], arc.task.max_e[i] + 1.1e-3) << i;
    EXPECT_LT(eased.task.max_e_psi_deg, arc.task.max_e_psi_deg);
    // The two rails after the first, as with semicircles.
    EXPECT_EQ(eased.task.rail_end_error.size(), 2u);
    if (std::string(name) == "H_p") {
      // H_p's peak thrust is the junction's step: 8.55 N -> 5.22 N; its yaw error halves.
      EXPECT_NEAR(arc.task.peak_thrust, 8.55, 0.01);
      EXPECT_NEAR(arc.peak_thrust_near, arc.task.peak_thrust, 1e-12);
      EXPECT_NEAR(eased.task.peak_thrust, 5.22, 0.01);
      EXPECT_LT(eased.task.max_e_psi_deg, 0.5 * arc.task.max_e_psi_deg);
    } else {
      EXPECT_NEAR(eased.task.peak_thrust, arc.task.peak_thrust, 0.02 * arc.task.peak_thrust);
    }
  }
}

}  // namespace
}  // namespace handy
