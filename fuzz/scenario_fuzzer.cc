// Scenario files: LoadScenario, BuildScenario (vehicle, controller, trajectory, design rules),
// the Simulator's checks (dt, duration, the initial state: no step is run), and the resolved
// scenario (scenario.yaml of a run folder), which must load again and resolve to itself.
#include <string>

#include "fuzz_common.h"
#include "handy/io/builder.h"
#include "handy/io/resolved_scenario.h"
#include "handy/io/scenario.h"
#include "handy/sim/simulator.h"

namespace {

/// The YAML without its comment lines (the header names the file it came from).
std::string WithoutComments(const std::string& text) {
  std::string out;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    if (text[at] != '#') out.append(text, at, end - at + 1);
    at = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace handy;
  fuzz::Guarded([&] {
    const std::string path = fuzz::WriteInput("scenario.yaml", data, size);
    const io::Scenario scenario = io::LoadScenario(path);
    io::BuiltScenario built = io::BuildScenario(scenario);
    try {
      const Simulator sim(*built.model, *built.controller, *built.trajectory, built.sim);
      fuzz::Check(sim.num_steps() >= 1, "a simulator without steps");
    } catch (const ConfigError& e) {
      // RunScenario reports these at their key (tests/io); here: the key must be one.
      fuzz::Check(!e.key().empty(), std::string("a simulator error without a key: ") + e.what());
      return;
    }
    const std::string resolved = io::ResolvedScenarioYaml(scenario, built);
    const std::string again_path = fuzz::WriteInput("scenario-resolved.yaml", resolved);
    std::string again;
    try {
      const io::Scenario s2 = io::LoadScenario(again_path);
      again = io::ResolvedScenarioYaml(s2, io::BuildScenario(s2));
    } catch (const io::InputError& e) {
      fuzz::Fail(std::string("the resolved scenario does not load: ") + e.what() + "\n" + resolved);
    }
    fuzz::Check(WithoutComments(again) == WithoutComments(resolved),
                "the resolved scenario does not resolve to itself:\n" + resolved);
  });
  return 0;
}
