#include "handy/io/tracking_point_design.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <map>
#include <stdexcept>

#include "handy/common/error.h"
#include "handy/common/field.h"
#include "handy/io/controller_config.h"
#include "handy/io/input_error.h"
#include "handy/io/run.h"
#include "handy/io/scenario.h"

#ifdef HANDY_HAVE_NLOPT
#include <nlopt.hpp>
#endif

namespace handy::io {

double TrackingPointCost(const Metrics& m, const TrackingPointWeights& w) {
  const double peak = std::max({m.max_abs_e_x_m, m.max_abs_e_y_m, m.max_abs_e_z_m});
  const double rms =
      std::sqrt(m.rms_e_x_m * m.rms_e_x_m + m.rms_e_y_m * m.rms_e_y_m + m.rms_e_z_m * m.rms_e_z_m);
  return w.peak_position_mm * 1e3 * peak + w.rms_position_mm * 1e3 * rms +
         w.peak_roll_deg * m.max_abs_phi_deg + w.peak_yaw_error_deg * m.max_abs_e_psi_deg +
         w.peak_thrust_N * m.max_thruster_force_N + w.effort_kN2s * 1e-3 * m.thrust_effort_N2s;
}

namespace {

/// The weights by name, for --weight and the JSON (names as TrackingPointWeights' members).
struct WeightField {
  const char* name;
  double TrackingPointWeights::*member;
};
constexpr WeightField kWeightFields[] = {
    {"peak_position_mm", &TrackingPointWeights::peak_position_mm},
    {"rms_position_mm", &TrackingPointWeights::rms_position_mm},
    {"peak_roll_deg", &TrackingPointWeights::peak_roll_deg},
    {"peak_yaw_error_deg", &TrackingPointWeights::peak_yaw_error_deg},
    {"peak_thrust_N", &TrackingPointWeights::peak_thrust_N},
    {"effort_kN2s", &TrackingPointWeights::effort_kN2s},
};

}  // namespace

void SetTrackingPointWeight(TrackingPointWeights* w, const std::string& name_value) {
  const size_t eq = name_value.find('=');
  const std::string name = name_value.substr(0, eq);
  std::string names;
  for (const WeightField& f : kWeightFields) {
    names += (names.empty() ? "" : ", ") + std::string(f.name);
    if (name != f.name) continue;
    if (eq == std::string::npos) {
      throw InputError("--weight", name, "expected NAME=VALUE, got no '='");
    }
    const std::string text = name_value.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0.0) {
      throw InputError("--weight", name,
                       fmt::format("expected a finite number >= 0, got '{}'", text));
    }
    w->*f.member = v;
    return;
  }
  throw InputError("--weight", name, "expected one of " + names);
}

bool IsForbiddenTrackingPoint(const InputError& e) {
  // BuildHandy keys rule 1 (where E lies) controller.tracking_point, and an override of one
  // coordinate (a sweep's controller.tracking_point[0]) names that coordinate; the builder
  // throws it before anything is simulated.
  const std::string& k = e.key();
  const bool tracking_point =
      k == "controller.tracking_point" || k.rfind("controller.tracking_point[", 0) == 0;
  return tracking_point && e.message().rfind("rule ", 0) == 0;
}

std::string TrackingPointOverride(const Vector3& E) {
  return fmt::format("controller.tracking_point=[{}, {}, {}]", E.x(), E.y(), E.z());
}

TrackingPointScore ScoreTrackingPoint(const TrackingPointProblem& problem, const Vector3& E) {
  TrackingPointScore score;
  score.E = E;
  std::vector<std::string> overrides = problem.overrides;
  overrides.push_back(TrackingPointOverride(E));
  const Scenario scenario = LoadScenario(problem.scenario, overrides);
  RunOptions options;
  options.resolved_yaml = false;  // nothing is written
  RunResult run;
  try {
    run = RunScenario(scenario, options);
  } catch (const InputError& e) {
    // A design rule of paper section 4.3 broken by where E lies (rule 1: E = O_B, or the lever
    // arm the solution needs is zero) is keyed controller.tracking_point and says "rule N
    // (section 4.3)..." (BuildHandy); the builder throws it before anything is simulated. Any
    // other error (a rule broken by the solution itself, a bad value) is the input's fault.
    if (!IsForbiddenTrackingPoint(e)) throw;
    score.forbidden = true;
    score.message = e.message();
    score.cost = kFailedCost;
    return score;
  }
  score.metrics = run.metrics;
  score.finished = run.finished();
  score.message = run.message;
  score.cost = score.finished ? TrackingPointCost(run.metrics, problem.weights) : kFailedCost;
  return score;
}

