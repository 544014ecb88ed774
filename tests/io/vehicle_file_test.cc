// Vehicle files: vehicles/rsm.yaml is exactly the RSM of the fixtures, every inertia form
// gives its formula, the written form reads back bit for bit, and every bad input (a bad
// thruster, inertia, limits) names the file, the thruster and the key.
#include <gtest/gtest.h>

#include <cmath>

#include "handy/io/input_error.h"
#include "handy/io/vehicle_file.h"
#include "testing/cli.h"
#include "testing/fixtures.h"

namespace handy::io {
namespace {

using handy::testing::TempDir;
using handy::testing::WriteFile;

const std::string kRsm = std::string(HANDY_SOURCE_DIR) + "/vehicles/rsm.yaml";

void ExpectSameParams(const VehicleParams& a, const VehicleParams& b, bool exact_derived) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.r_G, b.r_G);
  EXPECT_EQ(a.r_B, b.r_B);
  EXPECT_EQ(a.inertia_G, b.inertia_G);
  EXPECT_EQ(a.added_mass, b.added_mass);
  EXPECT_EQ(a.linear_damping, b.linear_damping);
  EXPECT_EQ(a.quadratic_damping, b.quadratic_damping);
  EXPECT_EQ(a.weight, b.weight);
  if (exact_derived) {
    EXPECT_EQ(a.buoyancy, b.buoyancy);
  } else {
    EXPECT_DOUBLE_EQ(a.buoyancy, b.buoyancy);  // rho V g vs the fixture's product order
  }
  EXPECT_EQ(a.munk_moment, b.munk_moment);
  ASSERT_EQ(a.thrusters.size(), b.thrusters.size());
  for (size_t k = 0; k < a.thrusters.size(); ++k) {
    SCOPED_TRACE(a.thrusters[k].name);
    EXPECT_EQ(a.thrusters[k].name, b.thrusters[k].name);
    EXPECT_EQ(a.thrusters[k].position, b.thrusters[k].position);
    EXPECT_EQ(a.thrusters[k].direction, b.thrusters[k].direction);
    EXPECT_EQ(a.thrusters[k].min_force, b.thrusters[k].min_force);
    EXPECT_EQ(a.thrusters[k].max_force, b.thrusters[k].max_force);
    EXPECT_EQ(a.thrusters[k].time_constant, b.thrusters[k].time_constant);
    EXPECT_EQ(a.thrusters[k].rate_limit, b.thrusters[k].rate_limit);
    EXPECT_EQ(a.thrusters[k].dead_band, b.thrusters[k].dead_band);
  }
}

TEST(VehicleFile, RsmFileIsTheFixtureRsm) {
  const VehicleSpec v = LoadVehicleFile(kRsm);
  ExpectSameParams(v.params, handy::testing::RsmParams(), false);
  EXPECT_NEAR(v.params.buoyancy, 189.54, 0.005);  // docs/conventions.md section 3
  EXPECT_NEAR(v.params.weight, 183.45, 0.005);
  EXPECT_EQ(v.file, kRsm);
  EXPECT_FALSE(v.source.empty());
}

TEST(VehicleFile, WrittenFormReadsBackBitForBit) {
  VehicleSpec v = LoadVehicleFile(kRsm);
  v.params.thrusters[0].direction = Vector3(0.3, 1.7, -0.2).normalized();  // not a unit axis
  v.params.thrusters[0].max_force = 12.5;
  v.params.thrusters[1].time_constant = 0.0123;  // the response, written and read back
  v.params.thrusters[2].rate_limit = 40.0;
  v.params.thrusters[3].dead_band = 0.15;
  v.params.inertia_G(0, 1) = v.params.inertia_G(1, 0) = 0.01;
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "v.yaml", EmitYaml(VehicleToYaml(v)));
  const VehicleSpec back = LoadVehicleFile(file);
  ExpectSameParams(back.params, v.params, true);
  EXPECT_EQ(back.source, v.source);
}

