#include "handy/sim/simulator.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/common/field.h"
#include "handy/guidance/kinematic_guidance.h"
#include "handy/kinematics/kinematics.h"

namespace handy {
namespace {
constexpr const char* kStateNames[12] = {"x", "y", "z", "phi", "theta", "psi",
                                         "u", "v", "w", "p",   "q",     "r"};

/// The controller on the measurement m. Without a delay the measured attitude is the true one
/// eta2 plus its noise d, and the trig of eta2 + d comes from the true one's c by the
/// angle-addition formulas (ShiftedEulerTrig, kinematics.h) instead of three more sincos; with a
/// delay the controller computes it from the angles it is given.
void ControlOnMeasurement(Controller& controller, const Measurement& m, int delay,
                          const EulerTrig& c, const Vector6& eta, ControlInput* in, double dt,
                          ControlOutput* out) noexcept {
  in->eta = m.eta;
  in->nu = m.nu;
  if (delay != 0) return controller.Step(*in, dt, out);
  const Vector3 eta2 = eta.tail<3>();
  const EulerTrig trig = ShiftedEulerTrig(c, eta2, Vector3(m.eta.tail<3>() - eta2));
  in->trig = &trig;
  controller.Step(*in, dt, out);
}

}  // namespace

Simulator::Simulator(const VehicleModel& model, Controller& controller,
                     const Trajectory& trajectory, const SimulationConfig& config)
    : controller_(controller),
      trajectory_(trajectory),
      config_(config),
      plant_(config.plant ? *config.plant : model, config.faults,
             config.dt > 0.0 && std::isfinite(config.dt) ? config.dt : 1.0,  // dt checked below
             config.plant != nullptr, config.attitude),
      sensors_(config.sensors) {
  quaternion_ = config_.attitude == PlantAttitude::kQuaternion;
  check_pitch_ = !quaternion_ || controller_.uses_euler_rates();
  RequireNumber("dt", config_.dt, Positive("s"));
  if (std::isnan(config_.duration) || std::isinf(config_.duration)) {
    throw ConfigError("duration", "expected a finite duration [s]");
  }
  if (config_.control_every < 1) {
    throw ConfigError(
        "control_every",
        fmt::format("expected a whole number of plant steps >= 1, got {}", config_.control_every));
  }
  if (!config_.eta0.allFinite()) throw ConfigError("eta0", "the initial pose is not finite");
  if (check_pitch_ && std::abs(config_.eta0(kPitch)) > config_.max_pitch) {  // J2 (eq. 2c)
    throw ConfigError("eta0", fmt::format("the initial pitch ({:.2f} deg) is beyond the "
                                          "Euler-angle limit of ±{:.1f} deg (J2 of eq. 2c is "
                                          "singular at ±90 deg)",
                                          Deg(config_.eta0(kPitch)), Deg(config_.max_pitch)));
  }
  if (!config_.nu0.allFinite()) throw ConfigError("nu0", "the initial velocity is not finite");
  if (!config_.current_ned.allFinite())
    throw ConfigError("current_ned", "the current is not finite");
  tracking_point_ = config_.tracking_point.value_or(controller_.tracking_point());
  if (!tracking_point_.allFinite())
    throw ConfigError("tracking_point", "expected finite coordinates [m]");
  duration_ = config_.duration > 0.0 ? config_.duration : trajectory_.duration();
  if (!(duration_ > 0.0) || !std::isfinite(duration_)) {
    throw ConfigError("duration", "expected a finite duration > 0 [s]");
  }
  if (config_.dt > duration_) {  // one step of dt would run past the end
    throw ConfigError("dt", fmt::format("expected a time step <= the duration ({} s), got {} s",
                                        duration_, config_.dt));
  }
  // The step count in double first: a tiny dt must not overflow the conversion to long.
  const double steps = std::ceil(duration_ / config_.dt - 1e-9);
  if (!(steps <= static_cast<double>(config_.max_steps))) {
    throw ConfigError("dt",
                      fmt::format("the run would take {:.3g} steps (duration {} s / dt {} s), "
                                  "more than the limit of {} steps; expected a larger time "
                                  "step or a shorter duration",
                                  steps, duration_, config_.dt, config_.max_steps));
  }
  num_steps_ = static_cast<long>(steps);
  if (num_steps_ < 1) throw ConfigError("duration", "the run has no step");
  sensing_ = config_.sensors.enabled();
  control_dt_ = config_.control_every * config_.dt;
  Reset();
}

void Simulator::Reset() noexcept {
  plant_.Reset(config_.eta0, config_.nu0);
  sensors_.Reset();
  k_ = 0;
  t_ = 0.0;
  until_control_ = 0;
  message_.clear();
  controller_.Reset();
}

inline SimulationStatus Simulator::Check(double t) noexcept {
  const Vector12& x = plant_.state();
  // x_i * 0 is 0 for a finite x_i and NaN for inf or NaN: one vectorised sum answers allFinite
  // (whose per-entry tests cost three times the instructions), the bounds as in Failure.
  const bool finite = std::isfinite((x * 0.0).sum());
  if (finite && !(check_pitch_ && std::abs(x(4)) > config_.max_pitch) &&
      !(x.head<3>().norm() > config_.max_position) &&
      !(x.tail<6>().array().abs() > config_.max_velocity).any()) {
    return SimulationStatus::kRunning;
  }
  return Failure(t);
}

SimulationStatus Simulator::Failure(double t) noexcept {
  const Vector12& x = plant_.state();
  if (!x.allFinite()) {  // the loop names the culprit
    for (int i = 0; i < 12; ++i) {
      if (!std::isfinite(x(i))) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "t = %.3f s: the state became non-finite (%s = %g)", t,
                      kStateNames[i], x(i));
        message_ = buf;
        return SimulationStatus::kNonFinite;
      }
    }
  }
  if (check_pitch_ && std::abs(x(4)) > config_.max_pitch) {  // J2 singular at theta = ±90 deg
    char buf[192];
    if (quaternion_) {  // the plant has no singularity there; the controller's law has
      std::snprintf(buf, sizeof buf,
                    "t = %.3f s: pitch reached %.2f deg, at the singularity of the controller's "
                    "J2 (eq. 2c, theta = ±90 deg; the quaternion plant has none)",
                    t, Deg(x(4)));
    } else {
      std::snprintf(buf, sizeof buf,
                    "t = %.3f s: pitch reached %.2f deg, at the Euler-angle singularity of J2 "
                    "(eq. 2c, theta = ±90 deg)",
                    t, Deg(x(4)));
    }
    message_ = buf;
    return SimulationStatus::kSingularAttitude;
  }
  const double pos = x.head<3>().norm();
  // Some |nu_i| above the bound is the peak above it (the state is finite here); the peak's
  // index is looked for only then, for the message.
  const bool too_fast = (x.tail<6>().array().abs() > config_.max_velocity).any();
  if (pos > config_.max_position || too_fast) {
    char buf[192];
    if (too_fast) {
      Eigen::Index fastest = 0;
      x.tail<6>().cwiseAbs().maxCoeff(&fastest);
      std::snprintf(buf, sizeof buf,
                    "t = %.3f s: the state diverged (%s = %.3g, above the "
                    "bound %.3g)",
                    t, kStateNames[6 + fastest], x(6 + fastest), config_.max_velocity);
    } else {
      std::snprintf(buf, sizeof buf,
                    "t = %.3f s: the state diverged (|position| = %.3g m, "
                    "above the bound %.3g m)",
                    t, pos, config_.max_position);
    }
    message_ = buf;
    return SimulationStatus::kDiverged;
  }
  return SimulationStatus::kRunning;
}

