// Small text helpers for messages (errors, explanations of solutions).
#pragma once

#include <string>
#include <vector>

namespace handy {

/// "a", "a and b", "a, b and c".
inline std::string JoinAnd(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += (i + 1 == items.size()) ? " and " : ", ";
    s += items[i];
  }
  return s;
}

}  // namespace handy
