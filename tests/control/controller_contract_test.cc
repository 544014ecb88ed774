// The contract every controller kind keeps (the Controller interface, control/controller.h),
// checked for each kind in kControllerKinds:
//   - bad parameters are refused at construction with a ConfigError naming the field;
//   - Step never touches the heap, alone or inside the simulator, with and without saturation;
//   - on the nominal paper task (docs/conventions.md section 4) the run finishes and every
//     output is finite, tau = B u, and u stays within the thrusters' limits;
//   - Reset returns the controller to its freshly built behaviour, bit for bit, and Reset twice
//     equals Reset once.
// A new controller kind joins with one line in kControllerKinds (docs/testing.md, "The
// controller contract").
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "handy/common/error.h"
#include "handy/control/blend_controller.h"
#include "handy/control/handy_controller.h"
#include "handy/control/los_controller.h"
#include "handy/control/open_loop_controller.h"
#include "handy/control/sliding_mode_controller.h"
#include "handy/sim/simulator.h"
#include "testing/allocation_counter.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What a factory gets: the vehicle and the path of the task the reference moves on.
struct ControllerSetup {
  std::shared_ptr<const VehicleModel> model;
  std::shared_ptr<const Path> path;
};
using ControllerFactory = std::function<std::unique_ptr<Controller>(const ControllerSetup&)>;

/// A construction that must throw a ConfigError whose key names `field` (the key is `field` or
/// ends with "." + `field`: the io layer may prefix the section).
struct BadConstruction {
  std::string what;
  std::string field;
  std::function<void(const ControllerSetup&)> build;
};

struct ControllerKind {
  std::string name;  ///< test-name suffix: letters, digits, underscores
  ControllerFactory make;
  std::vector<BadConstruction> bad;
  /// The kind allocates forces by feedback (a tight thruster limit makes it saturate).
  bool feedback = true;
};

// --- The kinds ------------------------------------------------------------------------------

ControllerKind HandyKind(const char* name, const DofMask& freed) {
  const auto with = [freed](auto edit) {
    return [freed, edit](const ControllerSetup& s) {
      HandyControllerParams p = testing::PaperControllerParams(freed);
      edit(p);
      HandyController c(s.model, p);
    };
  };
  return {name,
          [freed](const ControllerSetup& s) {
            return std::make_unique<HandyController>(s.model,
                                                     testing::PaperControllerParams(freed));
          },
          {{"zero inner-loop gain", "K[2]", with([](HandyControllerParams& p) { p.K(2) = 0.0; })},
           {"negative outer-loop gain", "Kp[0]",
            with([](HandyControllerParams& p) { p.Kp(0) = -1.0; })},
           {"NaN integral gain", "Ki[1]", with([](HandyControllerParams& p) { p.Ki(1) = kNaN; })},
           {"E at the origin (rule 1)", "tracking_point",
            with([](HandyControllerParams& p) { p.tracking_point.setZero(); })}}};
}

/// H_p with a robust inner loop (control/inner_loop.h) or a bounded compensation
/// (guidance/kinematic_guidance.h): `edit` sets the variant, the bad constructions break it.
ControllerKind HandyVariantKind(const char* name,
                                std::function<void(HandyControllerParams&)> variant,
                                std::vector<std::pair<std::string, std::string>> bad_fields,
                                std::function<void(HandyControllerParams&, int)> breaker) {
  const auto params = [variant] {
    HandyControllerParams p = testing::PaperControllerParams(testing::RollCompensation());
    variant(p);
    return p;
  };
  ControllerKind kind{name,
                      [params](const ControllerSetup& s) {
                        return std::make_unique<HandyController>(s.model, params());
                      },
                      {}};
  for (size_t i = 0; i < bad_fields.size(); ++i) {
    kind.bad.push_back(
        {bad_fields[i].first, bad_fields[i].second, [params, breaker, i](const ControllerSetup& s) {
           HandyControllerParams p = params();
           breaker(p, static_cast<int>(i));
           HandyController c(s.model, p);
         }});
  }
  return kind;
}

