// io::LoadReplay and the page data of handy view (src/io/replay.cc): run and study folders read
// back exactly (the poses of timeseries.csv bit for bit), thruster saturation flags, the whole
// reference path, base64, the HTML-safe JSON, and bad folders reported with file and line.
#include "handy/io/replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <zlib.h>

#include "handy/io/input_error.h"
#include "testing/cli.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;
using testing::TempDir;
using testing::WriteFile;

/// Decodes base64 (the test's own decoder, so that the encoder is checked against it).
std::vector<unsigned char> FromBase64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : (c == '/' ? 63 : -1);
  };
  std::vector<unsigned char> out;
  int bits = 0, acc = 0;
  for (char c : s) {
    const int v = value(c);
    if (v < 0) break;
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
    }
  }
  return out;
}

/// A packed series (base64 of zlib of byte-shuffled column-major values) back to row-major
/// values, m per sample, as the page unpacks it.
template <typename T>
std::vector<T> Unpack(const std::string& s, size_t m, size_t samples) {
  const std::vector<unsigned char> z = FromBase64(s);
  std::vector<unsigned char> shuffled(samples * m * sizeof(T));
  uLongf size = static_cast<uLongf>(shuffled.size());
  EXPECT_EQ(uncompress(shuffled.data(), &size, z.data(), static_cast<uLong>(z.size())), Z_OK);
  EXPECT_EQ(size, shuffled.size());
  const size_t count = samples * m;
  std::vector<unsigned char> bytes(shuffled.size());
  for (size_t b = 0; b < sizeof(T); ++b)
    for (size_t i = 0; i < count; ++i) bytes[i * sizeof(T) + b] = shuffled[b * count + i];
  std::vector<T> columns(count), rows(count);
  std::memcpy(columns.data(), bytes.data(), bytes.size());
  for (size_t k = 0; k < m; ++k)
    for (size_t i = 0; i < samples; ++i) rows[i * m + k] = columns[k * samples + i];
  return rows;
}

/// Column `name` of a CSV file, parsed with strtod.
std::vector<double> CsvColumn(const fs::path& file, const std::string& name) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  int col = -1, k = 0;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ','); ++k)
    if (cell == name) col = k;
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int i = 0; i <= col; ++i) std::getline(row, cell, ',');
    v.push_back(std::strtod(cell.c_str(), nullptr));
  }
  return v;
}

TEST(Replay, Base64MatchesRfc4648) {
  for (const auto& [in, out] :
       std::vector<std::pair<std::string, std::string>>{{"", ""},
                                                        {"f", "Zg=="},
                                                        {"fo", "Zm8="},
                                                        {"foo", "Zm9v"},
                                                        {"foob", "Zm9vYg=="},
                                                        {"fooba", "Zm9vYmE="},
                                                        {"foobar", "Zm9vYmFy"}}) {
    EXPECT_EQ(io::Base64(in.data(), in.size()), out) << in;
  }
  const unsigned char high[] = {0xff, 0xfe, 0x00, 0x80};
  EXPECT_EQ(io::Base64(high, 4), "//4AgA==");
}

class ReplayOfRuns : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    // An H_p run into the first turn with T1 limited to 2 N (0.6375 N on the rail, up to 8.4 N
    // in the turn without the limit), and a
    // study of two runs of which the second stops early.
    ASSERT_EQ(RunCli({"run", "scenarios/paper-hp.yaml", "--out", *dir_ / "run", "--quiet", "--set",
                      "simulation.duration=45", "--set", "vehicle.thrusters[0].max=2"})
                  .exit_code,
              0);
    WriteFile(dir_->path() / "study.yaml",
              "name: two\ndescription: \"a </script> in the text\"\nbase: " +
                  std::string(HANDY_SOURCE_DIR) +
                  "/scenarios/paper-hp.yaml\nset: {simulation.duration: 2}\nruns:\n"
                  "  - label: H_p\n    set: {controller.solution: roll}\n"
                  "  - label: short\n    set: {simulation.duration: 1}\n");
    ASSERT_EQ(
        RunCli({"compare", *dir_ / "study.yaml", "--out", *dir_ / "study", "--no-plots", "--quiet"})
            .exit_code,
        0);
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
};
TempDir* ReplayOfRuns::dir_ = nullptr;

