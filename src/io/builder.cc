#include "handy/io/builder.h"

#include <fmt/format.h>

#include <cmath>
#include <string_view>
#include <utility>

#include "handy/actuation/actuation_analysis.h"
#include "handy/common/angles.h"
#include "handy/common/text.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/guidance/solutions.h"
#include "handy/kinematics/kinematics.h"
#include "handy/model/perturbation.h"
#include "handy/sim/run_seed.h"

namespace handy::io {
namespace {

/// SimulationConfig's fields (the simulator's error keys) as the scenario's keys.
constexpr std::pair<std::string_view, std::string_view> kSimulationKeys[] = {
    {"dt", "simulation.dt"},
    {"duration", "simulation.duration"},
    {"eta0", "initial.attitude_deg"},
    {"nu0", "initial.nu"},
    {"current_ned", "environment.current"},
    {"tracking_point", "simulation.tracking_point"},
};

std::string SimulationKey(const std::string& key) {
  for (const auto& [field, file_key] : kSimulationKeys)
    if (key == field) return std::string(file_key);
  // The sensors' and the faults' keys are the scenario's own sections.
  if (key.rfind("sensors.", 0) == 0 || key.rfind("faults[", 0) == 0) return key;
  return detail::JoinKey("simulation", key);
}

/// An error at a key of the scenario file (or of the --set override that set it).
InputError ScenarioKeyError(const Scenario& s, const std::string& key, const std::string& message) {
  if (s.source) return YamlReader::ErrorAtPath(*s.source, key, message);
  return InputError("scenario " + s.name, key, message);
}

/// The plant's vehicle when the scenario gives it one or perturbs the controller's (null:
/// the controller's, as before). Same number of thrusters as the controller's: the commands
/// are the controller's, one per thruster.
std::shared_ptr<const VehicleModel> BuildPlant(const Scenario& s, const VehicleModel& controller) {
  if (!s.plant.apart()) return nullptr;
  const VehicleParams& base = s.plant.vehicle ? s.plant.vehicle->params : s.vehicle.params;
  if (base.thrusters.size() != controller.params().thrusters.size()) {
    throw ScenarioKeyError(
        s, "plant.vehicle.thrusters",
        fmt::format("expected as many thrusters as the controller's vehicle ({}), "
                    "got {}",
                    controller.params().thrusters.size(), base.thrusters.size()));
  }
  VehicleParams params;
  try {
    params = Perturb(base, s.plant.perturb);
  } catch (const ConfigError& e) {
    throw ScenarioKeyError(s, detail::JoinKey("plant.perturb", e.key()), e.message());
  }
  try {
    return std::make_shared<const VehicleModel>(std::move(params), VehicleRole::kPlant);
  } catch (const ConfigError& e) {
    throw ScenarioKeyError(s, detail::JoinKey("plant.perturb", e.key()), e.message());
  }
}

/// The faults with the thrusters' names turned into indices of the plant's thrusters.
std::vector<ThrusterFault> BuildFaults(const Scenario& s, const VehicleModel& plant) {
  std::vector<ThrusterFault> faults;
  const auto& thrusters = plant.params().thrusters;
  for (size_t i = 0; i < s.faults.size(); ++i) {
    const FaultConfig& f = s.faults[i];
    int index = -1;
    std::string names;
    for (size_t k = 0; k < thrusters.size(); ++k) {
      if (thrusters[k].name == f.thruster) index = static_cast<int>(k);
      names += (names.empty() ? "" : ", ") + thrusters[k].name;
    }
    if (index < 0) {
      throw ScenarioKeyError(s, detail::IndexKey("faults", i) + ".thruster",
                             fmt::format("expected a thruster of the plant's vehicle ({}), got {}",
                                         names, QuotedText(f.thruster)));
    }
    faults.push_back({index, f.at, f.force});
  }
  return faults;
}

/// The controller told of the faults (controller.reconfiguration, docs/reconfiguration.md)
/// instead of the plain Handy controller built for the same solution.
std::unique_ptr<Controller> BuildReconfiguring(const Scenario& s, const HandyConfig& c,
                                               const ResolvedSolution& solution,
                                               const std::shared_ptr<const VehicleModel>& model,
                                               const std::vector<ThrusterFault>& faults) {
  if (c.blend.policy != BlendMode::kOff) {
    throw ScenarioKeyError(s, "controller.reconfiguration.policy",
                           "expected off with a blend (controller.blend.policy is not off): the "
                           "reconfiguration switches one Handy controller");
  }
  HandyControllerParams p = c.params;
  p.freed_rotations = solution.freed;
  std::vector<ThrusterFailure> failures;
  for (const ThrusterFault& f : faults) failures.push_back({f.thruster, f.at, f.force});
  try {
    return std::make_unique<ReconfiguringController>(model, p, std::move(failures),
                                                     c.reconfiguration);
  } catch (const ConfigError& e) {
    // The faults' keys are the scenario's own section; the others the controller's.
    const bool fault_key = e.key().rfind("faults", 0) == 0;
    throw ScenarioKeyError(s, fault_key ? e.key() : detail::JoinKey("controller", e.key()),
                           e.message());
  }
}

/// Every valid solution of this vehicle for the config's task and E.
SolutionSet HandySolutions(const HandyConfig& c, const VehicleModel& model) {
  return EnumerateSolutions(AnalyzeActuation(model.B()), c.params.task, c.params.tracking_point);
}

/// The solution of kind handy: "auto" settled here, once, for the vehicle (docs/vehicles.md).
ResolvedSolution ResolveSolution(const HandyConfig& c, const VehicleModel& model) {
  ResolvedSolution r;
  r.freed = c.solution.freed;
  if (c.solution.automatic) {
    r.freed = SelectSolution(HandySolutions(c, model), "auto", "solution", &r.why);
  }
  r.name = SolutionName(r.freed);
  return r;
}

/// A design rule broken by the solution named, with the solutions that are valid.
ConfigError WithValidSolutions(const DesignRuleError& e, const HandyConfig& c,
                               const VehicleModel& model) {
  // Rule 1 is about where E lies; the other rules about the solution chosen.
  if (e.rule() == DesignRule::kRule1) return ConfigError("tracking_point", e.message());
  const SolutionSet set = HandySolutions(c, model);
  std::vector<std::string> names;
  for (const auto& s : set.solutions) names.push_back("'" + s.Name() + "'");
  const std::string valid = names.empty() ? std::string("none") : JoinAnd(names);
  return ConfigError(
      "solution",
      set.no_compensation_needed
          ? e.message() + "; this vehicle needs no compensation for the task: use 'none'"
          : e.message() + "; valid for this vehicle, task and tracking point: " + valid);
}

std::unique_ptr<Controller> BuildHandy(const HandyConfig& c, const ResolvedSolution& solution,
                                       const std::shared_ptr<const VehicleModel>& model,
                                       double dt) {
  HandyControllerParams p = c.params;
  p.freed_rotations = solution.freed;
  CheckInnerLoopSampling(p.inner_loop, p.sliding_mode, dt);
  ValidateBlendParams(c.blend.params);  // checked whether blending or not, as it is read
  try {
    if (c.blend.policy != BlendMode::kOff) {  // two Handy controllers: solution and blend.second
      BlendParams b = c.blend.params;
      b.first = p.freed_rotations;
      b.policy =
          c.blend.policy == BlendMode::kBalance ? BlendPolicy::kBalance : BlendPolicy::kConstant;
      return std::make_unique<BlendController>(model, p, b);
    }
    return std::make_unique<HandyController>(model, p);
  } catch (const DesignRuleError& e) {
    throw WithValidSolutions(e, c, *model);
  }
}

std::unique_ptr<Controller> BuildLos(const LosParams& p, const Trajectory& trajectory,
                                     const std::shared_ptr<const VehicleModel>& model) {
  const auto* path = dynamic_cast<const PathTrajectory*>(&trajectory);
  if (!path) {
    throw ConfigError("kind",
                      "the los controller needs a path trajectory "
                      "(seabed_scan or straight_line)");
  }
  return std::make_unique<LosController>(model, std::make_shared<const Path>(path->path()), p);
}

std::unique_ptr<Controller> BuildOpenLoop(const OpenLoopConfig& c, const VehicleModel& model) {
  const std::vector<Thruster>& t = model.params().thrusters;
  const ThrustSchedule& s = c.schedule;
  if (s.constant && s.steps.size() == 1) {
    return std::make_unique<OpenLoopController>(t, s.steps[0].forces);
  }
  return std::make_unique<OpenLoopController>(t, s.steps);
}

/// The controller of the scenario, and its solution ("auto" settled).
std::unique_ptr<Controller> BuildController(const ControllerConfig& config,
                                            const Trajectory& trajectory,
                                            const std::shared_ptr<const VehicleModel>& model,
                                            double dt, ResolvedSolution* solution) {
  solution->name = ControllerSolutionName(config);
  if (const auto* h = std::get_if<HandyConfig>(&config)) {
    *solution = ResolveSolution(*h, *model);
    return BuildHandy(*h, *solution, model, dt);
  }
  if (const auto* los = std::get_if<LosParams>(&config)) return BuildLos(*los, trajectory, model);
  if (const auto* smc = std::get_if<SmcParams>(&config)) {
    return std::make_unique<SlidingModeController>(model, *smc);
  }
  return BuildOpenLoop(std::get<OpenLoopConfig>(config), *model);
}

}  // namespace

InputError ScenarioInputError(const Scenario& s, const std::string& section, const ConfigError& e) {
  std::string key;
  switch (e.subject()) {
    case ConfigSubject::kVehicle:
      key = detail::JoinKey("vehicle", e.key());
      break;
    case ConfigSubject::kTrajectory:
      key = detail::JoinKey("trajectory", e.key());
      break;
    case ConfigSubject::kParams:
      key = section == "simulation" ? SimulationKey(e.key()) : detail::JoinKey(section, e.key());
      break;
  }
  if (s.source) return YamlReader::ErrorAtPath(*s.source, key, e.message());
  return InputError("scenario " + s.name, key, e.message());
}

std::unique_ptr<Trajectory> BuildTrajectory(const Scenario& s) {
  try {
    if (const auto* scan = std::get_if<SeabedScanParams>(&s.trajectory)) {
      return MakeSeabedScan(*scan);
    }
    return MakeStraightLine(std::get<StraightLineParams>(s.trajectory));
  } catch (const ConfigError& e) {
    throw ScenarioInputError(s, "trajectory", e);
  }
}

BuiltScenario BuildScenario(const Scenario& s) {
  BuiltScenario b;
  try {
    b.model = std::make_shared<const VehicleModel>(s.vehicle.params);
  } catch (const ConfigError& e) {
    throw InputError(s.vehicle.file.empty() ? (s.source ? s.source->file : s.name) : s.vehicle.file,
                     (s.vehicle.file.empty() ? "vehicle." : "") + e.key(), e.message());
  }
  b.trajectory = BuildTrajectory(s);
  try {
    b.controller =
        BuildController(s.controller, *b.trajectory, b.model, s.simulation.dt, &b.solution);
  } catch (const ConfigError& e) {
    throw ScenarioInputError(s, "controller", e);
  }

  SimulationConfig& c = b.sim;
  c.dt = s.simulation.dt;
  c.duration = s.simulation.duration.value_or(b.trajectory->duration());
  if (s.simulation.metrics_from >= c.duration) {
    throw YamlReader::ErrorAtPath(
        *s.source, "simulation.metrics_from",
        fmt::format("expected a time before the end of the run ({} s), got {} s", c.duration,
                    s.simulation.metrics_from));
  }
  const double dir = Rad(s.environment.current.direction_deg);
  c.current_ned = s.environment.current.speed * Vector3(std::cos(dir), std::sin(dir), 0.0);
  c.tracking_point = s.simulation.tracking_point;
  const Vector3 E = c.tracking_point.value_or(b.controller->tracking_point());

  // E on the reference's first point (plus the offset), attitude relative to its yaw.
  const Reference ref0 = b.trajectory->Evaluate(0.0);
  const Vector3 p_E = ref0.eta.head<3>() + s.initial.E_offset;
  const Vector3 attitude(Rad(s.initial.attitude_deg.x()), Rad(s.initial.attitude_deg.y()),
                         ref0.eta(5) + Rad(s.initial.attitude_deg.z()));
  c.eta0 = BodyPoseFromTrackingPoint(p_E, attitude, E);
  if (s.initial.nu) {
    c.nu0 = *s.initial.nu;
  } else {
    // Surge at the reference's initial speed (the path speed, or rest with a start ramp).
    c.nu0.setZero();
    c.nu0(kSurge) =
        std::visit([](const auto& t) { return t.ramp_time > 0.0 ? 0.0 : t.speed; }, s.trajectory);
  }
  // The plant apart from the controller (docs/plant.md): all off by default.
  c.control_every = s.simulation.control_every;
  c.attitude = s.simulation.attitude;
  c.plant = BuildPlant(s, *b.model);
  c.faults = BuildFaults(s, c.plant ? *c.plant : *b.model);
  if (const auto* h = std::get_if<HandyConfig>(&s.controller); h && h->reconfiguration.active()) {
    b.controller = BuildReconfiguring(s, *h, b.solution, b.model, c.faults);
  }
  c.sensors.eta_sigma = s.sensors.noise.eta;
  c.sensors.nu_sigma = s.sensors.noise.nu;
  c.sensors.seed = static_cast<std::uint64_t>(s.sensors.seed);
  if (s.batch_run) c.sensors.seed = RunSeed(c.sensors.seed, *s.batch_run);
  c.sensors.delay = s.sensors.delay;
  try {
    b.simulator = std::make_unique<Simulator>(*b.model, *b.controller, *b.trajectory, b.sim);
  } catch (const ConfigError& e) {
    throw ScenarioInputError(s, "simulation", e);
  }
  return b;
}

}  // namespace handy::io
