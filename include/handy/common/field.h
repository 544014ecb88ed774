// One description per configuration field, in the way of Drake's Serialize/Visit
// (drake/common/yaml/yaml_doxygen.h): a parameter struct lists each of its fields once, with
// the key the files use, the member and what the value must be (unit, sign, choices), in a
// member template
//
//   struct LosGuidanceParams {
//     double lookahead = 0.25;  ///< [m] Delta
//     bool measured_crab = true;
//     LosIntegral integral = LosIntegral::kNone;
//     template <class Archive>
//     void Serialize(Archive* a) {
//       a->Visit("lookahead", &lookahead, Positive("m"));  // key, member, constraint and unit
//       a->Visit("measured_crab", &measured_crab);
//       a->Visit("integral", &integral, kLosIntegralNames);  // a Choice list
//     }
//   };
//
// and every archive walks that one list: ValidateFields below (the core's own checks, with
// errors keyed by the field's name), the YAML reader and writer of the io layer
// (include/handy/io/archive.h: strict reading with "FILE: KEY: expected ..., got ..." errors,
// the resolved scenario.yaml, the "valid keys" of an unknown-key error) and the test that every
// field is documented in docs/configuration.md. The default of a field is the member's
// initial value.
//
// ADDING A KEY to a section is one line: give the struct the member (default and unit in its
// comment), add `a->Visit("my_gain", &my_gain, Positive("1/s"));` to its Serialize, and add
// the key's row to docs/configuration.md (tests/io/archive_test.cc fails until it
// is there). A new SECTION is a struct with its own Serialize, visited by its parent as
// `a->Visit("plant", &plant);` (a map in the file; absent: the struct's defaults).
//
// Field kinds an archive understands (member type, spec):
//   double, VectorN (N = 2, 3, 6) with a NumberSpec (Positive, NonNegative, NonPositive,
//     Finite, Degrees (radians in the member, degrees in the file); .Required(),
//     .OrWord("auto") (the word stands for 0), .OneForAll() (a vector given as one number),
//     .AllowInfinite());
//   std::optional<double | VectorN> with a NumberSpec .OrWord("auto") (absent or the word: empty);
//   int with AtLeast(n); bool; std::string (optionally kRequired);
//   an enum or bool with a std::array of Choice{value, "name"};
//   DofMask with kDofList (a list of DOF names, "surge, sway, ...");
//   Eigen::Matrix<double, N, 1> with Components<N>{{names}, {units}, sign} (a map of names);
//   a struct with its own Serialize (a sub-map), std::vector of such structs with ListSize;
//   a std::variant of such structs with Kinds{names} (a sub-map whose `kind` picks one);
//   MovedKey{to, why} without a member: the key was renamed, reading it names the new one.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "handy/common/error.h"
#include "handy/common/types.h"

namespace handy {

/// Sign constraint of a number.
enum class Sign { kAny, kPositive, kNonNegative, kNonPositive };

/// What a number (or each component of a vector) must be: sign, unit (for messages), whether
/// ±infinity is allowed. NaN is never accepted.
struct NumberSpec {
  Sign sign = Sign::kAny;
  std::string_view unit = "";
  bool allow_infinite = false;
  /// A word also accepted in place of the number (e.g. "auto"): for a plain double it stands
  /// for 0, for a std::optional for the empty value.
  std::string_view or_word = "";
  /// A vector may be given as one number meaning that value for every component.
  bool one_for_all = false;
  /// The key must be present.
  bool required = false;
  /// The member is in radians, the files in degrees (unit "deg").
  bool degrees = false;