TEST_F(ReplayOfRuns, RunFolderPosesAreTheCsvBitForBit) {
  const fs::path run = dir_->path() / "run";
  const io::Replay replay = io::LoadReplay(run);
  ASSERT_EQ(replay.kind, "run");
  ASSERT_EQ(replay.runs.size(), 1u);
  const io::ReplayRun& r = replay.runs[0];
  EXPECT_EQ(r.label, "run");
  EXPECT_EQ(r.controller, "handy");
  EXPECT_EQ(r.solution, "roll");
  EXPECT_EQ(r.status, "finished");
  const std::vector<double> t = CsvColumn(run / "timeseries.csv", "t");
  ASSERT_EQ(r.samples(), t.size());
  EXPECT_EQ(r.samples(), 4501u);
  const char* pose_columns[] = {"x", "y", "z", "phi", "theta", "psi"};
  for (int k = 0; k < 6; ++k) {
    const std::vector<double> c = CsvColumn(run / "timeseries.csv", pose_columns[k]);
    for (size_t i = 0; i < c.size(); ++i) ASSERT_EQ(r.pose[6 * i + k], c[i]) << pose_columns[k];
  }
  const std::vector<double> yE = CsvColumn(run / "timeseries.csv", "y_E");
  const std::vector<double> zd = CsvColumn(run / "timeseries.csv", "z_d");
  const std::vector<double> epsi = CsvColumn(run / "timeseries.csv", "e_psi");
  for (size_t i = 0; i < t.size(); ++i) {
    ASSERT_EQ(r.t[i], t[i]);
    ASSERT_EQ(r.E[3 * i + 1], yE[i]);
    ASSERT_EQ(r.E_d[3 * i + 2], zd[i]);
    ASSERT_EQ(r.error[6 * i + 5], epsi[i]);
  }

  // The page data carries the same doubles (Float64Array), thrust as float32.
  const auto j = nlohmann::json::parse(io::ReplayJson(replay));
  EXPECT_EQ(j["format"], "handy-replay");
  EXPECT_EQ(j["version"], 1);
  const auto& jr = j["runs"][0];
  EXPECT_EQ(jr["samples"], 4501);
  const std::vector<double> pose = Unpack<double>(jr["series"]["pose"].get<std::string>(), 6, 4501);
  ASSERT_EQ(pose, r.pose);
  EXPECT_EQ(Unpack<double>(jr["series"]["t"].get<std::string>(), 1, 4501), r.t);
  EXPECT_EQ(Unpack<double>(jr["series"]["E_d"].get<std::string>(), 3, 4501), r.E_d);
  EXPECT_EQ(Unpack<uint8_t>(jr["series"]["saturated"].get<std::string>(), 4, 4501), r.saturated);
  const std::vector<float> thrust =
      Unpack<float>(jr["series"]["thrust"].get<std::string>(), 4, 4501);
  ASSERT_EQ(thrust.size(), r.thrust.size());
  for (size_t i = 0; i < thrust.size(); ++i) EXPECT_EQ(thrust[i], static_cast<float>(r.thrust[i]));
  EXPECT_EQ(jr["vehicle"]["thrusters"][0]["max"], 2.0);
  EXPECT_TRUE(jr["vehicle"]["thrusters"][1]["max"].is_null());  // infinite: no limit
  // RSM's hull, from its inertia's cylinder, kept in the run folder's scenario.yaml.
  const auto& g = jr["vehicle"]["geometry"];
  EXPECT_EQ(g["shape"], "cylinder");
  EXPECT_EQ(g["length"], 0.6);
  EXPECT_EQ(g["radius"], 0.1);
  EXPECT_EQ(g["center"], nlohmann::json::array({0.0, 0.0, 0.0}));

  // What the first frame needs, before the series are unpacked: the first sample as the series
  // hold it, the box of E and the largest |thrust| over the whole run.
  const auto& first = jr["first"];
  EXPECT_EQ(first["t"].get<double>(), r.t[0]);
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(first["pose"][k].get<double>(), r.pose[k]) << k;
    EXPECT_EQ(first["error"][k].get<double>(), static_cast<float>(r.error[k])) << k;
  }
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(first["E"][k].get<double>(), r.E[k]) << k;
    EXPECT_EQ(first["E_d"][k].get<double>(), r.E_d[k]) << k;
    double lo = r.E[k], hi = r.E[k];
    for (size_t i = k; i < r.E.size(); i += 3) lo = std::min(lo, r.E[i]), hi = std::max(hi, r.E[i]);
    EXPECT_EQ(first["E_min"][k].get<double>(), lo) << k;
    EXPECT_EQ(first["E_max"][k].get<double>(), hi) << k;
  }
  // E moves north along the rail: the box is not the first sample's.
  EXPECT_GT(first["E_max"][0].get<double>() - first["E_min"][0].get<double>(), 1.0);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(first["thrust"][k].get<double>(), thrust[k]) << k;
    EXPECT_EQ(first["saturated"][k].get<int>(), r.saturated[k]) << k;
  }
  float peak = 0.0f;
  for (const float F : thrust) peak = std::max(peak, std::abs(F));
  EXPECT_EQ(first["thrust_peak"].get<double>(), peak);
  EXPECT_GT(peak, 2.0f);  // T1 sits at 2 N in the turn; another thruster pushes harder
}

TEST_F(ReplayOfRuns, SaturatedWhereAThrusterSitsAtItsLimit) {
  const io::Replay replay = io::LoadReplay(dir_->path() / "run");
  const io::ReplayRun& r = replay.runs[0];
  const size_t n = r.thruster_names.size();
  ASSERT_EQ(n, 4u);
  size_t at_limit = 0;
  for (size_t i = 0; i < r.samples(); ++i) {
    const double F1 = r.thrust[i * n];
    EXPECT_LE(F1, 2.0);
    EXPECT_EQ(r.saturated[i * n], F1 == 2.0 ? 1 : 0) << "sample " << i << ", F_T1 = " << F1;
    at_limit += r.saturated[i * n];
    for (size_t k = 1; k < n; ++k) EXPECT_EQ(r.saturated[i * n + k], 0) << "unlimited thruster";
  }
  EXPECT_GT(at_limit, 10u);      // saturated in the turn
  EXPECT_EQ(r.saturated[0], 0);  // not on the rail
  EXPECT_LT(at_limit, r.samples() / 2);
}