ControllerKind SlidingModeKind() {
  return HandyVariantKind(
      "handy_roll_sliding_mode",
      [](HandyControllerParams& p) { p.inner_loop = InnerLoop::kSlidingMode; },
      {{"zero boundary layer", "boundary_layer[3]"}, {"negative gain", "gain[5]"}},
      [](HandyControllerParams& p, int i) {
        if (i == 0) p.sliding_mode.boundary_layer(3) = 0.0;
        if (i == 1) p.sliding_mode.gain(5) = -1.0;
      });
}

ControllerKind SuperTwistingKind() {
  return HandyVariantKind(
      "handy_roll_super_twisting",
      [](HandyControllerParams& p) { p.inner_loop = InnerLoop::kSuperTwisting; },
      {{"zero alpha", "alpha[0]"}, {"NaN epsilon", "epsilon[2]"}},
      [](HandyControllerParams& p, int i) {
        if (i == 0) p.super_twisting.alpha(0) = 0.0;
        if (i == 1) p.super_twisting.epsilon(2) = kNaN;
      });
}

ControllerKind BoundedKind() {
  return HandyVariantKind(
      "handy_roll_bounded",
      [](HandyControllerParams& p) {
        p.bounded.angle = 0.349;  // 20 deg
        p.bounded.correction_speed = 0.1;
      },
      {{"zero barrier rate", "barrier_rate"}, {"negative correction speed", "correction_speed"}},
      [](HandyControllerParams& p, int i) {
        if (i == 0) p.bounded.barrier_rate = 0.0;
        if (i == 1) p.bounded.correction_speed = -0.1;
      });
}

ControllerKind BlendKind(const char* name, BlendPolicy policy) {
  const auto with = [policy](auto edit) {
    return [policy, edit](const ControllerSetup& s) {
      BlendParams p;
      p.policy = policy;
      edit(p);
      BlendController c(s.model, HandyControllerParams{}, p);
    };
  };
  return {name,
          [policy](const ControllerSetup& s) {
            BlendParams p;
            p.policy = policy;
            return std::make_unique<BlendController>(s.model, HandyControllerParams{}, p);
          },
          {{"weight above 1", "weight", with([](BlendParams& p) { p.weight = 1.5; })},
           {"zero weight rate", "weight_rate", with([](BlendParams& p) { p.weight_rate = 0.0; })},
           {"one solution twice", "second", with([](BlendParams& p) { p.second = p.first; })}}};
}

ControllerKind LosKind(const char* name, LosIntegral integral) {
  const auto with = [integral](auto edit) {
    return [integral, edit](const ControllerSetup& s) {
      LosParams p;
      p.guidance.integral = integral;
      edit(p);
      LosController c(s.model, s.path, p);
    };
  };
  return {
      name,
      [integral](const ControllerSetup& s) {
        LosParams p;
        p.guidance.integral = integral;
        return std::make_unique<LosController>(s.model, s.path, p);
      },
      {{"negative yaw damping", "yaw_damping", with([](LosParams& p) { p.yaw_damping = -1.0; })},
       {"zero lookahead", "lookahead", with([](LosParams& p) { p.guidance.lookahead = 0.0; })},
       {"NaN surge integral", "surge_integral",
        with([](LosParams& p) { p.surge_integral = kNaN; })},
       {"min speed above max speed", "min_speed",
        with([](LosParams& p) { p.guidance.min_speed = 0.5; })},
       {"a vehicle without T1", "thrusters", [integral](const ControllerSetup& s) {
          VehicleParams vp = s.model->params();
          vp.thrusters.erase(vp.thrusters.begin());
          LosParams p;
          p.guidance.integral = integral;
          LosController c(std::make_shared<const VehicleModel>(vp), s.path, p);
        }}}};
}

ControllerKind SmcKind() {
  const auto with = [](auto edit) {
    return [edit](const ControllerSetup& s) {
      SmcParams p;
      edit(p);
      SlidingModeController c(s.model, p);
    };
  };
  return {"smc",
          [](const ControllerSetup& s) {
            return std::make_unique<SlidingModeController>(s.model, SmcParams{});
          },
          {{"zero boundary layer", "boundary_layer.roll",
            with([](SmcParams& p) { p.boundary_layer(2) = 0.0; })},
           {"negative reaching gain", "reaching_gain.surge",
            with([](SmcParams& p) { p.reaching_gain(0) = -0.1; })},
           {"NaN tracking point", "tracking_point[0]",
            with([](SmcParams& p) { p.tracking_point.x() = kNaN; })},
           {"a vehicle without T4", "thrusters", [](const ControllerSetup& s) {
              VehicleParams vp = s.model->params();
              vp.thrusters.pop_back();
              SlidingModeController c(std::make_shared<const VehicleModel>(vp), SmcParams{});
            }}}};
}

