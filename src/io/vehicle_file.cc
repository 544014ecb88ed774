#include "handy/io/vehicle_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "handy/common/angles.h"
#include "handy/common/error.h"

namespace handy::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The dimensions of a solid of `shape` (cylinder: length, radius; box: size; ellipsoid:
/// semi_axes), read from `r` (an `inertia:` or a `geometry:` map).
HullGeometry ReadSolid(YamlReader& r, const std::string& shape) {
  HullGeometry g;
  if (shape == "cylinder") {
    g.shape = HullGeometry::Shape::kCylinder;
    g.length = r.Number("length", {Sign::kPositive, "m"});
    g.radius = r.Number("radius", {Sign::kPositive, "m"});
  } else if (shape == "box") {
    g.shape = HullGeometry::Shape::kBox;
    g.size = r.Vec3("size", {Sign::kPositive, "m"});
  } else {
    g.shape = HullGeometry::Shape::kEllipsoid;
    g.semi_axes = r.Vec3("semi_axes", {Sign::kPositive, "m"});
  }
  return g;
}

/// The optional `geometry:` section (drawing only).
HullGeometry ReadGeometry(YamlReader& r) {
  const std::string shape = r.Choice("shape", "", {"cylinder", "box", "ellipsoid"});
  HullGeometry g = ReadSolid(r, shape);
  g.center = r.Vec3("center", Vector3::Zero(), {Sign::kAny, "m"});
  r.Done();
  return g;
}

/// Rigid-body inertia about the CG, exactly one of the forms of docs/configuration.md; the
/// solid of the `shape` form in `*solid`.
Matrix3 ReadInertia(YamlReader& r, double m, std::optional<HullGeometry>* solid) {
  const bool has_shape = r.Has("shape"), has_diag = r.Has("diagonal"), has_matrix = r.Has("matrix");
  if (int(has_shape) + int(has_diag) + int(has_matrix) != 1) {
    std::string given;
    for (const char* k : {"shape", "diagonal", "matrix"})
      if (r.Has(k)) given += std::string(given.empty() ? "" : " and ") + k;
    throw r.Error("",
                  "expected exactly one of shape (cylinder | box | ellipsoid), diagonal or "
                  "matrix, got " +
                      (given.empty() ? std::string("none") : given));
  }
  Matrix3 I = Matrix3::Zero();
  if (has_diag) {
    I = r.Vec3("diagonal", {Sign::kPositive, "kg m^2"}).asDiagonal();
  } else if (has_matrix) {
    I = r.Mat3("matrix", {Sign::kAny, "kg m^2"});
    for (int i = 0; i < 3; ++i) {
      if (!(I(i, i) > 0.0)) {
        throw r.Error(fmt::format("matrix[{}][{}]", i, i),
                      fmt::format("expected a number > 0 [kg m^2] (a diagonal moment of "
                                  "inertia), got {}",
                                  I(i, i)));
      }
    }
  } else {
    const std::string shape = r.Choice("shape", "", {"cylinder", "box", "ellipsoid"});
    const HullGeometry g = ReadSolid(r, shape);
    *solid = g;
    if (g.shape == HullGeometry::Shape::kCylinder) {
      // Solid cylinder along x (docs/conventions.md section 3).
      const double L = g.length, rad = g.radius;
      I = Vector3(m * rad * rad / 2.0, m * (3 * rad * rad + L * L) / 12.0,
                  m * (3 * rad * rad + L * L) / 12.0)
              .asDiagonal();
    } else if (g.shape == HullGeometry::Shape::kBox) {
      const Vector3& s = g.size;
      I = Vector3(m * (s.y() * s.y() + s.z() * s.z()) / 12.0,
                  m * (s.x() * s.x() + s.z() * s.z()) / 12.0,
                  m * (s.x() * s.x() + s.y() * s.y()) / 12.0)
              .asDiagonal();
    } else {
      const Vector3& a = g.semi_axes;
      I = Vector3(m * (a.y() * a.y() + a.z() * a.z()) / 5.0,
                  m * (a.x() * a.x() + a.z() * a.z()) / 5.0,
                  m * (a.x() * a.x() + a.y() * a.y()) / 5.0)
              .asDiagonal();
    }
  }
  r.Done();
  return I;
}

/// Unit direction; normalised until it is a fixed point of normalisation, so that writing it
/// and reading it back gives the same bits.
Vector3 UnitDirection(Vector3 d) {
  for (int i = 0; i < 4; ++i) {
    const Vector3 n = d.normalized();
    if (n == d) break;
    d = n;
  }
  return d;
}

/// A thruster name becomes the timeseries column F_<name>: letters, digits, _ - . + only (no
/// comma, quote or space to break the CSV header), 1 to 32 of them.
bool IsColumnName(const std::string& name) {
  return !name.empty() && name.size() <= 32 && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == '+';
  });
}

