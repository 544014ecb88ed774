// The YAML archives of the field lists (include/handy/common/field.h): a struct's Serialize,
// written once, is read strictly from a YAML map, written back as YAML and listed by name.
//
//   LosParams p;                       // defaults
//   ReadFields(reader, &p);            // every key of the list, checked; defaults kept
//   reader.Done();                     // any other key: "unknown key (valid keys ...)"
//   YAML::Node n = FieldsToYaml(p);    // every key explicit, in list order
//   FieldNames<LosParams>()            // {"tracking_point", "lookahead", ...}
//
// Adding a key is one line in the struct's Serialize (field.h); nothing here changes. A field
// of a type of its own (SolutionChoice in controller_config.h) brings a ReadField and a
// WriteField overload, which the archives find by argument-dependent lookup.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "handy/common/field.h"
#include "handy/io/yaml_reader.h"

namespace handy::io {

/// Reads the fields of a struct from the map of a YamlReader: each key with its spec (a
/// missing optional key keeps the member's value, its default). Errors are InputErrors at
/// the key, as YamlReader throws them.
class YamlReadArchive {
 public:
  explicit YamlReadArchive(YamlReader& reader) : r_(reader) {}

  void Visit(std::string_view key, double* x, const NumberSpec& spec);
  template <int N>
  void Visit(std::string_view key, Eigen::Matrix<double, N, 1>* v, const NumberSpec& spec);
  template <class T>
  void Visit(std::string_view key, std::optional<T>* x, const NumberSpec& spec);
  void Visit(std::string_view key, int* x, const IntSpec& spec);
  void Visit(std::string_view key, bool* x);
  void Visit(std::string_view key, std::string* x);
  void Visit(std::string_view key, std::string* x, const RequiredSpec&);
  template <class E, size_t N>
  void Visit(std::string_view key, E* x, const std::array<Choice<E>, N>& choices);
  void Visit(std::string_view key, DofMask* mask, const DofListSpec&);
  template <int N>
  void Visit(std::string_view key, Eigen::Matrix<double, N, 1>* v, const Components<N>& spec);
  template <class T>
  requires Serializable<T, YamlReadArchive>
  void Visit(std::string_view key, T* section);
  template <class T>
  requires Serializable<T, YamlReadArchive>
  void Visit(std::string_view key, std::vector<T>* items, const ListSize& size);
  template <class... T, size_t N>
  void Visit(std::string_view key, std::variant<T...>* section, const Kinds<N>& kinds);
  void Visit(std::string_view key, const MovedKey& moved);
  /// A field of a type of its own: ReadField(YamlReader&, key, T*, spec), found by ADL.
  template <class T, class Spec>
  requires requires(YamlReader& r, const std::string& k, T* x, const Spec& s) {
    ReadField(r, k, x, s);
  }
  void Visit(std::string_view key, T* x, const Spec& spec) {
    ReadField(r_, std::string(key), x, spec);
  }

  YamlReader& reader() noexcept { return r_; }

 private:
  YamlReader& r_;
};

/// Writes the fields of a struct into a YAML map, every key explicit, numbers in the shortest
/// text that reads back to the same double (YamlNumber).
class YamlWriteArchive {
 public:
  YamlWriteArchive() : node_(YAML::NodeType::Map) {}

  void Visit(std::string_view key, const double* x, const NumberSpec& spec);
  template <int N>
  void Visit(std::string_view key, const Eigen::Matrix<double, N, 1>* v, const NumberSpec&) {
    node_[std::string(key)] = YamlList(*v);
  }
  template <class T>
  void Visit(std::string_view key, const std::optional<T>* x, const NumberSpec& spec) {
    if (x->has_value()) {
      Visit(key, &**x, spec);
    } else {
      node_[std::string(key)] = std::string(spec.or_word);
    }
  }
  void Visit(std::string_view key, const int* x, const IntSpec&) { node_[std::string(key)] = *x; }
  void Visit(std::string_view key, const bool* x) { node_[std::string(key)] = *x; }
  void Visit(std::string_view key, const std::string* x) { node_[std::string(key)] = *x; }
  void Visit(std::string_view key, const std::string* x, const RequiredSpec&) { Visit(key, x); }
  template <class E, size_t N>
  void Visit(std::string_view key, const E* x, const std::array<Choice<E>, N>& choices) {
    node_[std::string(key)] = std::string(ChoiceName(choices, *x));
  }
  void Visit(std::string_view key, const DofMask* mask, const DofListSpec&);
  template <int N>
  void Visit(std::string_view key, const Eigen::Matrix<double, N, 1>* v,
             const Components<N>& spec) {
    YAML::Node m(YAML::NodeType::Map);
    for (int i = 0; i < N; ++i) m[std::string(spec.names[i])] = YamlNumber((*v)(i));
    node_[std::string(key)] = m;
  }
  template <class T>
  requires Serializable<T, YamlWriteArchive>
  void Visit(std::string_view key, const T* section);
  template <class T>
  requires Serializable<T, YamlWriteArchive>
  void Visit(std::string_view key, const std::vector<T>* items, const ListSize&);
  template <class... T, size_t N>
  void Visit(std::string_view key, const std::variant<T...>* section, const Kinds<N>& kinds);
  void Visit(std::string_view, const MovedKey&) {}
  /// A field of a type of its own: WriteField(YAML::Node* map, key, const T&, spec) (ADL).
  template <class T, class Spec>
  requires requires(YAML::Node* n, const std::string& k, const T& x, const Spec& s) {
    WriteField(n, k, x, s);
  }
  void Visit(std::string_view key, const T* x, const Spec& spec) {
    WriteField(&node_, std::string(key), *x, spec);
  }

