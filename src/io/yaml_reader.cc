#include "handy/io/yaml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "yaml_file_cache.h"

namespace handy::io {
namespace {

bool StartsWithPath(const std::string& key, const std::string& prefix) {
  if (key.size() <= prefix.size() || key.compare(0, prefix.size(), prefix) != 0) return false;
  const char next = key[prefix.size()];
  return next == '.' || next == '[';
}

/// Splits "a.b[2].c" into {"a", "b", "[2]", "c"}.
std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  for (size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    if (c == '.') {
      parts.push_back(cur);
      cur.clear();
    } else if (c == '[') {
      if (!cur.empty()) parts.push_back(cur);
      const size_t close = key.find(']', i);
      if (close == std::string::npos) return {};
      parts.push_back(key.substr(i, close - i + 1));
      cur.clear();
      i = close;
      if (i + 1 < key.size() && key[i + 1] == '.') ++i;
    } else {
      cur += c;
    }
  }
  if (!cur.empty() || (!key.empty() && key.back() == '.')) parts.push_back(cur);
  for (const auto& p : parts)
    if (p.empty()) return {};
  return parts;
}

bool IsIndex(const std::string& part) { return part.size() > 2 && part.front() == '['; }

void SetAt(YAML::Node node, const std::vector<std::string>& parts, size_t i,
           const YAML::Node& value, const Override& o) {
  const std::string& part = parts[i];
  const std::string so_far = [&] {
    std::string s;
    for (size_t j = 0; j <= i; ++j) s += (j == 0 || IsIndex(parts[j]) ? "" : ".") + parts[j];
    return s;
  }();
  if (IsIndex(part)) {
    if (!node.IsSequence()) {
      throw InputError("--set", o.key, so_far.substr(0, so_far.rfind('[')) + " is not a list");
    }
    // A list index is decimal digits only: "[1x]" and "[-1]" are not read as 1 and 2^64 - 1.
    const std::string digits = part.substr(1, part.size() - 2);
    size_t idx = 0;
    const bool all_digits =
        !digits.empty() && digits.size() <= 9 &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!all_digits) {
      throw InputError("--set", o.key,
                       "expected a list index of digits such as [0], got " + QuotedText(part));
    }
    idx = std::stoul(digits);
    if (idx >= node.size()) {
      throw InputError(
          "--set", o.key,
          fmt::format("index {} is out of range (the list has {} items)", idx, node.size()));
    }
    if (i + 1 == parts.size()) {
      node[idx] = value;
      return;
    }
    SetAt(node[idx], parts, i + 1, value, o);
    return;
  }
  if (!node.IsMap()) {
    const std::string parent =
        i == 0 ? "the document" : so_far.substr(0, so_far.size() - part.size() - 1);
    throw InputError("--set", o.key, parent + " is not a map, got " + DescribeNode(node));
  }
  if (i + 1 == parts.size()) {
    node[part] = value;
    return;
  }
  if (!node[part] || node[part].IsNull()) node[part] = YAML::Node(YAML::NodeType::Map);
  SetAt(node[part], parts, i + 1, value, o);
}

/// A copy of the tree in which no two places share a node: yaml-cpp resolves an alias (*a) to
/// the anchored node (&a) itself, so an override of one would change the other. Throws past
/// `budget` nodes (an alias bomb expands exponentially).
YAML::Node Unshared(const YAML::Node& n, size_t* budget, const std::string& file) {
  if (*budget == 0) {
    throw InputError(file, "",
                     fmt::format("the document expands to more than {} nodes through its YAML "
                                 "aliases (*name); write the values out",
                                 kMaxUnsharedNodes));
  }
  --*budget;
  YAML::Node copy;
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      copy = YAML::Node(n.Scalar());
      break;
    case YAML::NodeType::Sequence:
      copy = YAML::Node(YAML::NodeType::Sequence);
      for (const YAML::Node& item : n) copy.push_back(Unshared(item, budget, file));
      break;
    case YAML::NodeType::Map:
      copy = YAML::Node(YAML::NodeType::Map);
      for (const auto& kv : n)
        copy[Unshared(kv.first, budget, file)] = Unshared(kv.second, budget, file);
      break;
    case YAML::NodeType::Null:
      copy = YAML::Node(YAML::NodeType::Null);
      break;
    default:
      return YAML::Node();
  }
  copy.SetTag(n.Tag());  // "!" marks a quoted scalar: a string, never a number
  copy.SetStyle(n.Style());
  return copy;
}