ThrustVector Forces(std::initializer_list<double> f) {
  ThrustVector u(static_cast<Eigen::Index>(f.size()));
  Eigen::Index i = 0;
  for (double v : f) u(i++) = v;
  return u;
}

ControllerKind OpenLoopKind() {
  // Steps that push, turn and dive, within the +-2 N of the limited variant below.
  const auto steps = [] {
    return std::vector<ThrustStep>{{0.0, Forces({1, 1, 0, 0})},
                                   {20.0, Forces({1.5, 0.5, 1, 1})},
                                   {45.0, Forces({0.5, 1.5, -1, 2})}};
  };
  return {"open_loop",
          [steps](const ControllerSetup& s) {
            return std::make_unique<OpenLoopController>(s.model->params().thrusters, steps());
          },
          {{"three forces for four thrusters", "forces",
            [](const ControllerSetup& s) {
              OpenLoopController c(s.model->params().thrusters, Forces({1, 2, 3}));
            }},
           {"a NaN force", "forces[1]",
            [](const ControllerSetup& s) {
              OpenLoopController c(s.model->params().thrusters, Forces({0, kNaN, 0, 0}));
            }},
           {"step times not increasing", "steps[1].t",
            [](const ControllerSetup& s) {
              OpenLoopController c(s.model->params().thrusters,
                                   std::vector<ThrustStep>{{2.0, Forces({0, 0, 0, 0})},
                                                           {1.0, Forces({0, 0, 0, 0})}});
            }}},
          /*feedback=*/false};
}

// Every controller kind, one line each: a new kind joins the contract here.
const ControllerKind kControllerKinds[] = {
    HandyKind("handy_roll", testing::RollCompensation()),  // H_p (paper eq. 22)
    HandyKind("handy_yaw", testing::YawCompensation()),    // H_r
    SlidingModeKind(),                                     // H_p, robust inner loops
    SuperTwistingKind(),
    BoundedKind(),                                        // H_p, bounded compensation
    BlendKind("blend_constant", BlendPolicy::kConstant),  // H_p and H_r blended
    BlendKind("blend_balance", BlendPolicy::kBalance),
    LosKind("los", LosIntegral::kNone),
    LosKind("ilos", LosIntegral::kIntegral),
    LosKind("alos", LosIntegral::kAdaptive),
    SmcKind(),
    OpenLoopKind(),
};

// --- The contract ---------------------------------------------------------------------------

/// RSM with every thruster limited to +-`limit` N (Table 1 gives no limits).
std::shared_ptr<const VehicleModel> LimitedRsm(double limit) {
  VehicleParams p = testing::RsmParams();
  for (Thruster& t : p.thrusters) {
    t.min_force = -limit;
    t.max_force = limit;
  }
  return std::make_shared<const VehicleModel>(p);
}

class ControllerContract : public ::testing::TestWithParam<ControllerKind> {
 protected:
  static const PathTrajectory& Scan() {
    static const auto scan = testing::PaperScan();
    return *scan;
  }
  static ControllerSetup Setup(std::shared_ptr<const VehicleModel> model) {
    return {std::move(model), std::make_shared<const Path>(Scan().path())};
  }
  /// The paper's start with E 5 cm to starboard (so that every loop has an error to correct).
  static SimulationConfig Start(double duration) {
    SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.05, 2.0));
    sc.duration = duration;
    return sc;
  }
};

bool KeyNames(const std::string& key, const std::string& field) {
  return key == field || (key.size() > field.size() &&
                          key.compare(key.size() - field.size(), field.size(), field) == 0 &&
                          key[key.size() - field.size() - 1] == '.');
}

