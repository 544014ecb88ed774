#!/usr/bin/python3
"""Deliberate small faults in the core, each of which the test suite must catch.

usage: /usr/bin/python3 scripts/fault_check.py [--only TEXT ...] [--list] [--scratch DIR]
                                                [--jobs N] [--table FILE]

Each fault of FAULTS is one exact edit of one source file (a sign, a weight, a mask, a
condition, an off-by-one). The script copies the working tree (tracked and untracked files, not
the ignored ones) into a scratch folder, builds the C++ tests there once, checks that they pass,
then for each fault: applies the edit to the scratch copy (never to the working tree), rebuilds
the test executables (only what the edit touches is recompiled: the scratch build folder and
ccache are reused from one fault and one run to the next), runs them, records which fail, and
puts the file back. It prints a markdown table of the tests that catch each fault and the time
taken, and exits 1 when a fault passes every test (a gap in the tests), 2 when a fault's text is
not found exactly once (the list is stale: update the fault with the code).

Add a fault for new code by appending a Fault(...) to FAULTS: the file, the exact text (it must
occur once in that file), its faulty replacement, and optionally the test executables to run
(default: every C++ test outside tests/app and tests/io). docs/testing.md has the last table.
Run it by hand (it takes about an hour on 2 cores); `--list` only checks that every fault's text
is found, in a second.
"""

import argparse
import concurrent.futures
import dataclasses
import filecmp
import os
import re
import shutil
import subprocess
import sys
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


@dataclasses.dataclass(frozen=True)
class Fault:
    name: str              # what is wrong, in a few words (the table's row)
    path: str              # file, relative to the repository
    find: str              # exact text; must occur exactly once in the file
    replace: str           # the faulty text
    tests: tuple = ()      # test executables to run (empty: DEFAULT_TESTS)


