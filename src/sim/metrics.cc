#include "handy/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "handy/common/angles.h"

namespace handy {
namespace {

/// The thrust of a sample: its peak |F_k| and sum F_k^2 (the effort's integrand), bit for bit the
/// values of Eigen's F.cwiseAbs().maxCoeff() and F.squaredNorm() on the dynamic-size
/// ThrustVector, in loops unrolled for the count of thrusters N: Eigen's reductions of a
/// dynamic size set up their packets for any size and cost most of a sample's metrics. The peak
/// is exact in any order (the forces are finite). The sum is taken in the order of Eigen 3.4's
/// reduction (Redux.h, LinearVectorizedTraversal) with packets of two doubles (SSE2, the
/// portable build): two packet accumulators over blocks of four, the pair after the blocks into
/// the first, the packet's two lanes added, then the odd last force. (No reassociation without
/// -ffast-math; with FMA (-march=native) a product could be contracted into a sum, and other
/// packets take another order: Eigen's own reductions there.)
#ifdef __FMA__
constexpr bool kSse2Sum = false;
#else
constexpr bool kSse2Sum = Eigen::internal::packet_traits<double>::Vectorizable &&
                          Eigen::internal::packet_traits<double>::size == 2;
#endif

template <int N>
inline void ThrustSums(const double* f, double* peak, double* sum) noexcept {
  double p = std::abs(f[0]);
  for (int i = 1; i < N; ++i) p = std::max(p, std::abs(f[i]));
  *peak = p;
  if constexpr (N == 1) {
    *sum = f[0] * f[0];
  } else {
    constexpr int kPairs = N / 2 * 2, kQuads = N / 4 * 4;  // the packets' end, the blocks'
    double a0 = f[0] * f[0], a1 = f[1] * f[1];
    if constexpr (kPairs > 2) {
      double b0 = f[2] * f[2], b1 = f[3] * f[3];
      for (int i = 4; i < kQuads; i += 4) {
        a0 += f[i] * f[i];
        a1 += f[i + 1] * f[i + 1];
        b0 += f[i + 2] * f[i + 2];
        b1 += f[i + 3] * f[i + 3];
      }
      a0 += b0;
      a1 += b1;
      if constexpr (kPairs > kQuads) {
        a0 += f[kQuads] * f[kQuads];
        a1 += f[kQuads + 1] * f[kQuads + 1];
      }
    }
    double s = a0 + a1;
    if constexpr (kPairs < N) s += f[N - 1] * f[N - 1];
    *sum = s;
  }
}

/// ThrustSums for F.size() = 1 .. kMaxThrusters.
template <int... I>
inline void ThrustSumsOf(const ThrustVector& F, double* peak, double* sum,
                         std::integer_sequence<int, I...>) noexcept {
  const Eigen::Index n = F.size();
  (void)((n == I + 1 ? (ThrustSums<I + 1>(F.data(), peak, sum), true) : false) || ...);
}

inline void ThrustSumsOf(const ThrustVector& F, double* peak, double* sum) noexcept {
  if constexpr (kSse2Sum) {
    ThrustSumsOf(F, peak, sum, std::make_integer_sequence<int, kMaxThrusters>());
  } else {
    *peak = F.cwiseAbs().maxCoeff();
    *sum = F.squaredNorm();
  }
}

}  // namespace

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
    ThrustSumsOf(s.force, &pending_max_, &pending_sq_);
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
