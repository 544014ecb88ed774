// Pieces shared by the writers of output folders (handy run, compare, sweep), by the readers
// of `set:` maps (study and sweep files) and by the readers of the paths those files and the
// scenarios give (WhyNotAFile). Private to the io module.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "handy/io/output_folder.h"
#include "handy/io/yaml_reader.h"

namespace handy::io::detail {

/// A YAML value as the text an override carries (flow style, one line), which YAML::Load reads
/// back as the same value.
std::string FlowText(const YAML::Node& value);

/// Refuses a dotted key of a map (`set:`, `grid:`, `monte_carlo`) longer than kMaxKeyBytes, as
/// an error at `at` of `reader` (the map itself: the key is too long to name as a path).
void CheckKeyLength(const YamlReader& reader, const std::string& at, const std::string& key);

/// The entries of the `set:` map at `key` as KEY=VALUE overrides (InputError at `key` when it
/// is not a map of dotted keys).
std::vector<std::string> SetOverrides(YamlReader& reader, const std::string& key);

/// The strict reader of a study or sweep file (its errors name the file).
YamlReader OpenBatchFile(const std::string& path);

/// The text at `key`, which must be a folder name (IsFolderName); the error calls it `noun`.
std::string FolderNameAt(YamlReader& r, const std::string& key, const std::string& noun);

/// Why `path` is not a regular file: "does not exist", "is not a file" (it exists: a folder,
/// ...) or "cannot be read (<the system's reason>)" (e.g. "File name too long"); nothing when it
/// is one. By the error_code overloads, which never throw: a path read from a file may be
/// anything (a multi-line text, longer than a file name may be), an input error (exit 2), not an
/// escaping std::filesystem::filesystem_error. The one check of the scenario's vehicle paths
/// (src/io/scenario.cc) and of ScenarioFileAt.
std::optional<std::string> WhyNotAFile(const std::string& path);

/// The scenario file at `key`: relative to `dir` (the folder of the file being read) unless
/// absolute, normalised; an error at `key` when it is not a regular file (WhyNotAFile).
std::string ScenarioFileAt(YamlReader& r, const std::string& key, const std::filesystem::path& dir);

/// Key of a KEY=VALUE override.
std::string OverrideKey(const std::string& kv);

/// Whether `key` (from an error) is the override key or lies under it.
bool KeyUnder(const std::string& key, const std::string& override_key);

/// The thread pool of study and sweep: calls work(i) once for every i in [0, count), in
/// increasing order of start, on min(jobs, count) threads, the caller's among them. work
/// must not throw. A thread the system refuses to start is not fatal: the threads running
/// take its share. Returns the number of threads that ran (>= 1 when count > 0).
size_t ForEachIndex(size_t count, int jobs, const std::function<void(size_t)>& work);

/// `dir` without a trailing separator ("out/x/" -> "out/x").
std::filesystem::path Normalized(const std::filesystem::path& dir);

/// Writes the file (binary); std::runtime_error naming it when that fails.
void WriteText(const std::filesystem::path& file, const std::string& text);

}  // namespace handy::io::detail