TEST_P(ControllerContract, BadParametersAreRefusedNamingTheField) {
  const ControllerKind& kind = GetParam();
  const ControllerSetup setup = Setup(testing::RsmModel());
  ASSERT_NO_THROW(kind.make(setup)) << "the nominal parameters must build";
  ASSERT_FALSE(kind.bad.empty()) << "a kind lists at least one bad construction";
  for (const BadConstruction& b : kind.bad) {
    SCOPED_TRACE(b.what);
    try {
      b.build(setup);
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_TRUE(KeyNames(e.key(), b.field)) << "key '" << e.key() << "', expected " << b.field;
      EXPECT_FALSE(e.message().empty());
    }
  }
}

TEST_P(ControllerContract, NameAndTrackingPoint) {
  const auto c = GetParam().make(Setup(testing::RsmModel()));
  EXPECT_FALSE(c->name().empty());
  EXPECT_TRUE(c->tracking_point().allFinite());
}

/// Every output of every applied step finite, tau = B u, u within the limits.
void ExpectSaneOutputs(const std::vector<Sample>& log, const VehicleModel& model) {
  const ThrustAllocator limits(model.params().thrusters);
  for (size_t k = 0; k < log.size(); ++k) {
    const ControlOutput& c = log[k].control;
    ASSERT_EQ(c.u.size(), model.num_thrusters()) << "t = " << log[k].t;
    ASSERT_TRUE(c.u.allFinite() && c.tau.allFinite() && c.tau_c.allFinite() && c.nu_c.allFinite() &&
                c.nu_c_dot.allFinite())
        << "t = " << log[k].t;
    ASSERT_LT((c.tau - model.B() * c.u).norm(), 1e-9 * (1.0 + c.u.norm())) << "t = " << log[k].t;
    ASSERT_TRUE((c.u.array() <= limits.max_force().array()).all() &&
                (c.u.array() >= limits.min_force().array()).all())
        << "t = " << log[k].t << ": u = " << c.u.transpose();
  }
}

TEST_P(ControllerContract, NominalTaskFinishesWithFiniteOutput) {
  const ControllerKind& kind = GetParam();
  const auto model = testing::RsmModel();
  const auto c = kind.make(Setup(model));
  const testing::ClosedLoopRun run =
      testing::RunClosedLoop(*model, *c, Scan(), testing::PaperStart());
  ASSERT_EQ(run.status, SimulationStatus::kFinished) << run.message;
  ASSERT_EQ(run.log.size(), 15771u);
  ExpectSaneOutputs(run.log, *model);
  if (kind.feedback) {
    // A feedback controller brings E to the reference: within 10 cm over the whole task (the
    // measured peaks are 4-12 mm, README "Results").
    EXPECT_LT(testing::PeakError(run.log, 0), 0.10);
    EXPECT_LT(testing::PeakError(run.log, 1), 0.10);
    EXPECT_LT(testing::PeakError(run.log, 2), 0.10);
  }
}

TEST_P(ControllerContract, LimitedThrustersStayWithinTheirLimits) {
  const ControllerKind& kind = GetParam();
  const auto model = LimitedRsm(2.0);
  const auto c = kind.make(Setup(model));
  const testing::ClosedLoopRun run = testing::RunClosedLoop(*model, *c, Scan(), Start(60.0));
  ASSERT_EQ(run.status, SimulationStatus::kFinished) << run.message;
  ExpectSaneOutputs(run.log, *model);
  int saturated = 0;
  for (const Sample& s : run.log) saturated += s.control.saturated ? 1 : 0;
  if (kind.feedback) {
    EXPECT_GT(saturated, 0) << "the saturated path was not exercised";
  }
}

/// Feeds the recorded inputs of `log` to `c` and expects the recorded outputs bit for bit.
void ExpectReplayEqual(Controller& c, const std::vector<Sample>& log, double dt, const char* what) {
  for (size_t k = 0; k < log.size(); ++k) {
    ControlInput in;
    in.t = log[k].t;
    in.eta = log[k].eta;
    in.nu = log[k].nu;
    in.ref = log[k].ref;
    ControlOutput out;
    c.Step(in, dt, &out);
    const ControlOutput& r = log[k].control;
    ASSERT_TRUE((out.u.array() == r.u.array()).all() && out.tau == r.tau && out.tau_c == r.tau_c &&
                out.nu_c == r.nu_c && out.nu_c_dot == r.nu_c_dot && out.saturated == r.saturated)
        << what << ": differs at t = " << in.t << "\nu " << out.u.transpose() << "\nrecorded "
        << r.u.transpose();
  }
}

