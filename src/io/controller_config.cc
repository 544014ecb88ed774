#include "handy/io/controller_config.h"

#include <fmt/format.h>

#include <cmath>

#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/guidance/solutions.h"
#include "handy/io/archive.h"

namespace handy::io {
namespace {

ThrustVector ReadForces(YamlReader& r, const std::string& key) {
  const YAML::Node n = r.Get(key);
  if (!n.IsSequence() || n.size() == 0 || n.size() > static_cast<size_t>(kMaxThrusters)) {
    throw r.Error(key, "expected a list of thruster forces [N], one per thruster");
  }
  ThrustVector u(static_cast<Eigen::Index>(n.size()));
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string k = fmt::format("{}[{}]", key, i);
    double v = 0.0;
    if (!ScalarNumber(n[i], &v)) throw r.Error(k, "expected a number [N]");
    if (!std::isfinite(v)) throw r.Error(k, "expected a finite force [N]");
    u(static_cast<Eigen::Index>(i)) = v;
  }
  return u;
}

YAML::Node ForcesToYaml(const ThrustVector& u) { return YamlList(u.data(), int(u.size())); }

}  // namespace

void ReadField(YamlReader& r, const std::string& key, SolutionChoice* x, const RequiredSpec&) {
  const std::string text = r.String(key);
  x->automatic = text == "auto";
  if (x->automatic) {
    x->freed.setZero();
    return;
  }
  try {
    x->freed = ParseSolutionName(text, key);
  } catch (const ConfigError& e) {
    throw r.Error(key, e.message() + " (or auto)");
  }
}

void WriteField(YAML::Node* map, const std::string& key, const SolutionChoice& x,
                const RequiredSpec&) {
  (*map)[key] = x.automatic ? std::string("auto") : SolutionName(x.freed);
}

void ReadField(YamlReader& r, const std::string&, ThrustSchedule* x, const RequiredSpec&) {
  const bool has_forces = r.Has("forces"), has_steps = r.Has("steps");
  if (has_forces == has_steps) {
    throw r.Error(has_forces ? "steps" : "forces",
                  "expected exactly one of forces: [F1, ...] (constant) or "
                  "steps: [{t: T, forces: [F1, ...]}, ...] (held from each t)");
  }
  x->steps.clear();
  x->constant = has_forces;
  if (has_forces) {
    x->steps.push_back({0.0, ReadForces(r, "forces")});
    return;
  }
  for (YamlReader& s : r.MapList("steps", 1, 100000)) {
    ThrustStep step;
    step.t = s.Number("t", NonNegative("s").Required());
    step.forces = ReadForces(s, "forces");
    s.Done();
    x->steps.push_back(step);
  }
}

void WriteField(YAML::Node* map, const std::string&, const ThrustSchedule& x, const RequiredSpec&) {
  if (x.constant && x.steps.size() == 1) {
    (*map)["forces"] = ForcesToYaml(x.steps[0].forces);
    return;
  }
  YAML::Node steps(YAML::NodeType::Sequence);
  for (const ThrustStep& s : x.steps) {
    YAML::Node m(YAML::NodeType::Map);
    m["t"] = YamlNumber(s.t);
    m["forces"] = ForcesToYaml(s.forces);
    steps.push_back(m);
  }
  (*map)["steps"] = steps;
}

std::string ControllerSolutionName(const ControllerConfig& c) {
  if (const auto* h = std::get_if<HandyConfig>(&c)) {
    return h->solution.automatic ? "auto" : SolutionName(h->solution.freed);
  }
  if (const auto* los = std::get_if<LosParams>(&c)) {
    return fmt::format("los-{}", ChoiceName(kLosIntegralNames, los->guidance.integral));
  }
  return ControllerKind(c);
}

Vector3 ConfiguredTrackingPoint(const ControllerConfig& c) {
  if (const auto* h = std::get_if<HandyConfig>(&c)) return h->params.tracking_point;
  if (const auto* los = std::get_if<LosParams>(&c)) return los->tracking_point;
  if (const auto* smc = std::get_if<SmcParams>(&c)) return smc->tracking_point;
  return Vector3::Zero();
}

}  // namespace handy::io
