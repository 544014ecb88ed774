#include "handy/control/reconfiguring_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "handy/actuation/actuation_analysis.h"
#include "handy/common/error.h"
#include "handy/common/text.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/guidance/solutions.h"

namespace handy {
namespace {

std::string FailureKey(int i, const char* field = nullptr) {
  std::string key = fmt::format("faults[{}]", i);
  if (field) key += std::string(".") + field;
  return key;
}

DofMask FreedOf(const std::string& solution) {
  return solution == "none" ? DofMask::Zero() : ParseSolutionName(solution, "solution");
}

std::string CandidateList(const std::vector<ControllerConfiguration>& c) {
  std::vector<std::string> names;
  for (const auto& x : c) names.push_back("'" + x.Describe() + "'");
  return JoinAnd(names);
}

}  // namespace

std::string ControllerConfiguration::Describe() const {
  const std::string t = DofListString(task);
  if (freed.isZero()) return t + " (no compensation)";
  return t + " by " + SolutionName(freed) + (exact_H ? " (exact H)" : "");
}

ReconfiguringController::ReconfiguringController(std::shared_ptr<const VehicleModel> model,
                                                 const HandyControllerParams& params,
                                                 std::vector<ThrusterFailure> failures,
                                                 const ReconfigurationParams& reconfiguration)
    : nominal_(model, params), params_(reconfiguration) {
  ValidateFields(params_);
  if (!params_.active()) {
    throw ConfigError("reconfiguration.policy", "expected best (off builds no reconfiguration)");
  }
  if (failures.empty()) {
    throw ConfigError("reconfiguration.policy",
                      "best needs a thruster failure to be told of, and faults: is empty");
  }
  const std::vector<Thruster>& thrusters = model->params().thrusters;
  const int n = static_cast<int>(thrusters.size());
  full_ = ThrustAllocator(thrusters);
  // Failures in time order (stable: the file's order at equal times); the index for the keys.
  std::vector<int> order(failures.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return failures[a].at < failures[b].at; });
  std::vector<bool> failed(static_cast<size_t>(n), false);
  ControllerConfiguration from{params.task, params.freed_rotations, params.exact_H};
  ThrustVector stuck = ThrustVector::Zero(n);
  for (int i : order) {
    const ThrusterFailure& f = failures[static_cast<size_t>(i)];
    if (f.thruster < 0 || f.thruster >= n) {
      throw ConfigError(FailureKey(i, "thruster"),
                        fmt::format("expected a thruster index in [0, {}), got {}", n, f.thruster));
    }
    if (failed[static_cast<size_t>(f.thruster)]) {
      throw ConfigError(FailureKey(i, "thruster"),
                        fmt::format("{} fails twice: a failed thruster stays stuck at its first "
                                    "fault's force",
                                    thrusters[static_cast<size_t>(f.thruster)].name));
    }
    if (!std::isfinite(f.at) || f.at < 0.0 || !std::isfinite(f.force)) {
      throw ConfigError(FailureKey(i), "expected a finite time >= 0 and a finite force");
    }
    failed[static_cast<size_t>(f.thruster)] = true;
    stuck(f.thruster) = f.force;

    Reconfiguration r;
    r.fault_at = f.at;
    r.planned_at = f.at + params_.detection_delay;
    r.from = from;
    Stage st;
    VehicleParams reduced = model->params();
    reduced.thrusters.clear();
    std::vector<std::string> failed_names;
    for (int k = 0; k < n; ++k) {
      if (failed[static_cast<size_t>(k)]) {
        r.failed.push_back(k);
        failed_names.push_back(thrusters[static_cast<size_t>(k)].name);
      } else {
        st.kept.push_back(k);
        reduced.thrusters.push_back(thrusters[static_cast<size_t>(k)]);
      }
    }
    // The failure's own thruster last, as the field says.
    r.failed.erase(std::find(r.failed.begin(), r.failed.end(), f.thruster));
    r.failed.push_back(f.thruster);
    st.stuck_u = stuck;
    st.stuck_wrench = full_.Wrench(stuck);
    const std::string what =
        fmt::format("{} stuck at {} N from {} s, told at {} s (detection_delay {} s)",
                    thrusters[static_cast<size_t>(f.thruster)].name, f.force, f.at, r.planned_at,
                    params_.detection_delay);
    if (st.kept.empty()) {
      throw ConfigError(FailureKey(i), what + ": no thruster is left to control with");
    }
    try {
      st.model = std::make_shared<const VehicleModel>(std::move(reduced));
    } catch (const ConfigError& e) {
      throw ConfigError(FailureKey(i), fmt::format("{}: without {} the vehicle cannot be "
                                                   "controlled ({})",
                                                   what, JoinAnd(failed_names), e.message()));
    }
    // The candidates, best first (guidance/solutions.h).
    const ActuationAnalysis a = AnalyzeActuation(st.model->B());
    const SolutionSet set = EnumerateSolutions(a, params.task, params.tracking_point);
    std::string possible;
    if (set.no_compensation_needed) {
      r.candidates.push_back({params.task, DofMask::Zero(), params.exact_H});
      possible = "the task needs no compensation with the remaining thrusters";
    } else if (!set.solutions.empty()) {
      for (const Solution& s : set.solutions) {
        r.candidates.push_back({params.task, s.freed, params.exact_H || !s.algorithm1_exact});
      }
      possible = fmt::format("the task keeps {} solution{} (fewest task DOFs given up first)",
                             set.solutions.size(), set.solutions.size() > 1 ? "s" : "");
    } else {
      r.reduced = true;
      for (const PossibleTask& t :
           RankedReducedTasks(a.independent, params.task, params.tracking_point)) {
        const DofMask freed = FreedOf(t.solution);
        bool exact = params.exact_H;
        if (!freed.isZero()) {
          for (const Solution& s :
               EnumerateSolutions(a.independent, t.task, params.tracking_point).solutions) {
            if (s.freed == freed) exact = exact || !s.algorithm1_exact;
          }
        }
        r.candidates.push_back({t.task, freed, exact});
      }
      std::string why;
      for (const auto& reason : set.reasons) why += (why.empty() ? "" : "; ") + reason;
      possible = fmt::format(
          "the task {} has no solution ({}); reduced tasks, best first "
          "(most task DOFs kept, then translations)",
          DofListString(params.task), why);
    }
    // One controller per candidate; a candidate that breaks a design rule is left out.
    std::vector<ControllerConfiguration> built;
    std::string dropped;
    for (const ControllerConfiguration& c : r.candidates) {
      HandyControllerParams p = params;
      p.task = c.task;
      p.freed_rotations = c.freed;
      p.exact_H = c.exact_H;
      if (c.freed.isZero()) p.bounded = CompensationBound{};  // nothing compensates to bound
      try {
        st.controllers.push_back(std::make_unique<HandyController>(st.model, p));
        built.push_back(c);
      } catch (const ConfigError& e) {
        dropped += fmt::format("; '{}' left out: {}", c.Describe(), e.what());
      }
    }
    if (built.empty()) {
      throw ConfigError(FailureKey(i), fmt::format("{}: no controller for the remaining thrusters "
                                                   "({}){}",
                                                   what, possible, dropped));
    }
    r.candidates = built;
    r.to = built.front();
    r.reason = fmt::format("{}; {}: {}; picked the first{}", what, possible,
                           CandidateList(r.candidates), dropped);
    from = r.to;
    plan_.push_back(std::move(r));
    stages_.push_back(std::move(st));
  }
  last_u_ = ThrustVector::Zero(n);
  offset_ = ThrustVector::Zero(n);
  Reset();
}