/// The first scalar (key or value) of the tree with a bad byte (`offset` of its text is not
/// npos: Utf8ErrorOffset, ControlCharOffset), as a dotted path; false if there is none.
bool FindBadByte(const YAML::Node& n, const std::string& path, size_t (*offset)(std::string_view),
                 std::string* where, size_t* byte) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: {
      const size_t bad = offset(n.Scalar());
      if (bad == std::string::npos) return false;
      *where = path;
      *byte = bad;
      return true;
    }
    case YAML::NodeType::Sequence:
      for (size_t i = 0; i < n.size(); ++i) {
        if (FindBadByte(n[i], fmt::format("{}[{}]", path, i), offset, where, byte)) return true;
      }
      return false;
    case YAML::NodeType::Map:
      for (const auto& kv : n) {
        // A key may itself be a list or a map (`[a, b]: 1`, `? {a: 1}`): its scalars are
        // walked as well, named `?` in the path (`g.?[1]`: item 1 of a key of g).
        if (!kv.first.IsScalar() &&
            FindBadByte(kv.first, path.empty() ? "?" : path + ".?", offset, where, byte)) {
          return true;
        }
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
        const std::string sub = path.empty() ? key : path + "." + key;
        if (offset(key) != std::string::npos) {
          *where = path.empty() ? "" : path;
          *byte = offset(key);
          return true;
        }
        if (FindBadByte(kv.second, sub, offset, where, byte)) return true;
      }
      return false;
    default:
      return false;
  }
}

std::string JoinKeys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) {
    if (!s.empty()) s += ", ";
    s += k;
  }
  return s.empty() ? "none" : s;
}

}  // namespace

Override ParseOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", text, "expected KEY=VALUE (e.g. --set trajectory.speed=0.3)");
  }
  if (Utf8ErrorOffset(text) != std::string::npos) {
    const std::string key = text.substr(0, eq == std::string::npos ? text.size() : eq);
    throw InputError("--set", Utf8ErrorOffset(key) == std::string::npos ? key : QuotedText(key),
                     fmt::format("expected UTF-8 text, got the byte 0x{:02x} at byte {}",
                                 static_cast<unsigned char>(text[Utf8ErrorOffset(text)]),
                                 Utf8ErrorOffset(text)));
  }
  if (const size_t bad = ControlCharOffset(std::string_view(text).substr(0, eq));
      bad != std::string::npos) {  // named escaped, not echoed raw to the terminal
    throw InputError(
        "--set", QuotedText(text.substr(0, eq)),
        fmt::format("expected a key without control characters, got one at byte {}", bad));
  }
  if (eq > kMaxKeyBytes) {
    throw InputError("--set", QuotedText(text.substr(0, eq)),
                     fmt::format("expected a key of at most {} bytes, got {}", kMaxKeyBytes, eq));
  }
  Override o{text.substr(0, eq), text.substr(eq + 1)};
  if (o.value.empty()) {
    // "KEY=" would silently mean the default; say what to write instead.
    throw InputError("--set", o.key,
                     "expected a value after '=' (e.g. --set trajectory.speed=0.3); to keep the "
                     "file's value or the default, leave the override out");
  }
  if (SplitKey(o.key).empty()) {
    throw InputError("--set", o.key,
                     "expected a dotted key such as controller.K or thrusters[0].max");
  }
  return o;
}

