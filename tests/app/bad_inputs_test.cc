// The regression corpus of bad inputs (tests/app/bad_inputs.yaml): every case runs the handy
// CLI in a fresh folder laid out like the repository (its files under cases/, and scenarios/,
// vehicles/ and studies/ linking to the repository's), and must exit with the case's code,
// print a message on stderr that holds the case's text (a file or option and a key), and
// write nothing: the folder, and the repository's folders it links to, are the same after.
//
// A case (see the head of bad_inputs.yaml for the full form):
//   - name: scenario_speed_negative
//     args: [run, scenarios/paper-hp.yaml, --set, trajectory.speed=-1]
//     exit: 2
//     message: "--set trajectory.speed: expected a number > 0"
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "testing/cli.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunCliIn;
using testing::TempDir;

struct BadInputCase {
  std::string name;
  std::vector<std::string> args;
  std::map<std::string, std::string> files;  ///< path under cases/ -> bytes
  int exit_code = 2;
  std::vector<std::string> messages;  ///< each must appear in stderr
};

/// GoogleTest prints a failing case by its name, not as bytes.
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

const std::string kSource = HANDY_SOURCE_DIR;
const char* kLinked[] = {"scenarios", "vehicles", "studies"};

std::string ReadSource(const std::string& path) {
  const std::string text = testing::ReadFile(kSource + "/" + path);
  if (text.empty()) throw std::runtime_error("bad_inputs.yaml: no file " + path);
  return text;
}

/// A file of a case: a literal text, or {from: REPO_FILE, replace: [[OLD, NEW], ...]} (each
/// OLD must occur), or {latin1: TEXT} (each character below U+0100 becomes one byte, for
/// bytes that are not UTF-8).
std::string FileBytes(const std::string& name, const YAML::Node& n) {
  if (n.IsScalar()) return n.as<std::string>();
  if (n["latin1"]) {
    const std::string utf8 = n["latin1"].as<std::string>();
    std::string bytes;
    for (size_t i = 0; i < utf8.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(utf8[i]);
      if (c < 0x80) {
        bytes += static_cast<char>(c);
      } else if ((c & 0xE0) == 0xC0 && i + 1 < utf8.size()) {
        bytes += static_cast<char>(((c & 0x1F) << 6) | (utf8[++i] & 0x3F));
      } else {
        throw std::runtime_error(name + ": latin1 holds a character above U+00FF");
      }
    }
    return bytes;
  }
  std::string text = ReadSource(n["from"].as<std::string>());
  if (n["replace"]) {
    for (const YAML::Node& pair : n["replace"]) {
      const std::string old_text = pair[0].as<std::string>();
      const size_t at = text.find(old_text);
      if (at == std::string::npos) throw std::runtime_error(name + ": no '" + old_text + "'");
      text.replace(at, old_text.size(), pair[1].as<std::string>());
    }
  }
  if (n["append"]) text += n["append"].as<std::string>();
  return text;
}

std::vector<BadInputCase> LoadCases() {
  const YAML::Node root = YAML::LoadFile(kSource + "/tests/app/bad_inputs.yaml");
  std::vector<BadInputCase> cases;
  std::set<std::string> names;
  for (const YAML::Node& c : root["cases"]) {
    BadInputCase k;
    k.name = c["name"].as<std::string>();
    if (!names.insert(k.name).second) throw std::runtime_error("duplicate case " + k.name);
    for (const YAML::Node& a : c["args"]) k.args.push_back(a.as<std::string>());
    if (c["files"]) {
      for (const auto& kv : c["files"]) {
        const std::string file = kv.first.as<std::string>();
        k.files[file] = FileBytes(k.name + ": " + file, kv.second);
      }
    }
    k.exit_code = c["exit"] ? c["exit"].as<int>() : 2;
    if (c["message"].IsSequence()) {
      for (const YAML::Node& m : c["message"]) k.messages.push_back(m.as<std::string>());
    } else {
      k.messages.push_back(c["message"].as<std::string>());
    }
    cases.push_back(std::move(k));
  }
  return cases;
}

/// Every entry under dir (not following links) with its type, size and modification time.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const fs::path& p = it->path();
    const auto st = fs::symlink_status(p);
    std::string what = std::to_string(static_cast<int>(st.type()));
    if (st.type() == fs::file_type::regular) {
      what += " " + std::to_string(fs::file_size(p)) + " " +
              std::to_string(fs::last_write_time(p).time_since_epoch().count());
    }
    out[fs::relative(p, dir).string()] = what;
  }
  return out;
}

class BadInputs : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInputs, ExitCodeMessageAndNothingWritten) {
  const BadInputCase& c = GetParam();
  TempDir dir;
  for (const char* linked : kLinked)
    fs::create_directory_symlink(kSource + "/" + linked, dir / linked);
  for (const auto& [file, bytes] : c.files) testing::WriteFile(dir.path() / "cases" / file, bytes);
  const auto before = Snapshot(dir.path());
  std::map<std::string, std::map<std::string, std::string>> repo_before;
  for (const char* linked : kLinked) repo_before[linked] = Snapshot(kSource + "/" + linked);

  const CliResult r = RunCliIn(dir.path(), c.args);

  EXPECT_EQ(r.exit_code, c.exit_code) << "stderr: " << r.err;
  for (const std::string& m : c.messages) {
    EXPECT_NE(r.err.find(m), std::string::npos)
        << "expected in stderr: " << m << "\nstderr: " << r.err;
  }
  EXPECT_EQ(r.err.rfind("handy: error: ", 0), 0u) << "stderr: " << r.err;
  EXPECT_LE(r.err.size(), 4000u) << "a message should name the key, not echo the input";
  EXPECT_EQ(Snapshot(dir.path()), before) << "something was written in the working folder";
  for (const char* linked : kLinked) {
    EXPECT_EQ(Snapshot(kSource + "/" + linked), repo_before[linked])
        << "something changed in the repository's " << linked << "/";
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputs, ::testing::ValuesIn(LoadCases()),
                         [](const ::testing::TestParamInfo<BadInputCase>& case_info) {
                           return case_info.param.name;
                         });

TEST(BadInputsCorpus, HoldsAtLeast150Cases) { EXPECT_GE(LoadCases().size(), 150u); }

}  // namespace
}  // namespace handy
