// handy matrix: show h_OB, h_E and the Handy matrix H of a vehicle and task (Algorithm 1).
#include <fmt/format.h>

#include <memory>

#include "command.h"
#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/io/builder.h"
#include "handy/io/scenario.h"
#include "handy/io/vehicle_file.h"

namespace handy::cli {
namespace {

struct MatrixOptions {
  std::string vehicle, scenario;
  std::vector<std::string> overrides;
  std::string task = "surge,sway,heave,yaw";
  std::string compensate;
  std::string point = "0.2,0,0.2";
  bool exact = false;
};

std::string Mask(const DofMask& h) {
  std::string s = "[";
  for (int i = 0; i < 6; ++i) s += fmt::format("{}{}", i ? " " : "", h(i) != 0.0 ? 1 : 0);
  return s + "]  " + DofListString(h);
}

void PrintMatrix(const char* title, const Eigen::Ref<const Eigen::MatrixXd>& m, bool dof_rows) {
  std::printf("%s\n%8s", title, "");
  const char* cols[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    std::printf("%10s", m.cols() == 6 ? cols[c] : fmt::format("T{}", c + 1).c_str());
  }
  std::printf("\n");
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    std::printf("%8s", dof_rows ? cols[r] : "");
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const double v = std::abs(m(r, c)) < 1e-12 ? 0.0 : m(r, c);
      std::printf("%10s", fmt::format("{:.4g}", v).c_str());
    }
    std::printf("\n");
  }
}

int Matrix(const MatrixOptions& o) {
  VehicleParams vehicle;
  std::string vehicle_from;
  HandyControllerParams p;
  std::string solution;
  if (!o.scenario.empty()) {
    const io::Scenario s = io::LoadScenario(o.scenario, o.overrides);
    const auto* handy = std::get_if<io::HandyConfig>(&s.controller);
    if (!handy) {
      throw io::InputError(o.scenario, "controller.kind",
                           fmt::format("handy matrix needs a handy controller, got '{}'",
                                       io::ControllerKind(s.controller)));
    }
    vehicle = s.vehicle.params;
    vehicle_from = s.vehicle.file.empty() ? o.scenario : s.vehicle.file;
    // The solution as the run would use it ("auto" settled by the builder, once).
    const io::BuiltScenario built = io::BuildScenario(s);
    p = handy->params;
    p.freed_rotations = built.solution.freed;
    solution = built.solution.name;
  } else {
    if (o.vehicle.empty())
      throw io::InputError("--vehicle", "", "give --vehicle FILE or --scenario FILE");
    if (o.compensate.empty()) {
      throw io::InputError("--compensate", "",
                           "give the compensating rotation: roll, yaw, pitch, "
                           "a '+'-joined set, or none");
    }
    vehicle = io::LoadVehicleFile(o.vehicle).params;
    vehicle_from = o.vehicle;
    try {
      p.task = ParseDofList(o.task, "--task");
      p.freed_rotations =
          o.compensate == "none" ? DofMask::Zero() : ParseDofList(o.compensate, "--compensate");
    } catch (const ConfigError& e) {
      throw io::InputError(e.key(), "", e.message());
    }
    p.tracking_point = ParsePointOption(o.point);
    p.exact_H = o.exact;
    solution = o.compensate;
  }
  const VehicleModel model(vehicle);
  HandySolution sol;
  try {
    sol = ResolveHandySolution(model, p);
  } catch (const ConfigError& e) {
    PrintError("no Handy matrix for this task: " + e.message());
    return kExitBadInput;
  }
  std::printf("vehicle %s (%s), %d thrusters\n", vehicle.name.c_str(), vehicle_from.c_str(),
              model.num_thrusters());
  std::printf("tracking point E = [%g, %g, %g] m; task at E: %s; compensation: %s\n",
              p.tracking_point.x(), p.tracking_point.y(), p.tracking_point.z(),
              DofListString(p.task).c_str(), solution.c_str());
  PrintMatrix("B, thruster configuration (eq. 9; columns [d; r x d]):", model.B(), true);
  std::printf("h_OB, actuated at O_B (eq. 23): %s\n", Mask(sol.h_OB).c_str());
  std::printf("h_E,  controlled at E  (eq. 23): %s\n", Mask(sol.h_E).c_str());
  PrintMatrix(p.freed_rotations.isZero()
                  ? "H = diag(h_OB) (no compensation):"
                  : (p.exact_H ? "H (exact, solving the task rows of T):" : "H (Algorithm 1):"),
              sol.H, true);
  return kExitOk;
}

}  // namespace

void RegisterMatrixCommand(CommandSet& commands) {
  auto o = std::make_shared<MatrixOptions>();
  CLI::App* cmd = commands.Add(
      "matrix",
      "Show the DOFs actuated at the body origin (h_OB), those controlled at the tracking point "
      "E (h_E) and the Handy matrix H (paper Algorithm 1), after checking the design rules of "
      "section 4.3.",
      [o] { return Matrix(*o); });
  cmd->add_option("--vehicle", o->vehicle, "vehicle file (vehicles/*.yaml), or a shipped name")
      ->transform(DataFile("vehicles"));
  cmd->add_option("--task", o->task, "DOFs required at E, comma-separated")->capture_default_str();
  cmd->add_option("--compensate", o->compensate,
                  "rotation freed to compensate the missing translation: roll, yaw, pitch, "
                  "a '+'-joined set, or none");
  cmd->add_option("--point", o->point, "tracking point E = ex,ey,ez [m] in the body frame")
      ->capture_default_str();
  cmd->add_flag("--exact", o->exact,
                "the exact H (solve the task rows of T) instead of Algorithm 1");
  cmd->add_option("--scenario", o->scenario, "take vehicle, task, E and solution from a scenario")
      ->transform(DataFile("scenarios"))
      ->excludes("--vehicle")
      ->excludes("--compensate");
  cmd->add_option("--set", o->overrides, "override a scenario key, KEY=VALUE (with --scenario)")
      ->allow_extra_args(false);
  cmd->footer(
      "Examples:\n"
      "  handy matrix --vehicle vehicles/rsm.yaml --task surge,sway,heave,yaw --compensate roll "
      "--point 0.2,0,0.2\n"
      "  handy matrix --scenario scenarios/paper-hr.yaml");
}

}  // namespace handy::cli
