#include "handy/io/resolved_scenario.h"

#include "handy/io/archive.h"

namespace handy::io {

std::string ResolvedScenarioYaml(const Scenario& s, const BuiltScenario& built) {
  Scenario resolved = s;
  if (auto* h = std::get_if<HandyConfig>(&resolved.controller)) {
    h->solution = {false, built.solution.freed};  // "auto": the solution picked
  }
  resolved.initial.nu = built.sim.nu0;
  resolved.simulation.duration = built.sim.duration;

  std::string header = "# Resolved scenario (every default explicit, the vehicle inline).\n";
  if (s.source) {
    header += "# From " + s.source->file;
    if (!s.vehicle.file.empty()) header += " with the vehicle " + s.vehicle.file;
    header += ".\n";
    for (const std::string& o : s.source->override_texts) header += "# Override: --set " + o + "\n";
  }
  return header + EmitYaml(FieldsToYaml(resolved));
}

std::string ResolvedScenarioYaml(const Scenario& s) {
  return ResolvedScenarioYaml(s, BuildScenario(s));
}

}  // namespace handy::io