inline bool Simulator::Control(const EulerTrig& c, ControlInput* in, Sample* s,
                               double dt) noexcept {
  if (sensing_) {  // the controller gets the measurement, delayed
    measured_ = sensors_.Measure(s->eta, s->nu);
    in->trig = nullptr;
    ControlOnMeasurement(controller_, measured_, config_.sensors.delay, c, s->eta, in, dt,
                         &s->control);
  } else {
    controller_.Step(*in, dt, &s->control);
  }
  for (Eigen::Index i = 0; i < s->control.u.size(); ++i) {
    if (!std::isfinite(s->control.u(i))) {
      char buf[128];
      std::snprintf(buf, sizeof buf,
                    "t = %.3f s: the controller returned a non-finite thrust "
                    "(thruster %ld = %g)",
                    t_, static_cast<long>(i), s->control.u(i));
      message_ = buf;
      return false;
    }
  }
  return true;
}

bool IsFinite(const Sample& s) noexcept {
  const ControlOutput& c = s.control;
  return std::isfinite(s.t) && s.eta.allFinite() && s.nu.allFinite() && s.ref.eta.allFinite() &&
         s.ref.eta_dot.allFinite() && s.ref.eta_ddot.allFinite() &&
         std::isfinite(s.ref.arc_length) && s.eta_E.allFinite() && s.error.allFinite() &&
         c.u.allFinite() && c.tau.allFinite() && c.tau_c.allFinite() && c.nu_c.allFinite() &&
         c.nu_c_dot.allFinite() && s.force.allFinite() && s.eta_measured.allFinite() &&
         s.nu_measured.allFinite() && s.quaternion.allFinite();
}

