// The --set parser: each line of the input is one KEY=VALUE override of the paper's H_p
// scenario (scenarios/paper-hp.yaml); ParseOverride, LoadScenario with the overrides,
// BuildScenario and the Simulator's checks (no step is run); an accepted scenario's resolved
// text (the run's scenario.yaml) must load again.
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "handy/io/builder.h"
#include "handy/io/resolved_scenario.h"
#include "handy/io/scenario.h"
#include "handy/sim/simulator.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace handy;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  size_t at = 0;
  while (at < text.size() && overrides.size() < 16) {  // a last line break ends the last line
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    overrides.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  fuzz::Guarded([&] {
    for (const std::string& o : overrides) io::ParseOverride(o);
    const io::Scenario scenario =
        io::LoadScenario(std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hp.yaml", overrides);
    io::BuiltScenario built = io::BuildScenario(scenario);
    try {
      const Simulator sim(*built.model, *built.controller, *built.trajectory, built.sim);
    } catch (const ConfigError& e) {
      fuzz::Check(!e.key().empty(), std::string("a simulator error without a key: ") + e.what());
      return;
    }
    const std::string resolved = io::ResolvedScenarioYaml(scenario, built);
    const std::string again = fuzz::WriteInput("set-resolved.yaml", resolved);
    try {
      io::BuildScenario(io::LoadScenario(again, {}));
    } catch (const std::exception& e) {
      fuzz::Fail(std::string("the run's scenario.yaml does not load: ") + e.what() + "\n" +
                 resolved);
    }
  });
  return 0;
}
