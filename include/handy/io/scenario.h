// Scenario files (scenarios/*.yaml): strict loading with --set overrides, and the resolved
// scenario (every default explicit, the vehicle inline) that reproduces a run bit for bit.
// Every key, unit and default is documented in docs/configuration.md.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "handy/io/controller_config.h"
#include "handy/io/vehicle_file.h"
#include "handy/io/yaml_reader.h"

namespace handy::io {

/// `trajectory:`. Angles in degrees as in the file; the builder converts them.
struct TrajectoryConfig {
  std::string kind = "seabed_scan";  ///< seabed_scan | straight_line
  // seabed_scan
  int rails = 3;
  double rail_length = 10.0;  ///< [m]
  double turn_radius = 1.5;   ///< [m]
  bool first_turn_starboard = true;
  std::string junctions = "arc";  ///< arc | eased (sin^2 easements, trajectory/easement.h)
  double easement_length = 1.0;   ///< [m] each easement of an eased turn
  // straight_line
  double length = 20.0;  ///< [m]
  // both
  double speed = 0.25;              ///< [m/s]
  double depth = 2.0;               ///< [m]
  Vector2 start = Vector2::Zero();  ///< [m] north, east
  double heading_deg = 0.0;         ///< [deg] first direction, from north to east
  double ramp_time = 0.0;           ///< [s]
};

/// `environment:`.
struct EnvironmentConfig {
  double current_speed = 0.0;          ///< [m/s]
  double current_direction_deg = 0.0;  ///< [deg] direction the water flows toward
};

/// `initial:`.
struct InitialConfig {
  Vector3 E_offset = Vector3::Zero();      ///< [m] NED offset of E from the reference start
  Vector3 attitude_deg = Vector3::Zero();  ///< [deg] roll, pitch, yaw relative to the reference
  std::optional<Vector6> nu;               ///< empty: auto, the reference's initial speed in surge
};

/// `simulation:`.
struct SimulationSettings {
  double dt = 0.01;                ///< [s]
  std::optional<double> duration;  ///< [s]; empty: auto, the trajectory's own
  /// [s] metrics (peaks, RMS, effort) from this time on; 0: the whole run.
  double metrics_from = 0.0;
};

struct Scenario {
  std::string name;
  std::string description;
  VehicleSpec vehicle;  ///< vehicle.file says where it came from (empty: inline)
  ControllerConfig controller;
  TrajectoryConfig trajectory;
  EnvironmentConfig environment;
  InitialConfig initial;
  SimulationSettings simulation;
  /// The scenario file and the overrides applied, so that errors found later (building)
  /// name the right file or override.
  std::shared_ptr<const YamlSource> source;
};

/// Loads a scenario file, applies the overrides ("KEY=VALUE", VALUE parsed as YAML) to the
/// tree, then parses it strictly. A vehicle given as a path is read relative to the
/// scenario file; an override under `vehicle.` inlines that file first. Throws InputError
/// ("FILE: KEY: ..." or "--set KEY: ...").
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Parses a scenario tree (already overridden). `source` names the file for errors; relative
/// vehicle paths are resolved against the directory of source->file.
Scenario ParseScenario(const YAML::Node& root, std::shared_ptr<const YamlSource> source);

/// The resolved scenario as YAML text: every key explicit, auto values replaced by the values
/// used (initial.nu, simulation.duration, weight, buoyancy), the vehicle inline. Loading it
/// gives a scenario whose run is bit for bit the same. Throws like BuildScenario.
std::string ResolvedScenarioYaml(const Scenario& scenario);

}  // namespace handy::io