/// The RSM file with one key replaced (value in YAML) or removed (value empty).
std::string RsmWith(const TempDir& dir, const std::string& key, const std::string& value) {
  YAML::Node root = YAML::LoadFile(kRsm);
  if (value.empty()) {
    root.remove(key);
  } else {
    ApplyOverride(root, {key, value});
  }
  return WriteFile(dir.path() / "bad.yaml", EmitYaml(root));
}

TEST(VehicleFile, InertiaFormsGiveTheirFormulas) {
  TempDir dir;
  const double m = 18.7;
  const Matrix3 box =
      LoadVehicleFile(RsmWith(dir, "inertia", "{shape: box, size: [0.6, 0.2, 0.3]}"))
          .params.inertia_G;
  EXPECT_DOUBLE_EQ(box(0, 0), m * (0.04 + 0.09) / 12.0);
  EXPECT_DOUBLE_EQ(box(1, 1), m * (0.36 + 0.09) / 12.0);
  EXPECT_DOUBLE_EQ(box(2, 2), m * (0.36 + 0.04) / 12.0);
  const Matrix3 ell =
      LoadVehicleFile(RsmWith(dir, "inertia", "{shape: ellipsoid, semi_axes: [0.3, 0.1, 0.1]}"))
          .params.inertia_G;
  EXPECT_DOUBLE_EQ(ell(0, 0), m * 0.02 / 5.0);
  EXPECT_DOUBLE_EQ(ell(1, 1), m * 0.1 / 5.0);
  const Matrix3 diag =
      LoadVehicleFile(RsmWith(dir, "inertia", "{diagonal: [0.1, 0.6, 0.7]}")).params.inertia_G;
  EXPECT_EQ(diag, Vector3(0.1, 0.6, 0.7).asDiagonal().toDenseMatrix());
  const Matrix3 full =
      LoadVehicleFile(
          RsmWith(dir, "inertia", "{matrix: [[0.1, 0.01, 0], [0.01, 0.6, 0], [0, 0, 0.7]]}"))
          .params.inertia_G;
  EXPECT_EQ(full(0, 1), 0.01);
  EXPECT_EQ(full(2, 2), 0.7);
  // Weight as a number, buoyancy as a number, thrust limits.
  EXPECT_EQ(LoadVehicleFile(RsmWith(dir, "weight", "180")).params.weight, 180.0);
  EXPECT_EQ(LoadVehicleFile(RsmWith(dir, "buoyancy", "190")).params.buoyancy, 190.0);
  const VehicleParams lim = LoadVehicleFile(RsmWith(dir, "thrusters[1].min", "-7")).params;
  EXPECT_EQ(lim.thrusters[1].min_force, -7.0);
  EXPECT_TRUE(std::isinf(lim.thrusters[1].max_force));
  // A direction is normalised on load.
  EXPECT_EQ(LoadVehicleFile(RsmWith(dir, "thrusters[2].direction", "[0, 0, 3]"))
                .params.thrusters[2]
                .direction,
            Vector3(0, 0, 1));
}

void ExpectSameGeometry(const HullGeometry& a, const HullGeometry& b) {
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.size, b.size);
  EXPECT_EQ(a.semi_axes, b.semi_axes);
  EXPECT_EQ(a.center, b.center);
}

