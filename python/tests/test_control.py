"""Tests of single controller and plant steps from Python (python/bindings/bind_control.cc):
a closed loop written in Python reproduces `handy run` (same code path as the C++ Simulator:
reference at t_k, control held over the step, RK4 plant), H of the controller is eq. (22), the
step's outputs satisfy eqs. (9) and (12), the plant step is RK4 on eqs. (1) and (7), and bad
input raises ValueError naming the argument.

Run:  HANDY_BUILD_DIR=build-py /usr/bin/python3 -m pytest python/tests/test_control.py
(HANDY_BUILD_DIR: absolute or relative to the repository, default build-test; a build without
the module skips this file; with CI set it fails.)
"""

import math
import os
import sys

import numpy as np
import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BUILD = os.environ.get("HANDY_BUILD_DIR", "build-test")
BUILD = BUILD if os.path.isabs(BUILD) else os.path.join(REPO, BUILD)
sys.path.insert(0, os.path.join(BUILD, "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from missing_part import import_or_missing  # noqa: E402
from rsm_model import coriolis_force, damping_force, restoring_force, rsm_mass_matrices  # noqa: E402,E501
from rsm_model import coriolis_force, damping_force, restoring_force, rsm_mass_matrices  # noqa: E402,E501

handy = import_or_missing("handy", f"handy module not built in {BUILD}/python")
# The step API, from the package once python/handy/__init__.py re-exports it, else from the
# compiled module itself.
api = handy

RSM = os.path.join(REPO, "vehicles", "rsm.yaml")
PAPER_HR = os.path.join(REPO, "scenarios", "paper-hr.yaml")
E = np.array([0.2, 0.0, 0.2])            # Table 1
H_OB = np.array([1, 0, 1, 1, 0, 1.0])    # eq. (23), RSM
H_E_P = np.array([1, 1, 1, 0, 0, 1.0])   # roll compensates sway, yaw controlled
H_E_R = np.array([1, 1, 1, 1, 0, 0.0])   # yaw compensates sway, roll controlled
U = 0.25                                 # [m/s] path speed (docs/conventions.md section 4)
DT = 0.01


@pytest.fixture(scope="module")
def rsm():
    return handy.VehicleModel(RSM)


def start_state(trajectory, E):
    """E on the reference's first point, level, heading along the path, nu = [U, 0, ...]."""
    ref0 = trajectory.evaluate(0.0)
    eta0 = handy.body_pose_from_tracking_point(ref0.eta[:3], [0.0, 0.0, ref0.eta[5]], E)
    return np.concatenate([eta0, [U, 0, 0, 0, 0, 0]])


def error_of_E(ref, eta, E):
    """Position error of E, e = eta_d - eta_E (eq. 14b), first three components."""
    return ref.eta[:3] - handy.tracking_point_pose(eta, E)[:3]


# --- the closed loop in Python ----------------------------------------------------------------

@pytest.fixture(scope="module")
def python_loop(rsm):
    """The paper task with H_r, looped in Python as Simulator::Step does it."""
    controller = api.HandyController(rsm, "yaw")
    trajectory = api.seabed_scan()
    E = controller.tracking_point
    x = start_state(trajectory, E)
    n = math.ceil(trajectory.duration / DT - 1e-9)   # the Simulator's step count
    errors = np.empty((n + 1, 3))
    for k in range(n):
        t = k * DT
        ref = trajectory.evaluate(t)
        errors[k] = error_of_E(ref, x[:6], E)
        out = controller.step(t, x[:6], x[6:], ref, DT)
        x = api.plant_rk4_step(rsm, x, out["tau"], DT)
        assert np.isfinite(x).all(), f"t = {t}"
    errors[n] = error_of_E(trajectory.evaluate(n * DT), x[:6], E)   # the final sample t_N
    return {"n": n, "t": DT * np.arange(n + 1), "errors": errors, "x_final": x}


def test_python_loop_keeps_E_on_the_reference(python_loop):
    first = python_loop["t"] <= 20.0
    norm = np.linalg.norm(python_loop["errors"][first], axis=1)
    whole = np.linalg.norm(python_loop["errors"], axis=1).max()
    print(f"\npeak |e| of E: first 20 s {norm.max():.3g} m, whole task {whole:.4g} m")
    assert norm.max() < 0.01 and whole < 0.01


def test_python_loop_reproduces_handy_run(python_loop):
    r = handy.run(handy.load_scenario(PAPER_HR))
    assert r.status == "finished" and r.metrics["steps"] == python_loop["n"] == 15770
    peaks = np.abs(python_loop["errors"]).max(axis=0)
    expected = [r.metrics[f"max_abs_e_{a}_m"] for a in "xyz"]
    print(f"\npeak |e_x|, |e_y|, |e_z| of E: Python loop {1e3 * peaks} mm, handy.run "
          f"{1e3 * np.array(expected)} mm, difference {np.abs(peaks - expected).max():.3g} m")
    np.testing.assert_allclose(peaks, expected, rtol=0, atol=1e-9)
    assert abs(peaks.max() - 5.43e-3) < 5e-6          # README: 5.43 mm for H_r
    ts = r.timeseries
    final = [ts[c][-1] for c in "x y z phi theta psi u v w p q r".split()]
    np.testing.assert_allclose(python_loop["x_final"], final, rtol=0, atol=1e-9)


# --- what the controller computes -------------------------------------------------------------

@pytest.mark.parametrize("solution,h_E,row,col,value", [
    ("roll", H_E_P, 3, 1, -1.0 / E[2]),     # H_p of eq. (22)
    ("yaw", H_E_R, 5, 1, 1.0 / E[0]),       # H_r of eq. (22)
])
def test_H_of_the_controller_is_eq22(rsm, solution, h_E, row, col, value):
    c = api.HandyController(rsm, solution, tracking_point=E)
    expected = np.diag(H_OB)
    expected[row, col] = value
    np.testing.assert_array_equal(c.h_OB, H_OB)
    np.testing.assert_array_equal(c.h_E, h_E)
    np.testing.assert_allclose(c.H, expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(c.H, handy.handy_matrix(H_OB, h_E, E), rtol=0, atol=1e-15)
    exact = api.HandyController(rsm, solution, tracking_point=E, exact_H=True)
    np.testing.assert_allclose(exact.H, handy.exact_handy_matrix(H_OB, h_E, E), rtol=0, atol=1e-15)


def test_no_compensation_drops_what_is_not_actuated(rsm):
    # README "Assumptions": without H, h_E = [1,1,1,1,0,1] and H = diag(h_OB).
    c = api.HandyController(rsm)
    np.testing.assert_array_equal(c.H, np.diag(H_OB))
    np.testing.assert_array_equal(c.h_E, [1, 1, 1, 1, 0, 1])


def test_step_outputs_satisfy_eq9_and_eq12(rsm):
    c = api.HandyController(rsm, "roll")
    ref = api.seabed_scan().evaluate(3.0)
    eta = ref.eta + np.array([0.05, -0.04, 0.03, 0.1, -0.05, 0.2])
    nu = np.array([0.2, 0.05, -0.02, 0.1, 0.03, -0.05])
    out = c.step(3.0, eta, nu, ref, DT)
    assert set(out) == {"u", "tau", "tau_c", "nu_c", "nu_c_dot", "saturated"}
    assert out["u"].shape == (rsm.num_thrusters,) and not out["saturated"]
    np.testing.assert_allclose(out["tau"], rsm.B @ out["u"], atol=1e-12)          # eq. (9)
    K = 8.0
    M = sum(rsm_mass_matrices())  # eq. (12) with M, C, D, g written out from Table 1
    tau_c = M @ (out["nu_c_dot"] + K * (out["nu_c"] - nu)) + coriolis_force(M, nu) + \
        damping_force(nu) + restoring_force(eta)                                   # eq. (12)
    np.testing.assert_allclose(out["tau_c"], tau_c, rtol=1e-12, atol=1e-12)
    # u = B+ tau_c (eq. 11): on the actuated DOFs the thrusters give what was asked.
    np.testing.assert_allclose(out["tau"][H_OB == 1], out["tau_c"][H_OB == 1], atol=1e-9)
    # nu_c of eq. (21) only uses actuated DOFs.
    np.testing.assert_array_equal(out["nu_c"][H_OB == 0], 0.0)


def test_reset_zeroes_the_integral_state_and_restarts_the_controller(rsm):
    c = api.HandyController(rsm, "yaw")
    ref = api.seabed_scan().evaluate(0.0)
    eta = handy.body_pose_from_tracking_point(ref.eta[:3] + [0.02, 0.03, -0.01], [0, 0, 0], E)
    nu = np.array([U, 0, 0, 0, 0, 0])
    np.testing.assert_array_equal(c.integral_state, np.zeros(6))   # chi(t_0) = 0
    first = c.step(0.0, eta, nu, ref, DT)
    for k in range(1, 5):
        c.step(k * DT, eta, nu, ref, DT)
    # Five forward-Euler steps of chi_dot = e (eq. 14b), e constant here; none saturated.
    e = error_of_E(ref, eta, E)
    assert np.abs(e).min() > 0.009 and not first["saturated"]
    np.testing.assert_allclose(c.integral_state[:3], 5 * DT * e, rtol=1e-12)
    c.reset()
    np.testing.assert_array_equal(c.integral_state, np.zeros(6))
    again = c.step(0.0, eta, nu, ref, DT)
    for key in first:
        np.testing.assert_array_equal(again[key], first[key], err_msg=key)


# --- trajectories and the plant step ----------------------------------------------------------

def test_seabed_scan_is_the_paper_task():
    traj = api.seabed_scan()
    length = 3 * 10.0 + 2 * math.pi * 1.5                 # 3 rails joined by 2 semicircles
    assert traj.length == pytest.approx(length, abs=1e-12)
    assert traj.duration == pytest.approx(length / U, abs=1e-12)   # 157.70 s
    r0 = traj.evaluate(0.0)
    np.testing.assert_allclose(r0.eta, [0, 0, 2, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(r0.eta_dot, [U, 0, 0, 0, 0, 0], atol=1e-15)
    assert (r0.arc_length, r0.segment) == (0.0, 0)
    # In the first turn (starboard, radius 1.5 m): yaw rate U/R, centripetal acceleration U^2/R.
    r = traj.evaluate(10.0 / U + 1.0)
    assert r.segment == 1 and r.arc_length == pytest.approx(10.25, abs=1e-12)
    assert r.eta_dot[5] == pytest.approx(U / 1.5, abs=1e-12)
    assert np.hypot(*r.eta_ddot[:2]) == pytest.approx(U**2 / 1.5, abs=1e-12)
    deeper = api.seabed_scan(rails=2, depth=5.0, first_turn_starboard=False)
    assert deeper.evaluate(50.0).eta[2] == 5.0 and deeper.evaluate(45.0).eta_dot[5] < 0
    assert deeper.duration == pytest.approx((20 + 1.5 * math.pi) / U, abs=1e-12)


def test_seabed_scan_with_eased_junctions():
    eased = api.seabed_scan(junctions="eased")
    # Easements of 1 m and an arc of peak radius 1.48409 m: the turns are 5.662 m (4.712 m).
    assert eased.duration == pytest.approx(165.30, abs=0.005)
    assert eased.evaluate(100.0).eta[1] == pytest.approx(3.0, abs=1e-12)    # second rail, y = 3
    tj = 10.0 / U                                     # the first junction: yaw rate continuous
    assert abs(eased.evaluate(tj + 1e-6).eta_dot[5] - eased.evaluate(tj - 1e-6).eta_dot[5]) < 1e-9
    arc = api.seabed_scan()
    assert arc.evaluate(tj + 1e-6).eta_dot[5] - arc.evaluate(tj - 1e-6).eta_dot[5] == \
        pytest.approx(U / 1.5, abs=1e-9)


def test_straight_line_and_reference_objects():
    line = api.straight_line(length=8.0, speed=0.5, heading=math.pi / 2, start=[1.0, 2.0])
    assert line.duration == pytest.approx(16.0)
    r = line.evaluate(4.0)
    np.testing.assert_allclose(r.eta, [1.0, 4.0, 2.0, 0, 0, math.pi / 2], atol=1e-12)
    own = api.Reference([1, 2, 3, 0, 0, 0.5], eta_dot=[0.1, 0, 0, 0, 0, 0])
    np.testing.assert_array_equal(own.eta, [1, 2, 3, 0, 0, 0.5])
    np.testing.assert_array_equal(own.eta_ddot, np.zeros(6))
    own.eta[0] = 99.0                                      # a copy: the reference is unchanged
    assert own.eta[0] == 1.0
    with pytest.raises(AttributeError):
        own.eta = np.zeros(6)


def state_derivative(model, x, tau, current):
    """[J(eta) nu; nu_dot] of eqs. (1) and (7)."""
    return np.concatenate([handy.kinematic_matrix(x[:6]) @ x[6:],
                           model.acceleration(x[:6], x[6:], tau, current)])


@pytest.mark.parametrize("current", [[0.0, 0.0, 0.0], [0.1, -0.2, 0.0]])
def test_plant_step_is_rk4_on_eq7(rsm, current):
    x = np.array([1.0, -0.5, 2.0, 0.2, -0.1, 0.7, 0.3, 0.05, -0.02, 0.1, -0.05, 0.08])
    tau = np.array([5.0, 0.0, -2.0, 0.3, 0.0, -0.4])
    h = 0.05
    f = lambda y: state_derivative(rsm, y, tau, np.array(current))
    k1 = f(x)
    k2 = f(x + h / 2 * k1)
    k3 = f(x + h / 2 * k2)
    k4 = f(x + h * k3)
    expected = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(api.plant_rk4_step(rsm, x, tau, h, current=current), expected,
                               rtol=0, atol=1e-12)


# --- bad input --------------------------------------------------------------------------------

Z6, Z12 = np.zeros(6), np.zeros(12)


@pytest.mark.parametrize("call,match", [
    (lambda m, c, r: c.step(0.0, np.zeros(5), Z6, r, DT), r"^eta: expected 6 numbers, got 5"),
    (lambda m, c, r: c.step(0.0, Z6, np.zeros((6, 1)), r, DT), r"^nu: expected 6 numbers"),
    (lambda m, c, r: c.step(0.0, Z6, "fast", r, DT), r"^nu: expected 6 numbers"),
    (lambda m, c, r: c.step(0.0, Z6, Z6, r, -DT), r"^dt: "),
    (lambda m, c, r: api.plant_rk4_step(m, Z12[:11], Z6, DT), r"^x: expected 12 numbers, got 11"),
    (lambda m, c, r: api.plant_rk4_step(m, Z12, Z6[:4], DT), r"^tau: expected 6 numbers, got 4"),
    (lambda m, c, r: api.plant_rk4_step(m, Z12, Z6, DT, current=[1, 0]), r"^current: "),
    (lambda m, c, r: api.HandyController(m, "roll", tracking_point=[0.2, 0.2]),
     r"^tracking_point: expected 3"),
    (lambda m, c, r: api.HandyController(m, "roll", K=Z6[:5]), r"^K: expected 6 numbers, got 5"),
    (lambda m, c, r: api.HandyController(m, "roll", Kp=Z6), r"^Kp: "),
    (lambda m, c, r: api.HandyController(m, "sway"), r"^solution: expected rotations.* 'sway'"),
    (lambda m, c, r: api.HandyController(m, "roll+surge"), r"^solution: expected rotations"),
    (lambda m, c, r: api.HandyController(m, "wobble"), r"^solution: unknown DOF 'wobble'"),
    (lambda m, c, r: api.HandyController(m, "pitch"), r"^solution: pitch cannot compensate"),
    (lambda m, c, r: api.HandyController(m, "roll", tracking_point=[0, 0, 0]),
     r"^tracking_point: rule 1"),
    (lambda m, c, r: api.HandyController(m, "roll", task=["surge", "swerve"]),
     r"^task: unknown DOF 'swerve'"),
    (lambda m, c, r: api.seabed_scan(rails=0), r"^rails: "),
    (lambda m, c, r: api.seabed_scan(speed=-1.0), r"^speed: "),
    (lambda m, c, r: api.seabed_scan(junctions="eased", easement_length=4.0),
     r"^easement_length: expected a length of at most 3.8595 m"),
    (lambda m, c, r: api.seabed_scan(junctions="clothoid"), r"^junctions: expected 'arc' or"),
    (lambda m, c, r: api.straight_line(length=0.0), r"^length: "),
    (lambda m, c, r: api.Reference(np.zeros(3)), r"^eta: expected 6 numbers, got 3"),
])
def test_bad_input_raises_value_error_naming_the_argument(rsm, call, match):
    c = api.HandyController(rsm, "roll")
    ref = api.seabed_scan().evaluate(0.0)
    with pytest.raises(ValueError, match=match):
        call(rsm, c, ref)
