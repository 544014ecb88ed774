"""Tests of the Python module handy (python/bindings): H of paper eq. (22) and what it achieves,
kinematics and the vehicle model against their defining identities, the paper task run from
Python against the CLI's own run folder, bad input, and runs in parallel threads.

Run:  HANDY_BUILD_DIR=build-py PYTHONPATH=build-py/python /usr/bin/python3 -m pytest python/tests
The build folder (absolute, or relative to the repository; default build-test) must hold the
module (<build>/python/handy) and, for the CLI comparisons, the `handy` binary; a build without
the module skips this file (fails it when CI is set).
"""

import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BUILD = os.environ.get("HANDY_BUILD_DIR", "build-test")
BUILD = BUILD if os.path.isabs(BUILD) else os.path.join(REPO, BUILD)
sys.path.insert(0, os.path.join(BUILD, "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from missing_part import import_or_missing, missing  # noqa: E402
from rsm_model import coriolis_force, damping_force, restoring_force, rsm_mass_matrices  # noqa: E402,E501

handy = import_or_missing("handy", f"handy module not built in {BUILD}/python")

CLI = os.path.join(BUILD, "handy")
PAPER_HP = os.path.join(REPO, "scenarios", "paper-hp.yaml")
RSM = os.path.join(REPO, "vehicles", "rsm.yaml")

H_OB = np.array([1, 0, 1, 1, 0, 1.0])    # eq. (23)
H_E_P = np.array([1, 1, 1, 0, 0, 1.0])   # roll compensates sway, yaw controlled
H_E_R = np.array([1, 1, 1, 1, 0, 0.0])   # yaw compensates sway, roll controlled
# metrics.json keys that measure the machine, not the run.
TIMING_KEYS = {"wall_time_s", "steps_per_second"}


def need_cli():
    if not os.access(CLI, os.X_OK):
        missing(f"CLI not built: {CLI}")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, cwd=REPO)


def eq22(E):
    """H_p and H_r as printed in eq. (22), for E = [ex, ey, ez]."""
    H_p = np.diag(H_OB)
    H_p[3, 1] = -1.0 / E[2]
    H_r = np.diag(H_OB)
    H_r[5, 1] = 1.0 / E[0]
    return H_p, H_r


# --- guidance: the Handy matrix ---------------------------------------------------------------

@pytest.mark.parametrize("E", [[0.2, 0.0, 0.2], [0.3, 0.0, 0.15]])
def test_every_form_of_H_returns_eq22(E):
    H_p, H_r = eq22(E)
    for f in (handy.handy_matrix, handy.handy_matrix_algorithm1, handy.exact_handy_matrix):
        np.testing.assert_allclose(f(H_OB, H_E_P, E), H_p, rtol=0, atol=1e-15, err_msg=f.__name__)
        np.testing.assert_allclose(f(H_OB, H_E_R, E), H_r, rtol=0, atol=1e-15, err_msg=f.__name__)


@pytest.mark.parametrize("h_E", [H_E_P, H_E_R])
def test_H_makes_E_move_as_asked_with_only_actuated_dofs(h_E):
    # docs/conventions.md section 2: nu_c = H T^-1 diag(h_E) nu~_E gives T nu_c = nu~_E on the
    # DOFs controlled at E and nu_c = 0 on the DOFs the thrusters cannot command.
    E = np.array([0.2, 0.0, 0.2])
    H = handy.handy_matrix(H_OB, h_E, E)
    rng = np.random.default_rng(7)
    for _ in range(5):
        nu_tilde_E = rng.normal(size=6)
        nu_c = H @ handy.tracking_transform_inverse(E) @ np.diag(h_E) @ nu_tilde_E
        controlled, idle = h_E == 1, H_OB == 0
        np.testing.assert_allclose((handy.tracking_transform(E) @ nu_c)[controlled],
                                   nu_tilde_E[controlled], atol=1e-12)
        np.testing.assert_array_equal(nu_c[idle], 0.0)


def test_controlled_at_E_and_dof_lists_give_eq23():
    task = handy.parse_dof_list("surge, sway, heave, yaw")
    np.testing.assert_array_equal(task, [1, 1, 1, 0, 0, 1])
    np.testing.assert_array_equal(
        handy.controlled_at_E(task, H_OB, handy.parse_dof_list("roll")), H_E_P)
    np.testing.assert_array_equal(
        handy.controlled_at_E(task, H_OB, handy.parse_dof_list("yaw")), H_E_R)
    assert handy.dof_list_string(H_E_P) == "surge, sway, heave, yaw"
    assert handy.DOF_NAMES == ("surge", "sway", "heave", "roll", "pitch", "yaw")


@pytest.mark.parametrize("h_E,E,rule", [
    (H_E_P, [0, 0, 0], "rule 1"),          # E at O_B
    (H_E_R, [0, 0, 0.2], "rule 1"),        # yaw makes sway at E only through e_x
    (H_E_P, [0.2, 0, 0], "rule 1"),        # roll makes sway at E only through e_z
    ([1, 1, 1, 0, 1, 1], [0.2, 0, 0.2], "rule 2"),  # pitch required at E but not actuated
])
def test_design_rules_raise_value_error_naming_the_rule(h_E, E, rule):
    with pytest.raises(ValueError, match=rule):
        handy.check_design_rules(H_OB, h_E, E)
    with pytest.raises(ValueError, match=rule):
        handy.handy_matrix(H_OB, h_E, E)
    assert handy.check_design_rules(H_OB, H_E_P, [0.2, 0, 0.2]) is None


def test_rule3_same_axis():
    # Surge missing, roll freed: a rotation about x cannot move E along x.
    h_OB = np.array([0, 1, 1, 1, 0, 1.0])
    with pytest.raises(ValueError, match="rule 3"):
        handy.check_design_rules(h_OB, [1, 1, 1, 0, 0, 1], [0.2, 0.1, 0.2])


def test_masks_must_be_zero_or_one():
    with pytest.raises(ValueError, match=r"h_E: expected 0 or 1 .* got 0.5 for sway"):
        handy.handy_matrix(H_OB, [1, 0.5, 1, 0, 0, 1], [0.2, 0, 0.2])
    with pytest.raises(ValueError, match="dofs"):
        handy.parse_dof_list("surge, swing")


def test_returned_arrays_are_copies():
    H = handy.handy_matrix(H_OB, H_E_P, [0.2, 0, 0.2])
    H[:] = 0
    assert handy.handy_matrix(H_OB, H_E_P, [0.2, 0, 0.2])[0, 0] == 1.0


# --- kinematics -------------------------------------------------------------------------------

def test_kinematics_inverses_and_velocity_of_E_by_finite_differences():
    rng = np.random.default_rng(3)
    E = np.array([0.2, -0.05, 0.2])
    for _ in range(5):
        eta = np.concatenate([rng.normal(size=3), rng.uniform(-1, 1, size=3)])
        nu = rng.normal(size=6)
        J = handy.kinematic_matrix(eta)
        np.testing.assert_allclose(J @ handy.kinematic_matrix_inverse(eta), np.eye(6), atol=1e-12)
        np.testing.assert_allclose(handy.tracking_transform(E) @ handy.tracking_transform_inverse(E),
                                   np.eye(6), atol=1e-15)
        np.testing.assert_allclose(J[:3, :3], handy.rotation_body_to_ned(eta[3:]), atol=0)
        # eta_E_dot = J(eta) T nu (paper eqs. 1 and 3), by central differences along eta_dot.
        h = 1e-6
        eta_dot = J @ nu
        pose_dot = (handy.tracking_point_pose(eta + h * eta_dot, E)
                    - handy.tracking_point_pose(eta - h * eta_dot, E)) / (2 * h)
        np.testing.assert_allclose(pose_dot, J @ handy.tracking_transform(E) @ nu, atol=1e-7)
        # The inverse placement puts E back where it was asked.
        p_E = rng.normal(size=3)
        eta_b = handy.body_pose_from_tracking_point(p_E, eta[3:], E)
        np.testing.assert_allclose(handy.tracking_point_pose(eta_b, E)[:3], p_E, atol=1e-14)
    assert handy.ssa(np.pi) == pytest.approx(-np.pi)
    np.testing.assert_array_equal(handy.skew([1, 2, 3]) @ [4, 5, 6], np.cross([1, 2, 3], [4, 5, 6]))


# --- vehicle model ----------------------------------------------------------------------------

def test_vehicle_model_satisfies_eq7_and_eq10():
    # The expected terms are written out in numpy from Table 1 (rsm_model.py), not taken from
    # the module's own coriolis/damping/restoring.
    v = handy.VehicleModel(RSM)
    assert v.name == "RSM" and v.thruster_names == ["T1", "T2", "T3", "T4"]
    M_RB, M_A = rsm_mass_matrices()
    np.testing.assert_allclose(v.M_RB, M_RB, rtol=0, atol=1e-14)
    np.testing.assert_allclose(v.M_A, M_A, rtol=0, atol=1e-14)
    M = M_RB + M_A
    np.testing.assert_allclose(v.M, M, rtol=0, atol=1e-14)
    R = 0.2  # eq. (10), R the hull radius of Table 1's RSM (docs/conventions.md section 3)
    B = np.array([[1, 1, 0, 0], [0, 0, 0, 0], [0, 0, 1, 1],
                  [0, 0, -R, R], [0, 0, 0, 0], [R, -R, 0, 0]])
    np.testing.assert_allclose(v.B, B, atol=1e-15)
    np.testing.assert_array_equal(v.actuated_dofs, H_OB)
    rng = np.random.default_rng(11)
    for _ in range(5):
        eta = np.concatenate([rng.normal(size=3), rng.uniform(-1, 1, size=3)])
        nu, tau = 0.3 * rng.normal(size=6), rng.normal(size=6)
        nu_dot = v.acceleration(eta, nu, tau)
        # M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau (paper eq. 7, no current; C from the
        # whole M: RSM keeps the Munk moment).
        C, D, g = coriolis_force(M, nu), damping_force(nu), restoring_force(eta)
        np.testing.assert_allclose(M @ nu_dot + C + D + g, tau, rtol=0, atol=1e-12)
        np.testing.assert_allclose(v.coriolis(nu), C, rtol=0, atol=1e-13)
        np.testing.assert_allclose(v.coriolis_rigid_body(nu), coriolis_force(M_RB, nu), atol=1e-13)
        np.testing.assert_allclose(v.coriolis_added_mass(nu), coriolis_force(M_A, nu), atol=1e-13)
        np.testing.assert_allclose(v.damping(nu), D, rtol=0, atol=1e-13)
        np.testing.assert_allclose(v.restoring(eta), g, rtol=0, atol=1e-12)
        # A current changes the answer (the model uses the relative velocity).
        assert not np.allclose(v.acceleration(eta, nu, tau, [0.3, 0.1, 0]), nu_dot)


def test_bad_vehicle_file_names_the_key(tmp_path):
    text = open(RSM).read().replace("mass: 18.7", "mass: -18.7")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(ValueError, match=r"bad\.yaml: mass: expected a number > 0"):
        handy.VehicleModel(str(bad))


# --- scenarios and runs -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def paper_runs(tmp_path_factory):
    """The paper task from Python (with its run folder) and from the CLI."""
    need_cli()
    tmp = tmp_path_factory.mktemp("paper")
    result = handy.run_scenario(PAPER_HP, out=str(tmp / "py"))
    done = cli("run", PAPER_HP, "--out", str(tmp / "cli"), "--quiet")
    assert done.returncode == 0, done.stderr
    return result, tmp / "py", tmp / "cli"


def test_paper_task_metrics_equal_the_cli(paper_runs):
    result, py_dir, cli_dir = paper_runs
    assert result.status == "finished" and result.message == ""
    cli_metrics = json.loads((cli_dir / "metrics.json").read_text())
    assert list(result.metrics) == list(cli_metrics)
    for key, value in cli_metrics.items():
        if key not in TIMING_KEYS:
            assert result.metrics[key] == value, key
    # The notes' numbers for H_p (section 4): E within a few mm, yaw held, the vehicle rolls.
    m = result.metrics
    assert m["steps"] == 15770 and m["solution"] == "roll"
    assert max(m["max_abs_e_x_m"], m["max_abs_e_y_m"], m["max_abs_e_z_m"]) < 0.006
    assert m["max_abs_e_psi_deg"] < 1.0 and 10.0 < m["max_abs_phi_deg"] < 25.0
    # The folder written from Python is the CLI's, apart from timing.
    assert (py_dir / "scenario.yaml").read_text() == (cli_dir / "scenario.yaml").read_text()
    assert (py_dir / "timeseries.csv").read_text() == (cli_dir / "timeseries.csv").read_text()


def test_timeseries_matches_the_csv_and_its_definitions(paper_runs):
    result, py_dir, _ = paper_runs
    ts = result.timeseries
    thrusters = ["F_T1", "F_T2", "F_T3", "F_T4"]
    expected = ("t,x,y,z,phi,theta,psi,u,v,w,p,q,r,x_d,y_d,z_d,phi_d,theta_d,psi_d,"
                "e_x,e_y,e_z,e_phi,e_theta,e_psi,x_E,y_E,z_E,").split(",")[:-1] + thrusters + \
        "tau_X,tau_Y,tau_Z,tau_K,tau_M,tau_N,u_c,v_c,w_c,p_c,q_c,r_c,saturated".split(",")
    assert list(ts) == expected == result.columns
    n = result.metrics["steps"] + 1
    assert all(a.shape == (n,) and a.dtype == np.float64 for a in ts.values())
    csv = np.loadtxt(py_dir / "timeseries.csv", delimiter=",", skiprows=1)
    assert csv.shape == (n, len(expected))
    for i, column in enumerate(expected):
        np.testing.assert_array_equal(ts[column], csv[:, i], err_msg=column)
    # Definitions of the columns: time grid, e = eta_d - eta_E, tau = B u, E's position.
    np.testing.assert_allclose(ts["t"], result.dt * np.arange(n), atol=1e-9)
    for axis in "xyz":
        np.testing.assert_allclose(ts["e_" + axis], ts[axis + "_d"] - ts[axis + "_E"], atol=1e-12)
    e_psi = np.array([handy.ssa(a) for a in ts["psi_d"] - ts["psi"]])
    np.testing.assert_allclose(ts["e_psi"], e_psi, atol=1e-12)
    B = handy.VehicleModel(RSM).B
    u = np.column_stack([ts[c] for c in thrusters])
    tau = np.column_stack([ts[c] for c in ("tau_X", "tau_Y", "tau_Z", "tau_K", "tau_M", "tau_N")])
    np.testing.assert_allclose(tau, u @ B.T, atol=1e-9)
    E = result.tracking_point
    k = n // 3
    eta_k = np.array([ts[c][k] for c in ("x", "y", "z", "phi", "theta", "psi")])
    np.testing.assert_allclose(handy.tracking_point_pose(eta_k, E)[:3],
                               [ts["x_E"][k], ts["y_E"][k], ts["z_E"][k]], atol=1e-12)
    assert set(np.unique(ts["saturated"])) <= {0.0, 1.0}


def test_scenario_object_and_overrides():
    s = handy.load_scenario(PAPER_HP, ["trajectory.speed=0.3", "controller.solution=yaw"])
    assert (s.name, s.controller, s.solution, s.dt) == ("paper-hp", "handy", "yaw", 0.01)
    np.testing.assert_array_equal(s.tracking_point, [0.2, 0, 0.2])
    assert s.vehicle_file.endswith("rsm.yaml") and s.vehicle.num_thrusters == 4
    assert "speed: 0.3" in s.resolved_yaml()


@pytest.mark.parametrize("overrides,expected", [
    (["simulation.dt=-1"], r"^--set simulation\.dt: expected a number > 0 \[s\], got -1"),
    (["controller.gain=3"], r"controller\.gain: unknown key"),
    (["controller.tracking_point=[0,0,0]"], r"rule 1"),
])
def test_bad_input_raises_value_error_with_the_cli_message(overrides, expected):
    with pytest.raises(ValueError, match=expected) as error:
        handy.run(handy.load_scenario(PAPER_HP, overrides))
    if os.access(CLI, os.X_OK):
        args = [a for o in overrides for a in ("--set", o)]
        done = cli("run", PAPER_HP, *args, "--out", "/nonexistent/never-written")
        assert done.returncode == 2
        assert done.stderr.strip() == f"handy: error: {error.value}"


def test_bad_scenario_file_names_the_file_and_key(tmp_path):
    text = open(PAPER_HP).read().replace("../vehicles/rsm.yaml", RSM).replace("dt: 0.01", "dt: 0")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(ValueError, match=r"bad\.yaml: simulation\.dt: expected a number > 0"):
        handy.load_scenario(str(bad))
    with pytest.raises(ValueError, match="cannot read"):
        handy.load_scenario(str(tmp_path / "missing.yaml"))


def test_failed_run_is_a_status_and_writes_nothing(tmp_path):
    out = tmp_path / "failed"
    r = handy.run_scenario(PAPER_HP, ["simulation.dt=1.5"], out=str(out))
    assert r.status == "failed" and not r.finished
    assert r.message.startswith("t = ")
    assert not out.exists()
    # The log stops before the failing step: t_0 .. t_(steps-1), all of it finite.
    ts = r.timeseries
    assert len(ts["t"]) == r.metrics["steps"] < 1000
    assert ts["t"][-1] == pytest.approx(r.metrics["sim_time_s"] - r.dt)
    assert all(np.isfinite(a).all() for a in ts.values())


@pytest.mark.parametrize("every", [1, 7])
def test_output_every_gives_the_rows_and_the_file_of_handy_run(tmp_path, every):
    """timeseries and a written timeseries.csv hold handy run's rows: t_0, t_every, ... and the
    final state t_N (15770 steps: 15770 = 7 * 2252 + 6, so with every 7 the final row is not a
    multiple of 7); the metrics count every sample whatever every is."""
    need_cli()
    overrides = [f"output.every={every}"]
    result = handy.run_scenario(PAPER_HP, overrides, out=str(tmp_path / "py"))
    done = cli("run", PAPER_HP, "--set", overrides[0], "--out", str(tmp_path / "cli"), "--quiet")
    assert done.returncode == 0, done.stderr
    written = (tmp_path / "py" / "timeseries.csv").read_bytes()
    assert written == (tmp_path / "cli" / "timeseries.csv").read_bytes()
    steps = result.metrics["steps"]
    assert steps == 15770
    index = list(range(0, steps + 1, every)) + ([steps] if steps % every else [])
    t = result.timeseries["t"]
    assert len(t) == len(index) == -(-steps // every) + 1
    np.testing.assert_allclose(t, result.dt * np.array(index), atol=1e-9)
    csv = np.loadtxt(tmp_path / "py" / "timeseries.csv", delimiter=",", skiprows=1)
    assert csv.shape == (len(index), len(result.columns))
    for i, column in enumerate(result.columns):
        np.testing.assert_array_equal(result.timeseries[column], csv[:, i], err_msg=column)
    # handy.run of the loaded scenario keeps the same rows; write() writes the same file.
    again = handy.run(handy.load_scenario(PAPER_HP, overrides))
    np.testing.assert_array_equal(again.timeseries["e_y"], result.timeseries["e_y"])
    again.write(str(tmp_path / "again"))
    assert (tmp_path / "again" / "timeseries.csv").read_bytes() == written


def test_metrics_do_not_change_with_output_every(paper_runs):
    every_sample, _, _ = paper_runs
    decimated = handy.run(handy.load_scenario(PAPER_HP, ["output.every=7"]))
    assert len(decimated.timeseries["t"]) < len(every_sample.timeseries["t"]) // 6
    assert {k: v for k, v in decimated.metrics.items() if k not in TIMING_KEYS} == \
        {k: v for k, v in every_sample.metrics.items() if k not in TIMING_KEYS}


def test_output_max_samples_is_refused_before_the_run_with_the_cli_message(tmp_path):
    """15771 rows with every 1, more than 100: refused (as handy run: no folder); with every 200,
    ceil(15770 / 200) + 1 = 80 rows fit in 100 and the run goes (the limit is on the rows kept,
    not on the steps)."""
    overrides = ["output.max_samples=100"]
    with pytest.raises(ValueError, match=r"output\.max_samples: the run would write 15771 rows"):
        handy.run(handy.load_scenario(PAPER_HP, overrides))
    out = tmp_path / "refused"
    with pytest.raises(ValueError) as error:
        handy.run_scenario(PAPER_HP, overrides, out=str(out))
    assert not out.exists()
    if os.access(CLI, os.X_OK):
        done = cli("run", PAPER_HP, "--set", overrides[0], "--out", str(tmp_path / "cli"))
        assert done.returncode == 2 and not (tmp_path / "cli").exists()
        assert done.stderr.strip() == f"handy: error: {error.value}"
    fits = handy.run(handy.load_scenario(PAPER_HP, overrides + ["output.every=200"]))
    assert fits.finished and len(fits.timeseries["t"]) == 80


def test_runs_in_threads_release_the_gil_and_agree():
    scenario = handy.load_scenario(PAPER_HP, ["simulation.duration=600"])
    serial = handy.run(scenario).metrics
    results, started = [None, None], [threading.Event(), threading.Event()]

    def work(i):
        started[i].set()
        results[i] = handy.run(scenario)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    # The main thread keeps running Python while the runs go on only because a run releases the
    # GIL: it then sees a run in flight (started, no result yet). A run holding the GIL would
    # keep the main thread out from its start to its result.
    started[0].wait()
    in_flight = 0
    while any(t.is_alive() for t in threads):
        in_flight += any(s.is_set() and r is None for s, r in zip(started, results))
        time.sleep(0.001)
    for t in threads:
        t.join()
    assert in_flight >= 1
    for r in results:
        assert {k: v for k, v in r.metrics.items() if k not in TIMING_KEYS} == \
            {k: v for k, v in serial.items() if k not in TIMING_KEYS}
