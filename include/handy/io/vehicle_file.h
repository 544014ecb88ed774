// Vehicle files (vehicles/*.yaml): strict loading into VehicleParams and writing back.
// Every key, unit and default is documented in docs/configuration.md.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "handy/io/yaml_reader.h"
#include "handy/model/vehicle_model.h"

namespace handy::io {

/// The hull's outer shape, for drawing only (`handy view`): the dynamics never read it.
/// From the vehicle file's `geometry:` section, else from the shape of its `inertia:`.
struct HullGeometry {
  enum class Shape { kCylinder, kBox, kEllipsoid };
  Shape shape = Shape::kCylinder;
  double length = 0.0;                  ///< [m] cylinder: along body x
  double radius = 0.0;                  ///< [m] cylinder
  Vector3 size = Vector3::Zero();       ///< [m] box: lx, ly, lz
  Vector3 semi_axes = Vector3::Zero();  ///< [m] ellipsoid: a, b, c
  Vector3 center = Vector3::Zero();     ///< [m] the shape's centre in the body frame
};

/// The name of a shape in vehicle files: "cylinder", "box" or "ellipsoid".
const char* ShapeName(HullGeometry::Shape shape);

/// A vehicle as read from a file or an inline map.
struct VehicleSpec {
  VehicleParams params;
  /// `geometry:` of the file; when absent, the solid of `inertia: {shape: ...}` centred on the
  /// centre of buoyancy (the centroid of the displaced hull); none for the other inertia forms.
  std::optional<HullGeometry> geometry;
  std::string source;  ///< the file's "source:" text (where the numbers come from)
  std::string file;    ///< path the vehicle was loaded from; empty for an inline map
};

/// Reads a vehicle map: every key checked, derived values filled (inertia from a shape,
/// weight auto, buoyancy from a volume, unit thrust directions), then ValidateVehicleParams,
/// whose ConfigError becomes an InputError at the same key; `role` says whose vehicle it is (a
/// plant's thrusters need not actuate a DOF independently). Throws InputError.
VehicleSpec ParseVehicle(YamlReader& reader, VehicleRole role = VehicleRole::kController);

/// Loads and parses a vehicle file. Throws InputError naming the file and key.
VehicleSpec LoadVehicleFile(const std::string& path);

/// The vehicle as a map with every key explicit (inertia as a matrix about the CG, weight
/// and buoyancy in newtons, thruster limits, the hull geometry when there is one, also when
/// it came from the inertia's shape), in the shortest text that reads back to the
/// same doubles: ParseVehicle of it gives the same VehicleParams bit for bit.
YAML::Node VehicleToYaml(const VehicleSpec& vehicle);

}  // namespace handy::io