FAULTS = [
    # --- kinematics (header-only: every object that includes it is rebuilt, the slowest) ------
    Fault("J1 (eq. 2b): one sign of the ZYX rotation", "include/handy/kinematics/kinematics.h",
          "return Matrix3FromRows(c.cpsi * c.cth, -c.spsi * c.cphi + c.cpsi * c.sth * c.sphi,",
          "return Matrix3FromRows(c.cpsi * c.cth, c.spsi * c.cphi + c.cpsi * c.sth * c.sphi,"),
    # --- model -------------------------------------------------------------------------------
    Fault("M_RB: sign of m S(r_G)", "src/model/vehicle_model.cc",
          "M.bottomLeftCorner<3, 3>() = mass * S;", "M.bottomLeftCorner<3, 3>() = -mass * S;"),
    Fault("M_RB: parallel-axis term dropped", "src/model/vehicle_model.cc",
          "M.bottomRightCorner<3, 3>() = inertia_G - mass * S * S;",
          "M.bottomRightCorner<3, 3>() = inertia_G;"),
    Fault("current: sign of the body-rotation term", "src/model/vehicle_model.cc",
          "nu_c_dot.head<3>() = -nu.tail<3>().cross(vc_body);\n  return M_inv_ * (tau - "
          "CoriolisRigidBody(nu) - CoriolisAddedMass(nu_r) - Damping(nu_r) - g +\n"
          "                   M_A_ * nu_c_dot);\n}\n\nVector6 VehicleModel::AccelerationFrom",
          "nu_c_dot.head<3>() = nu.tail<3>().cross(vc_body);\n  return M_inv_ * (tau - "
          "CoriolisRigidBody(nu) - CoriolisAddedMass(nu_r) - Damping(nu_r) - g +\n"
          "                   M_A_ * nu_c_dot);\n}\n\nVector6 VehicleModel::AccelerationFrom"),
    Fault("current: rigid-body Coriolis on nu_r", "src/model/vehicle_model.cc",
          "CoriolisRigidBody(nu) - CoriolisAddedMass(nu_r) - Damping(nu_r) - g +\n"
          "                   M_A_ * nu_c_dot);\n}\n\nVector6 VehicleModel::AccelerationFrom",
          "CoriolisRigidBody(nu_r) - CoriolisAddedMass(nu_r) - Damping(nu_r) - g +\n"
          "                   M_A_ * nu_c_dot);\n}\n\nVector6 VehicleModel::AccelerationFrom"),
    Fault("Munk moment not dropped when asked", "src/model/vehicle_model.cc",
          "f.tail<3>() -= nu.head<3>().cross(ab.head<3>());",
          "f.tail<3>() += 0.0 * nu.head<3>().cross(ab.head<3>());"),
    Fault("g(eta): net weight W - B flipped", "src/model/vehicle_model.cc",
          "net_weight_ = params_.weight - params_.buoyancy;",
          "net_weight_ = params_.buoyancy - params_.weight;"),
    Fault("g(eta): restoring moment from r_B dropped", "src/model/vehicle_model.cc",
          "restoring_moment_ = params_.weight * params_.r_G - params_.buoyancy * params_.r_B;",
          "restoring_moment_ = params_.weight * params_.r_G;"),
    Fault("stability: Munk coefficient at the wrong speed", "src/model/stability.cc",
          "s.munk_coefficient = s.at_rest - Stiffness(model, axis, 1.0);",
          "s.munk_coefficient = s.at_rest - Stiffness(model, axis, 0.5);"),
    # --- actuation ---------------------------------------------------------------------------
    Fault("B: moment column r x d reversed", "src/actuation/thrusters.cc",
          "B.col(static_cast<Eigen::Index>(k)) << d, thrusters[k].position.cross(d);",
          "B.col(static_cast<Eigen::Index>(k)) << d, d.cross(thrusters[k].position);"),
    Fault("B+: rank tolerance too coarse", "src/actuation/thrusters.cc",
          "const double tol = 1e-12 * std::max(1.0, lambda.cwiseAbs().maxCoeff());",
          "const double tol = 1e-1 * std::max(1.0, lambda.cwiseAbs().maxCoeff());"),
    Fault("allocation: a single redistribution pass", "src/actuation/allocator.cc",
          "for (Eigen::Index iteration = 0; iteration < 3 * n + 3; ++iteration) {",
          "for (Eigen::Index iteration = 0; iteration < 1; ++iteration) {"),
    Fault("allocation: held thrusters never released", "src/actuation/allocator.cc",
          "      if (release < 0) return;", "      if (release < 0 || true) return;"),
    Fault("allocation: saturation never flagged", "src/actuation/allocator.cc",
          "  SolveWithinLimits(tau, u);\n  return true;",
          "  SolveWithinLimits(tau, u);\n  return false;"),
    Fault("allocation: lower limit ignored", "src/actuation/allocator.cc",
          "hold(k) = x(k) > max_(k) ? kAtMax : (x(k) < min_(k) ? kAtMin : kFree);",
          "hold(k) = x(k) > max_(k) ? kAtMax : kFree;"),
    # --- trajectory --------------------------------------------------------------------------
    Fault("reference: centripetal term's sign", "src/trajectory/trajectory.cc",
          "r.eta_ddot << sdd * c - k2 * sn, sdd * sn + k2 * c,",
          "r.eta_ddot << sdd * c + k2 * sn, sdd * sn + k2 * c,"),
    Fault("path projection: cross-track sign", "src/trajectory/trajectory.cc",
          "r.cross_track = -diff.x() * std::sin(pp.heading) + diff.y() * std::cos(pp.heading);",
          "r.cross_track = diff.x() * std::sin(pp.heading) + diff.y() * std::cos(pp.heading);"),
    # --- guidance ----------------------------------------------------------------------------
    Fault("Algorithm 1: rotation loop stops before yaw (off by one)", "src/guidance/handy_matrix.cc",
          "for (int i = 3; i < 6; ++i) {     // rotations (1-based 4..6)",
          "for (int i = 3; i < 5; ++i) {     // rotations (1-based 4..6)"),
    Fault("Algorithm 1: Sigma transposed", "src/guidance/handy_matrix.cc",
          "H(i, j) = Sigma(i - 3, j);", "H(i, j) = Sigma(j, i - 3);"),
    Fault("rule 1: E at the origin accepted", "src/guidance/handy_matrix.cc",
          "  if (E.isZero(0.0)) {", "  if (false) {"),
    Fault("h_E: freed rotations not removed", "src/guidance/handy_matrix.cc",
          "(On(task, i) || On(h_OB, i)) && !On(freed, i) ? 1.0 : 0.0;",
          "(On(task, i) || On(h_OB, i)) ? 1.0 : 0.0;"),
    Fault("eq. (14b): error not masked by h_E", "src/guidance/kinematic_guidance.cc",
          "  e = m.cwiseProduct(e);\n", "\n"),
    Fault("eq. (14b): integral gain on e instead of chi", "src/guidance/kinematic_guidance.cc",
          "ref.eta_dot + Kp_.cwiseProduct(e) + Ki_.cwiseProduct(chi)",
          "ref.eta_dot + Kp_.cwiseProduct(e) + Ki_.cwiseProduct(e)"),
    Fault("nu_c_dot: d(J1^T)/dt sign", "src/guidance/kinematic_guidance.cc",
          "d.head<3>() = -w.cross(R.transpose() * xi.head<3>())",
          "d.head<3>() = w.cross(R.transpose() * xi.head<3>())"),
    Fault("nu_c_dot: lever arm of E dropped from eta_E_dot", "src/guidance/kinematic_guidance.cc",
          "eta_E_dot.head<3>() = R * (nu.head<3>() + w.cross(E_));",
          "eta_E_dot.head<3>() = R * nu.head<3>();"),
    Fault("LOS: sign of the lookahead angle", "src/guidance/los_guidance.cc",
          "      chi_r = std::atan(-e / D);  // LOSchi.m", "      chi_r = std::atan(e / D);  // LOSchi.m"),
    Fault("LOS: yaw-rate feed-forward sign", "src/guidance/los_guidance.cc",
          "      chi_r_dot = -D * e_dot / (D * D + e * e);\n      break;",
          "      chi_r_dot = D * e_dot / (D * D + e * e);\n      break;"),
    Fault("ILOS: integral term dropped from the yaw rate", "src/guidance/los_guidance.cc",
          "chi_r_dot = -D * (e_dot + P.ilos_gain * y_int_dot) / (D * D + ei * ei);",
          "chi_r_dot = -D * e_dot / (D * D + ei * ei);"),
    Fault("ALOS: beta_hat_dot left out of r_d", "src/guidance/los_guidance.cc",
          "out->r_d = chi_p_dot + chi_r_dot - beta_hat_dot;",
          "out->r_d = chi_p_dot + chi_r_dot;"),
    # --- control -----------------------------------------------------------------------------
    Fault("eq. (12): inner-loop gain's sign", "src/control/handy_controller.cc",
          "model.M() * (nu_c_dot + K.cwiseProduct(nu_c - nu))",
          "model.M() * (nu_c_dot + K.cwiseProduct(nu - nu_c))"),
    Fault("eq. (12): restoring forces not cancelled", "src/control/handy_controller.cc",
          "model.Damping(nu) + model.Restoring(c);", "model.Damping(nu);"),
    Fault("anti-windup: integral runs while saturated", "src/control/handy_controller.cc",
          "if (!out->saturated) Advance(law, dt);  // frozen while saturated",
          "Advance(law, dt);  // frozen while saturated"),
    Fault("LOS Reset leaves the heave integral", "src/control/los_controller.cc",
          "surge_int_ = heave_int_ = 0.0;", "surge_int_ = 0.0;"),
    Fault("LOS inner loop: roll damping's sign", "src/control/los_controller.cc",
          "2.0 * P.roll_damping * P.roll_bandwidth * in.nu(3);",
          "-2.0 * P.roll_damping * P.roll_bandwidth * in.nu(3);"),
    Fault("LOS: integrals run while saturated", "src/control/los_controller.cc",
          "  if (out->saturated) return;  // conditional integration (anti-windup, baselines.md",
          "  if (false) return;  // conditional integration (anti-windup, baselines.md"),
    Fault("SMC: yaw surface's lateral weight on e_z", "src/control/sliding_mode_controller.cc",
          "yaw_.c_psi * e_psi + c_v * e_dot.y() + c_y * f_y + c_I * I(3);",
          "yaw_.c_psi * e_psi + c_v * e_dot.z() + c_y * f_y + c_I * I(3);"),
    Fault("SMC: pole placement's c_I off by U", "src/control/sliding_mode_controller.cc",
          "s.c_I = a * omega * omega * omega / U;", "s.c_I = a * omega * omega * omega;"),
    Fault("open loop: a step applied before its time", "src/control/open_loop_controller.cc",
          "[](double t, const ThrustStep& s) { return t < s.t; });",
          "[](double t, const ThrustStep& s) { return t + 0.02 < s.t; });"),
    # --- sim ---------------------------------------------------------------------------------
    Fault("RK4: weights 1-2-2-1 changed", "src/sim/plant_step.cc",
          "return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);",
          "return x + (h / 6.0) * (k1 + 2.0 * k2 + k3 + 2.0 * k4);"),
    Fault("RK4: last stage at half a step", "src/sim/plant_step.cc",
          "x + h * k3, ShiftedEulerTrig(c, angles, h * k3.segment<3>(3))",
          "x + (0.5 * h) * k3, ShiftedEulerTrig(c, angles, (0.5 * h) * k3.segment<3>(3))"),
    Fault("simulator: one step too few", "src/sim/simulator.cc",
          "num_steps_ = static_cast<long>(steps);", "num_steps_ = static_cast<long>(steps) - 1;"),
    Fault("simulator: pitch limit not checked", "src/sim/simulator.cc",
          "if (check_pitch_ && std::abs(x(4)) > config_.max_pitch) {",
          "if (check_pitch_ && std::abs(x(4)) > 10.0) {"),
    Fault("metrics: the final state's control counted", "src/sim/metrics.cc",
          "if (pending_ && last == LastSample::kApplied) {",
          "if (pending_) {"),
    Fault("metrics: a failed run's last step left out", "src/sim/metrics.cc",
          "if (pending_ && last == LastSample::kApplied) {",
          "if (false) {"),
    Fault("simulator: a NaN thrust written to the log", "src/sim/simulator.cc",
          "st == SimulationStatus::kFinished || IsFinite(s))) {",
          "st == SimulationStatus::kFinished || true)) {"),
    Fault("metrics: RMS over n - 1 samples", "src/sim/metrics.cc",
          "(sum_sq_ / static_cast<double>(counted_)).cwiseSqrt()",
          "(sum_sq_ / static_cast<double>(counted_ - 1)).cwiseSqrt()"),
    # --- added with the code since the first list: the quaternion plant, the sensors, the
    # thruster dynamics, the reconfiguring controller ------------------------------------------
    Fault("quaternion RK4: weights 1-2-2-1 changed", "src/sim/plant_step.cc",
          "Vector13 next = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);",
          "Vector13 next = x + (h / 6.0) * (k1 + 2.0 * k2 + k3 + 2.0 * k4);"),
    Fault("quaternion plant: position rate R^T v", "src/sim/plant_step.cc",
          "dx.head<3>() = R * nu.head<3>();", "dx.head<3>() = R.transpose() * nu.head<3>();"),
    Fault("quaternion plant: current's body-rotation sign", "src/model/vehicle_model.cc",
          "const Vector3 vc_body = R.transpose() * current_ned;\n  Vector6 nu_r = nu;\n"
          "  nu_r.head<3>() -= vc_body;\n  Vector6 nu_c_dot = Vector6::Zero();\n"
          "  nu_c_dot.head<3>() = -nu.tail<3>()",
          "const Vector3 vc_body = R.transpose() * current_ned;\n  Vector6 nu_r = nu;\n"
          "  nu_r.head<3>() -= vc_body;\n  Vector6 nu_c_dot = Vector6::Zero();\n"
          "  nu_c_dot.head<3>() = nu.tail<3>()"),
    Fault("sensors: nu noise with eta's sigma", "src/sim/sensors.cc",
          "m.nu(nu_dof_[j]) += nu_sigma_[j] * normal_(generator_);",
          "m.nu(nu_dof_[j]) += eta_sigma_[j] * normal_(generator_);"),
    Fault("sensors: the delay line returns the newest", "src/sim/sensors.cc",
          "return taken_ <= config_.delay ? line_[0] : line_[head_];",
          "return taken_ <= config_.delay ? line_[0] : line_[head_ ? head_ - 1 : line_.size() - 1];"),
    Fault("sensors: Reset does not reseed", "src/sim/sensors.cc",
          "  generator_.seed(config_.seed);\n  normal_.reset();",
          "  if (taken_ == 0) generator_.seed(config_.seed);\n  normal_.reset();"),
    Fault("thruster lag: mid-step decay over the whole step", "src/actuation/thruster_dynamics.cc",
          "decay_mid_[k] = std::exp(-0.5 * h / t.time_constant);",
          "decay_mid_[k] = std::exp(-h / t.time_constant);"),
    Fault("thruster response: rate-limited phase too long", "src/actuation/thruster_dynamics.cc",
          "const double s1 = (std::abs(e0) - band) / R;", "const double s1 = std::abs(e0) / R;"),
    Fault("thruster dead band: negative commands zeroed",
          "include/handy/actuation/thruster_dynamics.h",
          "if (std::abs(u) < dead_band_[i]) return 0.0;", "if (u < dead_band_[i]) return 0.0;"),
    Fault("reconfiguration: stuck wrench not subtracted", "src/control/reconfiguring_controller.cc",
          "Allocate(law.tau_c - st.stuck_wrench, &u_r);", "Allocate(law.tau_c, &u_r);"),
    Fault("reconfiguration: switch at the fault, not when told",
          "src/control/reconfiguring_controller.cc",
          "in.t >= plan_[static_cast<size_t>(active_)].planned_at",
          "in.t >= plan_[static_cast<size_t>(active_)].fault_at"),
    Fault("reconfiguration: carried integral not masked by the new h_E",
          "src/control/reconfiguring_controller.cc",
          "                                .cwiseProduct(next.guidance().h_E()));", ");"),
    Fault("reconfiguration: transition offset's sign", "src/control/reconfiguring_controller.cc",
          "offset_(i) = last_u_(st.kept[i]) - u_r(i);", "offset_(i) = u_r(i) - last_u_(st.kept[i]);"),
    Fault("reconfiguration: integral runs while saturated",
          "src/control/reconfiguring_controller.cc",
          "if (!saturated) c.Advance(law, dt);", "c.Advance(law, dt);"),
    Fault("reconfiguration: the offset's clamp not flagged as saturation",
          "src/control/reconfiguring_controller.cc",
          "saturated = saturated || clamped != u;", "saturated = saturated || false;"),
    # the state derivative's plain-double path (StateDerivative, PlainForces): the step's own
    Fault("plain eq. (1): one sign of J1", "src/model/vehicle_model.cc",
          "-c.spsi * c.cphi + c.cpsi * c.sth * c.sphi,",
          "c.spsi * c.cphi + c.cpsi * c.sth * c.sphi,"),
    Fault("plain C(nu) nu: v x a dropped", "include/handy/model/vehicle_model.h",
          "for (int i = 0; i < 3; ++i) C[3 + i] = va[i] + wb[i];",
          "for (int i = 0; i < 3; ++i) C[3 + i] = 0.0 * va[i] + wb[i];"),
    Fault("plain D(nu) nu: quadratic term without |nu|", "include/handy/model/vehicle_model.h",
          "params_.quadratic_damping(i) * nu[i] * std::abs(nu[i]));",
          "params_.quadratic_damping(i) * nu[i] * nu[i]);"),
]


