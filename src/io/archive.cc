#include "handy/io/archive.h"

#include <fmt/format.h>

#include <cmath>

#include "handy/common/angles.h"
#include "handy/guidance/handy_matrix.h"

namespace handy::io {
namespace {

std::vector<std::string> DofNames(const DofMask& mask) {
  std::vector<std::string> names;
  for (int i = 0; i < 6; ++i)
    if (mask(i) != 0.0) names.emplace_back(kDofNames[static_cast<size_t>(i)]);
  return names;
}

}  // namespace

double DegreesReadingBackTo(double rad) {
  // Deg(rad) is within a few ulps of a value whose Rad() is rad (the degrees the file gave);
  // walk to the nearest such double so that the resolved scenario reproduces the run.
  const double d0 = Deg(rad);
  if (Rad(d0) == rad || !std::isfinite(d0)) return d0;
  double up = d0, down = d0;
  for (int i = 0; i < 64; ++i) {
    up = std::nextafter(up, HUGE_VAL);
    if (Rad(up) == rad) return up;
    down = std::nextafter(down, -HUGE_VAL);
    if (Rad(down) == rad) return down;
  }
  return d0;
}

void YamlReadArchive::Visit(std::string_view key_view, double* x, const NumberSpec& spec) {
  const std::string key(key_view);
  if (!spec.or_word.empty() && r_.IsWord(key, std::string(spec.or_word))) {
    *x = 0.0;  // the word stands for 0 (field.h)
    return;
  }
  if (spec.degrees) {
    // Absent: the member keeps its default as it is (Rad(Deg(x)) may differ from x by an ulp).
    if (spec.required || r_.Has(key)) *x = Rad(r_.Number(key, spec.Required()));
    return;
  }
  *x = spec.required ? r_.Number(key, spec) : r_.Number(key, *x, spec);
}

void YamlReadArchive::Visit(std::string_view key, int* x, const IntSpec& spec) {
  *x = r_.Integer(std::string(key), *x, spec.min);
}

void YamlReadArchive::Visit(std::string_view key, bool* x) { *x = r_.Bool(std::string(key), *x); }

void YamlReadArchive::Visit(std::string_view key, std::string* x) {
  *x = r_.String(std::string(key), *x);
}

void YamlReadArchive::Visit(std::string_view key, std::string* x, const RequiredSpec&) {
  *x = r_.String(std::string(key));
}

void YamlReadArchive::Visit(std::string_view key_view, DofMask* mask, const DofListSpec&) {
  const std::string key(key_view);
  if (!r_.Has(key)) return;
  std::string list;
  for (const std::string& name : r_.StringList(key, {})) list += (list.empty() ? "" : ",") + name;
  try {
    *mask = ParseDofList(list, key);
  } catch (const ConfigError& e) {
    throw r_.Error(key, e.message());
  }
}

void YamlReadArchive::Visit(std::string_view key_view, const MovedKey& moved) {
  const std::string key(key_view);
  const YAML::Node& map = r_.node();
  if (map[key].IsDefined()) {  // not r_.Has(): a moved key is not one of the valid ones
    throw r_.Error(key, fmt::format("moved: {} is now {}", moved.why, moved.to));
  }
}

void YamlWriteArchive::Visit(std::string_view key, const double* x, const NumberSpec& spec) {
  if (!spec.or_word.empty() && *x == 0.0) {
    node_[std::string(key)] = std::string(spec.or_word);
  } else if (spec.degrees) {
    node_[std::string(key)] = YamlNumber(DegreesReadingBackTo(*x));
  } else {
    node_[std::string(key)] = YamlNumber(*x);
  }
}

void YamlWriteArchive::Visit(std::string_view key, const DofMask* mask, const DofListSpec&) {
  node_[std::string(key)] = YamlStringList(DofNames(*mask));
}

}  // namespace handy::io
