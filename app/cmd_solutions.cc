// handy solutions: every valid compensation for a vehicle, a task and a tracking point
// (paper section 4.3; docs/vehicles.md).
#include <cstdio>
#include <memory>
#include <sstream>

#include "command.h"
#include "handy/actuation/actuation_analysis.h"
#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/guidance/solutions.h"
#include "handy/io/input_error.h"
#include "handy/io/vehicle_file.h"

namespace handy::cli {
namespace {

struct SolutionsOptions {
  std::string vehicle;
  std::string task = "surge,sway,heave,yaw";
  std::string point = "0.2,0,0.2";
  double min_lever = 0.05;
};

DofMask ParseTaskOption(const std::string& text) {
  try {
    return ParseDofList(text, "--task");
  } catch (const ConfigError& e) {
    throw io::InputError("--task", "", e.message());
  }
}

int Solutions(const SolutionsOptions& o) {
  const io::VehicleSpec v = io::LoadVehicleFile(o.vehicle);
  const ActuationAnalysis a = AnalyzeActuation(ConfigurationMatrix(v.params.thrusters));
  const SolutionSet set =
      EnumerateSolutions(a, ParseTaskOption(o.task), ParsePointOption(o.point), o.min_lever);
  std::printf("vehicle: %s (%s)\n%s", v.params.name.c_str(), o.vehicle.c_str(), a.Report().c_str());
  std::printf("%s", set.Report().c_str());
  if (set.solutions.empty() && !set.no_compensation_needed) {
    std::printf("tasks this vehicle can do at this tracking point (largest, none given up):\n");
    for (const auto& t : MaximalPossibleTasks(set.h_OB, set.E)) {
      std::printf("  - %s (solution: %s)\n", DofListString(t.task).c_str(), t.solution.c_str());
    }
    std::printf(
        "reduced tasks of this task, best first (what controller.reconfiguration "
        "switches to; docs/reconfiguration.md):\n");
    for (const auto& t : RankedReducedTasks(set.h_OB, set.task, set.E)) {
      std::printf("  - %s (solution: %s)\n", DofListString(t.task).c_str(), t.solution.c_str());
    }
  }
  return kExitOk;
}

}  // namespace

void RegisterSolutionsCommand(CommandSet& commands) {
  auto opt = std::make_shared<SolutionsOptions>();
  CLI::App* cmd =
      commands.Add("solutions",
                   "List every valid compensation (freed rotation per missing translation) of a "
                   "vehicle for a task at a tracking point, with h_E, H and what is given up.",
                   [opt] { return Solutions(*opt); });
  cmd->add_option("vehicle", opt->vehicle, "vehicle file (vehicles/*.yaml), or a shipped name")
      ->required()
      ->transform(DataFile("vehicles"));
  cmd->add_option("--task", opt->task, "DOFs required at E, comma-separated")
      ->capture_default_str();
  cmd->add_option("--point", opt->point, "tracking point E = ex,ey,ez [m] in the body frame")
      ->capture_default_str();
  cmd->add_option("--min-lever", opt->min_lever, "warn below this lever arm [m]")
      ->check(NonNegativeFinite("a length [m]"))
      ->capture_default_str();
  cmd->footer(
      "Example: handy solutions vehicles/rsm.yaml --task surge,sway,heave,yaw --point 0.2,0,0.2");
}

}  // namespace handy::cli
