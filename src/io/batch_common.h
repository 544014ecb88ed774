// Pieces shared by the writers of output folders (handy run, compare, sweep) and by the
// readers of `set:` maps (study and sweep files). Private to the io module.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "handy/io/yaml_reader.h"

namespace handy::io::detail {

/// A YAML value as the text an override carries (flow style, one line).
std::string FlowText(const YAML::Node& value);

/// The entries of the `set:` map at `key` as KEY=VALUE overrides (InputError at `key` when it
/// is not a map of dotted keys).
std::vector<std::string> SetOverrides(YamlReader& reader, const std::string& key);

/// A name usable as a folder name on any system: letters, digits, _ - . +, at most 64, not
/// starting with '.' or '-'.
bool IsFolderName(const std::string& name);

/// Key of a KEY=VALUE override.
std::string OverrideKey(const std::string& kv);

/// Whether `key` (from an error) is the override key or lies under it.
bool KeyUnder(const std::string& key, const std::string& override_key);

/// `dir` without a trailing separator ("out/x/" -> "out/x").
std::filesystem::path Normalized(const std::filesystem::path& dir);

/// Writes the file (binary); std::runtime_error naming it when that fails.
void WriteText(const std::filesystem::path& file, const std::string& text);

/// A hidden sibling folder of `target` to write into; Commit() puts it in target's place
/// (replacing an existing target only then), the destructor removes it when not committed. So
/// a failed run or study leaves no half-written output, and an old folder stays until the end.
class StagedFolder {
 public:
  explicit StagedFolder(const std::filesystem::path& target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& path() const noexcept { return path_; }
  void Commit();

 private:
  std::filesystem::path target_, parent_, path_;
  std::string tag_;
  bool committed_ = false;
};

}  // namespace handy::io::detail