def default_tests(root):
    """{test executable: its tests/ folder} for every C++ test outside tests/app and tests/io
    (the CLI and file layers)."""
    names = {}
    for folder, _, files in os.walk(os.path.join(root, "tests")):
        rel = os.path.relpath(folder, os.path.join(root, "tests")).split(os.sep)[0]
        if rel in ("app", "io"):
            continue
        names.update({f[:-3]: rel for f in files if f.endswith("_test.cc")})
    return dict(sorted(names.items()))


def module_of(path):
    parts = path.split("/")
    return parts[1] if parts[0] == "src" else parts[2]


def ordered(tests, folders, module):
    """The fault's own module's tests first, then the whole-system and paper tests, then the rest
    (with --first, the first failing program ends the fault's run)."""
    rank = {"system": 1, "paper": 2, "control": 3}
    rank[module] = 0  # after the others: in a literal, a control fault's "control" would win
    return sorted(tests, key=lambda t: (rank.get(folders.get(t, ""), 4), t))


def source_files():
    out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=REPO,
                         check=True, capture_output=True).stdout.decode()
    return [p for p in out.split("\0") if p and os.path.isfile(os.path.join(REPO, p))]


def sync(scratch):
    """Copies the working tree into scratch, touching only the files that changed (so that the
    scratch build rebuilds only those), and removes files that are gone."""
    files = source_files()
    manifest = os.path.join(scratch, ".fault_check_files")
    old = set(open(manifest).read().split("\n")) if os.path.exists(manifest) else set()
    for rel in files:
        src, dst = os.path.join(REPO, rel), os.path.join(scratch, rel)
        if os.path.exists(dst) and filecmp.cmp(src, dst, shallow=False):
            continue
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        # Not copy2: a copy that kept the source's older time could be older than the objects
        # the scratch build made from the previous version (after a header fault's rebuild, for
        # one), and ninja would not rebuild them.
        shutil.copyfile(src, dst)
        shutil.copymode(src, dst)
    for rel in old - set(files):
        if rel and os.path.exists(os.path.join(scratch, rel)):
            os.remove(os.path.join(scratch, rel))
    with open(manifest, "w") as f:
        f.write("\n".join(files))


