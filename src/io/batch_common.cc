#include "batch_common.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace handy::io::detail {

namespace fs = std::filesystem;

std::string FlowText(const YAML::Node& value) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << value;
  return out.c_str();
}

std::vector<std::string> SetOverrides(YamlReader& reader, const std::string& key) {
  std::vector<std::string> overrides;
  if (!reader.Has(key)) return overrides;
  const YAML::Node set = reader.Get(key);
  if (!set.IsMap()) {
    throw reader.Expected(key, "a map of dotted keys to values (e.g. controller.solution: yaw)",
                          set);
  }
  for (const auto& kv : set) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
    if (k.empty() || k.find('=') != std::string::npos) {
      throw reader.Error(
          key, "expected dotted keys such as controller.solution, got " + DescribeNode(kv.first));
    }
    overrides.push_back(k + "=" + FlowText(kv.second));
  }
  return overrides;
}

bool IsFolderName(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] == '.' || name[0] == '-') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == '+';
  });
}

std::string OverrideKey(const std::string& kv) { return kv.substr(0, kv.find('=')); }

bool KeyUnder(const std::string& key, const std::string& override_key) {
  if (key == override_key) return true;
  if (key.size() <= override_key.size() || key.compare(0, override_key.size(), override_key))
    return false;
  const char next = key[override_key.size()];
  return next == '.' || next == '[';
}

fs::path Normalized(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  if (d.filename().empty()) d = d.parent_path();
  return d;
}

void WriteText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

StagedFolder::StagedFolder(const fs::path& target)
    : target_(Normalized(target)), tag_(std::to_string(::getpid())) {
  parent_ = target_.parent_path();
  if (parent_.empty()) parent_ = ".";
  fs::create_directories(parent_);
  path_ = parent_ / ("." + target_.filename().string() + ".partial-" + tag_);
  fs::remove_all(path_);
  fs::create_directory(path_);
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (!committed_) fs::remove_all(path_, ec);
}

void StagedFolder::Commit() {
  if (fs::exists(target_)) {
    // Replace only now that the new folder is complete; the old one goes last.
    const fs::path old = parent_ / ("." + target_.filename().string() + ".old-" + tag_);
    fs::remove_all(old);
    fs::rename(target_, old);
    fs::rename(path_, target_);
    committed_ = true;
    fs::remove_all(old);
  } else {
    fs::rename(path_, target_);
    committed_ = true;
  }
}

}  // namespace handy::io::detail
