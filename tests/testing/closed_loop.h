// Closed-loop helpers for the core tests: the paper task (docs/conventions.md section 4) run
// through the core directly (no file loader), and peak values over a recorded log.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "handy/control/handy_controller.h"
#include "handy/sim/simulator.h"
#include "handy/trajectory/trajectory.h"
#include "testing/fixtures.h"

namespace handy::testing {

/// A mask with the given DOFs set (0-based: 3 = roll, 5 = yaw).
inline DofMask Freed(std::initializer_list<int> dofs) {
  DofMask m = DofMask::Zero();
  for (int i : dofs) m(i) = 1.0;
  return m;
}
inline DofMask NoCompensation() { return DofMask::Zero(); }
/// H_p: roll compensates sway; H_r: yaw compensates sway (paper eq. 22).
inline DofMask RollCompensation() { return Freed({3}); }
inline DofMask YawCompensation() { return Freed({5}); }

/// Table 1's controller (E = [0.2, 0, 0.2], K = Kp = 8, Ki = 2) with the given freed rotations.
inline HandyControllerParams PaperControllerParams(const DofMask& freed) {
  HandyControllerParams p;
  p.freed_rotations = freed;
  return p;
}

/// The paper's seabed scan (3 rails of 10 m, turns of 1.5 m, first to starboard, 0.25 m/s, 2 m).
inline std::unique_ptr<PathTrajectory> PaperScan() { return MakeSeabedScan(SeabedScanParams{}); }

/// The paper task's start: E on `p_E`, level, nu = [U, 0, 0, 0, 0, 0].
inline SimulationConfig PaperStart(const Vector3& p_E = Vector3(0.0, 0.0, 2.0), double dt = 0.01) {
  SimulationConfig sc;
  sc.dt = dt;
  // E of Table 1; the logged errors are those of the controller's tracking point.
  sc.eta0 = BodyPoseFromTrackingPoint(p_E, Vector3::Zero(), Vector3(0.2, 0.0, 0.2));
  sc.nu0 << 0.25, 0, 0, 0, 0, 0;
  return sc;
}

struct ClosedLoopRun {
  SimulationStatus status = SimulationStatus::kRunning;
  std::string message;
  std::vector<Sample> log;
};

/// Runs model + Handy controller + trajectory to the end and returns the whole log.
inline ClosedLoopRun RunHandy(const std::shared_ptr<const VehicleModel>& model,
                              const HandyControllerParams& params, const Trajectory& trajectory,
                              const SimulationConfig& config) {
  HandyController controller(model, params);
  Simulator sim(*model, controller, trajectory, config);
  ClosedLoopRun run;
  run.log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  run.status = sim.Run(&run.log);
  run.message = sim.message();
  return run;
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

/// The times at which the paper scan's yaw-rate reference jumps (rail/turn junctions) [s].
inline std::vector<double> PaperScanJunctions() {
  const double rail = 10.0 / 0.25, turn = kPi * 1.5 / 0.25;
  return {rail, rail + turn, 2 * rail + turn, 2 * rail + 2 * turn};
}

}  // namespace handy::testing