SimulationStatus Simulator::Step(Sample* s) noexcept {
  const Vector12& x = plant_.state();
  s->t = t_;
  s->eta = x.head<6>();
  s->nu = x.tail<6>();
  const EulerTrig c(s->eta.tail<3>());  // shared by the logged error, the controller and RK4
  // The controller's input, the reference evaluated into it (one copy of it less), the trig
  // shared; the sample's reference is its copy.
  ControlInput in{t_, s->eta, s->nu, trajectory_.Evaluate(t_), &c};
  s->ref = in.ref;
  s->eta_E = TrackingPointPose(s->eta, c, tracking_point_);
  s->error = TrackingErrorOf(s->ref, s->eta_E);
  // Sample and hold: the controller runs every control_every steps, over that period.
  if (until_control_ == 0) {
    if (!Control(c, &in, s, control_dt_)) return SimulationStatus::kNonFinite;
    if (config_.control_every > 1) held_ = s->control;
    until_control_ = config_.control_every;
  } else {
    s->control = held_;
  }
  --until_control_;
  if (sensing_) {
    s->eta_measured = measured_.eta;
    s->nu_measured = measured_.nu;
  }
  if (quaternion_) s->quaternion = plant_.quaternion();
  // The plant over [t_k, t_k + dt] by RK4, the commands held (zero-order hold).
  plant_.Step(c, s->control.u, s->control.tau, t_, config_.current_ned, &s->force);
  ++k_;
  t_ = static_cast<double>(k_) * config_.dt;
  const SimulationStatus st = Check(t_);
  if (st != SimulationStatus::kRunning) return st;
  return k_ >= num_steps_ ? SimulationStatus::kFinished : SimulationStatus::kRunning;
}

template <class Put>
SimulationStatus Simulator::RunWith(bool keep, Put put, void (*progress)(double, void*),
                                    void* progress_data, const std::atomic<bool>* stop) {
  Sample s;
  SimulationStatus st = SimulationStatus::kRunning;
  const long every = num_steps_ / 100 > 0 ? num_steps_ / 100 : 1;
  while (st == SimulationStatus::kRunning) {
    // A stop request (a signal) is honoured between steps, never inside one.
    if (stop && stop->load(std::memory_order_acquire)) {
      char text[64];
      std::snprintf(text, sizeof text, "t = %.3f s: interrupted", t_);
      message_ = text;
      return SimulationStatus::kInterrupted;
    }
    st = Step(&s);
    // A failing step's sample is kept when finite: it is the step that diverged, whose
    // thrust the metrics count; a NaN of the controller's is not written anywhere.
    if (keep &&
        (st == SimulationStatus::kRunning || st == SimulationStatus::kFinished || IsFinite(s))) {
      put(s);
    }
    if (progress && k_ % every == 0) progress(static_cast<double>(k_) / num_steps_, progress_data);
  }
  if (st == SimulationStatus::kFinished && keep) {
    // The final state, with the control that would be applied there (not applied).
    Sample last;
    last.t = t_;
    last.eta = plant_.state().head<6>();
    last.nu = plant_.state().tail<6>();
    last.ref = trajectory_.Evaluate(t_);
    last.eta_E = TrackingPointPose(last.eta, EulerTrig(last.eta.tail<3>()), tracking_point_);
    last.error = TrackingErrorOf(last.ref, last.eta_E);
    ControlInput in{t_, last.eta, last.nu, last.ref};
    if (sensing_) {
      const Measurement& m = sensors_.Measure(last.eta, last.nu);
      in.eta = last.eta_measured = m.eta;
      in.nu = last.nu_measured = m.nu;
    }
    controller_.Step(in, 0.0, &last.control);
    last.force = plant_.Forces(last.control.u, t_);
    if (quaternion_) last.quaternion = plant_.quaternion();
    put(last);
  }
  return st;
}

SimulationStatus Simulator::Run(std::vector<Sample>* log, void (*progress)(double, void*),
                                void* progress_data, const std::atomic<bool>* stop) {
  return RunWith(
      log != nullptr, [log](const Sample& s) { log->push_back(s); }, progress, progress_data, stop);
}

SimulationStatus Simulator::Run(SampleSink& sink, void (*progress)(double, void*),
                                void* progress_data, const std::atomic<bool>* stop) {
  return RunWith(
      true, [&sink](const Sample& s) { sink.Put(s); }, progress, progress_data, stop);
}

}  // namespace handy
