// The one paper-task harness of the tests: the project's instance of the paper's seabed-scanning
// task (docs/conventions.md section 4) and closed-loop runs of any controller on it, through the
// core directly (no file loader), with the peak values the tests and docs/baselines.md compare.
//
//   const auto scan = testing::PaperScan();
//   HandyController c(testing::RsmModel(),
//   testing::PaperControllerParams(testing::YawCompensation())); const testing::ClosedLoopRun run =
//   testing::RunClosedLoop(*model, c, *scan, testing::PaperStart()); const testing::TaskResult r =
//   testing::RunPaperTask(c, *scan);  // the same, summarised
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "handy/common/angles.h"
#include "handy/control/controller.h"
#include "handy/control/handy_controller.h"
#include "handy/sim/simulator.h"
#include "handy/trajectory/trajectory.h"
#include "testing/fixtures.h"

namespace handy::testing {

/// E of Table 1 [m], body frame.
inline const Vector3 kPaperE(0.2, 0.0, 0.2);

/// H_p: roll compensates sway; H_r: yaw compensates sway (paper eq. 22); none: Fig. 6.
inline DofMask NoCompensation() { return DofMask::Zero(); }
inline DofMask RollCompensation() { return Mask({kRoll}); }
inline DofMask YawCompensation() { return Mask({kYaw}); }

/// Table 1's controller (E = [0.2, 0, 0.2], K = Kp = 8, Ki = 2) with the given freed rotations.
inline HandyControllerParams PaperControllerParams(const DofMask& freed) {
  HandyControllerParams p;
  p.freed_rotations = freed;
  return p;
}

/// The paper's seabed scan (3 rails of 10 m, turns of 1.5 m, first to starboard, 0.25 m/s, 2 m
/// deep; 157.70 s).
inline std::shared_ptr<PathTrajectory> PaperScan() {
  return std::shared_ptr<PathTrajectory>(MakeSeabedScan(SeabedScanParams{}).release());
}

/// The times at which the paper scan's yaw-rate reference jumps (rail/turn junctions) [s].
inline std::vector<double> PaperScanJunctions() {
  const double rail = 10.0 / 0.25, turn = kPi * 1.5 / 0.25;
  return {rail, rail + turn, 2 * rail + turn, 2 * rail + 2 * turn};
}

/// The paper task's start: E (Table 1's) on `p_E` with heading `yaw`, level,
/// nu = [U, 0, 0, 0, 0, 0] with U = 0.25 m/s.
inline SimulationConfig PaperStart(const Vector3& p_E = Vector3(0.0, 0.0, 2.0), double dt = 0.01,
                                   double yaw = 0.0) {
  SimulationConfig sc;
  sc.dt = dt;
  sc.eta0 = BodyPoseFromTrackingPoint(p_E, Vector3(0.0, 0.0, yaw), kPaperE);
  sc.nu0 << 0.25, 0, 0, 0, 0, 0;
  return sc;
}

struct ClosedLoopRun {
  SimulationStatus status = SimulationStatus::kRunning;
  std::string message;
  std::vector<Sample> log;  ///< num_steps() + 1 samples when the run finished
};

/// Runs model + controller + trajectory to the end and returns the whole log.
inline ClosedLoopRun RunClosedLoop(const VehicleModel& model, Controller& controller,
                                   const Trajectory& trajectory, const SimulationConfig& config) {
  Simulator sim(model, controller, trajectory, config);
  ClosedLoopRun run;
  run.log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  run.status = sim.Run(&run.log);
  run.message = sim.message();
  return run;
}

/// The same with a Handy controller built from `params`.
inline ClosedLoopRun RunHandy(const std::shared_ptr<const VehicleModel>& model,
                              const HandyControllerParams& params, const Trajectory& trajectory,
                              const SimulationConfig& config) {
  HandyController controller(model, params);
  return RunClosedLoop(*model, controller, trajectory, config);
}

/// Peak of |f(sample)| over the log entries with t in [t0, t1].
template <class F>
double PeakAbs(const std::vector<Sample>& log, F f, double t0 = -1e300, double t1 = 1e300) {
  double peak = 0.0;
  for (const Sample& s : log) {
    if (s.t >= t0 && s.t <= t1) peak = std::max(peak, std::abs(f(s)));
  }
  return peak;
}
/// Peak of |error(i)| (e = eta_d - eta_E, angles wrapped) over [t0, t1].
inline double PeakError(const std::vector<Sample>& log, int i, double t0 = -1e300,
                        double t1 = 1e300) {
  return PeakAbs(
      log, [i](const Sample& s) { return s.error(i); }, t0, t1);
}

/// A paper-task run reduced to the numbers the tests compare.
struct TaskResult {
  SimulationStatus status = SimulationStatus::kRunning;
  std::string message;
  double max_e[3] = {0, 0, 0};       ///< [m] peak |e_x|, |e_y|, |e_z| over the whole run
  double max_e_psi_deg = 0.0;        ///< peak |e_psi| over the run
  double max_e_psi_turns_deg = 0.0;  ///< peak |e_psi| while the reference is on a turn
  double max_roll_deg = 0.0, max_pitch_deg = 0.0;
  double peak_thrust = 0.0;  ///< [N] max |u_k| over the applied controls
  double effort = 0.0;       ///< [N^2 s] integral of the sum of squared thrusts
  /// [m] peak error norm of E over the last 5 s of each rail after the first (index 0: rail 2).
  std::vector<double> rail_end_error;
};

/// The numbers of a recorded run on a path trajectory.
inline TaskResult SummarizeTask(const ClosedLoopRun& run, const PathTrajectory& traj, double dt) {
  TaskResult r;
  r.status = run.status;
  r.message = run.message;
  const auto& segs = traj.path().segments();
  std::vector<double>
      rail_end;  // end times of the rails (segments that do not turn) after the first
  for (size_t i = 1; i < segs.size(); ++i) {
    if (!segs[i].Turns()) {
      rail_end.push_back((segs[i].s_begin + segs[i].length) / traj.time_law().speed);
    }
  }
  r.rail_end_error.assign(rail_end.size(), 0.0);
  const std::vector<Sample>& log = run.log;
  for (size_t k = 0; k < log.size(); ++k) {
    const Sample& s = log[k];
    for (int i = 0; i < 3; ++i) r.max_e[i] = std::max(r.max_e[i], std::abs(s.error(i)));
    const double epsi = std::abs(Deg(s.error(5)));
    r.max_e_psi_deg = std::max(r.max_e_psi_deg, epsi);
    if (segs[static_cast<size_t>(s.ref.segment)].Turns()) {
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
  return r;
}

/// Runs the task on RSM from the paper's start (E on the first point, level, nu = [U,0,...])
/// with a constant NED current, logging the errors of Table 1's E.
inline TaskResult RunPaperTask(Controller& controller, const PathTrajectory& traj,
                               const Vector3& current_ned = Vector3::Zero(),
                               std::vector<Sample>* log_out = nullptr) {
  static const auto model = RsmModel();
  const Reference r0 = traj.Evaluate(0.0);
  SimulationConfig sc = PaperStart(Vector3(r0.eta.x(), r0.eta.y(), traj.depth()), 0.01, r0.eta(5));
  sc.nu0(0) = traj.time_law().speed;
  sc.current_ned = current_ned;
  sc.tracking_point = kPaperE;
  ClosedLoopRun run = RunClosedLoop(*model, controller, traj, sc);
  TaskResult r = SummarizeTask(run, traj, sc.dt);
  if (log_out) *log_out = std::move(run.log);
  return r;
}

}  // namespace handy::testing
