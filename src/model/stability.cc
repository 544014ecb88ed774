#include "handy/model/stability.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace handy {
namespace {

std::string Number(double v, const char* fmt = "%.3g") {
  char buf[48];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

// Moment about `axis` (0 roll, 1 pitch, 2 yaw) on the body tilted by `angle` about that axis
// while it moves at speed U along the earth-fixed direction of its untilted x-axis:
// -(C(nu) nu + g(eta)) (paper eq. 7 with nu_dot = 0, no thrust). Damping is left out: it
// depends on the angular velocity only (diagonal D), which is zero in this static picture.
double Moment(const VehicleModel& model, int axis, double angle, double U) {
  Vector3 eta2 = Vector3::Zero();
  eta2(axis) = angle;
  const EulerTrig c(eta2);
  Vector6 nu = Vector6::Zero();
  nu.head<3>() = RotationBodyToNed(c).transpose() * Vector3(U, 0.0, 0.0);
  const Vector6 f = model.Coriolis(nu) + model.Restoring(c);
  return -f(3 + axis);
}

// k = -dM/d(angle) at 0 by a central difference; M is smooth (sines and cosines), and the
// step 1e-5 rad leaves an error of order 1e-10 relative.
double Stiffness(const VehicleModel& model, int axis, double U) {
  constexpr double h = 1e-5;
  return -(Moment(model, axis, h, U) - Moment(model, axis, -h, U)) / (2.0 * h);
}

}  // namespace

StabilityReport CheckStaticStability(const VehicleModel& model, double speed,
                                     const DofMask& actuated) {
  StabilityReport r;
  r.speed = speed;
  const double scale = std::max(1.0, model.params().weight) * 1e-9;  // what counts as zero
  for (int axis = 0; axis < 3; ++axis) {
    RotationStiffness& s = r.rotations[static_cast<size_t>(axis)];
    s.dof = 3 + axis;
    s.at_rest = Stiffness(model, axis, 0.0);
    // The Munk moment is quadratic in U and the restoring moment does not depend on U.
    s.munk_coefficient = s.at_rest - Stiffness(model, axis, 1.0);
    s.at_speed = s.at_rest - s.munk_coefficient * speed * speed;
    if (s.at_rest <= scale) {
      s.critical_speed = 0.0;
    } else if (s.munk_coefficient <= scale) {
      s.critical_speed = std::numeric_limits<double>::infinity();
    } else {
      s.critical_speed = std::sqrt(s.at_rest / s.munk_coefficient);
    }
    s.stable = s.at_speed > scale;
    if (actuated(s.dof) != 0.0 || s.stable) continue;
    const std::string name(kDofNames[static_cast<size_t>(s.dof)]);
    std::string w = name + " is not actuated and not statically stable at " + Number(speed) +
                    " m/s: stiffness " + Number(s.at_speed) + " N m/rad";
    if (s.at_rest <= scale) {
      w += " (no restoring moment even at rest: k(0) = " + Number(s.at_rest) + " N m/rad)";
    } else {
      w += " (the Munk moment " + Number(s.munk_coefficient) + " U^2 exceeds the restoring " +
           Number(s.at_rest) + " N m/rad above " + Number(s.critical_speed) + " m/s)";
    }
    r.warnings.push_back(w);
  }
  // Heave not actuated: any net buoyancy makes the vehicle rise or sink.
  const double net = model.params().buoyancy - model.params().weight;
  if (actuated(2) == 0.0 && std::abs(net) > scale) {
    r.warnings.push_back("heave is not actuated and the vehicle is " + Number(std::abs(net)) +
                         " N " + (net > 0 ? "buoyant: it rises" : "heavy: it sinks") +
                         " unless the task holds depth through a compensation");
  }
  return r;
}

int LeverAxis(int rotation, int translation) noexcept {
  const int a = rotation - 3;
  if (a == translation) return -1;
  return 3 - a - translation;
}

std::optional<std::string> LeverArmWarning(const Vector3& E, int rotation, int translation,
                                           double min_lever) {
  const int k = LeverAxis(rotation, translation);
  if (k < 0) return std::nullopt;
  const double lever = std::abs(E(k));
  if (lever == 0.0 || lever >= min_lever) return std::nullopt;
  static constexpr const char* kCoord[3] = {"e_x", "e_y", "e_z"};
  return std::string(kDofNames[static_cast<size_t>(rotation)]) + " compensates " +
         std::string(kDofNames[static_cast<size_t>(translation)]) + " through the lever arm " +
         kCoord[k] + " = " + Number(E(k)) + " m, shorter than " + Number(min_lever) +
         " m: the tracking point is close to the " +
         std::string(kDofNames[static_cast<size_t>(rotation)]) + " axis, so the rotation rate " +
         "asked for is 1/|" + kCoord[k] + "| = " + Number(1.0 / lever) + " rad/s per m/s of " +
         std::string(kDofNames[static_cast<size_t>(translation)]);
}

}  // namespace handy
