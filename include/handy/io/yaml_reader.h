// Strict reading of YAML trees into handy's structs.
//
// A YamlReader wraps one YAML map together with where it came from (file name, dotted path of
// the map, the keys the user overrode with --set). Parsers ask it for keys by name with the
// expected type, sign and unit; it checks the value and, when something is wrong, throws an
// InputError that names the file and the dotted key and says what was expected and what was
// found, e.g. "scenarios/x.yaml: simulation.dt: expected a number > 0 [s], got -1". Every key a
// parser asks for (present or not) is recorded as valid, so Done() can reject the keys nobody
// asked for: "unknown key (valid keys under controller: kind, solution, ...)". An error about
// a key set on the command line names the override instead: "--set simulation.dt: ...".
//
// Typical use (see src/io/vehicle_file.cc):
//   YamlReader r(node, source);
//   p.mass = r.Number("mass", {Sign::kPositive, "kg"});
//   p.r_G = r.Vec3("center_of_gravity", Vector3::Zero(), {Sign::kAny, "m"});
//   YamlReader inertia = r.Map("inertia");  ...  inertia.Done();
//   r.Done();
//
// Adding a key to a parser is one call: its default, its check and its "valid keys" entry
// all come from that call.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "handy/common/field.h"
#include "handy/common/types.h"
#include "handy/io/input_error.h"

namespace handy::io {

/// Where a YAML tree came from; shared by every reader of the tree.
struct YamlSource {
  std::string file;  ///< shown in errors: the path as the user gave it
  /// Prepended to keys in "FILE: KEY" errors ("vehicle." for a vehicle inline in a scenario).
  std::string key_prefix;
  /// Prepended to keys to match them with the --set keys ("vehicle." for any vehicle tree of
  /// a scenario, inline or from its own file).
  std::string override_prefix;
  /// Full dotted keys set with --set (with their prefix, as the user typed them).
  std::vector<std::string> overrides;
  /// The --set texts themselves (KEY=VALUE), for the resolved scenario's header.
  std::vector<std::string> override_texts;
  /// Appended to file errors, e.g. " (the vehicle of scenarios/x.yaml)".
  std::string note;
  /// A scenario's vehicle file whose map was inlined for an override under `vehicle.` (its
  /// other errors still name that file); empty otherwise.
  std::string inlined_vehicle_file;
  /// The same for the plant's vehicle file (`plant.vehicle`) and overrides under
  /// `plant.vehicle.`.
  std::string inlined_plant_vehicle_file;
};

/// One --set KEY=VALUE override; VALUE is parsed as YAML.
struct Override {
  std::string key;    ///< dotted, e.g. "controller.tracking_point" or "thrusters[0].max"
  std::string value;  ///< YAML text, e.g. "[0.2, 0, 0.1]"
};

/// Splits "KEY=VALUE"; throws InputError("--set", ...) when there is no '=', no key, no value
/// or text that is not UTF-8.
Override ParseOverride(const std::string& text);

/// Sets `value` (YAML text) at the dotted key in `root`, creating the maps on the way. Throws
/// InputError naming the override when the value is not YAML or a key on the way is not a map
/// (or an out-of-range list index).
void ApplyOverride(YAML::Node root, const Override& override_kv);

/// Reads and parses a YAML file; throws InputError "FILE: cannot read ..." (or a folder),
/// "FILE: line L, column C: <parser message>", or "FILE: KEY: expected UTF-8 text" for a key or
/// value that is not UTF-8. The document must be a map.
YAML::Node LoadYamlFile(const std::string& path);

/// While one lives, LoadYamlFile parses each file once: a later load of the same path returns
/// a deep copy (YAML::Clone) of the tree the first load parsed, whatever became of the file
/// since. A sweep holds one while its runs run: every run loads the same base scenario and
/// vehicle files, and parsing them was most of a run's set-up. Any thread may load while one
/// lives; several may live at once (the cache is emptied when the last one goes).
class YamlFileCache {
 public:
  YamlFileCache();
  ~YamlFileCache();
  YamlFileCache(const YamlFileCache&) = delete;
  YamlFileCache& operator=(const YamlFileCache&) = delete;
};

/// "'abc'", "-1", "a list of 2 items", "a map", "nothing": what a node is, for messages. A long
/// or unprintable scalar is quoted by QuotedText (never echoed whole).
std::string DescribeNode(const YAML::Node& node);

/// Longest scalar DescribeNode echoes as it is [bytes].
inline constexpr size_t kMaxEchoedBytes = 80;
/// Longest dotted key an override (`--set`, a `set:`, `grid:` or `monte_carlo` map) may have
/// [bytes]: the longest real one is some 40; a resolved sweep writes its keys as YAML implicit
/// keys, which YAML limits to 1024 characters, so a longer one would not load again.
inline constexpr size_t kMaxKeyBytes = 256;
/// Most nodes a tree may have once its aliases are expanded (UnsharedTree).
inline constexpr size_t kMaxUnsharedNodes = 1000000;

/// Byte offset of the first byte of `text` that is not part of well-formed UTF-8 (RFC 3629: no
/// overlong forms, no surrogates, at most U+10FFFF); std::string::npos when it is all UTF-8.
size_t Utf8ErrorOffset(std::string_view text);

/// Byte offset of the first control character of `text` other than a tab or a line feed (the C0
/// controls and DEL); std::string::npos when there is none. yaml-cpp keeps a lone carriage
/// return inside a plain value ("40 \r\r" reads as the number 40, yet the text carries on into
/// an override and a CSV cell); a CRLF line end it drops, so CRLF files are fine.
size_t ControlCharOffset(std::string_view text);

/// `text` in single quotes for a message: printable ASCII and whole UTF-8 characters as they
/// are, other bytes as \xNN, cut after max_bytes with "(first N of M bytes)".
std::string QuotedText(std::string_view text, size_t max_bytes = kMaxEchoedBytes);

/// A deep copy of the tree where no node is shared: an alias (*a) becomes a copy of its anchor
/// (&a), so that an override (--set) of one path changes that path only. Throws InputError
/// naming `file` past kMaxUnsharedNodes nodes.
YAML::Node UnsharedTree(const YAML::Node& root, const std::string& file);

/// The node as a number: true and *x set for a plain scalar that YAML reads as a double (.nan
/// and .inf included; the caller checks the range), false otherwise.
bool ScalarNumber(const YAML::Node& node, double* x);

class YamlReader {
 public:
  /// Reader of the map `node` found at dotted `path` ("" for the document) of `source`.
  /// Throws InputError when node is not a map.
  YamlReader(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path = "");

