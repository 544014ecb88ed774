// Scenario files (scenarios/*.yaml): strict loading with --set overrides. Each section is a
// struct that lists its fields once (its Serialize, include/handy/common/field.h); the
// resolved scenario that reproduces a run is written from the same lists
// (include/handy/io/resolved_scenario.h). Every key, unit and default is documented in
// docs/configuration.md.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "handy/io/controller_config.h"
#include "handy/io/vehicle_file.h"
#include "handy/io/yaml_reader.h"
#include "handy/model/perturbation.h"
#include "handy/sim/plant.h"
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
  /// The controller runs every control_every plant steps, its output held in between.
  int control_every = 1;
  /// The plant's attitude: Euler angles (eq. 2) or a unit quaternion (docs/plant.md).
  PlantAttitude attitude = PlantAttitude::kEuler;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("dt", &dt, Positive("s"));
    a->Visit("duration", &duration, Positive("s").OrWord("auto"));
    a->Visit("metrics_from", &metrics_from, NonNegative("s"));
    a->Visit("tracking_point", &tracking_point, Finite("m").OrWord("auto"));
    a->Visit("control_every", &control_every, AtLeast(1));
    a->Visit("attitude", &attitude, kAttitudeNames);
  }
  static constexpr std::array<Choice<PlantAttitude>, 2> kAttitudeNames = {
      {{PlantAttitude::kEuler, "euler"}, {PlantAttitude::kQuaternion, "quaternion"}}};
};

/// The spec of `vehicle:`: a vehicle file's path (relative to the scenario) or a vehicle map.
struct VehicleFileOrMap {};

/// `plant:`: the vehicle the simulation moves, apart from the controller's (docs/plant.md).
/// Absent (or neither key given): the plant is the controller's vehicle, as before.
struct PlantConfig {
  /// Its own vehicle (a file relative to the scenario, or a map); empty: the scenario's.
  std::optional<VehicleSpec> vehicle;
  /// Applied to that vehicle (the defaults change nothing).
  VehiclePerturbation perturb;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("vehicle", &vehicle, VehicleFileOrMap{});
    a->Visit("perturb", &perturb);
  }
  /// The plant differs from the controller's vehicle object (its own vehicle or a perturbation).
  bool apart() const { return vehicle.has_value() || !IsIdentity(perturb); }
};

/// One of `faults:`: a thruster of the plant stuck at `force` from time `at` on.
struct FaultConfig {
  std::string thruster;  ///< its name in the plant's vehicle
  double at = 0.0;       ///< [s]
  double force = 0.0;    ///< [N]; 0: a dead thruster
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("thruster", &thruster, kRequired);
    a->Visit("at", &at, NonNegative("s").Required());
    a->Visit("force", &force, Finite("N"));
  }
};

/// `sensors.noise:`, the standard deviations of the Gaussian noise per DOF.
struct SensorNoiseConfig {
  Vector6 eta = Vector6::Zero();  ///< [m, m, m, rad, rad, rad]
  Vector6 nu = Vector6::Zero();   ///< [m/s, m/s, m/s, rad/s, rad/s, rad/s]
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("eta", &eta, NonNegative("m, rad").OneForAll());
    a->Visit("nu", &nu, NonNegative("m/s, rad/s").OneForAll());
  }
};

/// `sensors:`: what the controller is given instead of the true state (sim/sensors.h).
struct SensorsConfig {
  SensorNoiseConfig noise;
  int seed = 1;   ///< of the noise (a sweep's run i: RunSeed(seed, i), sim/run_seed.h)
  int delay = 0;  ///< [control periods]
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("noise", &noise);
    a->Visit("seed", &seed, AtLeast(0));
    a->Visit("delay", &delay, AtLeast(0));
  }
};

/// `output:`: what a run writes (docs/configuration.md, "Bounded runs").
struct OutputConfig {
  /// timeseries.csv gets every N-th sample (t_0, t_N, t_2N, ...) and the final one; the metrics
  /// still count every sample. 1: every sample.
  int every = 1;
  /// The most rows a run's timeseries.csv may have (and the most samples compare holds in memory
  /// for a run); a run over it is refused before it starts.
  int max_samples = 10000000;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("every", &every, AtLeast(1));
    a->Visit("max_samples", &max_samples, AtLeast(1));
  }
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
  PlantConfig plant;
  std::vector<FaultConfig> faults;
  SensorsConfig sensors;
  OutputConfig output;
  /// The scenario file and the overrides applied, so that errors found later (building)
  /// name the right file or override.
  std::shared_ptr<const YamlSource> source;
  /// Not in the file: the index of this run in a sweep, whose noise seed is then
  /// RunSeed(sensors.seed, index) (sim/run_seed.h), so that the sweep's runs get different,
  /// reproducible noise.
  std::optional<std::uint64_t> batch_run;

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
    a->Visit("plant", &plant);
    a->Visit("faults", &faults, ListSize{0, 64});
    a->Visit("sensors", &sensors);
    a->Visit("output", &output);
  }
};

void ReadField(YamlReader& reader, const std::string& key, VehicleSpec* vehicle,
               const VehicleFileOrMap&);
void WriteField(YAML::Node* map, const std::string& key, const VehicleSpec& vehicle,
                const VehicleFileOrMap&);
/// The plant's vehicle: absent, empty; else as the scenario's (its file relative to the
/// scenario, errors under plant.vehicle); written only when given.
void ReadField(YamlReader& reader, const std::string& key, std::optional<VehicleSpec>* vehicle,
               const VehicleFileOrMap&);
void WriteField(YAML::Node* map, const std::string& key, const std::optional<VehicleSpec>& vehicle,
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
