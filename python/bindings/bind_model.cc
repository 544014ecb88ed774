// handy.VehicleModel: the vehicle model of paper eq. (7) loaded from a vehicle file
// (vehicles/*.yaml, docs/configuration.md), with its matrices and force terms.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.h"
#include "handy/actuation/thrusters.h"
#include "handy/io/vehicle_file.h"
#include "handy/model/vehicle_model.h"

namespace py = pybind11;

namespace handy::python {

void BindModel(py::module_& m) {
  py::class_<VehicleModel>(m, "VehicleModel",
                           "The model M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau (paper eq. 7)\n"
                           "with an optional constant ocean current (Fossen 2021 section 10.3).")
      .def(py::init([](const std::string& path) {
             return VehicleModel(io::LoadVehicleFile(path).params);
           }),
           py::arg("path"),
           "Loads a vehicle file; raises ValueError naming the file and the key when it is bad.")
      .def_property_readonly("name", [](const VehicleModel& v) { return v.params().name; })
      .def_property_readonly(
          "mass", [](const VehicleModel& v) { return v.params().mass; }, "[kg]")
      .def_property_readonly(
          "weight", [](const VehicleModel& v) { return v.params().weight; }, "[N]")
      .def_property_readonly(
          "buoyancy", [](const VehicleModel& v) { return v.params().buoyancy; }, "[N]")
      .def_property_readonly("thruster_names",
                             [](const VehicleModel& v) {
                               std::vector<std::string> names;
                               for (const Thruster& t : v.params().thrusters)
                                 names.push_back(t.name);
                               return names;
                             })
      .def_property_readonly("num_thrusters", &VehicleModel::num_thrusters)
      .def_property_readonly(
          "M", [](const VehicleModel& v) -> Matrix6 { return v.M(); },
          "M = M_RB + M_A (6x6) about the body origin.")
      .def_property_readonly(
          "M_RB", [](const VehicleModel& v) -> Matrix6 { return v.M_RB(); },
          "Rigid-body mass matrix (6x6, Fossen 2021 eq. 3.44).")
      .def_property_readonly(
          "M_A", [](const VehicleModel& v) -> Matrix6 { return v.M_A(); },
          "Added-mass matrix (6x6), -diag(X_udot..N_rdot).")
      .def_property_readonly("M_inv", [](const VehicleModel& v) -> Matrix6 { return v.M_inv(); })
      .def_property_readonly(
          "B", [](const VehicleModel& v) -> Eigen::MatrixXd { return v.B(); },
          "Thruster configuration matrix (6 x num_thrusters), tau = B u (paper eq. 9).")
      .def_property_readonly(
          "actuated_dofs", [](const VehicleModel& v) -> DofMask { return ActuatedDofs(v.B()); },
          "h_OB (paper eq. 23): 1 for each DOF the thrusters command independently.")
      .def(
          "coriolis", [](const VehicleModel& v, const Vector6& nu) { return v.Coriolis(nu); },
          py::arg("nu"), "C(nu) nu (6) = C_RB(nu) nu + C_A(nu) nu.")
      .def(
          "coriolis_rigid_body",
          [](const VehicleModel& v, const Vector6& nu) { return v.CoriolisRigidBody(nu); },
          py::arg("nu"), "C_RB(nu) nu (6).")
      .def(
          "coriolis_added_mass",
          [](const VehicleModel& v, const Vector6& nu) { return v.CoriolisAddedMass(nu); },
          py::arg("nu"), "C_A(nu) nu (6), with the Munk moment when the file keeps it.")
      .def(
          "damping", [](const VehicleModel& v, const Vector6& nu) { return v.Damping(nu); },
          py::arg("nu"), "D(nu) nu (6): linear plus quadratic damping forces.")
      .def(
          "restoring", [](const VehicleModel& v, const Vector6& eta) { return v.Restoring(eta); },
          py::arg("eta"), "g(eta) (6), weight and buoyancy (Fossen 2021 eq. 4.6).")
      .def(
          "acceleration",
          [](const VehicleModel& v, const Vector6& eta, const Vector6& nu, const Vector6& tau,
             const Vector3& current_ned) { return v.Acceleration(eta, nu, tau, current_ned); },
          py::arg("eta"), py::arg("nu"), py::arg("tau"),
          py::arg("current_ned") = Vector3::Zero().eval(),
          "nu_dot (6) from paper eq. (7) for the wrench tau and a constant current [m/s, NED].")
      .def(
          "energy",
          [](const VehicleModel& v, const Vector6& eta, const Vector6& nu) {
            return v.Energy(eta, nu);
          },
          py::arg("eta"), py::arg("nu"),
          "[J] 0.5 nu^T M nu plus the potential of weight and buoyancy.")
      .def("__repr__", [](const VehicleModel& v) {
        return "<handy.VehicleModel '" + v.params().name + "', " +
               std::to_string(v.num_thrusters()) + " thrusters>";
      });
}

}  // namespace handy::python