  constexpr NumberSpec Required() const noexcept {
    NumberSpec s = *this;
    s.required = true;
    return s;
  }
  constexpr NumberSpec OrWord(std::string_view word) const noexcept {
    NumberSpec s = *this;
    s.or_word = word;
    return s;
  }
  constexpr NumberSpec OneForAll() const noexcept {
    NumberSpec s = *this;
    s.one_for_all = true;
    return s;
  }
  constexpr NumberSpec AllowInfinite() const noexcept {
    NumberSpec s = *this;
    s.allow_infinite = true;
    return s;
  }
  /// "a number > 0 [s]", "a finite number [m]", ... (with " or auto" when or_word is set).
  std::string Describe() const;
  /// True when x satisfies the spec (never for NaN).
  bool Accepts(double x) const noexcept;
};

constexpr NumberSpec Positive(std::string_view unit) { return {Sign::kPositive, unit}; }
constexpr NumberSpec NonNegative(std::string_view unit) { return {Sign::kNonNegative, unit}; }
constexpr NumberSpec NonPositive(std::string_view unit) { return {Sign::kNonPositive, unit}; }
/// Any finite number.
constexpr NumberSpec Finite(std::string_view unit) { return {Sign::kAny, unit}; }
/// An angle kept in radians and written in degrees in the files (the key ends in _deg); the
/// sign applies to both.
constexpr NumberSpec Degrees(Sign sign = Sign::kAny) {
  NumberSpec s{sign, "deg"};
  s.degrees = true;
  return s;
}

/// An integer >= min.
struct IntSpec {
  int min = 0;
};
constexpr IntSpec AtLeast(int min) { return {min}; }

/// A string or list that must be present.
struct RequiredSpec {};
inline constexpr RequiredSpec kRequired{};

/// One named value of an enum (or bool) field.
template <class E>
struct Choice {
  E value;
  std::string_view name;
};

/// A DofMask written as a list of DOF names (kDofNames).
struct DofListSpec {};
inline constexpr DofListSpec kDofList{};

/// A fixed vector written as a map of named components, each with its unit.
template <int N>
struct Components {
  std::array<std::string_view, N> names;
  std::array<std::string_view, N> units;
  Sign sign = Sign::kAny;
};

/// The kinds of a std::variant section, in the order of its alternatives: the section's
/// `kind` key names the alternative (default: the first).
template <size_t N>
struct Kinds {
  std::array<std::string_view, N> names;
  bool required = false;  ///< the section must be present
};

/// A key that moved elsewhere: reading it is an error that names the new key.
struct MovedKey {
  std::string_view to;   ///< the new key, e.g. "simulation.tracking_point"
  std::string_view why;  ///< what it is, for the message
};

/// Bounds on the length of a list of maps.
struct ListSize {
  size_t min = 0, max = 0;
};

/// The name of a choice's value; empty when the value is not listed.
template <class E, size_t N>
std::string_view ChoiceName(const std::array<Choice<E>, N>& choices, E value) noexcept {
  for (const Choice<E>& c : choices)
    if (c.value == value) return c.name;
  return {};
}

/// "one of a | b | c".
template <class E, size_t N>
std::string DescribeChoices(const std::array<Choice<E>, N>& choices) {
  std::string s = "one of ";
  for (size_t i = 0; i < N; ++i) s += (i ? " | " : "") + std::string(choices[i].name);
  return s;
}

/// Whether T has a `template <class A> void Serialize(A*)` (a section of its own).
template <class T, class Archive>
concept Serializable = requires(T t, Archive* a) {
  t.Serialize(a);
};

namespace detail {
/// "expected <spec>, got <x>" with x in the shortest text that reads back (fmt).
std::string ExpectedNumber(const NumberSpec& spec, double x);
std::string IndexKey(std::string_view key, size_t i);
std::string JoinKey(std::string_view prefix, std::string_view key);
}  // namespace detail

/// The archive of ValidateFields: checks every field against its spec and throws ConfigError
/// keyed by the field's dotted name within the struct ("lookahead", "K[2]",
/// "reaching_gain.roll", "thrusters[1].min").
class FieldValidator {
 public:
  explicit FieldValidator(std::string prefix = "") : prefix_(std::move(prefix)) {}