const HandyController& ReconfiguringController::active() const noexcept {
  if (active_ == 0) return nominal_;
  return *stages_[static_cast<size_t>(active_ - 1)].controllers.front();
}

void ReconfiguringController::Reset() noexcept {
  nominal_.Reset();
  for (Stage& s : stages_)
    for (auto& c : s.controllers) c->Reset();
  for (Reconfiguration& r : plan_) r.t = std::numeric_limits<double>::quiet_NaN();
  active_ = 0;
  offset_pending_ = false;
  offset_decay_ = 0.0;
  last_u_.setZero();
  offset_.setZero();
}

void ReconfiguringController::Switch() noexcept {
  const HandyController& old = active();
  HandyController& next = *stages_[static_cast<size_t>(active_)].controllers.front();
  if (params_.integral == IntegralTransfer::kCarry) {
    // chi of eq. (14b) at the same E in the earth frame: the same quantity where both control.
    next.set_integral_state(old.integral_state()
                                .cwiseProduct(old.guidance().h_E())
                                .cwiseProduct(next.guidance().h_E()));
    next.inner_loop().set_state(old.inner_loop().state());
  } else {
    next.set_integral_state(Vector6::Zero());
    next.inner_loop().Reset();
  }
  ++active_;
  offset_pending_ = params_.transition > 0.0;
  offset_decay_ = 0.0;
}

void ReconfiguringController::Step(const ControlInput& in, double dt, ControlOutput* out) noexcept {
  while (active_ < static_cast<int>(plan_.size()) &&
         in.t >= plan_[static_cast<size_t>(active_)].planned_at) {
    plan_[static_cast<size_t>(active_)].t = in.t;
    Switch();
  }
  if (active_ == 0) {  // before any failure is told: the nominal controller, as it is
    nominal_.Step(in, dt, out);
    last_u_ = out->u;
    return;
  }
  const Stage& st = stages_[static_cast<size_t>(active_ - 1)];
  HandyController& c = *st.controllers.front();
  const EulerTrig trig = in.Trig();
  HandyLawOutput law;
  c.Law(in, trig, &law);
  out->nu_c = law.guidance.nu_c;
  out->nu_c_dot = law.guidance.nu_c_dot;
  out->tau_c = law.tau_c;
  // eq. (11) on the remaining thrusters, the stuck wrench a known disturbance.
  ThrustVector u_r;
  bool saturated = c.allocator().Allocate(law.tau_c - st.stuck_wrench, &u_r);
  const auto n_r = static_cast<Eigen::Index>(st.kept.size());
  if (offset_pending_) {  // the commands the thrusters were running, the failed ones stuck
    for (Eigen::Index i = 0; i < n_r; ++i) offset_(i) = last_u_(st.kept[i]) - u_r(i);
    offset_decay_ = 1.0;
    offset_pending_ = false;
  }
  out->u = st.stuck_u;
  const ThrustVector& lo = c.allocator().min_force();
  const ThrustVector& hi = c.allocator().max_force();
  for (Eigen::Index i = 0; i < n_r; ++i) {
    double u = u_r(i);
    if (offset_decay_ > 0.0) {
      u += offset_decay_ * offset_(i);
      const double clamped = std::clamp(u, lo(i), hi(i));
      saturated = saturated || clamped != u;
      u = clamped;
    }
    out->u(st.kept[i]) = u;
  }
  out->tau = full_.Wrench(out->u);
  out->saturated = saturated;
  last_u_ = out->u;
  if (offset_decay_ > 0.0) {
    offset_decay_ *= std::exp(-dt / params_.transition);
    if (offset_decay_ < 1e-12) offset_decay_ = 0.0;
  }
  if (!saturated) c.Advance(law, dt);  // frozen while saturated (conditional integration)
}

}  // namespace handy