// The hull drawn by `handy view`: the file's geometry:, else the inertia's solid centred on the
// centre of buoyancy, else none; it never changes the dynamics, and it is written back (so the
// run folder's resolved scenario keeps it).
TEST(VehicleFile, HullGeometryFromTheFileOrTheInertiaShape) {
  TempDir dir;
  const VehicleSpec rsm = LoadVehicleFile(kRsm);
  ASSERT_TRUE(rsm.geometry.has_value());
  EXPECT_EQ(rsm.geometry->shape, HullGeometry::Shape::kCylinder);
  EXPECT_EQ(rsm.geometry->length, 0.6);
  EXPECT_EQ(rsm.geometry->radius, 0.1);
  EXPECT_EQ(rsm.geometry->center, rsm.params.r_B);

  YAML::Node moved = YAML::LoadFile(kRsm);
  moved["center_of_buoyancy"] = YAML::Load("[0.01, 0, -0.02]");
  const VehicleSpec shifted = LoadVehicleFile(WriteFile(dir.path() / "cb.yaml", EmitYaml(moved)));
  EXPECT_EQ(shifted.geometry->center, Vector3(0.01, 0, -0.02));

  const VehicleSpec box = LoadVehicleFile(
      RsmWith(dir, "geometry", "{shape: box, size: [0.5, 0.3, 0.2], center: [0.05, 0, -0.02]}"));
  ASSERT_TRUE(box.geometry.has_value());
  EXPECT_EQ(box.geometry->shape, HullGeometry::Shape::kBox);
  EXPECT_EQ(box.geometry->size, Vector3(0.5, 0.3, 0.2));
  EXPECT_EQ(box.geometry->center, Vector3(0.05, 0, -0.02));
  ExpectSameParams(box.params, rsm.params, true);  // drawing only: the model is RSM's

  const VehicleSpec ell =
      LoadVehicleFile(RsmWith(dir, "geometry", "{shape: ellipsoid, semi_axes: [0.3, 0.1, 0.1]}"));
  EXPECT_EQ(ell.geometry->shape, HullGeometry::Shape::kEllipsoid);
  EXPECT_EQ(ell.geometry->semi_axes, Vector3(0.3, 0.1, 0.1));
  EXPECT_EQ(ell.geometry->center, Vector3::Zero());

  EXPECT_FALSE(
      LoadVehicleFile(RsmWith(dir, "inertia", "{diagonal: [0.1, 0.6, 0.7]}")).geometry.has_value());

  for (const VehicleSpec* v : {&rsm, &box, &ell}) {
    const std::string file = WriteFile(dir.path() / "back.yaml", EmitYaml(VehicleToYaml(*v)));
    const VehicleSpec back = LoadVehicleFile(file);
    ASSERT_TRUE(back.geometry.has_value());
    ExpectSameGeometry(*back.geometry, *v->geometry);
  }
}

struct BadCase {
  const char* what;
  const char* key;  // key to replace (YAML value) or remove (empty value)
  const char* value;
  const char* message;  // expected message after "FILE: "
};

