// handy.handy_matrix & co.: the Handy matrix H of paper section 4 (Algorithm 1, eq. 22), the
// design rules 1-3 of section 4.3 and the DOF masks of eq. (23).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.h"
#include "handy/guidance/handy_matrix.h"

namespace py = pybind11;

namespace handy::python {

DofMask CheckedMask(const DofMask& mask, const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (mask(i) != 0.0 && mask(i) != 1.0) {
      std::ostringstream msg;
      msg << name << ": expected 0 or 1 per DOF (surge, sway, heave, roll, pitch, yaw), got "
          << mask(i) << " for " << kDofNames[static_cast<size_t>(i)];
      throw py::value_error(msg.str());
    }
  }
  return mask;
}

void BindGuidance(py::module_& m) {
  py::tuple names(6);
  for (size_t i = 0; i < 6; ++i) names[i] = py::str(std::string(kDofNames[i]));
  m.attr("DOF_NAMES") = names;

  m.def(
      "handy_matrix",
      [](const DofMask& h_OB, const DofMask& h_E, const Vector3& E) -> Matrix6 {
        return HandyMatrix(CheckedMask(h_OB, "h_OB"), CheckedMask(h_E, "h_E"), E);
      },
      py::arg("h_OB"), py::arg("h_E"), py::arg("E"),
      "H (6x6) for the DOFs actuated at O_B (h_OB), the DOFs controlled at E (h_E) and the\n"
      "tracking point E [m] (body frame): the design rules of section 4.3, then Algorithm 1.\n"
      "Raises ValueError naming the rule broken.");
  m.def(
      "handy_matrix_algorithm1",
      [](const DofMask& h_OB, const DofMask& h_E, const Vector3& E) -> Matrix6 {
        return HandyMatrixAlgorithm1(CheckedMask(h_OB, "h_OB"), CheckedMask(h_E, "h_E"), E);
      },
      py::arg("h_OB"), py::arg("h_E"), py::arg("E"),
      "Algorithm 1 exactly as printed, no rule checked (paper section 4.3).");
  m.def(
      "exact_handy_matrix",
      [](const DofMask& h_OB, const DofMask& h_E, const Vector3& E) -> Matrix6 {
        return ExactHandyMatrix(CheckedMask(h_OB, "h_OB"), CheckedMask(h_E, "h_E"), E);
      },
      py::arg("h_OB"), py::arg("h_E"), py::arg("E"),
      "H from the exact solution of the task rows of T on the actuated DOFs\n"
      "(docs/conventions.md section 2). Raises ValueError when that system is singular.");
  m.def(
      "check_design_rules",
      [](const DofMask& h_OB, const DofMask& h_E, const Vector3& E) {
        CheckDesignRules(CheckedMask(h_OB, "h_OB"), CheckedMask(h_E, "h_E"), E);
      },
      py::arg("h_OB"), py::arg("h_E"), py::arg("E"),
      "Returns None when (h_OB, h_E, E) satisfies rules 1-3 of section 4.3; raises ValueError\n"
      "whose message names the rule broken.");
  m.def(
      "controlled_at_E",
      [](const DofMask& task, const DofMask& h_OB, const DofMask& freed_rotations) -> DofMask {
        return ControlledAtE(CheckedMask(task, "task"), CheckedMask(h_OB, "h_OB"),
                             CheckedMask(freed_rotations, "freed_rotations"));
      },
      py::arg("task"), py::arg("h_OB"), py::arg("freed_rotations"),
      "h_E for a task: every DOF of the task or actuated, except the freed rotations.");
  m.def("parse_dof_list", &ParseDofList, py::arg("list"), py::arg("key") = "dofs",
        "Mask of 'surge,sway,heave,yaw' or 'yaw+pitch'; ValueError names `key`.");
  m.def(
      "dof_list_string",
      [](const DofMask& mask) { return DofListString(CheckedMask(mask, "mask")); }, py::arg("mask"),
      "'surge, sway, heave, yaw' for a mask.");
}

}  // namespace handy::python