  void Visit(std::string_view key, const double* x, const NumberSpec& spec) const {
    if (!spec.or_word.empty() && *x == 0.0) return;  // the word's value
    Check(key, *x, spec);
  }
  template <int N>
  void Visit(std::string_view key, const Eigen::Matrix<double, N, 1>* v,
             const NumberSpec& spec) const {
    for (int i = 0; i < N; ++i) {
      if (!spec.Accepts((*v)(i))) {
        throw ConfigError(Key(detail::IndexKey(key, static_cast<size_t>(i))),
                          detail::ExpectedNumber(spec, (*v)(i)));
      }
    }
  }
  template <class T>
  void Visit(std::string_view key, const std::optional<T>* x, const NumberSpec& spec) const {
    if (!x->has_value()) return;  // the word's value
    if constexpr (std::is_same_v<T, double>) {
      Check(key, **x, spec);
    } else {
      Visit(key, &**x, spec);
    }
  }
  void Visit(std::string_view key, const int* x, const IntSpec& spec) const;
  void Visit(std::string_view, const bool*) const {}
  void Visit(std::string_view, const std::string*) const {}
  void Visit(std::string_view, const std::string*, const RequiredSpec&) const {}
  template <class E, size_t N>
  void Visit(std::string_view key, const E* x, const std::array<Choice<E>, N>& choices) const {
    if (ChoiceName(choices, *x).empty()) {
      throw ConfigError(Key(key), "expected " + DescribeChoices(choices) + ", got another value");
    }
  }
  void Visit(std::string_view key, const DofMask* mask, const DofListSpec&) const;
  template <int N>
  void Visit(std::string_view key, const Eigen::Matrix<double, N, 1>* v,
             const Components<N>& spec) const {
    const FieldValidator inner(Key(key));
    for (int i = 0; i < N; ++i)
      inner.Visit(spec.names[i], &(*v)(i), NumberSpec{spec.sign, spec.units[i]});
  }
  template <class T>
  requires Serializable<T, FieldValidator>
  void Visit(std::string_view key, const T* section) const {
    FieldValidator inner(Key(key));
    const_cast<T*>(section)->Serialize(&inner);
  }
  template <class... T, size_t N>
  void Visit(std::string_view key, const std::variant<T...>* section, const Kinds<N>&) const {
    FieldValidator inner(Key(key));
    std::visit([&inner](const auto& alternative) { inner.Visit("", &alternative); }, *section);
  }
  void Visit(std::string_view, const MovedKey&) const {}
  template <class T>
  requires Serializable<T, FieldValidator>
  void Visit(std::string_view key, const std::vector<T>* items, const ListSize& size) const {
    CheckSize(key, items->size(), size);
    for (size_t i = 0; i < items->size(); ++i) {
      FieldValidator inner(Key(detail::IndexKey(key, i)));
      const_cast<T&>((*items)[i]).Serialize(&inner);
    }
  }

 private:
  std::string Key(std::string_view key) const { return detail::JoinKey(prefix_, key); }
  void Check(std::string_view key, double x, const NumberSpec& spec) const {
    if (!spec.Accepts(x)) throw ConfigError(Key(key), detail::ExpectedNumber(spec, x));
  }
  void CheckSize(std::string_view key, size_t n, const ListSize& size) const;
  std::string prefix_;
};

/// Throws ConfigError(key, "expected <spec>, got <x>") unless spec accepts x (a check of a
/// function's argument, outside any field list).
inline void RequireNumber(const std::string& key, double x, const NumberSpec& spec) {
  if (!spec.Accepts(x)) throw ConfigError(key, detail::ExpectedNumber(spec, x));
}

/// Checks every field of `params` against its spec (the struct's Serialize); throws
/// ConfigError keyed by the field's name. Cross-field conditions stay with the struct's own
/// Validate function.
template <class T>
void ValidateFields(const T& params) {
  FieldValidator v;
  const_cast<T&>(params).Serialize(&v);
}

}  // namespace handy
