// The parts of the Python module handy._handy, one per library module (python/bindings/).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "handy/common/types.h"

namespace handy::python {

/// guidance: the Handy matrix H (paper section 4), design rules, DOF masks.
void BindGuidance(pybind11::module_& m);
/// kinematics: J(eta), T(E) and the pose of the tracking point (paper section 2.2).
void BindKinematics(pybind11::module_& m);
/// model: VehicleModel from a vehicle file (paper eq. 7).
void BindModel(pybind11::module_& m);
/// control, trajectory, sim: single steps of HandyController (paper eqs. 11-15, 21), the
/// reference trajectories (section 2.1) and the RK4 plant step (eq. 7).
void BindControl(pybind11::module_& m);
/// io: scenarios, runs, run folders (the library behind `handy run`).
void BindIo(pybind11::module_& m);

/// The mask unchanged when every entry is 0 or 1; else ValueError naming `name` and the DOF.
DofMask CheckedMask(const DofMask& mask, const std::string& name);

}  // namespace handy::python
