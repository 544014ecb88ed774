// handy check: what a user needs to know about a vehicle before simulating it: the actuation
// analysis, static stability of the unactuated rotations at a speed, the tasks it can do and
// lever-arm warnings for the solutions of a task (docs/vehicles.md).
#include <cmath>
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
#include "handy/model/stability.h"

namespace handy::cli {
namespace {

struct CheckOptions {
  std::string vehicle;
  double speed = 0.25;
  std::string task = "surge,sway,heave,yaw";
  std::string point = "0.2,0,0.2";
  double min_lever = 0.05;
};

int Check(const CheckOptions& o) {
  if (!std::isfinite(o.speed) || o.speed < 0.0) {
    throw io::InputError("--speed", "", "expected a speed >= 0 [m/s]");
  }
  DofMask task;
  try {
    task = ParseDofList(o.task, "--task");
  } catch (const ConfigError& e) {
    throw io::InputError("--task", "", e.message());
  }
  const Vector3 E = ParsePointOption(o.point);
  const io::VehicleSpec v = io::LoadVehicleFile(o.vehicle);
  const VehicleModel model(v.params);
  const ActuationAnalysis a = AnalyzeActuation(model.B());
  const StabilityReport st = CheckStaticStability(model, o.speed, a.independent);
  for (const auto& r : st.rotations) {  // never print nan or inf as a stiffness
    if (!std::isfinite(r.at_rest) || !std::isfinite(r.at_speed) || std::isnan(r.critical_speed)) {
      throw io::InputError(std::isfinite(r.at_rest) ? "--speed" : o.vehicle, "",
                           "the static stiffness of " +
                               std::string(kDofNames[static_cast<size_t>(r.dof)]) +
                               " is not finite (the numbers overflow); expected a vehicle and a "
                               "speed of a physical size");
    }
  }
  std::printf("vehicle: %s (%s)\nsource: %s\n%s", v.params.name.c_str(), o.vehicle.c_str(),
              v.source.c_str(), a.Report().c_str());
  std::printf("static stiffness at %.3g m/s (restoring moment against the Munk moment):\n",
              o.speed);
  for (const auto& r : st.rotations) {
    char critical[64];
    if (std::isinf(r.critical_speed)) {
      std::snprintf(critical, sizeof critical, "none (the Munk moment never wins)");
    } else if (r.critical_speed == 0.0) {
      std::snprintf(critical, sizeof critical, "0 (not stable even at rest)");
    } else {
      std::snprintf(critical, sizeof critical, "%.3g m/s", r.critical_speed);
    }
    auto clean = [](double x) { return std::abs(x) < 1e-9 ? 0.0 : x; };
    std::printf("  %-5s %s: k(0) = %.4g N m/rad, k(U) = %.4g N m/rad, critical speed %s\n",
                std::string(kDofNames[static_cast<size_t>(r.dof)]).c_str(),
                a.independent(r.dof) != 0.0 ? "(actuated)  " : "(unactuated)", clean(r.at_rest),
                clean(r.at_speed), critical);
  }
  const SolutionSet set = EnumerateSolutions(a, task, E, o.min_lever);
  std::vector<std::string> warnings = st.warnings;
  for (const auto& s : set.solutions) {
    for (const auto& w : s.warnings) warnings.push_back("solution '" + s.Name() + "': " + w);
  }
  std::printf("task %s at E = [%g, %g, %g] m: ", DofListString(task).c_str(), E.x(), E.y(), E.z());
  if (set.no_compensation_needed) {
    std::printf("fully actuated for this task, no compensation needed\n");
  } else if (set.solutions.empty()) {
    std::printf("no valid solution\n");
    for (const auto& r : set.reasons) std::printf("  - %s\n", r.c_str());
  } else {
    std::printf("%zu solution(s):", set.solutions.size());
    for (const auto& s : set.solutions) {
      std::printf(" '%s'%s", s.Name().c_str(), s.algorithm1_exact ? "" : " (needs exact_H)");
    }
    std::printf(" (details: handy solutions)\n");
  }
  for (const auto& n : set.notes) std::printf("note: %s\n", n.c_str());
  std::printf("tasks this vehicle can do at this tracking point (largest, none given up):\n");
  for (const auto& t : MaximalPossibleTasks(a.independent, E)) {
    std::printf("  - %s (solution: %s)\n", DofListString(t.task).c_str(), t.solution.c_str());
  }
  if (warnings.empty()) {
    std::printf("no warnings\n");
  } else {
    for (const auto& w : warnings) std::printf("warning: %s\n", w.c_str());
  }
  return kExitOk;
}

}  // namespace

void RegisterCheckCommand(CommandSet& commands) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* cmd =
      commands.Add("check",
                   "Check a vehicle before simulating: actuation analysis, static stability of the "
                   "unactuated rotations at a speed, possible tasks, lever-arm warnings.",
                   [opt] { return Check(*opt); });
  cmd->add_option("vehicle", opt->vehicle, "vehicle file (vehicles/*.yaml), or a shipped name")
      ->required()
      ->transform(DataFile("vehicles"));
  cmd->add_option("--speed", opt->speed, "forward speed U [m/s]")->capture_default_str();
  cmd->add_option("--task", opt->task, "DOFs required at E, comma-separated")
      ->capture_default_str();
  cmd->add_option("--point", opt->point, "tracking point E = ex,ey,ez [m]")->capture_default_str();
  cmd->add_option("--min-lever", opt->min_lever, "warn below this lever arm [m]")
      ->check(NonNegativeFinite("a length [m]"))
      ->capture_default_str();
  cmd->footer("Example: handy check vehicles/rsm.yaml --speed 0.5");
}

}  // namespace handy::cli
