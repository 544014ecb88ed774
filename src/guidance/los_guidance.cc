#include "handy/guidance/los_guidance.h"

#include <cmath>
#include <string>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/kinematics/kinematics.h"

namespace handy {

void ValidateLosGuidanceParams(const LosGuidanceParams& p) {
  ValidateFields(p);
  if (!(p.min_speed <= p.max_speed)) {  // finite-first: NaN fails
    throw ConfigError("min_speed", "expected min_speed <= max_speed");
  }
  if (!(p.alos_bound < 0.5 * kPi)) {
    throw ConfigError("alos_bound", "expected a bound below pi/2 [rad]");
  }
}

LosGuidance::LosGuidance(std::shared_ptr<const Path> path, const Vector3& E,
                         const LosGuidanceParams& p)
    : path_(std::move(path)), E_(E), params_(p) {
  if (!path_ || path_->segments().empty()) {
    throw ConfigError("", "the LOS guidance needs a path with at least one segment",
                      ConfigSubject::kTrajectory);
  }
  if (!E_.allFinite()) throw ConfigError("tracking_point", "expected finite values [m]");
  ValidateLosGuidanceParams(params_);
}

void LosGuidance::Evaluate(const Reference& ref, const Vector6& eta, const Vector6& nu,
                           const LosGuidanceState& st, LosGuidanceOutput* out) const noexcept {
  const LosGuidanceParams& P = params_;
  const EulerTrig c(eta.tail<3>());
  const Vector6 eta_E = TrackingPointPose(eta, c, E_);
  const Vector3 p_E_dot = TrackingPointVelocity(c, E_, nu).head<3>();  // over ground

  // Spatial errors of E (baselines.md sections 0, 1.1): project onto the path near the
  // target's station, so that the projection follows the right rail across junctions.
  const PathProjection pr = path_->Project(eta_E.head<2>(), ref.arc_length);
  out->projection = pr;
  const double e = pr.cross_track;
  const double s_t = pr.station + pr.along_track - ref.arc_length;  // section 1.3
  const double h = eta_E(2) - ref.eta(2);
  out->cross_track = e;
  out->along_track_lead = s_t;
  out->vertical_error = h;

  // Path-frame rates (Serret-Frenet, section 1.5): e_dot = p_dot . n,
  // station rate = p_dot . t / (1 - kappa e); chi_p_dot = kappa * station rate.
  const double ct = std::cos(pr.heading), sn = std::sin(pr.heading);
  const double along_vel = p_E_dot.x() * ct + p_E_dot.y() * sn;
  const double e_dot = -p_E_dot.x() * sn + p_E_dot.y() * ct;
  const double denom = 1.0 - pr.curvature * e;
  const double station_rate = denom > 0.1 ? along_vel / denom : along_vel / 0.1;
  const double chi_p_dot = pr.curvature * station_rate;

  const double D = P.lookahead;
  double chi_r = 0.0, chi_r_dot = 0.0, beta_hat = 0.0, beta_hat_dot = 0.0;
  out->state_dot = LosGuidanceState{};
  switch (P.integral) {
    case LosIntegral::kNone:
      chi_r = std::atan(-e / D);  // LOSchi.m
      chi_r_dot = -D * e_dot / (D * D + e * e);
      break;
    case LosIntegral::kIntegral: {
      const double ei = e + P.ilos_gain * st.y_int;  // ILOSpsi.m
      const double y_int_dot = D * e / (D * D + ei * ei);
      chi_r = std::atan(-ei / D);
      chi_r_dot = -D * (e_dot + P.ilos_gain * y_int_dot) / (D * D + ei * ei);
      out->state_dot.y_int = y_int_dot;
      break;
    }
    case LosIntegral::kAdaptive: {
      chi_r = std::atan(-e / D);  // ALOSpsi.m
      chi_r_dot = -D * e_dot / (D * D + e * e);
      beta_hat = st.beta_hat;
      beta_hat_dot = P.alos_gain * D * e / std::sqrt(D * D + e * e);
      // Projection: freeze the estimate at the bound when the update points outward.
      if (std::abs(beta_hat) >= P.alos_bound && beta_hat * beta_hat_dot > 0.0) beta_hat_dot = 0.0;
      out->state_dot.beta_hat = beta_hat_dot;
      break;
    }
  }
  out->course_d = pr.heading + chi_r;

  // Crab of E measured from its velocity over ground in the heading frame: heading = course -
  // crab. Below a crawl the direction of the velocity is meaningless, so it is not used.
  double crab = 0.0;
  if (P.measured_crab) {
    const double u_g = p_E_dot.x() * c.cpsi + p_E_dot.y() * c.spsi;
    const double v_g = -p_E_dot.x() * c.spsi + p_E_dot.y() * c.cpsi;
    if (std::hypot(u_g, v_g) > 0.2 * P.min_speed && u_g > 0.0) crab = std::atan2(v_g, u_g);
  }
  out->crab = crab;
  out->psi_d = out->course_d - crab - beta_hat;
  out->r_d = chi_p_dot + chi_r_dot - beta_hat_dot;

  // Speed law (section 1.3): closing rate of s_t exact with the 1/cos(chi_r) factor.
  const double U_t = ref.eta_dot.head<2>().norm();
  const double Ds = P.speed_lookahead;
  double U_d =
      (U_t - P.speed_gain * s_t / std::sqrt(s_t * s_t + Ds * Ds)) * std::sqrt(e * e + D * D) / D;
  U_d = U_d < P.min_speed ? P.min_speed : (U_d > P.max_speed ? P.max_speed : U_d);
  out->speed_d = U_d;

  // Vertical rate (section 1.2, heave actuated): z_dot = z_dot_t - U_t h'/sqrt(h'^2+e^2+Dv^2).
  const double Dv = P.vertical_lookahead;
  double hv = h;
  if (P.integral != LosIntegral::kNone) {
    hv = h + P.vertical_integral_gain * st.z_int;
    out->state_dot.z_int = Dv * h / (Dv * Dv + hv * hv);
  }
  const double U_v = U_t > P.min_speed ? U_t : P.min_speed;
  out->z_dot_d = ref.eta_dot(2) - U_v * hv / std::sqrt(hv * hv + e * e + Dv * Dv);
}

}  // namespace handy