TEST_P(ControllerContract, ResetGivesTheFreshControllerBitForBit) {
  const ControllerKind& kind = GetParam();
  for (const double limit : {std::numeric_limits<double>::infinity(), 2.0}) {
    SCOPED_TRACE(limit);
    const auto model = std::isfinite(limit) ? LimitedRsm(limit) : testing::RsmModel();
    // A fresh controller's closed loop over the first junction (t = 40 s) records the inputs
    // and outputs; the same controller, now carrying 50 s of integral state, is reset and
    // replayed, then reset twice and replayed again.
    const auto c = kind.make(Setup(model));
    const SimulationConfig sc = Start(50.0);
    Simulator sim(*model, *c, Scan(), sc);
    std::vector<Sample> log;
    log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
    Sample s;
    for (long k = 0; k < sim.num_steps(); ++k) {
      ASSERT_EQ(sim.Step(&s),
                k + 1 < sim.num_steps() ? SimulationStatus::kRunning : SimulationStatus::kFinished)
          << sim.message();
      log.push_back(s);
    }
    c->Reset();
    ExpectReplayEqual(*c, log, sc.dt, "after one Reset");
    c->Reset();
    c->Reset();
    ExpectReplayEqual(*c, log, sc.dt, "after two Resets");
  }
}

TEST_P(ControllerContract, StepNeverAllocates) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  const ControllerKind& kind = GetParam();
  for (const double limit : {std::numeric_limits<double>::infinity(), 2.0}) {
    SCOPED_TRACE(limit);
    const auto model = std::isfinite(limit) ? LimitedRsm(limit) : testing::RsmModel();
    const auto c = kind.make(Setup(model));
    SimulationConfig sc = Start(60.0);
    sc.current_ned = Vector3(0.035, 0.035, 0.0);  // the integral and current paths too
    Simulator sim(*model, *c, Scan(), sc);
    Sample s;
    for (int k = 0; k < 3900; ++k) {  // to just before the first junction (40 s)
      ASSERT_EQ(sim.Step(&s), SimulationStatus::kRunning) << sim.message();
    }
    int saturated = 0;
    SimulationStatus status = SimulationStatus::kRunning;
    // 2000 steps inside the simulator, through the junction ...
    const long in_simulator = testing::CountAllocations([&] {
      for (int k = 0; k < 2000 && status == SimulationStatus::kRunning; ++k) {
        status = sim.Step(&s);
        saturated += s.control.saturated ? 1 : 0;
      }
    });
    EXPECT_EQ(status, SimulationStatus::kRunning) << sim.message();
    EXPECT_EQ(in_simulator, 0);
    // ... and the controller on its own, with a null and a given trig.
    ControlInput in;
    in.t = s.t;
    in.eta = s.eta;
    in.nu = s.nu;
    in.ref = s.ref;
    const EulerTrig trig(s.eta.tail<3>());
    ControlOutput out;
    const long alone = testing::CountAllocations([&] {
      for (int k = 0; k < 100; ++k) {
        in.trig = k % 2 ? &trig : nullptr;
        c->Step(in, 0.01, &out);
        saturated += out.saturated ? 1 : 0;
      }
    });
    EXPECT_EQ(alone, 0);
    if (kind.feedback && std::isfinite(limit)) {
      EXPECT_GT(saturated, 0) << "the saturated path was not exercised";
    }
  }
}

// Keeps the positive control's allocation observable (not elided by the optimiser).
void* volatile g_sink = nullptr;

TEST(ControllerContractCounter, SeesAnAllocation) {
  HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER();
  const long n = testing::CountAllocations([] {
    auto* v = new std::vector<double>(100, 1.0);
    g_sink = v;
    delete v;
  });
  EXPECT_GE(n, 4);  // new + storage + storage free + delete
}

INSTANTIATE_TEST_SUITE_P(Kinds, ControllerContract, ::testing::ValuesIn(kControllerKinds),
                         [](const auto& kind) { return kind.param.name; });

}  // namespace
}  // namespace handy
