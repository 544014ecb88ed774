#include "handy/common/field.h"

#include <fmt/format.h>

#include <cmath>

namespace handy {

std::string NumberSpec::Describe() const {
  std::string s;
  switch (sign) {
    case Sign::kAny:
      s = allow_infinite ? "a number" : "a finite number";
      break;
    case Sign::kPositive:
      s = "a number > 0";
      break;
    case Sign::kNonNegative:
      s = "a number >= 0";
      break;
    case Sign::kNonPositive:
      s = "a number <= 0";
      break;
  }
  if (!unit.empty()) s += fmt::format(" [{}]", unit);
  if (!or_word.empty()) s += fmt::format(" or {}", or_word);
  return s;
}

bool NumberSpec::Accepts(double x) const noexcept {
  if (std::isnan(x)) return false;
  if (std::isinf(x) && !allow_infinite) return false;
  switch (sign) {
    case Sign::kAny:
      return true;
    case Sign::kPositive:
      return x > 0.0;
    case Sign::kNonNegative:
      return x >= 0.0;
    case Sign::kNonPositive:
      return x <= 0.0;
  }
  return false;
}

namespace detail {

std::string ExpectedNumber(const NumberSpec& spec, double x) {
  return fmt::format("expected {}, got {}", spec.Describe(), x);
}

std::string IndexKey(std::string_view key, size_t i) { return fmt::format("{}[{}]", key, i); }

std::string JoinKey(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  if (key.empty()) return std::string(prefix);
  return fmt::format("{}.{}", prefix, key);
}

}  // namespace detail

void FieldValidator::Visit(std::string_view key, const int* x, const IntSpec& spec) const {
  if (*x < spec.min) {
    throw ConfigError(Key(key), fmt::format("expected an integer >= {}, got {}", spec.min, *x));
  }
}

void FieldValidator::Visit(std::string_view key, const DofMask* mask, const DofListSpec&) const {
  for (int i = 0; i < 6; ++i) {
    const double h = (*mask)(i);
    if (h != 0.0 && h != 1.0) {
      throw ConfigError(Key(key), fmt::format("a DOF mask holds only 0 or 1, got {}", h));
    }
  }
}

void FieldValidator::CheckSize(std::string_view key, size_t n, const ListSize& size) const {
  if (n < size.min || n > size.max) {
    throw ConfigError(Key(key),
                      fmt::format("expected {} to {} items, got {}", size.min, size.max, n));
  }
}

}  // namespace handy
