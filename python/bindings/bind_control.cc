// handy.HandyController, handy.Reference, handy.seabed_scan / straight_line and
// handy.plant_rk4_step: single steps of the paper's controller and of the plant, for a loop
// written in Python (the loop Simulator::Step runs: reference at t_k, control held over the
// step, RK4 plant; docs/conventions.md section 4).
//   controller: tau_c = M (nu_c_dot + K (nu_c - nu)) + C(nu) nu + D(nu) nu + g(eta)   (eq. 12)
//               u = B⁺ tau_c (eq. 11), nu_c = H T⁻¹ diag(h_E) nu~_E (eq. 21) under the PI
//               kinematic outer loop at E (eqs. 14-15)
//   plant:      M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau (eq. 7), eta_dot = J(eta) nu (eq. 1)
// Array arguments are checked here (ValueError naming the argument) so that a wrong size is a
// ValueError, not pybind11's TypeError. Nothing releases the GIL: every call is well under a
// microsecond of C++.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.h"
#include "handy/common/error.h"
#include "handy/control/handy_controller.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/model/vehicle_model.h"
#include "handy/sim/plant_step.h"
#include "handy/trajectory/trajectory.h"

namespace py = pybind11;

namespace handy::python {
namespace {

/// A fixed-size vector from any 1-D sequence of N numbers; ValueError naming `name` otherwise.
template <int N>
Eigen::Matrix<double, N, 1> Vec(const py::handle& obj, const char* name) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  if (obj.is_none())
    throw py::value_error(std::string(name) + ": expected " + std::to_string(N) +
                          " numbers, got None");
  const Array a = Array::ensure(obj);  // null (error cleared) when obj is not numeric
  if (!a || a.ndim() != 1 || a.shape(0) != N) {
    std::ostringstream msg;
    msg << name << ": expected " << N << " numbers";
    if (!a) {
      msg << ", got " << std::string(py::str(obj.get_type().attr("__name__")));
    } else if (a.ndim() == 1) {
      msg << ", got " << a.shape(0);
    } else if (a.ndim() == 0) {
      msg << ", got a scalar";
    } else {
      msg << " (1-D), got an array of shape (";
      for (py::ssize_t i = 0; i < a.ndim(); ++i) msg << (i ? ", " : "") << a.shape(i);
      msg << ")";
    }
    throw py::value_error(msg.str());
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = a.at(i);
  return v;
}

/// Vec, or zero when obj is None.
template <int N>
Eigen::Matrix<double, N, 1> VecOrZero(const py::handle& obj, const char* name) {
  return obj.is_none() ? Eigen::Matrix<double, N, 1>::Zero().eval() : Vec<N>(obj, name);
}

/// A ConfigError of the library re-raised with the Python argument's name as its key.
[[noreturn]] void RethrowAs(const ConfigError& e, const std::string& name) {
  throw py::value_error(name + ": " + e.message());
}

/// The Python keyword that a library key (K[2], rails, h_E, ...) is about.
std::string ArgumentName(const ConfigError& e) {
  const std::string& key = e.key();
  const size_t dot = key.rfind('.');
  std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
  name = name.substr(0, name.find('['));  // K[2] is the argument K
  // A broken design rule is about where E lies (rule 1) or about the solution chosen.
  if (const auto* rule = dynamic_cast<const DesignRuleError*>(&e)) {
    name = rule->rule() == DesignRule::kRule1 ? "tracking_point" : "solution";
  }
  return name;
}

/// freed_rotations from "none", "roll", "yaw", "pitch" or a '+'-joined set such as "yaw+pitch".
DofMask ParseSolution(const std::string& solution) {
  try {
    return ParseSolutionName(solution, "solution");
  } catch (const ConfigError& e) {
    RethrowAs(e, "solution");
  }
}

/// The task mask from a list of DOF names or one string "surge,sway,heave,yaw".
DofMask ParseTask(const py::object& task) {
  std::string list;
  if (py::isinstance<py::str>(task)) {
    list = task.cast<std::string>();
  } else {
    try {
      for (const std::string& s : task.cast<std::vector<std::string>>())
        list += (list.empty() ? "" : ",") + s;
    } catch (const py::cast_error&) {
      throw py::value_error(
          "task: expected a list of DOF names such as "
          "['surge', 'sway', 'heave', 'yaw']");
    }
  }
  try {
    return ParseDofList(list, "task");
  } catch (const ConfigError& e) {
    RethrowAs(e, "task");
  }
}

py::dict OutputDict(const ControlOutput& out) {
  py::dict d;
  d["u"] = Eigen::VectorXd(out.u);
  d["tau"] = Vector6(out.tau);
  d["tau_c"] = Vector6(out.tau_c);
  d["nu_c"] = Vector6(out.nu_c);
  d["nu_c_dot"] = Vector6(out.nu_c_dot);
  d["saturated"] = out.saturated;
  return d;
}

}  // namespace

void BindControl(py::module_& m) {
  // --- trajectory: eta_d(t) and its derivatives (paper section 2.1) --------------------------
  py::class_<Reference>(m, "Reference",
                        "The reference at one instant: eta_d (6), eta_dot, eta_ddot (NED, ZYX "
                        "Euler),\narc_length [m] and the path segment. Read-only; "
                        "PathTrajectory.evaluate(t) makes them.")
      .def(py::init([](const py::object& eta, const py::object& eta_dot, const py::object& eta_ddot,
                       double arc_length, int segment) {
             Reference r;
             r.eta = Vec<6>(eta, "eta");
             r.eta_dot = VecOrZero<6>(eta_dot, "eta_dot");
             r.eta_ddot = VecOrZero<6>(eta_ddot, "eta_ddot");
             r.arc_length = arc_length;
             r.segment = segment;
             return r;
           }),
           py::arg("eta"), py::arg("eta_dot") = py::none(), py::arg("eta_ddot") = py::none(),
           py::arg("arc_length") = 0.0, py::arg("segment") = 0,
           "A reference of your own (e.g. from another trajectory generator).")
      .def_property_readonly(
          "eta", [](const Reference& r) -> Vector6 { return r.eta; }, "eta_d (6) [m, rad]")
      .def_property_readonly("eta_dot", [](const Reference& r) -> Vector6 { return r.eta_dot; })
      .def_property_readonly("eta_ddot", [](const Reference& r) -> Vector6 { return r.eta_ddot; })
      .def_property_readonly(
          "arc_length", [](const Reference& r) { return r.arc_length; },
          "[m] path station sigma(t)")
      .def_property_readonly("segment", [](const Reference& r) { return r.segment; })
      .def("__repr__", [](const Reference& r) {
        std::ostringstream s;
        s << "<handy.Reference s = " << r.arc_length << " m, segment " << r.segment << ">";
        return s.str();
      });

  py::class_<PathTrajectory>(m, "PathTrajectory",
                             "A point moving along straight lines and arcs at constant depth, "
                             "yaw tangent\nto the path (paper section 2.1). Made by "
                             "seabed_scan() or straight_line().")
      .def("evaluate", &PathTrajectory::Evaluate, py::arg("t"),
           "Reference at t [s]: eta_d and its first and second derivatives in closed form.")
      .def_property_readonly("duration", &PathTrajectory::duration, "[s]")
      .def_property_readonly(
          "length", [](const PathTrajectory& p) { return p.path().length(); }, "[m] path length")
      .def_property_readonly("depth", &PathTrajectory::depth, "[m]")
      .def_property_readonly(
          "speed", [](const PathTrajectory& p) { return p.time_law().speed; }, "[m/s]")
      .def("__repr__", [](const PathTrajectory& p) {
        std::ostringstream s;
        s << "<handy.PathTrajectory " << p.path().segments().size() << " segments, "
          << p.path().length() << " m, " << p.duration() << " s>";
        return s.str();
      });

  const SeabedScanParams scan0;
  m.def(
      "seabed_scan",
      [](int rails, double rail_length, double turn_radius, double speed, double depth,
         const py::object& start, double heading, bool first_turn_starboard, double ramp_time,
         const std::string& junctions, double easement_length) {
        SeabedScanParams p;
        if (junctions != "arc" && junctions != "eased") {
          throw py::value_error("junctions: expected 'arc' or 'eased', got '" + junctions + "'");
        }
        p.junctions = junctions == "eased" ? Junctions::kEased : Junctions::kArc;
        p.easement_length = easement_length;
        p.rails = rails;
        p.rail_length = rail_length;
        p.turn_radius = turn_radius;
        p.speed = speed;
        p.depth = depth;
        p.start = Vec<2>(start, "start");
        p.heading = heading;
        p.first_turn_starboard = first_turn_starboard;
        p.ramp_time = ramp_time;
        try {
          return MakeSeabedScan(p);
        } catch (const ConfigError& e) {
          RethrowAs(e, ArgumentName(e));
        }
      },
      py::arg("rails") = scan0.rails, py::arg("rail_length") = scan0.rail_length,
      py::arg("turn_radius") = scan0.turn_radius, py::arg("speed") = scan0.speed,
      py::arg("depth") = scan0.depth, py::arg_v("start", scan0.start, "[0, 0]"),
      py::arg("heading") = scan0.heading,
      py::arg("first_turn_starboard") = scan0.first_turn_starboard,
      py::arg("ramp_time") = scan0.ramp_time, py::arg("junctions") = "arc",
      py::arg("easement_length") = scan0.easement_length,
      "The seabed-scanning task (paper section 2.1, Fig. 4): `rails` rails of `rail_length` [m]\n"
      "joined by semicircles of `turn_radius` [m], at `speed` [m/s] and `depth` [m], from "
      "`start`\n[m, north and east] with the first rail heading `heading` [rad]; `ramp_time` [s] "
      "adds\nsmooth start and stop ramps. `junctions='eased'` turns by easement, arc, easement\n"
      "(sin^2 curvature, easements of `easement_length` [m]) with the same rails and spacing.\n"
      "Raises ValueError naming the argument.");

  const StraightLineParams line0;
  m.def(
      "straight_line",
      [](double length, double speed, double depth, const py::object& start, double heading,
         double ramp_time) {
        StraightLineParams p;
        p.length = length;
        p.speed = speed;
        p.depth = depth;
        p.start = Vec<2>(start, "start");
        p.heading = heading;
        p.ramp_time = ramp_time;
        try {
          return MakeStraightLine(p);
        } catch (const ConfigError& e) {
          RethrowAs(e, ArgumentName(e));
        }
      },
      py::arg("length") = line0.length, py::arg("speed") = line0.speed,
      py::arg("depth") = line0.depth, py::arg_v("start", line0.start, "[0, 0]"),
      py::arg("heading") = line0.heading, py::arg("ramp_time") = line0.ramp_time,
      "A straight rail of `length` [m] at `speed` [m/s] and `depth` [m] from `start` "
      "heading\n`heading` [rad] (the parallel-convergence task of Fig. 6).");

  // --- control: the paper's controller (eqs. 11-15, 21) --------------------------------------
  const HandyControllerParams ctrl0;
  py::class_<HandyController>(
      m, "HandyController",
      "The paper's controller: the feedback-linearising inner loop (eq. 12) under the PI\n"
      "kinematic outer loop at the tracking point E (eqs. 14-15) with the Handy matrix H "
      "(eq. 21),\nthen u = B⁺ tau_c (eq. 11) with anti-windup. It holds its own copy of the "
      "vehicle model.")
      .def(py::init([](const VehicleModel& model, const std::string& solution,
                       const py::object& tracking_point, const py::object& K, const py::object& Kp,
                       const py::object& Ki, const py::object& task, bool exact_H) {
             HandyControllerParams p;
             p.freed_rotations = ParseSolution(solution);
             p.tracking_point = Vec<3>(tracking_point, "tracking_point");
             p.K = Vec<6>(K, "K");
             p.Kp = Vec<6>(Kp, "Kp");
             p.Ki = Vec<6>(Ki, "Ki");
             p.task = ParseTask(task);
             p.exact_H = exact_H;
             // VehicleModel is bound with pybind11's default (unique_ptr) holder; the controller
             // shares ownership of its model, so it gets a copy.
             auto shared = std::make_shared<const VehicleModel>(model);
             try {
               return std::make_unique<HandyController>(std::move(shared), p);
             } catch (const ConfigError& e) {
               RethrowAs(e, ArgumentName(e));
             }
           }),
           py::arg("model"), py::arg("solution") = "none",
           py::arg_v("tracking_point", ctrl0.tracking_point, "[0.2, 0, 0.2]"),
           py::arg_v("K", ctrl0.K, "8 * ones(6)"), py::arg_v("Kp", ctrl0.Kp, "8 * ones(6)"),
           py::arg_v("Ki", ctrl0.Ki, "2 * ones(6)"),
           py::arg("task") = std::vector<std::string>{"surge", "sway", "heave", "yaw"},
           py::arg("exact_H") = ctrl0.exact_H,
           "`solution`: the rotations freed to compensate the missing translation, 'none'\n"
           "(H = diag(h_OB)), 'roll' (H_p of eq. 22), 'yaw' (H_r), 'pitch' or a '+'-joined set;\n"
           "`tracking_point`: E [m] in the body frame; K, Kp [1/s], Ki [1/s^2]: diagonal gains "
           "(6);\n`task`: the DOFs required at E; `exact_H`: solve the task rows of T instead "
           "of\nAlgorithm 1. Raises ValueError naming the argument (design rules of section 4.3 "
           "included).")
      .def(
          "step",
          [](HandyController& c, double t, const py::object& eta, const py::object& nu,
             const Reference& ref, double dt) {
            if (!std::isfinite(dt) || dt < 0.0) {
              throw py::value_error("dt: expected a finite time step >= 0 [s], got " +
                                    std::to_string(dt));
            }
            ControlInput in;
            in.t = t;
            in.eta = Vec<6>(eta, "eta");
            in.nu = Vec<6>(nu, "nu");
            in.ref = ref;
            ControlOutput out;
            c.Step(in, dt, &out);
            return OutputDict(out);
          },
          py::arg("t"), py::arg("eta"), py::arg("nu"), py::arg("ref"), py::arg("dt"),
          "Control at t_k [s] from the sampled pose eta and velocity nu (6 each) and the\n"
          "reference `ref`, then the integral state advanced to t_k + dt (forward Euler, "
          "frozen\nwhile a thruster saturates). Returns a dict: u (thruster forces [N]), tau "
          "(= B u),\ntau_c (eq. 12), nu_c (eq. 21), nu_c_dot, saturated (bool).")
      .def("reset", &HandyController::Reset, "Sets the integral state to zero.")
      .def_property_readonly(
          "H", [](const HandyController& c) -> Matrix6 { return c.solution().H; },
          "The Handy matrix H (6x6) of eq. (21).")
      .def_property_readonly(
          "h_OB", [](const HandyController& c) -> DofMask { return c.solution().h_OB; },
          "The DOFs actuated at O_B (eq. 23).")
      .def_property_readonly(
          "h_E", [](const HandyController& c) -> DofMask { return c.solution().h_E; },
          "The DOFs controlled at E (eq. 23).")
      .def_property_readonly(
          "tracking_point", [](const HandyController& c) -> Vector3 { return c.guidance().E(); },
          "E [m], body frame.")
      .def_property_readonly(
          "integral_state", [](const HandyController& c) -> Vector6 { return c.integral_state(); },
          "chi (6), the integral of the masked error e of E (eq. 14b).")
      .def("__repr__", [](const HandyController& c) {
        return "<handy.HandyController H for h_E = [" + DofListString(c.solution().h_E) + "]>";
      });

  // --- sim: the plant step (eq. 7 and eq. 1, RK4) --------------------------------------------
  m.def(
      "plant_rk4_step",
      [](const VehicleModel& model, const py::object& x, const py::object& tau, double dt,
         const py::object& current) -> Vector12 {
        if (!std::isfinite(dt) || dt <= 0.0) {
          throw py::value_error("dt: expected a finite time step > 0 [s], got " +
                                std::to_string(dt));
        }
        return PlantRk4Step(model, Vec<12>(x, "x"), Vec<6>(tau, "tau"), Vec<3>(current, "current"),
                            dt);
      },
      py::arg("model"), py::arg("x"), py::arg("tau"), py::arg("dt"),
      py::arg_v("current", Vector3::Zero().eval(), "[0, 0, 0]"),
      "x(t + dt) (12) for x = [eta; nu], the wrench tau (6) held over the step and a "
      "constant\ncurrent [m/s, NED]: one classic RK4 step of eqs. (1) and (7), the step the "
      "simulator takes.");
}

}  // namespace handy::python
