// From a Scenario to the objects the simulator runs: vehicle model, trajectory, controller,
// SimulationConfig and the Simulator over them. Every decision the files leave open is taken
// here, once, and carried in the BuiltScenario: the solution `auto` picks, the duration, the
// initial velocity, the point whose errors are logged (docs/conventions.md section 4 for the
// start). The core's errors (ConfigError, keyed in the core's own words: "lookahead", "dt") become
// InputErrors at the scenario's key
// ("controller.lookahead", "simulation.dt") in one place, ScenarioInputError.
#pragma once

#include <memory>
#include <string>

#include "handy/common/error.h"
#include "handy/control/controller.h"
#include "handy/io/controller_config.h"
#include "handy/io/scenario.h"
#include "handy/model/vehicle_model.h"
#include "handy/sim/simulator.h"
#include "handy/trajectory/trajectory.h"

namespace handy::io {

/// The solution a run uses: for kind handy with solution "auto", the one picked for this
/// vehicle's thrusters, the task and E (fewest task DOFs given up first, docs/vehicles.md),
/// with why; otherwise the configured name and an empty `why`.
struct ResolvedSolution {
  std::string name;  ///< "roll", "yaw", "none", "los-ilos", "smc", ...: never "auto"
  std::string why;   ///< for "auto": which solutions were valid and why this one
  DofMask freed = DofMask::Zero();
};

struct BuiltScenario {
  std::shared_ptr<const VehicleModel> model;
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<Controller> controller;  ///< built with `solution` ("auto" settled)
  SimulationConfig sim;
  ResolvedSolution solution;  ///< the solution run, and why for "auto"
  /// Over model, controller and trajectory (its constructor checked `sim`). Its
  /// tracking_point() is E, the point whose errors the run logs.
  std::unique_ptr<Simulator> simulator;
};

/// The trajectory of the scenario. Throws InputError at the trajectory key.
std::unique_ptr<Trajectory> BuildTrajectory(const Scenario& scenario);

/// Builds everything. Initial state: E at the reference's first point plus initial.E_offset
/// (NED), attitude = initial.attitude_deg with the yaw relative to the reference's initial yaw,
/// the body origin placed accordingly (BodyPoseFromTrackingPoint); nu = initial.nu, or auto:
/// [U0, 0, 0, 0, 0, 0] with U0 the reference's initial speed (trajectory.speed without a start
/// ramp). Current: speed * [cos, sin, 0] of direction_deg. E: simulation.tracking_point, or
/// auto: the controller's tracking_point(). Throws InputError (ScenarioInputError).
BuiltScenario BuildScenario(const Scenario& scenario);

/// A core ConfigError raised while building `section` of the scenario ("controller",
/// "trajectory", "simulation", "vehicle"), as the error of the scenario file or of the
/// --set override it is about: the key in the file's words (SimulationConfig's dt, eta0,
/// nu0, ... are the keys of `simulation:`, `initial:` and `environment:`); the errors about
/// the vehicle or the trajectory a controller was given at their own sections.
InputError ScenarioInputError(const Scenario& scenario, const std::string& section,
                              const ConfigError& error);

}  // namespace handy::io
