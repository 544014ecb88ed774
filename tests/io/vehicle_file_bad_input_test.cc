// Bad vehicle files give a clear error naming the file, the thruster and the field.
// The checks live in the core's ValidateVehicleParams; this goes through the file loader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "handy/io/input_error.h"
#include "handy/io/vehicle_file.h"

namespace handy {
namespace {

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
  const auto path =
      std::filesystem::temp_directory_path() / ("handy_bad_vehicle_" + name + ".yaml");
  std::ofstream(path) << text;
  try {
    io::LoadVehicleFile(path.string());
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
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
}  // namespace handy