  const YAML::Node& node() const noexcept { return node_; }

 private:
  YAML::Node node_;
};

/// A std::vector of sections (structs with a Serialize for Archive).
template <class T, class Archive>
concept ListOfSections = requires {
  typename T::value_type;
}
&&Serializable<typename T::value_type, Archive>;

/// Collects the dotted keys of a struct's fields (sections and list elements included:
/// "reaching_gain.surge", "thrusters[i].name"), for the documentation test and messages.
class FieldNameArchive {
 public:
  explicit FieldNameArchive(std::vector<std::string>* names, std::string prefix = "")
      : names_(names), prefix_(std::move(prefix)) {}

  template <class... T, size_t N>
  void Visit(std::string_view key, std::variant<T...>*, const Kinds<N>&) {
    const std::string name = detail::JoinKey(prefix_, key);
    names_->push_back(detail::JoinKey(name, "kind"));
    FieldNameArchive inner(names_, name);
    (T{}.Serialize(&inner), ...);  // every kind's fields
  }
  void Visit(std::string_view, const MovedKey&) {}
  template <class T, class... Spec>
  void Visit(std::string_view key, T* x, const Spec&... spec) {
    const std::string name = detail::JoinKey(prefix_, key);
    if constexpr (Serializable<T, FieldNameArchive>) {
      FieldNameArchive inner(names_, name);
      x->Serialize(&inner);
    } else if constexpr (ListOfSections<T, FieldNameArchive> && sizeof...(Spec) == 1) {
      FieldNameArchive inner(names_, name + "[i]");
      typename T::value_type element;
      element.Serialize(&inner);
    } else {
      names_->push_back(name);
      if constexpr (sizeof...(Spec) == 1) AddComponents(name, spec...);
    }
  }