StencilCheck CheckStencil(const TrackingPointProblem& problem, const Vector3& E, double h,
                          const Vector2& lower, const Vector2& upper) {
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw ConfigError("h", fmt::format("expected a stencil step > 0 [m], got {}", h));
  }
  StencilCheck c;
  c.centre = ScoreTrackingPoint(problem, E);
  c.best_improvement = -HUGE_VAL;
  for (int i = -1; i <= 1; ++i) {
    for (int k = -1; k <= 1; ++k) {
      if (i == 0 && k == 0) continue;
      const Vector3 n = E + Vector3(i * h, 0.0, k * h);
      if (n.x() < lower.x() || n.x() > upper.x() || n.z() < lower.y() || n.z() > upper.y()) {
        ++c.outside;
        continue;
      }
      c.neighbours.push_back(ScoreTrackingPoint(problem, n));
      c.best_improvement = std::max(c.best_improvement, c.centre.cost - c.neighbours.back().cost);
    }
  }
  return c;
}

#ifdef HANDY_HAVE_NLOPT

bool HaveTrackingPointRefinement() { return true; }

TrackingPointRefinement RefineTrackingPoint(const TrackingPointProblem& problem,
                                            const Vector3& start,
                                            const TrackingPointRefineOptions& o) {
  if (!o.lower.allFinite() || !o.upper.allFinite() || (o.lower.array() >= o.upper.array()).any()) {
    throw ConfigError("refine.bounds", "expected finite lower bounds below the upper bounds [m]");
  }
  const Vector2 xz(start.x(), start.z());
  if ((xz.array() < o.lower.array()).any() || (xz.array() > o.upper.array()).any()) {
    throw ConfigError(
        "refine.start",
        fmt::format("expected a start within the bounds [{}, {}] x [{}, {}] m, "
                    "got x_E = {}, z_E = {}",
                    o.lower.x(), o.upper.x(), o.lower.y(), o.upper.y(), xz.x(), xz.y()));
  }
  RequireNumber("refine.initial_step", o.initial_step, Positive("m"));
  RequireNumber("refine.x_tolerance", o.x_tolerance, Positive("m"));
  if (o.max_evaluations < 1) {
    throw ConfigError("refine.max_evaluations", "expected at least 1 evaluation");
  }

  TrackingPointRefinement r;
  std::exception_ptr error;  // an exception of a run, carried through NLopt's C code
  struct Context {
    const TrackingPointProblem* problem;
    double y_E;
    TrackingPointRefinement* r;
    std::exception_ptr* error;
    nlopt::opt* opt;
  };
  nlopt::opt opt(nlopt::LN_SBPLX, 2);
  Context ctx{&problem, start.y(), &r, &error, &opt};
  const auto objective = [](unsigned, const double* x, double*, void* data) -> double {
    auto* c = static_cast<Context*>(data);
    try {
      TrackingPointScore s = ScoreTrackingPoint(*c->problem, Vector3(x[0], c->y_E, x[1]));
      c->r->history.push_back(s);
      return s.cost;
    } catch (...) {
      *c->error = std::current_exception();
      c->opt->force_stop();
      return kFailedCost;
    }
  };
  opt.set_min_objective(objective, &ctx);
  opt.set_lower_bounds({o.lower.x(), o.lower.y()});
  opt.set_upper_bounds({o.upper.x(), o.upper.y()});
  opt.set_initial_step(o.initial_step);
  opt.set_xtol_abs(o.x_tolerance);
  opt.set_maxeval(o.max_evaluations);
  std::vector<double> x = {xz.x(), xz.y()};
  double best = 0.0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = opt.optimize(x, best);
  } catch (const nlopt::forced_stop&) {
    result = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::ROUNDOFF_LIMITED;
  }
  if (error) std::rethrow_exception(error);
  if (r.history.empty()) throw std::runtime_error("the optimiser evaluated no point");
  r.evaluations = static_cast<int>(r.history.size());
  r.result = nlopt_result_to_string(static_cast<nlopt_result>(result));
  r.start = r.history.front();
  r.best = *std::min_element(
      r.history.begin(), r.history.end(),
      [](const TrackingPointScore& a, const TrackingPointScore& b) { return a.cost < b.cost; });
  return r;
}

#else

bool HaveTrackingPointRefinement() { return false; }

TrackingPointRefinement RefineTrackingPoint(const TrackingPointProblem&, const Vector3&,
                                            const TrackingPointRefineOptions&) {
  throw std::runtime_error(
      "handy was built without NLopt (Debian: libnlopt-cxx-dev; scripts/setup.sh installs it): "
      "the refinement of the tracking point is not available");
}

