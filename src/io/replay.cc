#include "handy/io/replay.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "handy/io/builder.h"
#include "handy/io/input_error.h"

#include <yaml-cpp/yaml.h>
#include <zlib.h>

namespace handy::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

static_assert(std::endian::native == std::endian::little,
              "the page reads the series as little-endian typed arrays");

std::string ReadWholeFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(file.string(), "", "missing (expected a file of a run or study folder)");
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw InputError(file.string(), "", "cannot read the file");
  return ss.str();
}

ordered_json ReadJson(const fs::path& file) {
  const std::string text = ReadWholeFile(file);
  try {
    return ordered_json::parse(text);
  } catch (const ordered_json::parse_error& e) {
    throw InputError(file.string(), "",
                     fmt::format("expected JSON, got a parse error: {}", e.what()));
  }
}

/// j[key] as a string; `where` is the key as the error names it (default `key`).
std::string JsonString(const ordered_json& j, const fs::path& file, const std::string& key,
                       const std::string& where = "") {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string())
    throw InputError(file.string(), where.empty() ? key : where, "expected a string");
  return j[key].get<std::string>();
}

/// The columns of timeseries.csv the replay needs, by name.
struct CsvColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  ///< one vector per name
};

/// Reads the named columns of a CSV file of numbers (the header names them; other columns are
/// skipped). from_chars is correctly rounded, so the doubles are those the run wrote.
CsvColumns ReadCsvColumns(const fs::path& file, const std::vector<std::string>& wanted) {
  const std::string text = ReadWholeFile(file);
  size_t pos = 0;
  const auto next_line = [&](std::string_view* line) {
    if (pos >= text.size()) return false;
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    *line = std::string_view(text).substr(pos, end - pos);
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    pos = end + 1;
    return true;
  };
  std::string_view header;
  if (!next_line(&header) || header.empty())
    throw InputError(file.string(), "",
                     "expected a header line of column names, got an empty file");
  std::map<std::string, int, std::less<>> column_of;
  int count = 0;
  for (size_t b = 0;; ++count) {
    const size_t e = header.find(',', b);
    column_of.emplace(std::string(header.substr(b, e - b)), count);
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  ++count;
  std::vector<int> slot(static_cast<size_t>(count), -1);
  for (size_t k = 0; k < wanted.size(); ++k) {
    const auto it = column_of.find(wanted[k]);
    if (it == column_of.end()) {
      throw InputError(file.string(), "",
                       fmt::format("expected a column '{}' in the header, got '{}'", wanted[k],
                                   std::string(header.substr(0, 200))));
    }
    slot[static_cast<size_t>(it->second)] = static_cast<int>(k);
  }
  CsvColumns c{wanted, std::vector<std::vector<double>>(wanted.size())};
  std::string_view line;
  for (int line_no = 2; next_line(&line); ++line_no) {
    if (line.empty() && pos >= text.size()) break;  // the final newline
    int col = 0;
    size_t b = 0;
    for (;; ++col) {
      const size_t e = line.find(',', b);
      const std::string_view field = line.substr(b, e == std::string_view::npos ? e : e - b);
      if (col < count && slot[static_cast<size_t>(col)] >= 0) {
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
        if (ec != std::errc() || ptr != field.data() + field.size()) {
          const auto k = static_cast<size_t>(slot[static_cast<size_t>(col)]);
          throw InputError(file.string(), fmt::format("line {}, column {}", line_no, wanted[k]),
                           fmt::format("expected a number, got '{}'", std::string(field)));
        }
        c.values[static_cast<size_t>(slot[static_cast<size_t>(col)])].push_back(v);
      }
      if (e == std::string_view::npos) break;
      b = e + 1;
    }
    if (col + 1 != count) {
      throw InputError(file.string(), fmt::format("line {}", line_no),
                       fmt::format("expected {} fields as in the header, got {}", count, col + 1));
    }
  }
  if (c.values.empty() || c.values[0].empty())
    throw InputError(file.string(), "", "expected at least one sample after the header, got none");
  return c;
}

/// Interleaves columns [first, first + n) of `c` sample by sample.
std::vector<double> Interleave(const CsvColumns& c, size_t first, size_t n) {
  const size_t samples = c.values[0].size();
  std::vector<double> out(samples * n);
  for (size_t i = 0; i < samples; ++i)
    for (size_t k = 0; k < n; ++k) out[i * n + k] = c.values[first + k][i];
  return out;
}

/// A series of samples x m values as the page reads it (docs/viewer.md, "The data in the
/// page"): column-major, byte-shuffled (byte b of every value together: the sign and exponent
/// bytes of a smooth series repeat and compress well), deflated (zlib), base64.
template <typename T>
std::string PackSeries(const std::vector<double>& v, size_t m) {
  const size_t n = m ? v.size() / m : 0, count = v.size();
  std::vector<T> columns(count);
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < m; ++k) columns[k * n + i] = static_cast<T>(v[i * m + k]);
  std::vector<unsigned char> shuffled(count * sizeof(T));
  const auto* bytes = reinterpret_cast<const unsigned char*>(columns.data());
  for (size_t i = 0; i < count; ++i)
    for (size_t b = 0; b < sizeof(T); ++b) shuffled[b * count + i] = bytes[i * sizeof(T) + b];
  return Base64(Deflate(shuffled.data(), shuffled.size()));
}