Thruster ReadThruster(YamlReader& r) {
  Thruster t;
  t.name = r.String("name");
  if (!IsColumnName(t.name)) {
    throw r.Error("name",
                  "expected a name of 1 to 32 letters, digits, _ - . + (it names the "
                  "timeseries column F_<name>), got " +
                      QuotedText(t.name));
  }
  t.position = r.Vec3("position", {Sign::kAny, "m"});
  const Vector3 d = r.Vec3("direction", {Sign::kAny, ""});
  if (!(d.norm() > 1e-9))
    throw r.Expected("direction", "a non-zero direction vector", r.Get("direction"));
  t.direction = UnitDirection(d);
  t.min_force = r.Number("min", -kInf, {Sign::kAny, "N", true});
  t.max_force = r.Number("max", kInf, {Sign::kAny, "N", true});
  if (t.min_force > t.max_force) {
    throw r.Error("min", fmt::format("expected min <= max, got min = {} N, max = {} N", t.min_force,
                                     t.max_force));
  }
  // The thruster's response to its command (actuation/thruster_dynamics.h); the defaults are
  // an instant thruster.
  t.time_constant = r.Number("time_constant", 0.0, {Sign::kNonNegative, "s"});
  t.rate_limit = r.Number("rate_limit", kInf, {Sign::kPositive, "N/s", true});
  t.dead_band = r.Number("dead_band", 0.0, {Sign::kNonNegative, "N"});
  r.Done();
  return t;
}

/// Maps a core key such as "thrusters[2] (T3).direction" to the file's "thrusters[2].direction".
std::string FileKey(std::string key) {
  const size_t open = key.find(" (");
  if (open != std::string::npos) {
    const size_t close = key.find(')', open);
    if (close != std::string::npos) key.erase(open, close - open + 1);
  }
  return key;
}

}  // namespace

const char* ShapeName(HullGeometry::Shape shape) {
  switch (shape) {
    case HullGeometry::Shape::kCylinder:
      return "cylinder";
    case HullGeometry::Shape::kBox:
      return "box";
    case HullGeometry::Shape::kEllipsoid:
      return "ellipsoid";
  }
  return "cylinder";
}

