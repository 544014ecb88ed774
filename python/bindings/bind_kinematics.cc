// handy.kinematic_matrix & co.: the kinematics of paper section 2.2 (NED, ZYX Euler angles,
// docs/conventions.md section 1).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "handy/common/angles.h"
#include "handy/kinematics/kinematics.h"

namespace py = pybind11;

namespace handy::python {

void BindKinematics(py::module_& m) {
  m.def(
      "kinematic_matrix", [](const Vector6& eta) -> Matrix6 { return KinematicMatrix(eta); },
      py::arg("eta"), "J(eta) = blockdiag(J1, J2) (6x6, paper eq. 2), eta_dot = J(eta) nu.");
  m.def(
      "kinematic_matrix_inverse",
      [](const Vector6& eta) -> Matrix6 {
        return KinematicMatrixInverse(EulerTrig(eta.tail<3>()));
      },
      py::arg("eta"), "J(eta)^-1 = blockdiag(J1^T, J2^-1) (6x6).");
  m.def(
      "rotation_body_to_ned",
      [](const Vector3& eta2) -> Matrix3 { return RotationBodyToNed(EulerTrig(eta2)); },
      py::arg("eta2"), "J1 = Rz(psi) Ry(theta) Rx(phi) (3x3) for eta2 = [phi, theta, psi] [rad].");
  m.def(
      "tracking_transform", [](const Vector3& E) -> Matrix6 { return TrackingTransform(E); },
      py::arg("E"), "T of paper eq. (4) (6x6): nu_E = T nu for the tracking point E [m].");
  m.def(
      "tracking_transform_inverse",
      [](const Vector3& E) -> Matrix6 { return TrackingTransformInverse(E); }, py::arg("E"),
      "T^-1 = [[I, -S(E)], [0, I]] (6x6).");
  m.def(
      "tracking_point_pose",
      [](const Vector6& eta, const Vector3& E) -> Vector6 {
        return TrackingPointPose(eta, EulerTrig(eta.tail<3>()), E);
      },
      py::arg("eta"), py::arg("E"), "eta_E = [p + J1 E; eta2]: pose of E in NED (6).");
  m.def("body_pose_from_tracking_point", &BodyPoseFromTrackingPoint, py::arg("p_E"),
        py::arg("eta2"), py::arg("E"),
        "Body-origin pose eta (6) that puts E at NED position p_E [m] with attitude eta2 [rad].");
  m.def(
      "skew", [](const Vector3& a) -> Matrix3 { return Skew(a); }, py::arg("a"),
      "Cross-product matrix (3x3), skew(a) b = a x b; the paper's S(a) is -skew(a).");
  m.def("ssa", &Ssa, py::arg("a"), "Smallest signed angle in [-pi, pi) [rad] (Fossen 2021).");
}

}  // namespace handy::python
