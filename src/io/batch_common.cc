#include "batch_common.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <fstream>
#include <memory>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace handy::io::detail {

namespace fs = std::filesystem;

YamlReader OpenBatchFile(const std::string& path) {
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  return YamlReader(LoadYamlFile(path), source);
}

std::string FolderNameAt(YamlReader& r, const std::string& key, const std::string& noun) {
  const std::string name = r.String(key);
  if (!IsFolderName(name)) {
    throw r.Error(
        key, "expected a " + noun +
                 " usable as a folder name (letters, digits, _ - . +; at most 64), got '" + name +
                 "'");
  }
  return name;
}

std::optional<std::string> WhyNotAFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return std::nullopt;
  std::error_code exists_ec;
  if (fs::exists(path, exists_ec)) return "is not a file";
  if (exists_ec) return "cannot be read (" + exists_ec.message() + ")";
  return "does not exist";
}

std::string ScenarioFileAt(YamlReader& r, const std::string& key, const fs::path& dir) {
  const fs::path given(r.String(key));
  const std::string file =
      (given.is_absolute() ? given.lexically_normal() : (dir / given).lexically_normal()).string();
  // A path too long for the file system is "no such file" too (exit 2).
  if (WhyNotAFile(file)) throw r.Error(key, "no such scenario file: " + file);
  return file;
}

size_t ForEachIndex(size_t count, int jobs, const std::function<void(size_t)>& work) {
  if (count == 0) return 0;
  // Each worker takes the next index until none is left, so a slow run does not hold back
  // the others and every index runs exactly once whatever the number of threads.
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < count; i = next++) work(i);
  };
  const size_t wanted = std::clamp<size_t>(static_cast<size_t>(std::max(jobs, 1)), 1, count);
  std::vector<std::thread> threads;
  threads.reserve(wanted - 1);
  for (size_t j = 1; j < wanted; ++j) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // no more threads (a resource limit): the ones running share the work
    }
  }
  worker();
  for (std::thread& t : threads) t.join();
  return threads.size() + 1;
}

std::string FlowText(const YAML::Node& value) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << value;
  std::string text = out.c_str();
  // The text is read back as a YAML document of its own (ApplyOverride), where a plain scalar
  // that starts with a document marker ("---" or "..." and a space, or alone) is the marker: the
  // string "... 0.35" (a value inside a flow list) would come back as null. yaml-cpp's emitter
  // writes it plain, so quote it: it stays the string it was.
  const auto marker = [&](const char* m) {
    return text.compare(0, 3, m) == 0 &&
           (text.size() == 3 || text[3] == ' ' || text[3] == '\t' || text[3] == '\n');
  };
  if (value.IsScalar() && (marker("---") || marker("..."))) {
    YAML::Emitter quoted;
    quoted << YAML::DoubleQuoted << value;
    text = quoted.c_str();
  }
  return text;
}

void CheckKeyLength(const YamlReader& reader, const std::string& at, const std::string& key) {
  if (key.size() <= kMaxKeyBytes) return;
  throw reader.Error(at, fmt::format("expected keys of at most {} bytes, got {} of {} bytes",
                                     kMaxKeyBytes, QuotedText(key), key.size()));
}

std::vector<std::string> SetOverrides(YamlReader& reader, const std::string& key) {
  std::vector<std::string> overrides;
  if (!reader.Has(key)) return overrides;
  const YAML::Node set = reader.Get(key);
  if (!set.IsMap()) {
    throw reader.Expected(key, "a map of dotted keys to values (e.g. controller.solution: yaw)",
                          set);
  }
  std::set<std::string> seen;  // yaml-cpp keeps both of a repeated key: the strict rule here too
  for (const auto& kv : set) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
    if (k.empty() || k.find('=') != std::string::npos) {
      throw reader.Error(
          key, "expected dotted keys such as controller.solution, got " + DescribeNode(kv.first));
    }
    CheckKeyLength(reader, key, k);
    if (!seen.insert(k).second) throw reader.Error(key + "." + k, "duplicate key");
    overrides.push_back(k + "=" + FlowText(kv.second));
  }
  return overrides;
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

}  // namespace handy::io::detail
