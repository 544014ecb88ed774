#include "handy/sim/metrics.h"

#include <algorithm>
#include <cmath>

#include "handy/common/angles.h"

namespace handy {

void MetricsAccumulator::Add(const Sample& s) noexcept {
  if (pending_) {  // the previous sample's forces were applied over [t_i, t_i + dt)
    max_force_ = std::max(max_force_, pending_max_);
    effort_ += dt_ * pending_sq_;
    pending_ = false;
  }
  ++samples_;
  last_t_ = s.t;
  last_error_ = s.error;
  if (s.t < from_s_ - 1e-9 * dt_) return;  // tolerant to t_k = k dt rounding
  ++counted_;
  const Vector3 e = s.error.head<3>();
  max_e_ = max_e_.cwiseMax(e.cwiseAbs());
  sum_sq_ += e.cwiseAbs2();
  max_psi_ = std::max(max_psi_, std::abs(s.error(5)));
  max_phi_ = std::max(max_phi_, std::abs(Ssa(s.eta(3))));
  max_theta_ = std::max(max_theta_, std::abs(Ssa(s.eta(4))));
  if (s.force.size() > 0) {
    pending_ = true;
    pending_max_ = s.force.cwiseAbs().maxCoeff();
    pending_sq_ = s.force.squaredNorm();
  }
}

Metrics MetricsAccumulator::Finish(LastSample last) const noexcept {
  Metrics m;
  m.from_s = from_s_;
  if (samples_ == 0) return m;
  m.steps = samples_ - 1;
  m.sim_time_s = last_t_;
  m.max_thruster_force_N = max_force_;
  m.thrust_effort_N2s = effort_;
  if (pending_ && last == LastSample::kApplied) {  // the last control was applied too
    m.max_thruster_force_N = std::max(m.max_thruster_force_N, pending_max_);
    m.thrust_effort_N2s += dt_ * pending_sq_;
  }
  const Vector3 rms = counted_ > 0 ? Vector3((sum_sq_ / static_cast<double>(counted_)).cwiseSqrt())
                                   : Vector3::Zero();
  m.max_abs_e_x_m = max_e_.x();
  m.max_abs_e_y_m = max_e_.y();
  m.max_abs_e_z_m = max_e_.z();
  m.rms_e_x_m = rms.x();
  m.rms_e_y_m = rms.y();
  m.rms_e_z_m = rms.z();
  m.max_abs_e_psi_deg = Deg(max_psi_);
  m.max_abs_phi_deg = Deg(max_phi_);
  m.max_abs_theta_deg = Deg(max_theta_);
  m.final_e_x_m = last_error_(0);
  m.final_e_y_m = last_error_(1);
  m.final_e_z_m = last_error_(2);
  m.final_e_psi_deg = Deg(last_error_(5));
  return m;
}

Metrics ComputeMetrics(const std::vector<Sample>& samples, double dt, double from_s,
                       LastSample last) {
  MetricsAccumulator acc(dt, from_s);
  for (const Sample& s : samples) acc.Add(s);
  return acc.Finish(last);
}

}  // namespace handy
