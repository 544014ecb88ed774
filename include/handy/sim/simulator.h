// Fixed-step closed-loop simulation (docs/conventions.md section 4): at t_k the controller is
// evaluated on the sampled state and held over the step (zero-order hold); the plant advances
// by RK4; the controller's integral state by forward Euler. Numerical trouble (a non-finite
// value, the Euler-angle singularity, a diverging state) stops the run with a status and a
// message saying what and when. Step() and Run() neither allocate (once the recorder is
// reserved) nor throw.
//
// Beyond the perfect world (all off by default, and then every run is what it was without
// them, bit for bit): the plant's own vehicle apart from the controller's model, the thrusters'
// response and failures (sim/plant.h), sensor noise and delay (sim/sensors.h), and a control
// period of several plant steps (control_every), over which the controller's output is held.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "handy/control/controller.h"
#include "handy/model/vehicle_model.h"
#include "handy/sim/plant.h"
#include "handy/sim/sensors.h"
#include "handy/trajectory/trajectory.h"

namespace handy {

struct SimulationConfig {
  double dt = 0.01;                       ///< [s] the plant's step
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
  /// The controller runs every `control_every` plant steps (>= 1) and its output is held in
  /// between; its integral state advances by control_every * dt.
  int control_every = 1;
  /// What the controller is given instead of the true state (noise, delay in control periods).
  SensorConfig sensors;
  /// Thrusters failed at a time, known to the plant only.
  std::vector<ThrusterFault> faults;
  /// The plant's own vehicle; null: the plant is the `model` given to the Simulator, the
  /// controller's (which then applies the controller's wrench B u while the thrusters exert their
  /// commands, as before the plant could differ).
  std::shared_ptr<const VehicleModel> plant;
  /// How the plant integrates its attitude: Euler angles (stops at |pitch| > max_pitch, J2's
  /// singularity), or a unit quaternion (stops there only when the controller itself uses J2,
  /// Controller::uses_euler_rates()).
  PlantAttitude attitude = PlantAttitude::kEuler;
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
  Vector6 eta, nu;        ///< true state at t
  Reference ref;          ///< reference at t
  Vector6 eta_E;          ///< pose of E at t (eq. 5) of the true state: position of E in NED
  Vector6 error;          ///< eta_d - eta_E of the true state, angles wrapped, not masked
  ControlOutput control;  ///< the controller's output held over [t, t+dt) (u: the commands)
  ThrustVector force;     ///< [N] the forces the plant's thrusters exert at t
  /// What the controller was given, held with its output (sensing on; zero otherwise).
  Vector6 eta_measured = Vector6::Zero(), nu_measured = Vector6::Zero();
  /// The quaternion plant's attitude at t [eta, eps1, eps2, eps3] (zero with the Euler plant).
  Vector4 quaternion = Vector4::Zero();
};

/// True when every number of the sample is finite (a failed run's log ends at its last such
/// sample: its files hold no NaN or inf).
bool IsFinite(const Sample& s) noexcept;

/// Receives the samples of Simulator::Run as the run makes them, instead of a vector of every
/// sample (a long run's timeseries written as it goes, in constant memory). Put is called in
/// the order t_0, t_1, ..., with the same samples Run would append to its log; it must not
/// throw (a writer records its error and reports it after the run).
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void Put(const Sample& sample) noexcept = 0;
};

class Simulator {
 public:
  /// `model` is the controller's vehicle and the plant's unless config.plant gives the plant
  /// its own (the controller keeps its model either way; model must outlive the Simulator).
  /// Throws ConfigError keyed by SimulationConfig's field ("dt", "eta0", "nu0", "control_every",
  /// "sensors.noise.eta[i]", "faults[i].thruster", ...) on a bad configuration (dt <= 0,
  /// non-finite initial state, pitch beyond the Euler limit, control_every < 1, a bad fault, a
  /// negative sigma, ...).
  Simulator(const VehicleModel& model, Controller& controller, const Trajectory& trajectory,
            const SimulationConfig& config);

