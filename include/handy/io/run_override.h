// The overrides of one run of a study or a sweep: each KEY=VALUE with where it came from, so
// that an error in a run's scenario is reported at the line of the file the user wrote.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace handy::io {

/// One KEY=VALUE override of a batch run (`handy compare`'s or `handy sweep`'s), and its
/// origin: "name" (the run's scenario name, always first), "set" (the file's `set:`),
/// "runs[i].set" (a study run's own `set:`), "grid.KEY", "monte_carlo.uniform.KEY", or "--set"
/// (the command line, always last).
struct RunOverride {
  std::string text;    ///< KEY=VALUE, VALUE as YAML text (what LoadScenario applies)
  std::string origin;  ///< where it came from, as above

  bool SetsName() const { return origin == "name"; }
  bool operator==(const RunOverride&) const = default;
};

/// The KEY=VALUE texts in the order they apply: what LoadScenario(base, ...) takes.
std::vector<std::string> OverrideTexts(const std::vector<RunOverride>& overrides);

/// The texts without the "name" one: what reproduces the run after `handy run BASE`.
std::vector<std::string> ReproducingTexts(const std::vector<RunOverride>& overrides);

/// The index of the override an error at `error_key` is about: the last one applied whose key
/// is `error_key` or a parent of it; empty when none is. Study and sweep both map a run's input
/// error to the message the user sees with it.
std::optional<size_t> OverrideOf(const std::vector<RunOverride>& overrides,
                                 const std::string& error_key);

}  // namespace handy::io
