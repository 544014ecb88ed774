#include "testing/sweep_outputs.h"

#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "testing/cli.h"

namespace handy::testing {
namespace fs = std::filesystem;

std::string SmallSweepText(int seed, int samples) {
  return "name: short\nbase: " + std::string(HANDY_SOURCE_DIR) +
         "/scenarios/paper-hr.yaml\nset: {simulation.duration: 2}\n"
         "grid:\n  initial.attitude_deg: [[0, 0, 0], [0, 85, 0]]\n"
         "  initial.nu: [auto, [0, 0, 0, 0, 1, 0]]\n"
         "monte_carlo:\n  samples: " +
         std::to_string(samples) + "\n  seed: " + std::to_string(seed) +
         "\n  uniform: {environment.current.speed: [0.0, 0.05]}\n";
}

namespace {

/// The fields of one CSV line (RFC 4180 quoting; no line breaks inside fields here).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      f.emplace_back();
    } else {
      f.back() += c;
    }
  }
  return f;
}

}  // namespace

std::string RunsCsvWithoutWallClock(const std::string& csv) {
  std::string out;
  size_t wall = std::string::npos, sps = std::string::npos;
  size_t at = 0;
  for (bool header = true; at < csv.size(); header = false) {
    // A record ends at a newline outside quotes.
    size_t end = at;
    for (bool quoted = false; end < csv.size() && (csv[end] != '\n' || quoted); ++end)
      if (csv[end] == '"') quoted = !quoted;
    std::vector<std::string> f = Fields(csv.substr(at, end - at));
    if (header) {
      for (size_t k = 0; k < f.size(); ++k) {
        if (f[k] == "wall_time_s") wall = k;
        if (f[k] == "steps_per_second") sps = k;
      }
    } else {
      if (wall < f.size()) f[wall] = "";
      if (sps < f.size()) f[sps] = "";
    }
    for (size_t k = 0; k < f.size(); ++k) out += (k ? "," : "") + f[k];
    out += "\n";
    at = end + 1;
  }
  return out;
}

std::string SummaryJsonWithoutWallClock(const std::string& text) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  for (const char* key : {"wall_time_s", "runs_per_second", "jobs"}) j.erase(key);
  return j.dump(2);
}

std::string SummaryMdWithoutWallClock(const std::string& md) {
  static const std::regex kWall(R"([0-9.]+ s with [0-9]+ jobs? \([0-9.]+ runs/s\))");
  return std::regex_replace(md, kWall, "(wall clock)");
}

std::string SweepOutputsDiffer(const fs::path& a, const fs::path& b) {
  struct File {
    const char* name;
    std::string (*normalise)(const std::string&);
  };
  const File files[] = {
      {"runs.csv", RunsCsvWithoutWallClock},
      {"summary.json", SummaryJsonWithoutWallClock},
      {"summary.md", SummaryMdWithoutWallClock},
      {"sweep.yaml", [](const std::string& s) { return s; }},
  };
  for (const File& f : files) {
    if (!fs::is_regular_file(a / f.name)) return (a / f.name).string() + " is missing";
    if (!fs::is_regular_file(b / f.name)) return (b / f.name).string() + " is missing";
    const std::string x = f.normalise(ReadFile(a / f.name));
    const std::string y = f.normalise(ReadFile(b / f.name));
    if (x != y) {
      size_t k = 0;
      while (k < x.size() && k < y.size() && x[k] == y[k]) ++k;
      const size_t from = k < 80 ? 0 : k - 80;
      return std::string(f.name) + " differs at byte " + std::to_string(k) + ":\n  " +
             x.substr(from, 160) + "\nvs\n  " + y.substr(from, 160);
    }
  }
  return "";
}

std::map<std::string, std::string> FolderSnapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::end(it); ++it) {
    const auto type = fs::symlink_status(it->path()).type();
    std::string what = std::to_string(static_cast<int>(type));
    if (type == fs::file_type::regular) what += ":" + ReadFile(it->path());
    out[fs::relative(it->path(), dir).string()] = what;
  }
  return out;
}

}  // namespace handy::testing
