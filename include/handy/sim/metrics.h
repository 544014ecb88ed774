// Summary numbers of a run (the quantities of metrics.json), from the logged samples.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "handy/sim/simulator.h"

namespace handy {

/// Errors are those of the tracking point E, e = eta_d - eta_E (angles wrapped with ssa);
/// attitudes are wrapped with ssa too, so a full roll-over shows as 180 deg, not 360.
struct Metrics {
  long steps = 0;           ///< samples.size() - 1 (samples at t_0 .. t_N)
  double sim_time_s = 0.0;  ///< [s] t of the last sample
  double max_abs_e_x_m = 0.0, max_abs_e_y_m = 0.0, max_abs_e_z_m = 0.0;  ///< [m]
  double rms_e_x_m = 0.0, rms_e_y_m = 0.0, rms_e_z_m = 0.0;              ///< [m] over all samples
  double max_abs_e_psi_deg = 0.0;                                        ///< [deg] peak yaw error
  double max_abs_phi_deg = 0.0;                                          ///< [deg] peak roll
  double max_abs_theta_deg = 0.0;                                        ///< [deg] peak pitch
  /// [N] peak |F_k| of the forces the thrusters exerted (Sample::force; the commands unless
  /// the thrusters have a response or a fault)
  double max_thruster_force_N = 0.0;
  double thrust_effort_N2s = 0.0;  ///< [N^2 s] sum over steps of dt * sum_k F_k^2
  double final_e_x_m = 0.0, final_e_y_m = 0.0, final_e_z_m = 0.0;  ///< [m] at the last sample
  double final_e_psi_deg = 0.0;                                    ///< [deg]
  double from_s = 0.0;  ///< [s] peaks, RMS and effort count the samples with t >= from_s
};

/// Where a metric is shown besides metrics.json, runs.csv and comparison.json, which carry
/// every one.
enum MetricShown : unsigned {
  kInTables = 1u,     ///< comparison.md
  kInSummaries = 2u,  ///< the summaries handy run, compare and sweep print, sweep statistics
};

/// One number of Metrics as every output names it: the list below is the one place a metric
/// is described, and the JSON, CSV and Markdown writers, the sweep statistics and the CLI
/// summaries iterate it. A new metric: its member in Metrics, its value in ComputeMetrics,
/// one line here (and its row in docs/configuration.md).
struct MetricField {
  std::string_view key;    ///< metrics.json, runs.csv, comparison.json key ("max_abs_e_x_m")
  std::string_view label;  ///< heading in tables ("peak e_x")
  std::string_view unit;   ///< unit of the tables' value ("mm")
  double scale;            ///< the tables show scale * the member (m -> mm: 1e3)
  int decimals;            ///< digits after the point in tables
  double Metrics::*member;
  unsigned shown;  ///< MetricShown flags

  double Value(const Metrics& m) const noexcept { return m.*member; }
  /// The value in the tables' unit.
  double Scaled(const Metrics& m) const noexcept { return scale * (m.*member); }
  /// "peak e_x [mm]".
  std::string Heading() const { return std::string(label) + " [" + std::string(unit) + "]"; }
};

inline constexpr MetricField kMetricFields[] = {
    {"max_abs_e_x_m", "peak e_x", "mm", 1e3, 2, &Metrics::max_abs_e_x_m, kInTables | kInSummaries},
    {"max_abs_e_y_m", "peak e_y", "mm", 1e3, 2, &Metrics::max_abs_e_y_m, kInTables | kInSummaries},
    {"max_abs_e_z_m", "peak e_z", "mm", 1e3, 2, &Metrics::max_abs_e_z_m, kInTables | kInSummaries},
    {"rms_e_x_m", "RMS e_x", "mm", 1e3, 2, &Metrics::rms_e_x_m, kInTables},
    {"rms_e_y_m", "RMS e_y", "mm", 1e3, 2, &Metrics::rms_e_y_m, kInTables},
    {"rms_e_z_m", "RMS e_z", "mm", 1e3, 2, &Metrics::rms_e_z_m, kInTables},
    {"max_abs_e_psi_deg", "peak yaw error", "deg", 1.0, 2, &Metrics::max_abs_e_psi_deg,
     kInTables | kInSummaries},
    {"max_abs_phi_deg", "peak roll", "deg", 1.0, 2, &Metrics::max_abs_phi_deg,
     kInTables | kInSummaries},
    {"max_abs_theta_deg", "peak pitch", "deg", 1.0, 2, &Metrics::max_abs_theta_deg,
     kInTables | kInSummaries},
    {"max_thruster_force_N", "peak thrust", "N", 1.0, 2, &Metrics::max_thruster_force_N,
     kInTables | kInSummaries},
    {"thrust_effort_N2s", "thrust effort", "N^2 s", 1.0, 1, &Metrics::thrust_effort_N2s, kInTables},
    {"final_e_x_m", "final e_x", "mm", 1e3, 2, &Metrics::final_e_x_m, 0u},
    {"final_e_y_m", "final e_y", "mm", 1e3, 2, &Metrics::final_e_y_m, 0u},
    {"final_e_z_m", "final e_z", "mm", 1e3, 2, &Metrics::final_e_z_m, 0u},
    {"final_e_psi_deg", "final yaw error", "deg", 1.0, 2, &Metrics::final_e_psi_deg, 0u},
};

/// What the last sample of a log is: the final state of a finished run (its control computed
/// there, not applied), or the step a failed or interrupted run ended on (applied).
enum class LastSample { kFinalState, kApplied };

/// Metrics of a log of samples t_0 .. t_N. The controls of samples 0 .. N-1 were applied
/// over a step each; the last sample's control is counted in the thrust peak and effort only
/// when it was applied (`last`: a failed run's metrics count the step that diverged). RMS and peaks
/// of errors, attitudes and thrust, and the effort, run over the samples with t >= from_s (all by
/// default: from_s = 0 leaves out an initial transient when positive); steps, sim_time_s and the
/// final errors are the run's.
Metrics ComputeMetrics(const std::vector<Sample>& samples, double dt, double from_s = 0.0,
                       LastSample last = LastSample::kFinalState);

/// ComputeMetrics one sample at a time, for a run whose samples are not kept (a timeseries
/// written as it goes, decimated or not): Add every sample t_0 .. t_N in order, then Finish.
/// The numbers are those of ComputeMetrics on the same samples, bit for bit (ComputeMetrics is
/// this loop). A sample's thrust enters the peak and the effort when the next one is added (its
/// control was applied), the last one's only with LastSample::kApplied. Add neither allocates
/// nor throws.
class MetricsAccumulator {
 public:
  MetricsAccumulator(double dt, double from_s) noexcept : dt_(dt), from_s_(from_s) {}
  void Add(const Sample& s) noexcept;
  Metrics Finish(LastSample last = LastSample::kFinalState) const noexcept;
  long samples() const noexcept { return samples_; }

 private:
  double dt_, from_s_;
  long samples_ = 0;
  size_t counted_ = 0;
  Vector3 max_e_ = Vector3::Zero(), sum_sq_ = Vector3::Zero();
  double max_psi_ = 0.0, max_phi_ = 0.0, max_theta_ = 0.0;
  double max_force_ = 0.0, effort_ = 0.0;
  // The latest sample's thrust, counted once its control is known to have been applied.
  bool pending_ = false;
  double pending_max_ = 0.0, pending_sq_ = 0.0;
  double last_t_ = 0.0;
  Vector6 last_error_ = Vector6::Zero();
};

}  // namespace handy
