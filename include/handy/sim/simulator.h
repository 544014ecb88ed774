// Fixed-step closed-loop simulation (docs/conventions.md section 4): at t_k the controller is
// evaluated on the sampled state and held over the step (zero-order hold); the plant advances
// by RK4; the controller's integral state by forward Euler. Numerical trouble (a non-finite
// value, the Euler-angle singularity, a diverging state) stops the run with a status and a
// message saying what and when. Step() and Run() neither allocate (once the recorder is
// reserved) nor throw.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "handy/control/controller.h"
#include "handy/model/vehicle_model.h"
#include "handy/trajectory/trajectory.h"

namespace handy {

struct SimulationConfig {
  double dt = 0.01;                       ///< [s]
  double duration = 0.0;                  ///< [s] <= 0: the trajectory's own duration
  Vector3 current_ned = Vector3::Zero();  ///< [m/s] constant current (NED)
  Vector6 eta0 = Vector6::Zero();         ///< initial pose of the body origin
  Vector6 nu0 = Vector6::Zero();          ///< initial body velocity
  /// [m] E, the point whose errors are logged; unset: the controller's tracking_point().
  std::optional<Vector3> tracking_point;
  /// Stop when |position| or |velocity| exceeds these (a diverging state).
  double max_position = 1e4;  ///< [m]
  double max_velocity = 1e3;  ///< [m/s or rad/s]
  double max_pitch = 1.5533;  ///< [rad] 89 deg: J2 singular at ±90 deg
  /// Most steps a run may take (ceil(duration / dt)); more is a ConfigError at simulation.dt
  /// before anything runs (dt = 1e-300 would otherwise overflow the step count).
  long max_steps = 1000000000;
};

/// kInterrupted: Run's stop flag was set (SIGINT/SIGTERM, handy/io/interrupt.h), the run stopped
/// at a step boundary.
enum class SimulationStatus {
  kRunning,
  kFinished,
  kNonFinite,
  kSingularAttitude,
  kDiverged,
  kInterrupted
};

/// One logged instant.
struct Sample {
  double t = 0.0;
  Vector6 eta, nu;        ///< state at t
  Reference ref;          ///< reference at t
  Vector6 eta_E;          ///< pose of E at t (eq. 5): position of E in NED, the attitude
  Vector6 error;          ///< eta_d - eta_E, angles wrapped, not masked
  ControlOutput control;  ///< control computed at t (held over [t, t+dt))
};

class Simulator {
 public:
  /// Throws ConfigError keyed by SimulationConfig's field ("dt", "eta0", "nu0", ...) on a bad
  /// configuration (dt <= 0, non-finite initial state, pitch beyond the Euler limit, ...).
  Simulator(const VehicleModel& model, Controller& controller, const Trajectory& trajectory,
            const SimulationConfig& config);

  /// Number of steps of a full run: ceil(duration / dt) (tolerant to rounding).
  long num_steps() const noexcept { return num_steps_; }
  double duration() const noexcept { return duration_; }

  /// Resets state and controller to the initial conditions.
  void Reset() noexcept;
  /// One step: control at t_k, RK4 over [t_k, t_k + dt]. Fills *sample with the values at t_k.
  SimulationStatus Step(Sample* sample) noexcept;
  /// Runs to the end. If `log` is non-null it receives num_steps()+1 samples (the last one is
  /// the final state, with the control evaluated there but not applied); reserve it first to
  /// avoid allocation. `progress` (may be null) is called about every 1% of the run. When
  /// `stop` (may be null) is set, the run stops at the next step boundary: kInterrupted, with
  /// the time in message() ("t = 1.000 s: interrupted").
  SimulationStatus Run(std::vector<Sample>* log, void (*progress)(double fraction, void*) = nullptr,
                       void* progress_data = nullptr, const std::atomic<bool>* stop = nullptr);

  double time() const noexcept { return t_; }
  /// [m] The point whose errors Sample::error holds (the config's, else the controller's).
  const Vector3& tracking_point() const noexcept { return tracking_point_; }
  long step_index() const noexcept { return k_; }
  const Vector12& state() const noexcept { return x_; }
  /// What went wrong, when the status is not kRunning/kFinished (e.g. "t = 12.340 s: w is nan").
  const std::string& message() const noexcept { return message_; }

 private:
  SimulationStatus Check(double t) noexcept;

  const VehicleModel& model_;
  Controller& controller_;
  const Trajectory& trajectory_;
  SimulationConfig config_;
  double duration_ = 0.0;
  long num_steps_ = 0;
  long k_ = 0;
  double t_ = 0.0;
  Vector12 x_ = Vector12::Zero();
  Vector3 tracking_point_ = Vector3::Zero();
  std::string message_;
};

}  // namespace handy