void ApplyOverride(YAML::Node root, const Override& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set", o.key,
                     "the value is not valid YAML (" + e.msg + "), got '" + o.value + "'");
  }
  // The value as parsed, as LoadYamlFile checks a file's: a control character typed raw or as
  // a double-quoted escape ("\x01") would reach the outputs, and the scenario.yaml written
  // with them would be refused when loaded again.
  std::string where;
  size_t byte = 0;
  if (FindBadByte(value, "", ControlCharOffset, &where, &byte)) {
    const std::string at = where.empty() || where[0] == '[' ? where : "." + where;
    throw InputError("--set", o.key + at,
                     fmt::format("expected text without control characters, got a control "
                                 "character at byte {} of the value (a tab and a line break are "
                                 "the only ones a value may hold)",
                                 byte));
  }
  const std::vector<std::string> parts = SplitKey(o.key);
  if (parts.empty()) throw InputError("--set", o.key, "expected a dotted key");
  SetAt(root, parts, 0, value, o);
}

namespace {

/// The trees of the files loaded while a YamlFileCache lives (LoadYamlFile).
struct FileTrees {
  std::mutex mutex;
  int users = 0;       // YamlFileCache objects alive
  uint64_t epoch = 0;  // periods with one alive so far
  std::map<std::string, YAML::Node> trees;
};

FileTrees& Trees() {
  static FileTrees t;
  return t;
}

YAML::Node ParseYamlFile(const std::string& path);

}  // namespace

YamlFileCache::YamlFileCache() {
  FileTrees& t = Trees();
  std::lock_guard<std::mutex> lock(t.mutex);
  if (t.users++ == 0) ++t.epoch;
}

YamlFileCache::~YamlFileCache() {
  FileTrees& t = Trees();
  std::lock_guard<std::mutex> lock(t.mutex);
  if (--t.users == 0) t.trees.clear();
}

uint64_t detail::YamlFileCacheEpoch() {
  FileTrees& t = Trees();
  std::lock_guard<std::mutex> lock(t.mutex);
  return t.users > 0 ? t.epoch : 0;
}

YAML::Node LoadYamlFile(const std::string& path) {
  FileTrees& t = Trees();
  {
    std::lock_guard<std::mutex> lock(t.mutex);
    // Cloned under the lock: yaml-cpp's const traversal of a tree is not safe from two threads.
    const auto it = t.users > 0 ? t.trees.find(path) : t.trees.end();
    if (it != t.trees.end()) return YAML::Clone(it->second);
  }
  YAML::Node root = ParseYamlFile(path);  // outside the lock: two first loads may both parse
  std::lock_guard<std::mutex> lock(t.mutex);
  if (t.users > 0 && t.trees.count(path) == 0) {
    t.trees.emplace(path, YAML::Clone(root));  // the cache's own tree, never handed out
  }
  return root;
}

namespace {

YAML::Node ParseYamlFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, "", "expected a YAML file, got a folder");
  }
  std::ifstream in(path);
  if (!in) {
    throw InputError(path, "", std::string("cannot read the file (") + std::strerror(errno) + ")");
  }
  std::stringstream read;
  read << in.rdbuf();
  const std::string text = read.str();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(
        path, "", fmt::format("line {}, column {}: {}", e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) {
    throw InputError(path, "",
                     "expected a map of keys (KEY: VALUE lines), got " + DescribeNode(root));
  }
  // Text goes into JSON and CSV files, which are UTF-8: check it here, naming the key, not when
  // a writer fails after the run. (A byte that is not UTF-8 in a comment is harmless.) Every
  // scalar of the tree, not only when the file's bytes look wrong: yaml-cpp turns a NUL byte and
  // the one after it into 0xA0, which is not UTF-8, in a file that is.
  std::string where;
  size_t byte = 0;
  if (FindBadByte(root, "", Utf8ErrorOffset, &where, &byte)) {
    throw InputError(path, where,
                     fmt::format("expected UTF-8 text, got a byte that is not UTF-8 at byte {} "
                                 "of {} (save the file as UTF-8)",
                                 byte, where.empty() ? "a key" : "the value"));
  }
  // A control character reaches a value as a raw byte or as a double-quoted escape ("\e").
  if (FindBadByte(root, "", ControlCharOffset, &where, &byte)) {
    throw InputError(path, where,
                     fmt::format("expected text without control characters, got a control "
                                 "character at byte {} of {} (a tab and a line break are the only "
                                 "ones a value may hold; a lone carriage return is one)",
                                 byte, where.empty() ? "a key" : "the value"));
  }
  return root;
}

}  // namespace

