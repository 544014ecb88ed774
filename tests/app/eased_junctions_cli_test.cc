// `trajectory.junctions` and `trajectory.easement_length` through `handy run`: bad values are
// refused with the file or override and the key, exit code 2 and nothing written; an eased run
// reports its equivalent radius and duration, and its resolved scenario reproduces it.
#include <gtest/gtest.h>

#include <filesystem>

#include "testing/cli.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::ReadFile;
using testing::RunCli;
using testing::TempDir;
using testing::WriteFile;

void ExpectRefused(const std::vector<std::string>& args, const TempDir& dir,
                   const std::string& expected) {
  const CliResult r = RunCli(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "handy: error: " + expected + "\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EasedJunctionsCli, UnknownJunctionsIsRefused) {
  TempDir dir;
  ExpectRefused({"run", "scenarios/paper-hp.yaml", "--out", dir / "out", "--set",
                 "trajectory.junctions=clothoid"},
                dir, "--set trajectory.junctions: expected one of arc | eased, got clothoid");
}

TEST(EasedJunctionsCli, EasementThatCannotFitIsRefused) {
  TempDir dir;
  const std::string msg =
      ": expected a length of at most 3.8595 m for the rail spacing 2 turn_radius = 3 m (the "
      "easements cannot fit: with 4 m the turn shifts the next rail by at least 3.1091 m), got "
      "4 m";
  ExpectRefused({"run", "scenarios/paper-hp.yaml", "--out", dir / "out", "--set",
                 "trajectory.junctions=eased", "--set", "trajectory.easement_length=4"},
                dir, "--set trajectory.easement_length" + msg);
  // In a file: the file and the key. The rails of the file are 2 m apart (turn_radius 1).
  std::string text = ReadFile(std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hp.yaml");
  const std::string vehicle = "vehicle: ../vehicles/rsm.yaml", radius = "turn_radius: 1.5";
  const size_t at_vehicle = text.find(vehicle), at_radius = text.find(radius);
  ASSERT_NE(at_vehicle, std::string::npos);
  ASSERT_NE(at_radius, std::string::npos);
  text = text.substr(0, at_vehicle) + "vehicle: " + HANDY_SOURCE_DIR + "/vehicles/rsm.yaml" +
         text.substr(at_vehicle + vehicle.size(), at_radius - at_vehicle - vehicle.size()) +
         "turn_radius: 1\n  junctions: eased\n  easement_length: 2.6" +
         text.substr(at_radius + radius.size());
  const std::string file = WriteFile(dir.path() / "s.yaml", text);
  ExpectRefused({"run", file, "--out", dir / "out"}, dir,
                file +
                    ": trajectory.easement_length: expected a length of at most 2.5730 m for the "
                    "rail spacing 2 turn_radius = 2 m (the easements cannot fit: with 2.6 m the "
                    "turn shifts the next rail by at least 2.0209 m), got 2.6 m");
  ExpectRefused({"run", "scenarios/paper-hp.yaml", "--out", dir / "out", "--set",
                 "trajectory.junctions=eased", "--set", "trajectory.easement_length=0"},
                dir, "--set trajectory.easement_length: expected a number > 0 [m], got 0");
}

TEST(EasedJunctionsCli, EasedRunReportsItsTurnsAndReproduces) {
  TempDir dir;
  const CliResult r = RunCli({"run", "scenarios/paper-hp.yaml", "--out", dir / "a", "--set",
                              "trajectory.junctions=eased"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("16530 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("eased junctions: easements of 1.000 m, peak curvature 1/1.4841 m "
                       "(semicircles 1/1.5000 m), turns of 5.662 m (semicircles 4.712 m), "
                       "trajectory 165.30 s"),
            std::string::npos)
      << r.out;
  const std::string resolved = ReadFile(dir / "a/scenario.yaml");
  EXPECT_NE(resolved.find("junctions: eased"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("easement_length: 1"), std::string::npos) << resolved;
  // The resolved scenario runs the same trajectory again, bit for bit.
  const CliResult again = RunCli({"run", dir / "a/scenario.yaml", "--out", dir / "b", "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(ReadFile(dir / "a/timeseries.csv"), ReadFile(dir / "b/timeseries.csv"));
  // The default stays the semicircles, and says nothing about easements.
  const CliResult arc = RunCli({"run", "scenarios/paper-hp.yaml", "--out", dir / "c"});
  ASSERT_EQ(arc.exit_code, 0) << arc.err;
  EXPECT_NE(arc.out.find("15770 steps"), std::string::npos) << arc.out;
  EXPECT_EQ(arc.out.find("eased"), std::string::npos) << arc.out;
  EXPECT_NE(ReadFile(dir / "c/scenario.yaml").find("junctions: arc"), std::string::npos);
}

}  // namespace
}  // namespace handy
