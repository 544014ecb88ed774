// Fixed-size Eigen aliases used throughout handy. Sizes fixed by the physics (6 DOF) are
// compile-time; the thruster count is dynamic but bounded (kMaxThrusters), so thruster
// vectors and matrices live on the stack and the control step never touches the heap.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string_view>

// Forces inlining of the small functions the plant and controller call several times a step
// (J1, J2, C(nu) nu, g, D): GCC's -O3 left them out of line, a call and the spilled arguments
// each time. Inlining changes no number (no FMA contraction without -march, no reordering).
#define HANDY_STEP_INLINE [[gnu::always_inline]] inline

namespace handy {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector12 = Eigen::Matrix<double, 12, 1>;
using Vector4 = Eigen::Vector4d;
using Vector13 = Eigen::Matrix<double, 13, 1>;

/// Largest number of thrusters a vehicle may have.
inline constexpr int kMaxThrusters = 16;
/// Thruster forces u [N] (n_thrusters).
using ThrustVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxThrusters, 1>;
/// Thruster configuration matrix B (6 x n_thrusters), tau = B u (paper eq. 9).
using ConfigMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxThrusters>;
/// Allocation matrix B⁺ (n_thrusters x 6), u = B⁺ tau (paper eq. 11).
using AllocationMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxThrusters, 6>;

/// A 0/1 flag per DOF in the order surge, sway, heave, roll, pitch, yaw
/// (h_OB and h_E of paper eq. 23). Stored as doubles so that diag(h) is a cheap product.
using DofMask = Vector6;

/// Indices of the DOFs in nu = [u, v, w, p, q, r], eta, tau and the DOF masks.
enum DofIndex : int { kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4, kYaw = 5 };

/// DOF names in the order of nu = [u, v, w, p, q, r].
inline constexpr std::array<std::string_view, 6> kDofNames = {"surge", "sway",  "heave",
                                                              "roll",  "pitch", "yaw"};

}  // namespace handy
