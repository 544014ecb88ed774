// Scenario files (scenarios/*.yaml): strict loading with --set overrides. Each section is a
// struct that lists its fields once (its Serialize, include/handy/common/field.h); the
// resolved scenario that reproduces a run is written from the same lists
// (include/handy/io/resolved_scenario.h). Every key, unit and default is documented in
// docs/configuration.md.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "handy/io/controller_config.h"
#include "handy/io/vehicle_file.h"
#include "handy/io/yaml_reader.h"
#include "handy/trajectory/trajectory.h"

namespace handy::io {

/// `trajectory:`: the parameters of one kind (trajectory.h), named by kTrajectoryKinds.
using TrajectoryConfig = std::variant<SeabedScanParams, StraightLineParams>;
inline constexpr Kinds<2> kTrajectoryKinds = {{"seabed_scan", "straight_line"}};
static_assert(kTrajectoryKinds.names.size() == std::variant_size_v<TrajectoryConfig>);

/// `environment.current:`, constant and irrotational.
struct CurrentConfig {
  double speed = 0.0;          ///< [m/s]
  double direction_deg = 0.0;  ///< [deg] direction the water flows toward, north to east
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("speed", &speed, NonNegative("m/s"));
    a->Visit("direction_deg", &direction_deg, Finite("deg"));
  }
};

/// `environment:`.
struct EnvironmentConfig {
  CurrentConfig current;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("current", &current);
  }
};

/// `initial:`.
struct InitialConfig {
  Vector3 E_offset = Vector3::Zero();      ///< [m] NED offset of E from the reference start
  Vector3 attitude_deg = Vector3::Zero();  ///< [deg] roll, pitch, yaw relative to the reference
  std::optional<Vector6> nu;               ///< empty: auto, the reference's initial speed in surge
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("E_offset", &E_offset, Finite("m"));
    a->Visit("attitude_deg", &attitude_deg, Finite("deg"));
    a->Visit("nu", &nu, Finite("m/s, rad/s").OrWord("auto"));
  }
};

/// `simulation:`.
struct SimulationSettings {
  double dt = 0.01;                ///< [s]
  std::optional<double> duration;  ///< [s]; empty: auto, the trajectory's own
  /// [s] metrics (peaks, RMS, effort) from this time on; 0: the whole run.
  double metrics_from = 0.0;
  /// [m] the point (body frame) whose errors the run logs; empty: auto, the controller's E.
  std::optional<Vector3> tracking_point;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("dt", &dt, Positive("s"));
    a->Visit("duration", &duration, Positive("s").OrWord("auto"));
    a->Visit("metrics_from", &metrics_from, NonNegative("s"));
    a->Visit("tracking_point", &tracking_point, Finite("m").OrWord("auto"));
  }
};

/// The spec of `vehicle:`: a vehicle file's path (relative to the scenario) or a vehicle map.
struct VehicleFileOrMap {};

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

  /// The fields of the file (common/field.h); `vehicle` is a path or a map (ReadField below,
  /// then ParseVehicle). A new section is one line here and its struct.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name, kRequired);
    a->Visit("description", &description);
    a->Visit("vehicle", &vehicle, VehicleFileOrMap{});
    a->Visit("controller", &controller, kControllerKinds);
    a->Visit("trajectory", &trajectory, kTrajectoryKinds);
    a->Visit("environment", &environment);
    a->Visit("initial", &initial);
    a->Visit("simulation", &simulation);
  }
};

void ReadField(YamlReader& reader, const std::string& key, VehicleSpec* vehicle,
               const VehicleFileOrMap&);
void WriteField(YAML::Node* map, const std::string& key, const VehicleSpec& vehicle,
                const VehicleFileOrMap&);

/// Loads a scenario file, applies the overrides ("KEY=VALUE", VALUE parsed as YAML) to the
/// tree, then parses it strictly. A vehicle given as a path is read relative to the
/// scenario file; an override under `vehicle.` inlines that file first. Throws InputError
/// ("FILE: KEY: ..." or "--set KEY: ...").
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Parses a scenario tree (already overridden). `source` names the file for errors; relative
/// vehicle paths are resolved against the directory of source->file.
Scenario ParseScenario(const YAML::Node& root, std::shared_ptr<const YamlSource> source);

}  // namespace handy::io