class BadVehicle : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadVehicle, NamesFileKeyAndExpectation) {
  const BadCase& c = GetParam();
  TempDir dir;
  const std::string file = RsmWith(dir, c.key, c.value);
  try {
    LoadVehicleFile(file);
    FAIL() << "no error for " << c.what;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": " + c.message) << c.what;
    EXPECT_EQ(e.where(), file);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadVehicle,
    ::testing::Values(
        BadCase{"missing key", "mass", "", "mass: missing required key"},
        BadCase{"unknown key", "colour", "red",
                "colour: unknown key (valid keys at the top level: name, source, mass, "
                "center_of_gravity, center_of_buoyancy, inertia, added_mass, damping, gravity, "
                "water_density, weight, buoyancy, munk_moment, geometry, thrusters)"},
        BadCase{"wrong type", "mass", "heavy", "mass: expected a number > 0 [kg], got heavy"},
        BadCase{"negative mass", "mass", "-18.7", "mass: expected a number > 0 [kg], got -18.7"},
        BadCase{"negative inertia", "inertia", "{diagonal: [0.1, -0.6, 0.6]}",
                "inertia.diagonal[1]: expected a number > 0 [kg m^2], got -0.6"},
        BadCase{"inertia not positive definite", "inertia",
                "{matrix: [[0.1, 0.5, 0], [0.5, 0.6, 0], [0, 0, 0.6]]}",
                "inertia: the inertia matrix must be positive definite (smallest eigenvalue "
                "-0.2090169943749474)"},
        BadCase{"two inertia forms", "inertia.diagonal", "[1, 1, 1]",
                "inertia: expected exactly one of shape (cylinder | box | ellipsoid), diagonal "
                "or matrix, got shape and diagonal"},
        BadCase{"mass matrix not positive definite", "added_mass",
                "[-1.88, -18.8, 30, 0, -0.564, -0.564]",
                "added_mass: the mass matrix M = M_RB + M_A is not positive definite (smallest "
                "eigenvalue -11.3); added-mass coefficients X_udot..N_rdot are usually <= 0"},
        BadCase{"NaN", "damping.quadratic", "[-20.4, .nan, -156, -0.388, -8.41, -8.41]",
                "damping.quadratic[1]: expected a number <= 0, got .nan"},
        BadCase{"short list", "center_of_gravity", "[0, 0]",
                "center_of_gravity: expected a list of 3 numbers [m], got a list of 2 items"},
        BadCase{"weight word", "weight", "heavy",
                "weight: expected a number >= 0 [N] or auto, got heavy"},
        BadCase{"zero direction", "thrusters[3].direction", "[0, 0, 0]",
                "thrusters[3].direction: expected a non-zero direction vector, got a list of 3 "
                "items"},
        BadCase{"duplicate thruster", "thrusters[1].name", "T1",
                "thrusters[1].name: duplicate thruster name 'T1'"},
        BadCase{"unknown thruster key", "thrusters[0].power", "5",
                "thrusters[0].power: unknown key (valid keys under thrusters[0]: name, position, "
                "direction, min, max, time_constant, rate_limit, dead_band)"},
        BadCase{"negative time constant", "thrusters[1].time_constant", "-0.1",
                "thrusters[1].time_constant: expected a number >= 0 [s], got -0.1"},
        BadCase{"infinite time constant", "thrusters[1].time_constant", ".inf",
                "thrusters[1].time_constant: expected a number >= 0 [s], got .inf"},
        BadCase{"zero rate limit", "thrusters[2].rate_limit", "0",
                "thrusters[2].rate_limit: expected a number > 0 [N/s], got 0"},
        BadCase{"negative dead band", "thrusters[3].dead_band", "-1",
                "thrusters[3].dead_band: expected a number >= 0 [N], got -1"},
        BadCase{"min above max", "thrusters[0]",
                "{name: T1, position: [-0.3, -0.2, 0], direction: [1, 0, 0], min: 30, max: 20}",
                "thrusters[0].min: expected min <= max, got min = 30 N, max = 20 N"},
        BadCase{"unknown hull shape", "geometry", "{shape: sphere, radius: 0.1}",
                "geometry.shape: expected one of cylinder | box | ellipsoid, got sphere"},
        BadCase{"hull without its size", "geometry", "{shape: cylinder, length: 0.6}",
                "geometry.radius: missing required key"},
        BadCase{"negative hull size", "geometry", "{shape: box, size: [0.5, -0.3, 0.2]}",
                "geometry.size[1]: expected a number > 0 [m], got -0.3"},
        BadCase{"unknown hull key", "geometry",
                "{shape: cylinder, length: 0.6, radius: 0.1, "
                "colour: red}",
                "geometry.colour: unknown key (valid keys under geometry: shape, length, radius, "
                "center)"},
        BadCase{"no thrusters", "thrusters", "[]",
                "thrusters: expected a list of 1 to 16 maps, got a list of 0 items"}));

TEST(VehicleFile, QuotedNumberIsAString) {
  TempDir dir;
  std::string text = handy::testing::ReadFile(kRsm);
  text.replace(text.find("mass: 18.7"), 10, "mass: '18.7'");
  const std::string file = WriteFile(dir.path() / "quoted.yaml", text);
  try {
    LoadVehicleFile(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": mass: expected a number > 0 [kg], got the string '18.7'");
  }
}

TEST(VehicleFile, MissingAndMalformedFiles) {
  TempDir dir;
  const std::string missing = dir / "none.yaml";
  try {
    LoadVehicleFile(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              missing + ": cannot read the file (No such file or directory)");
  }
  const std::string broken = WriteFile(dir.path() / "broken.yaml", "name: [RSM\nmass: 1\n");
  try {
    LoadVehicleFile(broken);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(broken + ": line ", 0), 0u) << e.what();
  }
}