  const YAML::Node& node() const noexcept { return node_; }
  const std::string& path() const noexcept { return path_; }
  const YamlSource& source() const noexcept { return *source_; }
  /// Dotted path of a key of this map ("controller.K").
  std::string KeyPath(const std::string& key) const;

  /// Whether the key is present (and not null); marks it as a valid key.
  bool Has(const std::string& key);
  /// The raw node of a key (undefined when absent); marks it as valid.
  YAML::Node Get(const std::string& key);

  /// Required / optional number.
  double Number(const std::string& key, const NumberSpec& spec);
  double Number(const std::string& key, double fallback, const NumberSpec& spec);
  /// Optional integer >= min_value.
  int Integer(const std::string& key, int fallback, int min_value);
  bool Bool(const std::string& key, bool fallback);
  /// Required / optional string (a scalar; numbers are accepted as their text).
  std::string String(const std::string& key);
  std::string String(const std::string& key, const std::string& fallback);
  /// Optional string that must be one of `allowed`.
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  /// True when the key holds the word `word` (e.g. "auto"); marks the key as valid.
  bool IsWord(const std::string& key, const std::string& word);

  /// Fixed-length lists of numbers; each element is checked against spec (errors name
  /// "KEY[i]"). Vec6 with allow_scalar also accepts one number meaning that value six times.
  Vector3 Vec3(const std::string& key, const NumberSpec& spec);
  Vector3 Vec3(const std::string& key, const Vector3& fallback, const NumberSpec& spec);
  Vector2 Vec2(const std::string& key, const Vector2& fallback, const NumberSpec& spec);
  Vector6 Vec6(const std::string& key, const NumberSpec& spec);
  Vector6 Vec6(const std::string& key, const Vector6& fallback, const NumberSpec& spec,
               bool allow_scalar = false);
  /// A 3 x 3 matrix given as three rows of three numbers.
  Matrix3 Mat3(const std::string& key, const NumberSpec& spec);
  /// A list of strings (a YAML list, or one comma-separated string).
  std::vector<std::string> StringList(const std::string& key,
                                      const std::vector<std::string>& fallback);

  /// Required / optional child map.
  YamlReader Map(const std::string& key);
  std::optional<YamlReader> OptionalMap(const std::string& key);
  /// Required list of maps, one reader per element (paths "KEY[i]"); checks the length.
  std::vector<YamlReader> MapList(const std::string& key, size_t min_size, size_t max_size);

  /// Throws for keys of this map that no parser asked for, and for duplicate keys.
  void Done();

  /// An error about a key of this map (empty key: the map itself).
  InputError Error(const std::string& key, const std::string& message) const;
  /// "expected <what>, got <DescribeNode(got)>".
  InputError Expected(const std::string& key, const std::string& what, const YAML::Node& got) const;
  /// An error at any dotted path of this tree (relative to the document), e.g. a key that
  /// the core reported through ConfigError.
  static InputError ErrorAtPath(const YamlSource& source, const std::string& path,
                                const std::string& message);

 private:
  YAML::Node Require(const std::string& key);
  double ParseNumber(const std::string& key, const YAML::Node& n, const NumberSpec& spec) const;
  template <int N>
  Eigen::Matrix<double, N, 1> ParseVector(const std::string& key, const YAML::Node& n,
                                          const NumberSpec& spec, bool allow_scalar) const;

  YAML::Node node_;
  std::shared_ptr<const YamlSource> source_;
  std::string path_;
  std::vector<std::string> known_;
};

/// YAML scalar for a double in the shortest text that reads back to the same bits
/// (".inf", "-.inf", ".nan" for the special values).
YAML::Node YamlNumber(double x);
/// Flow-style list of numbers.
YAML::Node YamlList(const double* values, int n);
template <class Derived>
YAML::Node YamlList(const Eigen::MatrixBase<Derived>& v) {
  const Eigen::Matrix<double, Eigen::Dynamic, 1> copy = v;
  return YamlList(copy.data(), static_cast<int>(copy.size()));
}
/// Flow-style list of strings.
YAML::Node YamlStringList(const std::vector<std::string>& items);
/// Emits a tree as block YAML (lists of numbers stay in flow style), ending with a newline.
std::string EmitYaml(const YAML::Node& root);

}  // namespace handy::io