std::string PackBytes(const std::vector<uint8_t>& v, size_t m) {
  std::vector<double> d(v.begin(), v.end());
  return PackSeries<uint8_t>(d, m);
}

ordered_json Vec3Json(const Vector3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

/// A finite limit, or null (JSON has no infinity).
ordered_json LimitJson(double limit) {
  return std::isfinite(limit) ? ordered_json(limit) : ordered_json(nullptr);
}

/// Values [i * m, i * m + m) of `v` as a JSON list, each rounded to T as the series are packed
/// (NaN and infinities become null: JSON has neither).
template <typename T, typename V>
ordered_json SampleJson(const std::vector<V>& v, size_t m, size_t i) {
  ordered_json out = ordered_json::array();
  for (size_t k = 0; k < m; ++k) out.push_back(static_cast<double>(static_cast<T>(v[i * m + k])));
  return out;
}

/// What the page's first frame needs before it unpacks the series (docs/viewer.md, "The data
/// in the page"): the first sample, the box of E's finite positions and the largest finite
/// |thrust| (as float32, the page's thrust type), so that the scene, its bounds and the thrust
/// arrows' scale are those the whole series give.
ordered_json FirstFrameJson(const ReplayRun& r, size_t k) {
  ordered_json first;
  first["t"] = r.t.front();
  first["pose"] = SampleJson<double>(r.pose, 6, 0);
  first["E"] = SampleJson<double>(r.E, 3, 0);
  first["E_d"] = SampleJson<double>(r.E_d, 3, 0);
  first["error"] = SampleJson<float>(r.error, 6, 0);
  first["thrust"] = SampleJson<float>(r.thrust, k, 0);
  first["saturated"] = SampleJson<uint8_t>(r.saturated, k, 0);
  ordered_json lo = ordered_json::array(), hi = ordered_json::array();
  for (size_t c = 0; c < 3; ++c) {
    double a = std::numeric_limits<double>::infinity(), b = -a;
    for (size_t i = c; i < r.E.size(); i += 3) {
      if (!std::isfinite(r.E[i])) continue;
      a = std::min(a, r.E[i]);
      b = std::max(b, r.E[i]);
    }
    lo.push_back(a);  // null when no sample is finite
    hi.push_back(b);
  }
  first["E_min"] = lo;
  first["E_max"] = hi;
  double peak = 0.0;
  for (const double F : r.thrust) {
    const double f = std::abs(static_cast<double>(static_cast<float>(F)));
    if (std::isfinite(f)) peak = std::max(peak, f);
  }
  first["thrust_peak"] = peak;
  return first;
}

ordered_json RunJson(const ReplayRun& r) {
  const VehicleParams& p = r.scenario.vehicle.params;
  ordered_json thrusters = ordered_json::array();
  for (const Thruster& t : p.thrusters) {
    thrusters.push_back({{"name", t.name},
                         {"position", Vec3Json(t.position)},
                         {"direction", Vec3Json(t.direction)},
                         {"min", LimitJson(t.min_force)},
                         {"max", LimitJson(t.max_force)}});
  }
  ordered_json j;
  j["label"] = r.label;
  j["folder"] = r.folder.filename().string();
  j["scenario"] = r.scenario.name;
  j["controller"] = r.controller;
  j["solution"] = r.solution;
  j["integral"] = r.los_integral;
  j["status"] = r.status;
  j["message"] = r.message;
  j["samples"] = r.samples();
  j["dt"] = r.scenario.simulation.dt;
  j["duration"] = r.duration;
  j["t_end"] = r.t.back();
  j["vehicle"] = {{"name", p.name}, {"thrusters", thrusters}};
  if (const auto& g = r.scenario.vehicle.geometry) {
    // The keys of the vehicle file's geometry: (viewer/src/scene.js draws them).
    ordered_json gj = {{"shape", ShapeName(g->shape)}};
    switch (g->shape) {
      case HullGeometry::Shape::kCylinder:
        gj["length"] = g->length;
        gj["radius"] = g->radius;
        break;
      case HullGeometry::Shape::kBox:
        gj["size"] = Vec3Json(g->size);
        break;
      case HullGeometry::Shape::kEllipsoid:
        gj["semi_axes"] = Vec3Json(g->semi_axes);
        break;
    }
    gj["center"] = Vec3Json(g->center);
    j["vehicle"]["geometry"] = gj;
  }
  j["current"] = {{"speed", r.scenario.environment.current.speed},
                  {"direction_deg", r.scenario.environment.current.direction_deg}};
  const size_t k = p.thrusters.size();
  j["first"] = FirstFrameJson(r, k);
  j["series"] = {{"t", PackSeries<double>(r.t, 1)},
                 {"pose", PackSeries<double>(r.pose, 6)},
                 {"E", PackSeries<double>(r.E, 3)},
                 {"E_d", PackSeries<double>(r.E_d, 3)},
                 {"reference", PackSeries<double>(r.reference, 3)},
                 {"error", PackSeries<float>(r.error, 6)},
                 {"thrust", PackSeries<float>(r.thrust, k)},
                 {"saturated", PackBytes(r.saturated, k)}};
  return j;
}

}  // namespace