#endif

// ---- The study -----------------------------------------------------------------------------

namespace {

int GridAxis(const Sweep& sweep, const std::string& key) {
  for (size_t a = 0; a < sweep.grid.size(); ++a)
    if (sweep.grid[a].key == key) return static_cast<int>(a);
  return -1;
}

/// The grid values of a coordinate axis as numbers (CheckTrackingPointStudy checked them).
std::vector<double> AxisNumbers(const Sweep& sweep, int axis) {
  std::vector<double> v;
  for (const std::string& text : sweep.grid[static_cast<size_t>(axis)].values) {
    v.push_back(std::strtod(text.c_str(), nullptr));
  }
  return v;
}

/// The score of a grid run from its outcome (no new run).
TrackingPointScore GridScore(const SweepRunOutcome& o, const Vector3& E,
                             const TrackingPointWeights& w) {
  TrackingPointScore s;
  s.E = E;
  s.forbidden = o.forbidden;
  s.finished = o.finished();
  s.message = o.message;
  s.metrics = o.metrics;
  s.cost = s.finished ? TrackingPointCost(o.metrics, w) : kFailedCost;
  return s;
}

/// The grid step around value v: the distance to its nearest neighbour on the axis.
double GridStep(const std::vector<double>& values, double v) {
  double step = HUGE_VAL;
  for (double u : values)
    if (u != v) step = std::min(step, std::abs(u - v));
  return std::isfinite(step) ? step : 0.05;  // one value only: 5 cm
}

}  // namespace

void CheckTrackingPointStudy(const Sweep& sweep) {
  if (sweep.monte_carlo.samples > 0) {
    throw InputError(sweep.file, "monte_carlo",
                     "a tracking-point study has one run per E: expected no monte_carlo section");
  }
  for (const char* key : {kTrackingPointXKey, kTrackingPointZKey}) {
    const int a = GridAxis(sweep, key);
    if (a < 0) {
      throw InputError(sweep.file, "grid",
                       fmt::format("a tracking-point study needs the grid keys {} (x_E) and {} "
                                   "(z_E), got no {}",
                                   kTrackingPointXKey, kTrackingPointZKey, key));
    }
    for (const std::string& text : sweep.grid[static_cast<size_t>(a)].values) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v)) {
        throw InputError(sweep.file, std::string("grid.") + key,
                         fmt::format("expected numbers [m], got '{}'", text));
      }
    }
  }
  for (const SweepGridAxis& a : sweep.grid) {
    if (a.key != kTrackingPointXKey && a.key != kTrackingPointZKey && a.key != kSolutionKey) {
      throw InputError(sweep.file, "grid." + a.key,
                       fmt::format("a tracking-point study varies only {}, {} and {}; put other "
                                   "keys in `set`",
                                   kTrackingPointXKey, kTrackingPointZKey, kSolutionKey));
    }
  }
}