def check_texts(faults, root):
    """Names of the faults whose text does not occur exactly once."""
    stale = []
    for f in faults:
        path = os.path.join(root, f.path)
        count = open(path, encoding="utf-8").read().count(f.find) if os.path.exists(path) else 0
        if count != 1:
            stale.append(f"{f.name}: '{f.find}' occurs {count} times in {f.path}")
    return stale


def configure(scratch, build):
    if os.path.exists(os.path.join(build, "build.ninja")):
        return
    subprocess.run(["cmake", "-S", scratch, "-B", build, "-G", "Ninja",
                    "-DCMAKE_BUILD_TYPE=Release", "-DHANDY_ASSERTS=ON",
                    "-DHANDY_BUILD_PYTHON=OFF", "-DHANDY_BUILD_BENCHMARKS=OFF",
                    "-DPython3_EXECUTABLE=/usr/bin/python3"], check=True,
                   stdout=subprocess.DEVNULL)


def build_targets(build, targets, jobs):
    done = subprocess.run(["ninja", "-C", build, f"-j{jobs}", *targets], capture_output=True,
                          text=True)
    return done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]


FAILED = re.compile(r"^\[  FAILED  \] ([\w/.]+)", re.M)


def run_test(build, scratch, name, timeout=900):
    """(passed, failing test names) of one test executable, run from the source tree."""
    exe = os.path.join(build, "tests", name)
    try:
        done = subprocess.run([exe, "--gtest_brief=1"], cwd=scratch, capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return False, ["(timed out)"]
    if done.returncode == 0:
        return True, []
    names = sorted(set(n for n in FAILED.findall(done.stdout) if "." in n))
    return False, names or [f"(exit {done.returncode})"]


def run_tests(build, scratch, names, jobs, first=False):
    """{program: failing tests} of the programs that fail; with `first`, programs are built and
    run in order, `jobs` at a time, until one fails."""
    if not first:
        with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
            results = dict(zip(names, pool.map(lambda n: run_test(build, scratch, n), names)))
        return {n: r[1] for n, r in results.items() if not r[0]}
    for i in range(0, len(names), jobs):
        batch = names[i:i + jobs]
        ok, log = build_targets(build, batch, jobs)
        if not ok:
            return {"(build)": [log]}
        failed = run_tests(build, scratch, batch, jobs)
        if failed:
            return failed
    return {}


def describe(caught):
    parts = []
    for exe, tests in sorted(caught.items()):
        shown = ", ".join(t.split(".", 1)[-1] if "." in t else t for t in tests[:2])
        more = f" +{len(tests) - 2}" if len(tests) > 2 else ""
        parts.append(f"`{exe}` ({shown}{more})")
    return "; ".join(parts)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", action="append",
                        help="run the faults whose name contains this text (repeatable: any of "
                             "them)")
    parser.add_argument("--list", action="store_true",
                        help="check that every fault's text is found, list the faults, exit")
    parser.add_argument("--scratch", default=os.path.join(REPO, "build-fault-check"),
                        help="scratch copy of the tree, kept between runs (default: "
                             "%(default)s, git-ignored; its build folder sits at the same depth "
                             "below its sources as build-test/, so that with ccache's base_dir "
                             "above both the first build reuses the objects of yours)")
    parser.add_argument("--jobs", type=int, default=2, help="build and test jobs (default 2)")
    parser.add_argument("--table", help="also write the markdown table to this file")
    parser.add_argument("--first", action="store_true",
                        help="stop each fault at the first test program that catches it (the "
                             "fault's own module first): faster, the table shows one catcher")
    args = parser.parse_args(argv)
    faults = [f for f in FAULTS if not args.only or any(o in f.name for o in args.only)]
    stale = check_texts(faults, REPO)
    if args.list or stale:
        for f in faults:
            print(f"{f.path}: {f.name}")
        for s in stale:
            print(f"fault_check: stale fault: {s}", file=sys.stderr)
        print(f"{len(faults)} faults, {len(stale)} stale", file=sys.stderr)
        return 2 if stale else 0

    start = time.monotonic()
    scratch = os.path.abspath(args.scratch)
    os.makedirs(scratch, exist_ok=True)
    sync(scratch)
    build = os.path.join(scratch, "build-fault")
    configure(scratch, build)
    folders = default_tests(scratch)
    everything = list(folders)
    print(f"fault_check: {len(faults)} faults, scratch {scratch}; building and running the "
          f"{len(everything)} default test executables without a fault", flush=True)
    ok, log = build_targets(build, everything, args.jobs)
    if not ok:
        print(log, file=sys.stderr)
        print("fault_check: the unmodified tree does not build", file=sys.stderr)
        return 2
    failing = run_tests(build, scratch, everything, args.jobs)
    if failing:
        print(f"fault_check: tests fail without a fault: {describe(failing)}", file=sys.stderr)
        return 2

    rows, missed = [], []
    # Faults in headers last: they rebuild every object that includes them (the slowest).
    # Numbered as in FAULTS (the table's #), also when --only picks some of them.
    queue = sorted(((FAULTS.index(f) + 1, f) for f in faults),
                   key=lambda nf: nf[1].path.startswith("include/"))
    for number, fault in queue:
        t0 = time.monotonic()
        path = os.path.join(scratch, fault.path)
        original = open(path, encoding="utf-8").read()
        tests = ordered(list(fault.tests) or everything, folders, module_of(fault.path))
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original.replace(fault.find, fault.replace, 1))
            if args.first:  # build what is run, as it is run
                caught = run_tests(build, scratch, tests, args.jobs, first=True)
                ok = "(build)" not in caught
                log = "" if ok else caught["(build)"][0]
            else:
                ok, log = build_targets(build, tests, args.jobs)
                caught = run_tests(build, scratch, tests, args.jobs) if ok else {"(build)": [log]}
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        if not ok:
            print(log, file=sys.stderr)
            print(f"fault_check: fault {number} ({fault.name}) does not compile: fix the fault",
                  file=sys.stderr)
            return 2
        if not caught:
            missed.append(fault.name)
        rows.append((number, module_of(fault.path), fault.name,
                     describe(caught) or "**not caught**"))
        print(f"| {' | '.join(str(c) for c in rows[-1])} |", flush=True)  # the row, as it comes
        print(f"[{number}/{len(FAULTS)}] {fault.name}: "
              f"{len(caught)} of {len(tests)} test programs fail "
              f"({time.monotonic() - t0:.0f} s)", flush=True)
    # Leave the scratch build matching the tree.
    build_targets(build, everything, args.jobs)

    minutes = (time.monotonic() - start) / 60.0
    lines = ["| # | module | fault | caught by (test program: failing tests) |",
             "|---|---|---|---|"]
    lines += [f"| {n} | {m} | {name} | {c} |" for n, m, name, c in sorted(rows)]
    lines.append("")
    lines.append(f"{len(rows)} faults, {len(rows) - len(missed)} caught, in {minutes:.0f} min "
                 f"({args.jobs} jobs{', first catcher only' if args.first else ''}).")
    table = "\n".join(lines)
    print(table)
    if args.table:
        with open(args.table, "w", encoding="utf-8") as f:
            f.write(table + "\n")
    if missed:
        print(f"fault_check: not caught: {'; '.join(missed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