std::vector<unsigned char> Deflate(const void* data, size_t size) {
  uLongf length = compressBound(static_cast<uLong>(size));
  std::vector<unsigned char> out(length);
  if (compress2(out.data(), &length, static_cast<const Bytef*>(data), static_cast<uLong>(size),
                6) != Z_OK)
    throw std::runtime_error("zlib: cannot compress the replay data");
  out.resize(length);
  return out;
}

std::string Base64(const std::vector<unsigned char>& bytes) {
  return Base64(bytes.data(), bytes.size());
}

std::string Base64(const void* data, size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const uint32_t w = (uint32_t(b[i]) << 16) | (uint32_t(b[i + 1]) << 8) | b[i + 2];
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(w >> s) & 63]);
  }
  if (i < size) {
    const bool two = i + 1 < size;
    const uint32_t w = (uint32_t(b[i]) << 16) | (two ? uint32_t(b[i + 1]) << 8 : 0);
    out.push_back(kAlphabet[(w >> 18) & 63]);
    out.push_back(kAlphabet[(w >> 12) & 63]);
    out.push_back(two ? kAlphabet[(w >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

ReplayRun LoadReplayRun(const fs::path& folder, const std::string& label) {
  ReplayRun r;
  r.label = label;
  r.folder = folder;
  const fs::path metrics_file = folder / "metrics.json";
  const ordered_json metrics = ReadJson(metrics_file);
  r.controller = JsonString(metrics, metrics_file, "controller");
  r.solution = metrics.contains("solution") && metrics["solution"].is_string()
                   ? metrics["solution"].get<std::string>()
                   : "";
  r.status = JsonString(metrics, metrics_file, "status");
  if (metrics.contains("message") && metrics["message"].is_string())
    r.message = metrics["message"].get<std::string>();

  const fs::path scenario_file = folder / "scenario.yaml";
  if (!fs::is_regular_file(scenario_file))
    throw InputError(scenario_file.string(), "", "missing (expected a file of a run folder)");
  r.scenario = LoadScenario(scenario_file.string());
  // The LOS law picks ILOS's or ALOS's colour (handy_plots.runs.controller_key does the same).
  const YAML::Node controller = YAML::LoadFile(scenario_file.string())["controller"];
  if (controller && controller["integral"]) {
    const std::string law = controller["integral"].as<std::string>();
    if (law != "none") r.los_integral = law;
  }
  for (const Thruster& t : r.scenario.vehicle.params.thrusters) r.thruster_names.push_back(t.name);

  // The whole reference path, from the scenario's own trajectory.
  const std::unique_ptr<Trajectory> trajectory = BuildTrajectory(r.scenario);
  r.duration = r.scenario.simulation.duration.value_or(trajectory->duration());
  const auto steps = static_cast<long>(std::ceil(r.duration / kReferenceStep - 1e-9));
  for (long k = 0; k <= steps; ++k) {
    const Reference ref = trajectory->Evaluate(std::min(double(k) * kReferenceStep, r.duration));
    for (int i = 0; i < 3; ++i) r.reference.push_back(ref.eta(i));
  }

  std::vector<std::string> wanted = {"t",   "x",   "y",     "z",       "phi",  "theta", "psi",
                                     "x_E", "y_E", "z_E",   "x_d",     "y_d",  "z_d",   "e_x",
                                     "e_y", "e_z", "e_phi", "e_theta", "e_psi"};
  const size_t first_force = wanted.size();
  for (const std::string& n : r.thruster_names) wanted.push_back("F_" + n);
  const CsvColumns c = ReadCsvColumns(folder / "timeseries.csv", wanted);
  r.t = c.values[0];
  r.pose = Interleave(c, 1, 6);
  r.E = Interleave(c, 7, 3);
  r.E_d = Interleave(c, 10, 3);
  r.error = Interleave(c, 13, 6);
  const size_t n = r.thruster_names.size();
  r.thrust = Interleave(c, first_force, n);
  r.saturated.resize(r.thrust.size());
  const auto& thrusters = r.scenario.vehicle.params.thrusters;
  for (size_t i = 0; i < r.samples(); ++i) {
    for (size_t k = 0; k < n; ++k) {
      // The allocator holds a saturated thruster exactly at its limit (eq. 11 with limits).
      const double F = r.thrust[i * n + k];
      const bool at_max = std::isfinite(thrusters[k].max_force) && F >= thrusters[k].max_force;
      const bool at_min = std::isfinite(thrusters[k].min_force) && F <= thrusters[k].min_force;
      r.saturated[i * n + k] = (at_max || at_min) ? 1 : 0;
    }
  }
  return r;
}

Replay LoadReplay(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string(), "", "expected a run or study folder, got no such folder");
  Replay replay;
  replay.source = dir;
  if (fs::is_regular_file(dir / "comparison.json", ec)) {
    const fs::path file = dir / "comparison.json";
    const ordered_json j = ReadJson(file);
    replay.kind = "study";
    replay.title = JsonString(j, file, "study");
    if (j.contains("description") && j["description"].is_string())
      replay.description = j["description"].get<std::string>();
    if (!j.contains("runs") || !j["runs"].is_array())
      throw InputError(file.string(), "runs", "expected a list of runs");
    for (size_t k = 0; k < j["runs"].size(); ++k) {
      const ordered_json& run = j["runs"][k];
      const std::string key = fmt::format("runs[{}]", k);
      const std::string label = JsonString(run, file, "label", key + ".label");
      if (!run.contains("folder") || !run["folder"].is_string())
        throw InputError(file.string(), key + ".folder", "expected a string");
      const std::string folder = run["folder"].get<std::string>();
      if (folder.empty()) continue;  // the run could not start: nothing to show
      replay.runs.push_back(LoadReplayRun(dir / folder, label));
    }
    if (replay.runs.empty())
      throw InputError(file.string(), "runs", "expected at least one run with a folder, got none");
  } else if (fs::is_regular_file(dir / "timeseries.csv", ec)) {
    replay.kind = "run";
    fs::path name = dir.filename();
    if (name.empty()) name = dir.parent_path().filename();
    replay.runs.push_back(LoadReplayRun(dir, name.string()));
    replay.title = replay.runs[0].scenario.name;
    replay.description = replay.runs[0].scenario.description;
  } else {
    throw InputError(dir.string(), "",
                     "expected a run folder (timeseries.csv, metrics.json, scenario.yaml: handy "
                     "run) or a study folder (comparison.json: handy compare), got neither");
  }
  return replay;
}

std::string ReplayJson(const Replay& replay) {
  ordered_json j;
  j["format"] = "handy-replay";
  j["version"] = 1;
  j["kind"] = replay.kind;
  j["title"] = replay.title;
  j["description"] = replay.description;
  j["source"] = replay.source.string();
  j["reference_step"] = kReferenceStep;
  j["runs"] = ordered_json::array();
  for (const ReplayRun& r : replay.runs) j["runs"].push_back(RunJson(r));
  // "</" could end the <script> element the JSON sits in; "<\/" is the same JSON string.
  std::string text = j.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
  std::string safe;
  safe.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    safe.push_back(text[i]);
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') safe.push_back('\\');
  }
  return safe;
}

std::string ReplayHtml(const std::string& page_template, const Replay& replay) {
  const size_t at = page_template.find(kReplayDataPlaceholder);
  if (at == std::string::npos)
    throw std::runtime_error(
        fmt::format("the viewer page has no data placeholder {}", kReplayDataPlaceholder));
  std::string html = page_template.substr(0, at);
  html += ReplayJson(replay);
  html += page_template.substr(at + std::string(kReplayDataPlaceholder).size());
  return html;
}

}  // namespace handy::io
