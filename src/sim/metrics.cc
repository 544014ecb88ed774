#include "handy/sim/metrics.h"

#include <algorithm>
#include <cmath>

#include "handy/common/angles.h"

namespace handy {

Metrics ComputeMetrics(const std::vector<Sample>& samples, double dt, double from_s,
                       LastSample last) {
  Metrics m;
  m.from_s = from_s;
  if (samples.empty()) return m;
  const size_t n = samples.size();
  m.steps = static_cast<long>(n) - 1;
  m.sim_time_s = samples.back().t;
  Vector3 max_e = Vector3::Zero(), sum_sq = Vector3::Zero();
  double max_psi = 0.0, max_phi = 0.0, max_theta = 0.0;
  size_t counted = 0;
  const size_t applied = last == LastSample::kApplied ? n : n - 1;  // controls applied
  for (size_t i = 0; i < n; ++i) {
    const Sample& s = samples[i];
    if (s.t < from_s - 1e-9 * dt) continue;  // tolerant to t_k = k dt rounding
    ++counted;
    const Vector3 e = s.error.head<3>();
    max_e = max_e.cwiseMax(e.cwiseAbs());
    sum_sq += e.cwiseAbs2();
    max_psi = std::max(max_psi, std::abs(s.error(5)));
    max_phi = std::max(max_phi, std::abs(Ssa(s.eta(3))));
    max_theta = std::max(max_theta, std::abs(Ssa(s.eta(4))));
    if (i < applied && s.force.size() > 0) {  // forces applied over [t_i, t_i + dt)
      m.max_thruster_force_N = std::max(m.max_thruster_force_N, s.force.cwiseAbs().maxCoeff());
      m.thrust_effort_N2s += dt * s.force.squaredNorm();
    }
  }
  const Vector3 rms =
      counted > 0 ? Vector3((sum_sq / static_cast<double>(counted)).cwiseSqrt()) : Vector3::Zero();
  m.max_abs_e_x_m = max_e.x();
  m.max_abs_e_y_m = max_e.y();
  m.max_abs_e_z_m = max_e.z();
  m.rms_e_x_m = rms.x();
  m.rms_e_y_m = rms.y();
  m.rms_e_z_m = rms.z();
  m.max_abs_e_psi_deg = Deg(max_psi);
  m.max_abs_phi_deg = Deg(max_phi);
  m.max_abs_theta_deg = Deg(max_theta);
  const Vector6& ef = samples.back().error;
  m.final_e_x_m = ef(0);
  m.final_e_y_m = ef(1);
  m.final_e_z_m = ef(2);
  m.final_e_psi_deg = Deg(ef(5));
  return m;
}

}  // namespace handy
