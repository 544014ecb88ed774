// The paper's seabed-scanning task (docs/conventions.md section 4) run in closed loop with any
// controller, reduced to the numbers the baseline tests and docs/baselines.md compare.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "handy/common/angles.h"
#include "handy/control/controller.h"
#include "handy/sim/simulator.h"
#include "handy/trajectory/trajectory.h"
#include "testing/fixtures.h"

namespace handy::baselines_test {

using testing::RsmModel;

inline const Vector3 kPaperE(0.2, 0.0, 0.2);

/// The project's task: 3 rails of 10 m, turns of 1.5 m, 2 m deep, 0.25 m/s (157.70 s).
inline std::shared_ptr<PathTrajectory> BaselineScan() {
  return std::shared_ptr<PathTrajectory>(MakeSeabedScan(SeabedScanParams{}).release());
}

struct TaskResult {
  SimulationStatus status = SimulationStatus::kRunning;
  double max_e[3] = {0, 0, 0};       ///< [m] peak |e_x|, |e_y|, |e_z| over the whole run
  double max_e_psi_deg = 0.0;        ///< peak |e_psi| over the run
  double max_e_psi_turns_deg = 0.0;  ///< peak |e_psi| while the reference is on a turn
  double max_roll_deg = 0.0, max_pitch_deg = 0.0;
  double peak_thrust = 0.0;  ///< [N] max |u_k| over the run
  double effort = 0.0;       ///< [N^2 s] integral of the sum of squared thrusts
  /// [m] peak horizontal+vertical error norm of E over the last 5 s of each rail after the
  /// first (index 0: rail 2, ...).
  std::vector<double> rail_end_error;
};

/// Runs the task from the paper's start (E on the first point, level, nu = [U,0,...]) with a
/// constant NED current.
inline TaskResult RunPaperTask(Controller& controller, const PathTrajectory& traj,
                               const Vector3& current_ned = Vector3::Zero(),
                               std::vector<Sample>* log_out = nullptr) {
  static const auto model = RsmModel();
  SimulationConfig sc;
  sc.eta0 = BodyPoseFromTrackingPoint(
      Vector3(traj.Evaluate(0.0).eta.x(), traj.Evaluate(0.0).eta.y(), traj.depth()),
      Vector3(0, 0, traj.Evaluate(0.0).eta(5)), kPaperE);
  sc.nu0 << traj.time_law().speed, 0, 0, 0, 0, 0;
  sc.current_ned = current_ned;
  sc.tracking_point = kPaperE;
  Simulator sim(*model, controller, traj, sc);
  std::vector<Sample> log;
  log.reserve(static_cast<size_t>(sim.num_steps()) + 2);
  TaskResult r;
  r.status = sim.Run(&log);
  const double dt = sc.dt;
  const auto& segs = traj.path().segments();
  // End times of the rails (even segment indices) after the first.
  std::vector<double> rail_end;
  for (size_t i = 2; i < segs.size(); i += 2) {
    rail_end.push_back((segs[i].s_begin + segs[i].length) / traj.time_law().speed);
  }
  r.rail_end_error.assign(rail_end.size(), 0.0);
  for (size_t k = 0; k < log.size(); ++k) {
    const Sample& s = log[k];
    for (int i = 0; i < 3; ++i) r.max_e[i] = std::max(r.max_e[i], std::abs(s.error(i)));
    const double epsi = std::abs(Deg(s.error(5)));
    r.max_e_psi_deg = std::max(r.max_e_psi_deg, epsi);
    if (segs[static_cast<size_t>(s.ref.segment)].curvature != 0.0) {
      r.max_e_psi_turns_deg = std::max(r.max_e_psi_turns_deg, epsi);
    }
    r.max_roll_deg = std::max(r.max_roll_deg, std::abs(Deg(s.eta(3))));
    r.max_pitch_deg = std::max(r.max_pitch_deg, std::abs(Deg(s.eta(4))));
    if (k + 1 < log.size()) {  // the last sample's control is not applied
      r.peak_thrust = std::max(r.peak_thrust, s.control.u.cwiseAbs().maxCoeff());
      r.effort += dt * s.control.u.squaredNorm();
    }
    for (size_t j = 0; j < rail_end.size(); ++j) {
      if (s.t >= rail_end[j] - 5.0 && s.t <= rail_end[j]) {
        r.rail_end_error[j] = std::max(r.rail_end_error[j], s.error.head<3>().norm());
      }
    }
  }
  if (log_out) *log_out = std::move(log);
  return r;
}

}  // namespace handy::baselines_test
