// The scenario's `controller:` section: a std::variant of the kinds' configs, each a struct
// that lists its fields once (its Serialize, include/handy/common/field.h); `kind` picks the
// alternative, and the reader's Done() then names exactly that kind's keys as the valid ones.
//
// Adding a key to a kind: one line in the Serialize of its struct (LosParams,
// LosGuidanceParams, SmcParams, HandyControllerParams, OpenLoopConfig) and its row in
// docs/configuration.md. Adding a kind: its config struct with a Serialize, one alternative
// of ControllerConfig with its name in kControllerKinds (same position), and its
// BuildController case in src/io/builder.cc.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "handy/common/field.h"
#include "handy/control/blend_controller.h"
#include "handy/control/handy_controller.h"
#include "handy/control/los_controller.h"
#include "handy/control/open_loop_controller.h"
#include "handy/control/reconfiguring_controller.h"
#include "handy/control/sliding_mode_controller.h"
#include "handy/io/yaml_reader.h"

namespace handy::io {

/// `solution` of kind handy: the rotations freed to compensate (a named solution, "none"), or
/// `auto`, which the builder settles for the vehicle (BuiltScenario::solution).
struct SolutionChoice {
  bool automatic = false;
  DofMask freed = DofMask::Zero();  ///< the named solution (zero: none); unused when automatic
};

/// `controller.blend.policy`: off (one Handy controller) or the policy of a BlendController.
enum class BlendMode { kOff, kConstant, kBalance };
inline constexpr std::array<Choice<BlendMode>, 3> kBlendModeNames = {{
    {BlendMode::kOff, "off"},
    {BlendMode::kConstant, "constant"},
    {BlendMode::kBalance, "balance"},
}};

/// `controller.blend` (docs/blending.md): the first solution (a = 1) is `solution`, the
/// second (a = 0) `blend.second`.
struct BlendConfig {
  BlendMode policy = BlendMode::kOff;
  BlendParams params;  ///< its `first` and `policy` are set by the builder
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("policy", &policy, kBlendModeNames);
    params.Serialize(a);
  }
};

/// kind: handy, the paper's controller (eqs. 12, 14-15, 21), or a blend of two of them.
struct HandyConfig {
  SolutionChoice solution;
  /// Its freed_rotations are set by the builder from `solution`.
  HandyControllerParams params;
  BlendConfig blend;
  /// After a thruster failure of `faults:` (docs/reconfiguration.md); off by default.
  ReconfigurationParams reconfiguration;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("solution", &solution, kRequired);
    params.Serialize(a);
    a->Visit("blend", &blend);
    a->Visit("reconfiguration", &reconfiguration);
  }
};

/// kind: open_loop (docs/vehicles.md): thruster forces without feedback, `forces` (constant
/// from t = 0) or `steps` (each held from its t), exactly one of the two.
struct ThrustSchedule {
  std::vector<ThrustStep> steps;
  bool constant = true;  ///< given (and written back) as `forces`
};
struct OpenLoopConfig {
  ThrustSchedule schedule;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("forces", &schedule, kRequired);  // `forces` or `steps` (ReadField below)
    a->Visit("tracking_point",
             MovedKey{"simulation.tracking_point", "the point whose errors the run logs"});
  }
};

/// The controller section: one alternative per kind, named by kControllerKinds.
using ControllerConfig = std::variant<HandyConfig, LosParams, SmcParams, OpenLoopConfig>;
inline constexpr Kinds<4> kControllerKinds = {{"handy", "los", "smc", "open_loop"}, true};
static_assert(kControllerKinds.names.size() == std::variant_size_v<ControllerConfig>);

/// "handy", "los", ...
inline std::string ControllerKind(const ControllerConfig& c) {
  return std::string(kControllerKinds.names[c.index()]);
}

/// What the run's solution is called: for kind handy the solution's name ("roll", "none";
/// "auto" before the builder settles it), else "los-none", "los-ilos", "smc", "open_loop".
std::string ControllerSolutionName(const ControllerConfig& config);

/// [m] E as configured (the built controller's tracking_point() is the one a run uses; this is
/// for callers that need it before building, e.g. the tracking-point design): zero for
/// open_loop, which has none.
Vector3 ConfiguredTrackingPoint(const ControllerConfig& config);

// Fields of their own types (the archives of include/handy/io/archive.h call these).
void ReadField(YamlReader& reader, const std::string& key, SolutionChoice* x, const RequiredSpec&);
void WriteField(YAML::Node* map, const std::string& key, const SolutionChoice& x,
                const RequiredSpec&);
/// Reads `forces` or `steps` (exactly one), whatever `key` says.
void ReadField(YamlReader& reader, const std::string& key, ThrustSchedule* x, const RequiredSpec&);
/// Writes `forces` or `steps` into the map.
void WriteField(YAML::Node* map, const std::string& key, const ThrustSchedule& x,
                const RequiredSpec&);

}  // namespace handy::io