std::vector<TrackingPointOptimum> OptimizeTrackingPoint(
    const Sweep& sweep, const std::vector<SweepRun>& runs, const SweepResult& result,
    const TrackingPointStudyOptions& options,
    const std::function<void(const std::string&)>& progress) {
  CheckTrackingPointStudy(sweep);
  if (runs.size() != result.runs.size()) {
    throw std::invalid_argument("OptimizeTrackingPoint: the runs of the sweep's result expected");
  }
  const int ax = GridAxis(sweep, kTrackingPointXKey), az = GridAxis(sweep, kTrackingPointZKey);
  const int as = GridAxis(sweep, kSolutionKey);
  const std::vector<double> xs = AxisNumbers(sweep, ax), zs = AxisNumbers(sweep, az);
  const auto [x_min, x_max] = std::minmax_element(xs.begin(), xs.end());
  const auto [z_min, z_max] = std::minmax_element(zs.begin(), zs.end());

  // The runs of each solution, in the order the grid lists the solutions.
  const size_t solutions = as < 0 ? 1 : sweep.grid[static_cast<size_t>(as)].values.size();
  std::vector<TrackingPointOptimum> optima(solutions);
  std::vector<std::vector<size_t>> members(solutions);
  for (const SweepRun& run : runs) {
    const size_t k = as < 0 ? 0 : run.grid_choice[static_cast<size_t>(as)];
    members[k].push_back(run.index);
  }

  for (size_t k = 0; k < solutions; ++k) {
    TrackingPointOptimum& opt = optima[k];
    if (as >= 0) opt.solution = sweep.grid[static_cast<size_t>(as)].values[k];
    const std::string name = opt.solution.empty() ? "the grid" : opt.solution;
    if (members[k].empty()) continue;
    // y_E is not on the grid: the base scenario's (with the study's overrides).
    const SweepRun& first = runs[members[k].front()];
    const double y_E =
        ConfiguredTrackingPoint(LoadScenario(sweep.base, OverrideTexts(first.overrides)).controller)
            .y();
    const auto E_of = [&](const SweepRun& run) {
      return Vector3(xs[run.grid_choice[static_cast<size_t>(ax)]], y_E,
                     zs[run.grid_choice[static_cast<size_t>(az)]]);
    };
    for (size_t i : members[k]) {
      const SweepRunOutcome& o = result.runs[i];
      ++opt.points;
      if (o.forbidden) {
        ++opt.forbidden;
      } else if (o.finished()) {
        ++opt.finished;
        const TrackingPointScore s = GridScore(o, E_of(runs[i]), options.weights);
        if (!opt.has_grid_best || s.cost < opt.grid_best.cost) {
          opt.has_grid_best = true;
          opt.grid_best_run = i;
          opt.grid_best = s;
        }
      } else {
        ++opt.failed;
      }
    }
    // The overrides of the study for this solution; E is appended after them.
    TrackingPointProblem problem{sweep.base, OverrideTexts(first.overrides), options.weights};
    if (progress) progress(fmt::format("{}: Table 1's E", name));
    opt.table1 = ScoreTrackingPoint(
        problem, Vector3(kTable1TrackingPoint.x(), y_E, kTable1TrackingPoint.z()));
    if (!opt.has_grid_best) continue;

    Vector3 best_E = opt.grid_best.E;
    if (options.refine) {
      // Locally, from the best grid point: +-2 grid steps, inside the grid.
      const double hx = 2.0 * GridStep(xs, best_E.x()), hz = 2.0 * GridStep(zs, best_E.z());
      TrackingPointRefineOptions ro;
      ro.lower = Vector2(std::max(*x_min, best_E.x() - hx), std::max(*z_min, best_E.z() - hz));
      ro.upper = Vector2(std::min(*x_max, best_E.x() + hx), std::min(*z_max, best_E.z() + hz));
      ro.initial_step = 0.25 * std::min(hx, hz);
      ro.max_evaluations = options.max_evaluations;
      if ((ro.lower.array() < ro.upper.array()).all()) {
        if (progress)
          progress(fmt::format("{}: refining from E = [{}, {}, {}]", name, best_E.x(), best_E.y(),
                               best_E.z()));
        opt.lower = ro.lower;
        opt.upper = ro.upper;
        opt.refinement = RefineTrackingPoint(problem, best_E, ro);
        opt.refined = true;
        best_E = opt.refinement.best.E;
      }
    }
    if (progress) progress(fmt::format("{}: stencil check, h = {} m", name, options.stencil_step));
    opt.stencil = CheckStencil(problem, best_E, options.stencil_step, Vector2(*x_min, *z_min),
                               Vector2(*x_max, *z_max));
    opt.local_optimum =
        opt.stencil.IsLocalOptimum(options.stencil_tolerance * std::abs(opt.best().cost));
  }
  return optima;
}

namespace {

using Json = nlohmann::ordered_json;

Json ScoreJson(const TrackingPointScore& s) {
  Json j;
  j["E"] = {s.E.x(), s.E.y(), s.E.z()};
  j["status"] = s.forbidden ? "forbidden" : (s.finished ? "finished" : "failed");
  if (!s.finished) {
    j["message"] = s.message;
    return j;
  }
  const Metrics& m = s.metrics;
  j["cost"] = s.cost;
  j["peak_position_mm"] = 1e3 * std::max({m.max_abs_e_x_m, m.max_abs_e_y_m, m.max_abs_e_z_m});
  j["rms_position_mm"] = 1e3 * std::sqrt(m.rms_e_x_m * m.rms_e_x_m + m.rms_e_y_m * m.rms_e_y_m +
                                         m.rms_e_z_m * m.rms_e_z_m);
  j["peak_roll_deg"] = m.max_abs_phi_deg;
  j["peak_yaw_error_deg"] = m.max_abs_e_psi_deg;
  j["peak_thrust_N"] = m.max_thruster_force_N;
  j["effort_kN2s"] = 1e-3 * m.thrust_effort_N2s;
  return j;
}

}  // namespace