// Bad vehicle files give a clear error naming the file, the thruster and the field (the checks
// live in the core's ValidateVehicleParams; these go through the file loader).
// A valid two-thruster vehicle; `thrusters` and `inertia` are spliced in.
std::string Vehicle(const std::string& thrusters,
                    const std::string& inertia = "  diagonal: [0.1, 0.5, 0.5]\n") {
  return "name: bad\nsource: \"test\"\nmass: 10\ninertia:\n" + inertia +
         "added_mass: [-1, -5, -5, 0, -0.1, -0.1]\nbuoyancy: 98.1\nthrusters:\n" + thrusters;
}
const std::string kGood =
    "  - {name: A, position: [-0.3, -0.2, 0], direction: [1, 0, 0]}\n"
    "  - {name: B, position: [-0.3, 0.2, 0], direction: [1, 0, 0]}\n";

std::string ErrorOf(const std::string& name, const std::string& text) {
  const TempDir dir;
  const std::string path = WriteFile(dir.path() / ("bad_vehicle_" + name + ".yaml"), text);
  try {
    LoadVehicleFile(path);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    return e.what();
  }
  return "no error";
}

TEST(BadVehicleFiles, GoodFileLoads) { EXPECT_EQ(ErrorOf("good", Vehicle(kGood)), "no error"); }

TEST(BadVehicleFiles, ZeroDirection) {
  const std::string e = ErrorOf("zero", Vehicle(kGood + "  - {name: C, position: [0, 0, 0], "
                                                        "direction: [0, 0, 0]}\n"));
  EXPECT_NE(e.find("thrusters[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("direction"), std::string::npos) << e;
}

TEST(BadVehicleFiles, NonFiniteDirection) {
  const std::string e = ErrorOf("nan", Vehicle(kGood + "  - {name: C, position: [0, 0, 0], "
                                                       "direction: [.nan, 0, 1]}\n"));
  EXPECT_NE(e.find("thrusters[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("direction"), std::string::npos) << e;
}

TEST(BadVehicleFiles, DuplicateName) {
  const std::string e = ErrorOf("dupname", Vehicle(kGood + "  - {name: A, position: [0, 0, 0], "
                                                           "direction: [0, 0, 1]}\n"));
  EXPECT_NE(e.find("thrusters[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicate"), std::string::npos) << e;
}

TEST(BadVehicleFiles, DuplicateThruster) {
  const std::string e = ErrorOf("dup", Vehicle(kGood + "  - {name: C, position: [-0.3, 0.2, 0], "
                                                       "direction: [2, 0, 0]}\n"));
  EXPECT_NE(e.find("thrusters[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicate of thruster 1 (B)"), std::string::npos) << e;
}

TEST(BadVehicleFiles, MinAboveMax) {
  const std::string e =
      ErrorOf("minmax", Vehicle(kGood + "  - {name: C, position: [0, 0, 0], "
                                        "direction: [0, 0, 1], min: 5, max: 1}\n"));
  EXPECT_NE(e.find("thrusters[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("min"), std::string::npos) << e;
  EXPECT_NE(e.find("min <= max"), std::string::npos) << e;
}

TEST(BadVehicleFiles, InertiaNotPositiveDefinite) {
  const std::string e = ErrorOf("inertia", Vehicle(kGood, "  diagonal: [0.1, -0.5, 0.5]\n"));
  EXPECT_NE(e.find("inertia"), std::string::npos) << e;
  const std::string m =
      ErrorOf("inertia_matrix", Vehicle(kGood, "  matrix: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]\n"));
  EXPECT_NE(m.find("inertia"), std::string::npos) << m;
  EXPECT_NE(m.find("positive definite"), std::string::npos) << m;
}

TEST(BadVehicleFiles, NothingActuated) {
  // One thruster off the axis: X and N only together, no DOF on its own.
  const std::string e =
      ErrorOf("nothing", Vehicle("  - {name: A, position: [0, 1, 0], direction: [1, 0, 0]}\n"));
  EXPECT_NE(e.find("thrusters"), std::string::npos) << e;
  EXPECT_NE(e.find("actuate no DOF"), std::string::npos) << e;
}

}  // namespace
}  // namespace handy::io
