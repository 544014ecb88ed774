// Summary numbers of a run (the quantities of metrics.json), from the logged samples.
#pragma once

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
  double max_thruster_force_N = 0.0;  ///< [N] peak |u_k| over the applied controls
  double thrust_effort_N2s = 0.0;     ///< [N^2 s] sum over steps of dt * sum_k u_k^2
  double final_e_x_m = 0.0, final_e_y_m = 0.0, final_e_z_m = 0.0;  ///< [m] at the last sample
  double final_e_psi_deg = 0.0;                                    ///< [deg]
  double from_s = 0.0;  ///< [s] peaks, RMS and effort count the samples with t >= from_s
};

/// Metrics of a log of samples t_0 .. t_N. The controls of samples 0 .. N-1 were applied
/// over a step each; the last sample's control (computed at the final state) is not counted
/// in the thrust peak and effort. RMS and peaks of errors, attitudes and thrust, and the
/// effort, run over the samples with t >= from_s (all by default: from_s = 0 leaves out an
/// initial transient when positive); steps, sim_time_s and the final errors are the run's.
Metrics ComputeMetrics(const std::vector<Sample>& samples, double dt, double from_s = 0.0);

}  // namespace handy