std::string TrackingPointOptimumJson(const std::vector<TrackingPointOptimum>& optima,
                                     const TrackingPointStudyOptions& options) {
  Json j;
  Json w;
  for (const WeightField& f : kWeightFields) w[f.name] = options.weights.*f.member;
  j["weights"] = w;
  j["stencil"] = {{"h_m", options.stencil_step}, {"tolerance", options.stencil_tolerance}};
  j["table1_E"] = {kTable1TrackingPoint.x(), kTable1TrackingPoint.y(), kTable1TrackingPoint.z()};
  Json sol = Json::object();
  for (const TrackingPointOptimum& o : optima) {
    Json s;
    s["points"] = o.points;
    s["finished"] = o.finished;
    s["failed"] = o.failed;
    s["forbidden"] = o.forbidden;
    s["table1"] = ScoreJson(o.table1);
    if (o.has_grid_best) {
      s["grid_best"] = ScoreJson(o.grid_best);
      s["grid_best"]["run"] = o.grid_best_run;
      s["best"] = ScoreJson(o.best());
      s["refined"] = o.refined;
      if (o.refined) {
        s["bounds"] = {{"x_E", {o.lower.x(), o.upper.x()}}, {"z_E", {o.lower.y(), o.upper.y()}}};
        s["evaluations"] = o.refinement.evaluations;
        s["result"] = o.refinement.result;
      }
      Json st;
      st["best_improvement"] = o.stencil.best_improvement;
      st["tolerance"] = options.stencil_tolerance * std::abs(o.best().cost);
      st["local_optimum"] = o.local_optimum;
      st["outside_grid"] = o.stencil.outside;  // neighbours beyond the grid's box, left out
      Json n = Json::array();
      for (const TrackingPointScore& x : o.stencil.neighbours) n.push_back(ScoreJson(x));
      st["neighbours"] = n;
      s["stencil"] = st;
    }
    sol[o.solution] = s;
  }
  j["solutions"] = sol;
  return j.dump(2) + "\n";
}

std::string TrackingPointOptimumMarkdown(const std::vector<TrackingPointOptimum>& optima,
                                         const TrackingPointStudyOptions& options) {
  std::string md = "# The best tracking point\n\nJ = ";
  for (const WeightField& f : kWeightFields) {
    md += fmt::format("{}{} x {}", f.name == kWeightFields[0].name ? "" : " + ",
                      options.weights.*f.member, f.name);
  }
  md += fmt::format(
      " (peak and RMS position error of E [mm], peak roll and yaw error [deg], peak thrust "
      "[N], thrust effort [kN^2 s]). Local optimum: no point of the stencil of step h = {} m "
      "better by more than {} % of J.\n\n",
      options.stencil_step, 100.0 * options.stencil_tolerance);
  md +=
      "| solution | E | J | peak e [mm] | RMS e [mm] | roll [deg] | yaw err [deg] | thrust [N] "
      "| effort [kN^2 s] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const TrackingPointOptimum& o : optima) {
    const auto row = [&](const char* what, const TrackingPointScore& s) {
      const Json j = ScoreJson(s);
      std::string r = fmt::format("| {} {} | [{:.4g}, {:.4g}, {:.4g}] ", o.solution, what, s.E.x(),
                                  s.E.y(), s.E.z());
      if (!s.finished) return r + "| " + j["status"].get<std::string>() + " | | | | | | |\n";
      return r + fmt::format("| {:.3f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n",
                             s.cost, j["peak_position_mm"].get<double>(),
                             j["rms_position_mm"].get<double>(), j["peak_roll_deg"].get<double>(),
                             j["peak_yaw_error_deg"].get<double>(),
                             j["peak_thrust_N"].get<double>(), j["effort_kN2s"].get<double>());
    };
    md += row("Table 1", o.table1);
    if (!o.has_grid_best) continue;
    md += row("grid best", o.grid_best);
    if (o.refined) md += row("refined", o.refinement.best);
  }
  md += "\n";
  for (const TrackingPointOptimum& o : optima) {
    md += fmt::format(
        "- {}: {} grid points, {} finished, {} failed, {} forbidden by a design "
        "rule (not simulated)",
        o.solution.empty() ? "grid" : o.solution, o.points, o.finished, o.failed, o.forbidden);
    if (o.has_grid_best) {
      if (o.refined) {
        md += fmt::format("; NLopt Subplex: {} runs, {}", o.refinement.evaluations,
                          o.refinement.result);
      }
      md += fmt::format(
          "; stencil: best neighbour better by {:.4g} ({}{})", o.stencil.best_improvement,
          o.local_optimum ? "a local optimum" : "NOT a local optimum",
          o.stencil.outside > 0
              ? fmt::format(" within the grid: {} neighbours outside left out", o.stencil.outside)
              : "");
    }
    md += "\n";
  }
  return md;
}

}  // namespace handy::io