VehicleSpec ParseVehicle(YamlReader& r, VehicleRole role) {
  VehicleSpec spec;
  VehicleParams& p = spec.params;
  p.name = r.String("name");
  spec.source = r.String("source", "");
  p.mass = r.Number("mass", {Sign::kPositive, "kg"});
  p.r_G = r.Vec3("center_of_gravity", Vector3::Zero(), {Sign::kAny, "m"});
  p.r_B = r.Vec3("center_of_buoyancy", Vector3::Zero(), {Sign::kAny, "m"});
  std::optional<HullGeometry> inertia_solid;
  {
    YamlReader inertia = r.Map("inertia");
    p.inertia_G = ReadInertia(inertia, p.mass, &inertia_solid);
  }
  // Added mass is usually <= 0 (Fossen's sign); other values are accepted when M stays
  // positive definite, which ValidateVehicleParams checks.
  p.added_mass = r.Vec6("added_mass", {Sign::kAny, "kg or kg m^2"});
  if (auto damping = r.OptionalMap("damping")) {
    p.linear_damping = damping->Vec6("linear", Vector6::Zero(), {Sign::kNonPositive, ""});
    p.quadratic_damping = damping->Vec6("quadratic", Vector6::Zero(), {Sign::kNonPositive, ""});
    damping->Done();
  }
  const double g = r.Number("gravity", 9.81, {Sign::kPositive, "m/s^2"});
  const double rho = r.Number("water_density", 1025.0, {Sign::kPositive, "kg/m^3"});
  p.weight = r.IsWord("weight", "auto") || !r.Has("weight")
                 ? p.mass * g
                 : r.Number("weight", {Sign::kNonNegative, "N", false, "auto"});
  if (!r.Has("buoyancy")) {
    throw r.Error("buoyancy", "missing required key (a force [N] or {volume: V [m^3]})");
  }
  if (r.Get("buoyancy").IsMap()) {
    YamlReader b = r.Map("buoyancy");
    p.buoyancy = rho * b.Number("volume", {Sign::kNonNegative, "m^3"}) * g;  // B = rho V g
    b.Done();
  } else {
    const YAML::Node n = r.Get("buoyancy");
    if (!n.IsScalar()) throw r.Expected("buoyancy", "a number >= 0 [N] or {volume: V [m^3]}", n);
    p.buoyancy = r.Number("buoyancy", {Sign::kNonNegative, "N"});
  }
  p.munk_moment = r.Bool("munk_moment", true);
  if (auto geometry = r.OptionalMap("geometry")) {
    spec.geometry = ReadGeometry(*geometry);
  } else if (inertia_solid) {
    spec.geometry = inertia_solid;
    spec.geometry->center = p.r_B;
  }
  for (YamlReader& t : r.MapList("thrusters", 1, kMaxThrusters))
    p.thrusters.push_back(ReadThruster(t));
  r.Done();
  try {
    ValidateVehicleParams(p, role);
  } catch (const ConfigError& e) {
    throw YamlReader::ErrorAtPath(r.source(), FileKey(e.key()), e.message());
  }
  return spec;
}

VehicleSpec LoadVehicleFile(const std::string& path) {
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  YamlReader r(LoadYamlFile(path), source);
  VehicleSpec spec = ParseVehicle(r);
  spec.file = path;
  return spec;
}

YAML::Node VehicleToYaml(const VehicleSpec& v) {
  const VehicleParams& p = v.params;
  YAML::Node n(YAML::NodeType::Map);
  n["name"] = p.name;
  if (!v.source.empty()) n["source"] = v.source;
  n["mass"] = YamlNumber(p.mass);
  n["center_of_gravity"] = YamlList(p.r_G);
  n["center_of_buoyancy"] = YamlList(p.r_B);
  YAML::Node rows(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) rows.push_back(YamlList(Vector3(p.inertia_G.row(i).transpose())));
  rows.SetStyle(YAML::EmitterStyle::Flow);
  n["inertia"]["matrix"] = rows;
  n["added_mass"] = YamlList(p.added_mass);
  n["damping"]["linear"] = YamlList(p.linear_damping);
  n["damping"]["quadratic"] = YamlList(p.quadratic_damping);
  n["weight"] = YamlNumber(p.weight);
  n["buoyancy"] = YamlNumber(p.buoyancy);
  n["munk_moment"] = p.munk_moment;
  if (v.geometry) {
    const HullGeometry& g = *v.geometry;
    YAML::Node gn(YAML::NodeType::Map);
    gn["shape"] = ShapeName(g.shape);
    switch (g.shape) {
      case HullGeometry::Shape::kCylinder:
        gn["length"] = YamlNumber(g.length);
        gn["radius"] = YamlNumber(g.radius);
        break;
      case HullGeometry::Shape::kBox:
        gn["size"] = YamlList(g.size);
        break;
      case HullGeometry::Shape::kEllipsoid:
        gn["semi_axes"] = YamlList(g.semi_axes);
        break;
    }
    gn["center"] = YamlList(g.center);
    n["geometry"] = gn;
  }
  YAML::Node thrusters(YAML::NodeType::Sequence);
  for (const Thruster& t : p.thrusters) {
    YAML::Node tn(YAML::NodeType::Map);
    tn["name"] = t.name;
    tn["position"] = YamlList(t.position);
    tn["direction"] = YamlList(t.direction);
    tn["min"] = YamlNumber(t.min_force);
    tn["max"] = YamlNumber(t.max_force);
    tn["time_constant"] = YamlNumber(t.time_constant);
    tn["rate_limit"] = YamlNumber(t.rate_limit);
    tn["dead_band"] = YamlNumber(t.dead_band);
    thrusters.push_back(tn);
  }
  n["thrusters"] = thrusters;
  return n;
}

}  // namespace handy::io
