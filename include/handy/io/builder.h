// From a Scenario to the objects the simulator runs: vehicle model, controller, trajectory
// and SimulationConfig (docs/conventions.md section 4 for the start).
#pragma once

#include <memory>

#include "handy/control/controller.h"
#include "handy/io/controller_config.h"
#include "handy/io/scenario.h"
#include "handy/model/vehicle_model.h"
#include "handy/sim/simulator.h"
#include "handy/trajectory/trajectory.h"

namespace handy::io {

struct BuiltScenario {
  std::shared_ptr<const VehicleModel> model;
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<Controller> controller;  ///< built with `solution` ("auto" resolved once)
  SimulationConfig sim;
  ResolvedSolution solution;  ///< the solution run, and why for "auto"
};

/// The trajectory of the scenario. Throws InputError at the trajectory key.
std::unique_ptr<Trajectory> BuildTrajectory(const Scenario& scenario);

/// Builds everything. Initial state: E at the reference's first point plus initial.E_offset
/// (NED), attitude = initial.attitude_deg with the yaw relative to the reference's initial yaw,
/// the body origin placed accordingly (BodyPoseFromTrackingPoint); nu = initial.nu, or auto:
/// [U0, 0, 0, 0, 0, 0] with U0 the reference's initial speed (trajectory.speed without a start
/// ramp). Current: speed * [cos, sin, 0] of direction_deg. Throws InputError (a core
/// ConfigError is reported at its key in the scenario file or override).
BuiltScenario BuildScenario(const Scenario& scenario);

/// ResolvedScenarioYaml (scenario.h) of a scenario already built, without building it again.
std::string ResolvedScenarioYaml(const Scenario& scenario, const BuiltScenario& built);

/// [s] the duration the run will use (simulation.duration or the trajectory's own).
double RunDuration(const Scenario& scenario, const Trajectory& trajectory);

}  // namespace handy::io
