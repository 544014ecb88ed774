// The resolved scenario (scenario.yaml of a run folder): every key explicit, the decisions
// the builder took written as values (the solution `auto` picked, simulation.duration,
// initial.nu, the vehicle's weight and buoyancy in newtons), the vehicle inline. Loading it
// gives a scenario whose run is the same bit for bit. Written from the field lists of the
// sections (Scenario::Serialize), after the builder: it reads the BuiltScenario, never
// decides again.
#pragma once

#include <string>

#include "handy/io/builder.h"
#include "handy/io/scenario.h"

namespace handy::io {

/// The resolved scenario of a scenario already built, as YAML text with a header of comments
/// (the file it came from, each --set with its value).
std::string ResolvedScenarioYaml(const Scenario& scenario, const BuiltScenario& built);

/// The same, building the scenario first. Throws like BuildScenario.
std::string ResolvedScenarioYaml(const Scenario& scenario);

}  // namespace handy::io