YAML::Node UnsharedTree(const YAML::Node& root, const std::string& file) {
  size_t budget = kMaxUnsharedNodes;
  return Unshared(root, &budget, file);
}

size_t ControlCharOffset(std::string_view s) {
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F) return i;
  }
  return std::string::npos;
}

size_t Utf8ErrorOffset(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = 0;
    uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3, cp = c & 0x07;
    } else {
      return i;
    }
    for (size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return i;
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (cc & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
    const uint32_t min_cp[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < min_cp[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += n + 1;
  }
  return std::string::npos;
}

std::string QuotedText(std::string_view s, size_t max_bytes) {
  std::string out = "'";
  size_t i = 0;
  for (; i < s.size() && out.size() <= max_bytes; ++i) {  // the quoted text, escapes counted
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else if (c >= 0x80) {
      // Keep a valid UTF-8 character whole; show a stray byte as \xNN.
      size_t len = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
      if (len > 0 && i + len <= s.size() &&
          Utf8ErrorOffset(s.substr(i, len)) == std::string::npos) {
        out.append(s.data() + i, len);
        i += len - 1;
      } else {
        out += fmt::format("\\x{:02x}", c);
      }
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += fmt::format("\\x{:02x}", c);
    }
  }
  out += "'";
  if (i < s.size()) out += fmt::format(" (first {} of {} bytes)", i, s.size());
  return out;
}

bool ScalarNumber(const YAML::Node& n, double* x) {
  if (!n.IsScalar() || n.Tag() == "!") return false;  // "!": a quoted string
  try {
    *x = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return true;
}

std::string DescribeNode(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar: {
      // Echo a value short and printable: a binary file read as one scalar is not repeated.
      const std::string& v = n.Scalar();
      const bool plain =
          v.size() <= kMaxEchoedBytes && std::all_of(v.begin(), v.end(), [](char c) {
            return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F;
          });
      if (n.Tag() == "!") return "the string " + QuotedText(v);
      return plain ? v : QuotedText(v);
    }
    case YAML::NodeType::Sequence:
      return fmt::format("a list of {} items", n.size());
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

YamlReader::YamlReader(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {
  if (!node_.IsMap()) throw Error("", "expected a map of keys, got " + DescribeNode(node_));
}

std::string YamlReader::KeyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

InputError YamlReader::ErrorAtPath(const YamlSource& s, const std::string& path,
                                   const std::string& message) {
  const std::string full = s.override_prefix + path;
  for (const std::string& o : s.overrides) {
    if (o == full || StartsWithPath(full, o)) return InputError("--set", full, message);
    if (StartsWithPath(o, full)) return InputError("--set", o, message);
  }
  return InputError(s.file, s.key_prefix + path, message + s.note);
}

InputError YamlReader::Error(const std::string& key, const std::string& message) const {
  return ErrorAtPath(*source_, KeyPath(key), message);
}

InputError YamlReader::Expected(const std::string& key, const std::string& what,
                                const YAML::Node& got) const {
  return Error(key, "expected " + what + ", got " + DescribeNode(got));
}

bool YamlReader::Has(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  const YAML::Node& cn = node_;
  const YAML::Node n = cn[key];
  return n.IsDefined() && !n.IsNull();
}

YAML::Node YamlReader::Get(const std::string& key) {
  Has(key);
  const YAML::Node& cn = node_;
  return cn[key];
}

YAML::Node YamlReader::Require(const std::string& key) {
  if (!Has(key)) throw Error(key, "missing required key");
  return Get(key);
}

double YamlReader::ParseNumber(const std::string& key, const YAML::Node& n,
                               const NumberSpec& spec) const {
  double x = 0.0;
  if (!ScalarNumber(n, &x) || !spec.Accepts(x)) throw Expected(key, spec.Describe(), n);
  return x;
}

double YamlReader::Number(const std::string& key, const NumberSpec& spec) {
  return ParseNumber(key, Require(key), spec);
}

double YamlReader::Number(const std::string& key, double fallback, const NumberSpec& spec) {
  return Has(key) ? ParseNumber(key, Get(key), spec) : fallback;
}

int YamlReader::Integer(const std::string& key, int fallback, int min_value) {
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  const std::string what = fmt::format("an integer >= {}", min_value);
  if (!n.IsScalar() || n.Tag() == "!") throw Expected(key, what, n);
  int v = 0;
  try {
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    throw Expected(key, what, n);
  }
  if (v < min_value) throw Expected(key, what, n);
  return v;
}

bool YamlReader::Bool(const std::string& key, bool fallback) {
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  if (n.IsScalar() && n.Tag() != "!") {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
    }
  }
  throw Expected(key, "true or false", n);
}

std::string YamlReader::String(const std::string& key) {
  const YAML::Node n = Require(key);
  if (!n.IsScalar()) throw Expected(key, "a string", n);
  if (const size_t bad = Utf8ErrorOffset(n.Scalar()); bad != std::string::npos) {
    throw Error(key, fmt::format("expected UTF-8 text, got {} (not UTF-8 at byte {})",
                                 QuotedText(n.Scalar()), bad));
  }
  return n.Scalar();
}

std::string YamlReader::String(const std::string& key, const std::string& fallback) {
  return Has(key) ? String(key) : fallback;
}

std::string YamlReader::Choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  std::string what = "one of ";
  for (size_t i = 0; i < allowed.size(); ++i) what += (i ? " | " : "") + allowed[i];
  if (!n.IsScalar() || std::find(allowed.begin(), allowed.end(), n.Scalar()) == allowed.end()) {
    throw Expected(key, what, n);
  }
  return n.Scalar();
}

bool YamlReader::IsWord(const std::string& key, const std::string& word) {
  const YAML::Node n = Get(key);
  return n.IsDefined() && n.IsScalar() && n.Scalar() == word;
}

template <int N>
Eigen::Matrix<double, N, 1> YamlReader::ParseVector(const std::string& key, const YAML::Node& n,
                                                    const NumberSpec& spec,
                                                    bool allow_scalar) const {
  Eigen::Matrix<double, N, 1> v;
  if (allow_scalar && n.IsScalar()) {
    v.setConstant(ParseNumber(key, n, spec));
    return v;
  }
  if (!n.IsSequence() || n.size() != static_cast<size_t>(N)) {
    const std::string what =
        fmt::format("{}a list of {} numbers{}", allow_scalar ? "one number or " : "", N,
                    spec.unit.empty() ? "" : fmt::format(" [{}]", spec.unit));
    throw Expected(key, what, n);
  }
  for (int i = 0; i < N; ++i) v(i) = ParseNumber(fmt::format("{}[{}]", key, i), n[i], spec);
  return v;
}

Vector3 YamlReader::Vec3(const std::string& key, const NumberSpec& spec) {
  return ParseVector<3>(key, Require(key), spec, false);
}
Vector3 YamlReader::Vec3(const std::string& key, const Vector3& fallback, const NumberSpec& spec) {
  return Has(key) ? ParseVector<3>(key, Get(key), spec, false) : fallback;
}
Vector2 YamlReader::Vec2(const std::string& key, const Vector2& fallback, const NumberSpec& spec) {
  return Has(key) ? ParseVector<2>(key, Get(key), spec, false) : fallback;
}
Vector6 YamlReader::Vec6(const std::string& key, const NumberSpec& spec) {
  return ParseVector<6>(key, Require(key), spec, false);
}
Vector6 YamlReader::Vec6(const std::string& key, const Vector6& fallback, const NumberSpec& spec,
                         bool allow_scalar) {
  return Has(key) ? ParseVector<6>(key, Get(key), spec, allow_scalar) : fallback;
}

Matrix3 YamlReader::Mat3(const std::string& key, const NumberSpec& spec) {
  const YAML::Node n = Require(key);
  const std::string what = "three rows of three numbers, [[a, b, c], [d, e, f], [g, h, i]]";
  if (!n.IsSequence() || n.size() != 3) throw Expected(key, what, n);
  Matrix3 m;
  for (int r = 0; r < 3; ++r) {
    const YAML::Node row = n[r];
    if (!row.IsSequence() || row.size() != 3)
      throw Expected(fmt::format("{}[{}]", key, r), what, row);
    for (int c = 0; c < 3; ++c)
      m(r, c) = ParseNumber(fmt::format("{}[{}][{}]", key, r, c), row[c], spec);
  }
  return m;
}

std::vector<std::string> YamlReader::StringList(const std::string& key,
                                                const std::vector<std::string>& fallback) {
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  std::vector<std::string> out;
  if (n.IsScalar()) {
    std::stringstream ss(n.Scalar());
    std::string item;
    while (std::getline(ss, item, ',')) {
      item.erase(0, item.find_first_not_of(" \t"));
      item.erase(item.find_last_not_of(" \t") + 1);
      if (!item.empty()) out.push_back(item);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) throw Expected(fmt::format("{}[{}]", key, i), "a string", n[i]);
      out.push_back(n[i].Scalar());
    }
  }
  if (out.empty()) throw Expected(key, "a non-empty list of names", n);
  return out;
}

YamlReader YamlReader::Map(const std::string& key) {
  const YAML::Node n = Require(key);
  if (!n.IsMap()) throw Expected(key, "a map of keys", n);
  return YamlReader(n, source_, KeyPath(key));
}

std::optional<YamlReader> YamlReader::OptionalMap(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  return Map(key);
}

std::vector<YamlReader> YamlReader::MapList(const std::string& key, size_t min_size,
                                            size_t max_size) {
  const YAML::Node n = Require(key);
  const std::string what = fmt::format("a list of {} to {} maps", min_size, max_size);
  if (!n.IsSequence() || n.size() < min_size || n.size() > max_size) throw Expected(key, what, n);
  std::vector<YamlReader> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string elem = fmt::format("{}[{}]", key, i);
    if (!n[i].IsMap()) throw Expected(elem, "a map of keys", n[i]);
    out.emplace_back(n[i], source_, KeyPath(elem));
  }
  return out;
}

void YamlReader::Done() {
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (!seen.insert(key).second) throw Error(key, "duplicate key");
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
      // Named as the user sees the tree: a vehicle file's top level is "vehicle".
      std::string label = source_->override_prefix + path_;
      if (!label.empty() && label.back() == '.') label.pop_back();
      const std::string where =
          label.empty() ? "valid keys at the top level" : "valid keys under " + label;
      throw Error(key, "unknown key (" + where + ": " + JoinKeys(known_) + ")");
    }
  }
}

YAML::Node YamlNumber(double x) {
  if (std::isnan(x)) return YAML::Node(".nan");
  if (std::isinf(x)) return YAML::Node(x > 0 ? ".inf" : "-.inf");
  return YAML::Node(fmt::format("{}", x));
}

YAML::Node YamlList(const double* values, int n) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (int i = 0; i < n; ++i) list.push_back(YamlNumber(values[i]));
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

YAML::Node YamlStringList(const std::vector<std::string>& items) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& s : items) list.push_back(YAML::Node(s));
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

std::string EmitYaml(const YAML::Node& root) {
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

}  // namespace handy::io
