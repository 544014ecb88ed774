// Pieces shared by the writers of output folders (handy run, compare, sweep) and by the
// readers of `set:` maps (study and sweep files). Private to the io module.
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

/// A YAML value as the text an override carries (flow style, one line).
std::string FlowText(const YAML::Node& value);

/// The entries of the `set:` map at `key` as KEY=VALUE overrides (InputError at `key` when it
/// is not a map of dotted keys).
std::vector<std::string> SetOverrides(YamlReader& reader, const std::string& key);

/// The strict reader of a study or sweep file (its errors name the file).
YamlReader OpenBatchFile(const std::string& path);

/// The text at `key`, which must be a folder name (IsFolderName); the error calls it `noun`.
std::string FolderNameAt(YamlReader& r, const std::string& key, const std::string& noun);

/// The scenario file at `key`: relative to `dir` (the folder of the file being read) unless
/// absolute, normalised; an error at `key` when no such file exists.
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