  /// Number of steps of a full run: ceil(duration / dt) (tolerant to rounding).
  long num_steps() const noexcept { return num_steps_; }
  double duration() const noexcept { return duration_; }

  /// Resets state, thrusters, sensors and controller to the initial conditions.
  void Reset() noexcept;
  /// One plant step: the controller at t_k (every control_every steps, else its output held),
  /// RK4 over [t_k, t_k + dt]. Fills *sample with the values at t_k.
  SimulationStatus Step(Sample* sample) noexcept;
  /// Runs to the end. If `log` is non-null it receives num_steps()+1 samples (the last one is
  /// the final state, with the control evaluated there but not applied); reserve it first to
  /// avoid allocation. A run that fails ends its log with the step that failed (its control
  /// applied over it), unless that sample holds a non-finite number (a NaN thrust or wrench):
  /// then the log ends one sample before. `progress` (may be null) is called about every 1% of the
  /// run. When `stop` (may be null) is set, the run stops at the next step boundary: kInterrupted,
  /// with the time in message() ("t = 1.000 s: interrupted").
  SimulationStatus Run(std::vector<Sample>* log, void (*progress)(double fraction, void*) = nullptr,
                       void* progress_data = nullptr, const std::atomic<bool>* stop = nullptr);
  /// Run, with each sample given to `sink` as it is made (the same samples, in the same order,
  /// as the log above receives). Neither the run nor its steps allocate; the sink may.
  SimulationStatus Run(SampleSink& sink, void (*progress)(double fraction, void*) = nullptr,
                       void* progress_data = nullptr, const std::atomic<bool>* stop = nullptr);

  double time() const noexcept { return t_; }
  /// [m] The point whose errors Sample::error holds (the config's, else the controller's).
  const Vector3& tracking_point() const noexcept { return tracking_point_; }
  long step_index() const noexcept { return k_; }
  const Vector12& state() const noexcept { return plant_.state(); }
  const Plant& plant() const noexcept { return plant_; }
  /// The controller is not given the true state (noise or delay).
  bool sensing() const noexcept { return sensing_; }
  /// What went wrong, when the status is not kRunning/kFinished (e.g. "t = 12.340 s: w is nan").
  const std::string& message() const noexcept { return message_; }

 private:
  /// Samples (through the sensors when sensing: they replace in's state and trig) and runs the
  /// controller on *in at t_k into s->control; false (message set) on a non-finite thrust.
  bool Control(const EulerTrig& c, ControlInput* in, Sample* s, double dt) noexcept;
  /// kRunning, or the status and message of the state's trouble at t (Failure).
  SimulationStatus Check(double t) noexcept;
  /// The first trouble of the state at t: non-finite, the pitch limit, a bound.
  [[gnu::cold, gnu::noinline]] SimulationStatus Failure(double t) noexcept;
  /// Run's loop: put(sample) for each sample kept (only when `keep`).
  template <class Put>
  SimulationStatus RunWith(bool keep, Put put, void (*progress)(double, void*), void* progress_data,
                           const std::atomic<bool>* stop);

  Controller& controller_;
  const Trajectory& trajectory_;
  SimulationConfig config_;
  Plant plant_;
  Sensors sensors_;
  bool sensing_ = false;
  bool quaternion_ = false;  // the quaternion plant: Sample::quaternion is filled
  bool check_pitch_ =
      true;  // stop at |pitch| > max_pitch (the Euler plant, or J2 in the controller)
  double duration_ = 0.0;
  long num_steps_ = 0;
  long k_ = 0;
  double t_ = 0.0;
  double control_dt_ = 0.0;  // [s] the control period, control_every * dt
  int until_control_ = 0;    // plant steps before the controller runs again
  ControlOutput held_;       // the output held between control instants (control_every > 1)
  Measurement measured_;     // what the controller was given last
  Vector3 tracking_point_ = Vector3::Zero();
  std::string message_;
};

}  // namespace handy