TEST_F(ReplayOfRuns, ReferenceIsTheWholeTrajectory) {
  const io::Replay replay = io::LoadReplay(dir_->path() / "study");
  ASSERT_EQ(replay.kind, "study");
  EXPECT_EQ(replay.title, "two");
  ASSERT_EQ(replay.runs.size(), 2u);
  EXPECT_EQ(replay.runs[0].label, "H_p");
  EXPECT_EQ(replay.runs[1].label, "short");
  const io::ReplayRun& s = replay.runs[1];
  EXPECT_EQ(s.samples(), 101u);
  EXPECT_DOUBLE_EQ(s.duration, 1.0);
  // E_d every kReferenceStep s from 0 to the duration, on the rail: north at 0.25 m/s, 2 m deep.
  ASSERT_EQ(s.reference.size(), 3u * 21u);
  for (size_t k = 0; k < 21; ++k) {
    EXPECT_NEAR(s.reference[3 * k], 0.25 * io::kReferenceStep * double(k), 1e-12);
    EXPECT_NEAR(s.reference[3 * k + 1], 0.0, 1e-12);
    EXPECT_NEAR(s.reference[3 * k + 2], 2.0, 1e-12);
  }
  // The reference at the samples is the logged E_d.
  EXPECT_EQ(s.reference[3 * 20], s.E_d[3 * 100]);
}

TEST_F(ReplayOfRuns, JsonIsSafeInsideAScriptElement) {
  const io::Replay replay = io::LoadReplay(dir_->path() / "study");
  EXPECT_EQ(replay.description, "a </script> in the text");
  const std::string json = io::ReplayJson(replay);
  EXPECT_EQ(json.find("</"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(json)["description"], "a </script> in the text");
  const std::string html = io::ReplayHtml("<p>@@HANDY_REPLAY_DATA@@</p>", replay);
  EXPECT_EQ(html, "<p>" + json + "</p>");
  EXPECT_THROW(io::ReplayHtml("<p>no slot</p>", replay), std::runtime_error);
}

std::string LoadError(const fs::path& dir) {
  try {
    io::LoadReplay(dir);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(ReplayOfRuns, BadFoldersNameTheFileAndWhatWasFound) {
  TempDir bad;
  EXPECT_EQ(LoadError(bad / "none"),
            bad / "none" + ": expected a run or study folder, got no such folder");
  EXPECT_NE(LoadError(bad.path()).find("expected a run folder (timeseries.csv"), std::string::npos);

  // A copy of the run with one number broken, then one column missing.
  const fs::path run = bad.path() / "run";
  fs::copy(dir_->path() / "run", run);
  const fs::path csv = run / "timeseries.csv";
  std::string text = testing::ReadFile(csv);
  std::string broken = text;
  const size_t line3 = broken.find('\n', broken.find('\n') + 1) + 1;   // start of line 3
  broken.replace(line3 + broken.substr(line3).find(',') + 1, 1, "x");  // first char of x
  WriteFile(csv, broken);
  EXPECT_NE(LoadError(run).find(csv.string() + ": line 3, column x: expected a number, got '"),
            std::string::npos)
      << LoadError(run);
  WriteFile(csv, text.substr(0, text.find('\n') + 1) + "1,2\n");
  EXPECT_NE(LoadError(run).find("line 2: expected "), std::string::npos) << LoadError(run);
  std::string renamed = text;
  renamed.replace(renamed.find(",psi,"), 5, ",yaw,");
  WriteFile(csv, renamed);
  EXPECT_NE(LoadError(run).find(csv.string() + ": expected a column 'psi' in the header"),
            std::string::npos)
      << LoadError(run);
  WriteFile(csv, text.substr(0, text.find('\n') + 1));
  EXPECT_NE(LoadError(run).find("expected at least one sample"), std::string::npos);
  fs::remove(run / "metrics.json");
  EXPECT_EQ(LoadError(run), (run / "metrics.json").string() +
                                ": missing (expected a file of a run or study folder)");

  // A study whose comparison.json lists a folder that is not there.
  const fs::path study = bad.path() / "study";
  fs::copy(dir_->path() / "study", study, fs::copy_options::recursive);
  fs::remove_all(study / "short");
  EXPECT_EQ(LoadError(study), (study / "short" / "metrics.json").string() +
                                  ": missing (expected a file of a run or study folder)");
  WriteFile(study / "comparison.json", "{\"study\": \"x\", \"runs\": 3}");
  EXPECT_EQ(LoadError(study),
            (study / "comparison.json").string() + ": runs: expected a list of runs");
}

}  // namespace
}  // namespace handy