 private:
  template <class Spec>
  void AddComponents(const std::string& name, const Spec& spec) {
    if constexpr (requires {
                    spec.names;
                    spec.units;
                  }) {
      for (std::string_view c : spec.names) names_->push_back(name + "." + std::string(c));
    }
  }
  std::vector<std::string>* names_;
  std::string prefix_;
};

/// [deg] The degrees whose Rad() is exactly `rad` nearest to Deg(rad), so that an angle read
/// in degrees and written back reads back to the same radians.
double DegreesReadingBackTo(double rad);

/// Reads every field of `obj` from the reader's map (without Done(): the caller may read
/// more keys, then calls Done()).
template <class T>
void ReadFields(YamlReader& reader, T* obj) {
  YamlReadArchive a(reader);
  obj->Serialize(&a);
}

/// The fields of `obj` as a YAML map.
template <class T>
YAML::Node FieldsToYaml(const T& obj) {
  YamlWriteArchive a;
  const_cast<T&>(obj).Serialize(&a);
  return a.node();
}

/// The dotted keys of T's fields, in list order (a key that several kinds share, once).
template <class T>
std::vector<std::string> FieldNames(std::string prefix = "") {
  std::vector<std::string> names;
  FieldNameArchive a(&names, std::move(prefix));
  T obj{};
  obj.Serialize(&a);
  std::vector<std::string> unique;
  for (const std::string& n : names)
    if (std::find(unique.begin(), unique.end(), n) == unique.end()) unique.push_back(n);
  return unique;
}

/// Reads a variant section's map: `kind` (one of kinds.names, default the first), then the
/// fields of that kind; Done() on the map.
template <class... T, size_t N>
void ReadVariantFields(YamlReader& reader, std::variant<T...>* section, const Kinds<N>& kinds);
/// A variant section as a map, `kind` first.
template <class... T, size_t N>
YAML::Node VariantFieldsToYaml(const std::variant<T...>& section, const Kinds<N>& kinds);

// ---- templates ------------------------------------------------------------------------------

template <int N>
void YamlReadArchive::Visit(std::string_view key_view, Eigen::Matrix<double, N, 1>* v,
                            const NumberSpec& spec) {
  const std::string key(key_view);
  if constexpr (N == 2) {
    *v = r_.Vec2(key, *v, spec);
  } else if constexpr (N == 3) {
    *v = spec.required ? r_.Vec3(key, spec) : r_.Vec3(key, *v, spec);
  } else {
    static_assert(N == 6, "vectors of 2, 3 or 6 numbers");
    *v = spec.required ? r_.Vec6(key, spec) : r_.Vec6(key, *v, spec, spec.one_for_all);
  }
}

template <class T>
void YamlReadArchive::Visit(std::string_view key_view, std::optional<T>* x,
                            const NumberSpec& spec) {
  const std::string key(key_view);
  if (!r_.Has(key)) return;  // keeps the default
  if (!spec.or_word.empty() && r_.IsWord(key, std::string(spec.or_word))) {
    x->reset();
    return;
  }
  T value;  // explicitly zero: T{} leaves an Eigen vector uninitialised
  if constexpr (std::is_arithmetic_v<T>) {
    value = x->value_or(T(0));
  } else {
    value = x->has_value() ? **x : T::Zero();
  }
  NumberSpec required = spec.Required();
  Visit(key, &value, required);
  *x = value;
}

template <class E, size_t N>
void YamlReadArchive::Visit(std::string_view key_view, E* x,
                            const std::array<Choice<E>, N>& choices) {
  const std::string key(key_view);
  std::vector<std::string> names;
  for (const Choice<E>& c : choices) names.emplace_back(c.name);
  const std::string name = r_.Choice(key, std::string(ChoiceName(choices, *x)), names);
  for (const Choice<E>& c : choices)
    if (c.name == name) *x = c.value;
}

template <int N>
void YamlReadArchive::Visit(std::string_view key, Eigen::Matrix<double, N, 1>* v,
                            const Components<N>& spec) {
  if (auto m = r_.OptionalMap(std::string(key))) {
    for (int i = 0; i < N; ++i) {
      (*v)(i) =
          m->Number(std::string(spec.names[i]), (*v)(i), NumberSpec{spec.sign, spec.units[i]});
    }
    m->Done();
  }
}

template <class T>
requires Serializable<T, YamlReadArchive>
void YamlReadArchive::Visit(std::string_view key, T* section) {
  if (auto m = r_.OptionalMap(std::string(key))) {
    ReadFields(*m, section);
    m->Done();
  }
}

template <class T>
requires Serializable<T, YamlReadArchive>
void YamlReadArchive::Visit(std::string_view key, std::vector<T>* items, const ListSize& size) {
  // A list that may be empty may also be left out: it keeps its default.
  if (size.min == 0 && !r_.Has(std::string(key))) return;
  items->clear();
  for (YamlReader& element : r_.MapList(std::string(key), size.min, size.max)) {
    T item;
    ReadFields(element, &item);
    element.Done();
    items->push_back(std::move(item));
  }
}

template <class... T, size_t N>
void ReadVariantFields(YamlReader& reader, std::variant<T...>* section, const Kinds<N>& kinds) {
  static_assert(N == sizeof...(T), "one kind name per alternative");
  std::vector<std::string> names(kinds.names.begin(), kinds.names.end());
  const std::string kind = reader.Choice("kind", names.front(), names);
  size_t index = 0;
  while (kinds.names[index] != kind) ++index;
  size_t i = 0;  // the alternative `index`, with its defaults
  ((i++ == index ? (*section = T{}, 0) : 0), ...);
  std::visit([&reader](auto& alternative) { ReadFields(reader, &alternative); }, *section);
  reader.Done();
}

template <class... T, size_t N>
YAML::Node VariantFieldsToYaml(const std::variant<T...>& section, const Kinds<N>& kinds) {
  YAML::Node n(YAML::NodeType::Map);
  n["kind"] = std::string(kinds.names[section.index()]);
  const YAML::Node fields = std::visit([](const auto& a) { return FieldsToYaml(a); }, section);
  for (const auto& kv : fields) n[kv.first.Scalar()] = kv.second;
  return n;
}

template <class... T, size_t N>
void YamlReadArchive::Visit(std::string_view key_view, std::variant<T...>* section,
                            const Kinds<N>& kinds) {
  const std::string key(key_view);
  if (!r_.Has(key)) {
    if (kinds.required) throw r_.Error(key, "missing required key");
    return;
  }
  YamlReader m = r_.Map(key);
  ReadVariantFields(m, section, kinds);
}

template <class... T, size_t N>
void YamlWriteArchive::Visit(std::string_view key, const std::variant<T...>* section,
                             const Kinds<N>& kinds) {
  node_[std::string(key)] = VariantFieldsToYaml(*section, kinds);
}

template <class T>
requires Serializable<T, YamlWriteArchive>
void YamlWriteArchive::Visit(std::string_view key, const T* section) {
  node_[std::string(key)] = FieldsToYaml(*section);
}

template <class T>
requires Serializable<T, YamlWriteArchive>
void YamlWriteArchive::Visit(std::string_view key, const std::vector<T>* items, const ListSize&) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const T& item : *items) list.push_back(FieldsToYaml(item));
  node_[std::string(key)] = list;
}

}  // namespace handy::io
