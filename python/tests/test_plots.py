"""Tests of handy_plots and the plot scripts: every figure plots the run's data (each line's
points are the timeseries.csv columns it names, read here with numpy, in the figure's units;
outlines sit where the body is), writes non-empty PNG and PDF files, and the colour map is one
colour per controller, the same in every figure. The sweep figure's dots are runs.csv's values
per grid point."""

import json
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from handy_plots import CONTROLLER_COLORS, color_for, figures, load_run, load_study, save_figure  # noqa: E402,E501
from handy_plots.runs import LEADING_COLUMNS, TRAILING_COLUMNS, RunFormatError, controller_key  # noqa: E402,E501

THRUSTERS = ["T1", "T2", "T3", "T4"]
E = np.array([0.2, 0.0, 0.2])


def scan_reference(t, speed=0.25, rail=2.0, radius=0.5):
    """A small seabed scan: a rail along +x, a starboard semicircle, a rail back along -x."""
    s = speed * t
    turn = math.pi * radius
    x = np.where(s < rail, s, 0.0)
    y = np.zeros_like(s)
    psi = np.zeros_like(s)
    in_turn = (s >= rail) & (s < rail + turn)
    a = (s[in_turn] - rail) / radius
    x[in_turn] = rail + radius * np.sin(a)
    y[in_turn] = radius * (1 - np.cos(a))
    psi[in_turn] = a
    after = s >= rail + turn
    x[after] = rail - (s[after] - rail - turn)
    y[after] = 2 * radius
    psi[after] = math.pi
    return x, y, psi


def write_run(folder, controller, solution, straight=False, lateral_offset=0.0, scenario=None,
              status="finished"):
    """A synthetic run: the body follows the reference with small errors (or a constant lateral
    offset), written in the fixed timeseries.csv format with metrics.json."""
    os.makedirs(folder, exist_ok=True)
    t = np.arange(0.0, 24.0, 0.05)
    if straight:
        x_d, y_d, psi_d = 0.25 * t, np.zeros_like(t), np.zeros_like(t)
    else:
        x_d, y_d, psi_d = scan_reference(t)
    wobble = 0.003 * np.sin(0.8 * t)
    phi = (0.3 if solution == "roll" else 0.01) * np.sin(0.5 * t)
    theta = 0.05 * np.sin(0.3 * t)
    psi = psi_d + (0.2 if solution == "yaw" else 0.005) * np.sin(0.4 * t)
    x_E = x_d + wobble
    y_E = y_d + lateral_offset + wobble
    z_E = 2.0 + wobble
    # Body origin from E (approximately: yaw only) so that the outline sits around E.
    x = x_E - E[0] * np.cos(psi)
    y = y_E - E[0] * np.sin(psi)
    z = z_E - E[2]
    cols = {
        "t": t, "x": x, "y": y, "z": z, "phi": phi, "theta": theta, "psi": psi,
        "u": np.full_like(t, 0.25), "v": 0 * t, "w": 0 * t, "p": 0 * t, "q": 0 * t, "r": 0 * t,
        "x_d": x_d, "y_d": y_d, "z_d": np.full_like(t, 2.0), "phi_d": 0 * t, "theta_d": 0 * t,
        "psi_d": psi_d, "e_x": x_d - x_E, "e_y": y_d - y_E, "e_z": 2.0 - z_E, "e_phi": -phi,
        "e_theta": -theta, "e_psi": psi_d - psi, "x_E": x_E, "y_E": y_E, "z_E": z_E,
    }
    header = list(LEADING_COLUMNS) + ["F_" + n for n in THRUSTERS] + list(TRAILING_COLUMNS)
    for k, name in enumerate(THRUSTERS):
        cols["F_" + name] = 1.0 + k + np.sin(t)
    for name in TRAILING_COLUMNS:
        cols[name] = 0 * t
    data = np.column_stack([cols[name] for name in header])
    np.savetxt(os.path.join(folder, "timeseries.csv"), data, delimiter=",",
               header=",".join(header), comments="", fmt="%.9g")
    metrics = {"scenario": os.path.basename(folder), "controller": controller,
               "solution": solution, "status": status, "message": ""}
    with open(os.path.join(folder, "metrics.json"), "w", encoding="utf-8") as f:
        json.dump(metrics, f)
    if scenario is not None:
        import yaml
        with open(os.path.join(folder, "scenario.yaml"), "w", encoding="utf-8") as f:
            yaml.safe_dump(scenario, f)
    return folder


@pytest.fixture
def study(tmp_path):
    out = tmp_path / "study"
    specs = [("H_p", "handy", "roll"), ("H_r", "handy", "yaw"), ("LOS", "los", ""),
             ("SMC", "smc", ""), ("no-H", "handy", "none")]
    for label, controller, solution in specs:
        write_run(str(out / label), controller, solution,
                  lateral_offset=0.5 if solution == "none" else 0.0)
    summary = {"study": "synthetic", "runs": [{"label": s[0], "folder": s[0]} for s in specs]}
    (out / "comparison.json").write_text(json.dumps(summary))
    return str(out)


def csv_columns(folder):
    """The run's timeseries.csv, read here with numpy (not through handy_plots)."""
    path = os.path.join(folder, "timeseries.csv")
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {name: data[:, i] for i, name in enumerate(header)}


def line_labelled(ax, label):
    lines = [line for line in ax.get_lines() if line.get_label() == label]
    assert len(lines) == 1, (label, [line.get_label() for line in ax.get_lines()])
    return lines[0]


def assert_line(line, x, y):
    np.testing.assert_allclose(np.asarray(line.get_xdata(), float), x, rtol=1e-15, atol=0)
    np.testing.assert_allclose(np.asarray(line.get_ydata(), float), y, rtol=1e-15, atol=0)


DEG = 180.0 / math.pi
# (figure, the column plotted in each panel, scale to the panel's unit, reference column per panel)
TIME_PANELS = {
    "position_errors": (["e_x", "e_y", "e_z"], 1000.0, [None, None, None]),
    "attitude_errors": (["e_phi", "e_theta", "e_psi"], DEG, [None, None, None]),
    "positions": (["x_E", "y_E", "z_E"], 1.0, ["x_d", "y_d", "z_d"]),
    "attitude": (["phi", "theta", "psi"], DEG, [None, None, "psi_d"]),
}


def assert_time_panels_plot_the_csv(fig, name, runs):
    columns, scale, reference = TIME_PANELS[name]
    assert len(fig.axes) == len(columns)
    for ax, column, ref in zip(fig.axes, columns, reference):
        for run in runs:
            data = csv_columns(run.path)
            assert_line(line_labelled(ax, run.legend), data["t"], scale * data[column])
        if ref is not None:
            data = csv_columns(runs[0].path)
            assert_line(line_labelled(ax, "reference"), data["t"], scale * data[ref])


def assert_top_view_plots_the_path_of_E(fig, runs):
    ax = fig.axes[0]
    for run in runs:  # seen from above, north up: east on the horizontal axis
        data = csv_columns(run.path)
        assert_line(line_labelled(ax, run.legend), data["y_E"], data["x_E"])
    data = csv_columns(runs[0].path)
    assert_line(line_labelled(ax, "reference (path of E_d)"), data["y_d"], data["x_d"])


def assert_thruster_forces_plot_the_csv(fig, runs):
    assert len(fig.axes) == len(THRUSTERS)
    for ax, name in zip(fig.axes, THRUSTERS):
        for run in runs:
            data = csv_columns(run.path)
            assert_line(line_labelled(ax, run.legend), data["t"], data["F_" + name])


def assert_written(paths):
    assert [os.path.splitext(p)[1] for p in paths] == [".png", ".pdf"]
    for path in paths:
        assert os.path.getsize(path) > 2000, path
    with open(paths[0], "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    with open(paths[1], "rb") as f:
        assert f.read(5) == b"%PDF-"


def test_study_is_loaded_in_comparison_order(study):
    runs, summary = load_study(study)
    assert [r.label for r in runs] == ["H_p", "H_r", "LOS", "SMC", "no-H"]
    assert [r.key for r in runs] == ["H_p", "H_r", "LOS", "SMC", "no-H"]
    assert summary["study"] == "synthetic"
    assert runs[0].thrusters == THRUSTERS


@pytest.mark.parametrize("name,pick", [
    ("top_view", lambda r: r),
    ("turn_snapshot", lambda r: r[:2]),
    ("position_errors", lambda r: r[:2]),
    ("attitude_errors", lambda r: r[:2]),
    ("positions", lambda r: r[1:4]),
    ("attitude", lambda r: r[1:4]),
    ("thruster_forces", lambda r: r),
])
def test_each_figure_writes_png_and_pdf(study, tmp_path, name, pick):
    runs, _ = load_study(study)
    fig = getattr(figures, name)(pick(runs))
    assert_written(save_figure(fig, str(tmp_path / "fig"), name))


@pytest.mark.parametrize("name", sorted(TIME_PANELS))
def test_time_figures_plot_the_csv_columns(study, name):
    runs, _ = load_study(study)
    picked = runs[1:4]
    assert_time_panels_plot_the_csv(getattr(figures, name)(picked), name, picked)


def test_top_view_and_thruster_forces_plot_the_csv_columns(study):
    runs, _ = load_study(study)
    assert_top_view_plots_the_path_of_E(figures.top_view(runs), runs)
    assert_thruster_forces_plot_the_csv(figures.thruster_forces(runs), runs)


def test_turn_snapshot_draws_the_body_where_it_is(study):
    from matplotlib.path import Path
    runs, _ = load_study(study)
    fig = figures.turn_snapshot(runs[:2])
    t0, _, t1 = figures.first_turn_window(runs[0])
    for run in runs[:2]:
        ax = [a for a in fig.axes if a.get_title().startswith(run.label + ": top view")][0]
        data = csv_columns(run.path)
        t = data["t"]
        # The reference over the turn and 4 s either side, north up.
        turn = (t >= t0 - 4.0) & (t <= t1 + 4.0)
        assert_line(line_labelled(ax, "reference"), data["y_d"][turn], data["x_d"][turn])
        # E's dots are E's positions at the outline instants, and each outline contains the
        # body origin of its instant.
        dots = [line for line in ax.get_lines() if line.get_marker() == "o"]
        instants = [run.index_at(x) for x in np.linspace(t0, t1, 7)]
        i_snap = int(np.argmax(np.abs(data["phi"][(t >= t0) & (t <= t1)]))) + \
            int(np.flatnonzero(t >= t0)[0])
        expected = [(data["y_E"][i], data["x_E"][i]) for i in instants + [i_snap]]
        got = [(float(d.get_xdata()[0]), float(d.get_ydata()[0])) for d in dots]
        np.testing.assert_allclose(got, expected, rtol=1e-15)
        outlines = [p for p in ax.patches if p.get_fill()]
        assert len(outlines) == len(instants) + 1
        for patch, i in zip(outlines, instants + [i_snap]):
            assert Path(patch.get_xy()).contains_point((data["y"][i], data["x"][i]))
            assert not Path(patch.get_xy()).contains_point((data["y"][i] + 0.3, data["x"][i]))


def test_parallel_convergence_figure(tmp_path):
    runs = [load_run(write_run(str(tmp_path / "noh"), "handy", "none", straight=True,
                               lateral_offset=0.5)),
            load_run(write_run(str(tmp_path / "hp"), "handy", "roll", straight=True))]
    fig = figures.parallel_convergence(runs)
    assert_written(save_figure(fig, str(tmp_path / "fig"), "fig06"))
    # The outlines sit where the body is: one hull polygon per instant and run, each containing
    # the body origin of its instant; E's path over the window; e_y [mm] and roll [deg] below.
    from matplotlib.path import Path
    for k, run in enumerate(runs):
        data = csv_columns(run.path)
        top = fig.axes[k]
        shown = data["t"] <= 20.0 + 1e-9
        paths = [line for line in top.get_lines() if len(line.get_xdata()) == shown.sum()]
        assert any(np.array_equal(line.get_xdata(), data["x_E"][shown]) and
                   np.array_equal(line.get_ydata(), data["y_E"][shown]) for line in paths)
        filled = [p for p in top.patches if p.get_fill()]
        assert len(filled) == 9  # every 2.5 s over 20 s
        for patch, t in zip(filled, np.arange(0.0, 20.0 + 1e-9, 2.5)):
            i = int(np.argmin(np.abs(data["t"] - t)))
            assert Path(patch.get_xy()).contains_point((data["x"][i], data["y"][i]))
        assert_line(line_labelled(fig.axes[len(runs)], run.legend), data["t"],
                    1000.0 * data["e_y"])
        assert_line(line_labelled(fig.axes[len(runs) + 1], run.legend), data["t"],
                    DEG * data["phi"])


def capture_saved_figures(monkeypatch, module):
    """{stem: figure} of what module.main saves (the files are still written)."""
    saved = {}

    def save(fig, out_dir, stem):
        saved[stem] = fig
        return save_figure(fig, out_dir, stem)
    monkeypatch.setattr(module, "save_figure", save)
    return saved


def test_plot_study_script_writes_the_figures(study, monkeypatch):
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
    import plot_study
    saved = capture_saved_figures(monkeypatch, plot_study)
    assert plot_study.main([study]) == 0
    runs, _ = load_study(study)
    by = {r.label: r for r in runs}
    assert_top_view_plots_the_path_of_E(saved["fig04_top_view"], runs)
    assert_time_panels_plot_the_csv(saved["fig08_position_errors_Hp_Hr"], "position_errors",
                                    [by["H_p"], by["H_r"]])
    assert_time_panels_plot_the_csv(saved["fig09_attitude_errors_Hp_Hr"], "attitude_errors",
                                    [by["H_p"], by["H_r"]])
    assert_time_panels_plot_the_csv(saved["fig10_positions_Hr_LOS_SMC"], "positions",
                                    [by["H_r"], by["LOS"], by["SMC"]])
    assert_time_panels_plot_the_csv(saved["fig11_attitude_Hr_LOS_SMC"], "attitude",
                                    [by["H_r"], by["LOS"], by["SMC"]])
    assert_thruster_forces_plot_the_csv(saved["thruster_forces"], runs)
    written = sorted(os.listdir(os.path.join(study, "figures")))
    for stem in ["fig04_top_view", "fig07_turn_Hp_Hr", "fig08_position_errors_Hp_Hr",
                 "fig09_attitude_errors_Hp_Hr", "fig10_positions_Hr_LOS_SMC",
                 "fig11_attitude_Hr_LOS_SMC", "thruster_forces"]:
        assert stem + ".png" in written and stem + ".pdf" in written


def test_plot_run_script_on_a_straight_run(tmp_path, monkeypatch):
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
    import plot_run
    folder = write_run(str(tmp_path / "line"), "handy", "none", straight=True,
                       lateral_offset=0.5)
    saved = capture_saved_figures(monkeypatch, plot_run)
    assert plot_run.main([folder]) == 0
    written = os.listdir(os.path.join(folder, "figures"))
    assert "parallel_convergence.png" in written and "turn_snapshot.png" not in written
    run = load_run(folder)
    for name in ("position_errors", "attitude_errors", "attitude"):
        assert_time_panels_plot_the_csv(saved[name], name, [run])
    assert_top_view_plots_the_path_of_E(saved["top_view"], [run])
    assert_thruster_forces_plot_the_csv(saved["thruster_forces"], [run])


def write_sweep(folder, values, samples, failed=()):
    """A synthetic `handy sweep` folder: one numeric grid key, `samples` runs per value."""
    os.makedirs(folder, exist_ok=True)
    rows, groups = [], []
    for g, v in enumerate(values):
        groups.append({"point": g, "label": f"trajectory.speed={v}",
                       "values": {"trajectory.speed": v}})
        for s in range(samples):
            i = g * samples + s
            rows.append({"run": i, "status": "failed" if i in failed else "finished",
                         "max_abs_e_x_m": 0.001 * (1 + i), "max_abs_e_y_m": 0.0015 * (1 + s),
                         "max_abs_e_z_m": 0.0005, "max_thruster_force_N": 2.0 + v + 0.1 * s})
    with open(os.path.join(folder, "runs.csv"), "w", encoding="utf-8") as f:
        f.write(",".join(rows[0]) + "\n")
        for r in rows:
            f.write(",".join(str(x) for x in r.values()) + "\n")
    summary = {"sweep": "synthetic", "samples_per_point": samples,
               "grid_keys": ["trajectory.speed"], "groups": groups, "runs": len(rows),
               "finished": len(rows) - len(failed), "failed": len(failed)}
    with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f)
    return rows


def test_plot_sweep_draws_each_finished_run_at_its_grid_value(tmp_path):
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
    import plot_sweep
    values, samples = [0.15, 0.25, 0.35], 3
    rows = write_sweep(str(tmp_path / "sweep"), values, samples, failed={4})
    summary, table = plot_sweep.read_table(str(tmp_path / "sweep"))
    fig, plt = plot_sweep.draw(summary, table)
    error_ax, force_ax = fig.axes
    for ax, value in ((error_ax, lambda r: 1e3 * max(r["max_abs_e_x_m"], r["max_abs_e_y_m"],
                                                      r["max_abs_e_z_m"])),
                      (force_ax, lambda r: r["max_thruster_force_N"])):
        dots = [line for line in ax.get_lines() if line.get_marker() == "o"]
        assert len(dots) == len(values)
        means = []
        for g, (v, line) in enumerate(zip(values, dots)):
            members = [r for r in rows[g * samples:(g + 1) * samples] if r["status"] == "finished"]
            np.testing.assert_allclose(line.get_xdata(), [v] * len(members))
            np.testing.assert_allclose(line.get_ydata(), [value(r) for r in members], rtol=1e-12)
            means.append(np.mean([value(r) for r in members]))
        mean_line = line_labelled(ax, "mean over the finished runs")
        assert_line(mean_line, values, means)
    assert "1 failed" in fig._suptitle.get_text()
    plt.close(fig)
    assert plot_sweep.main([str(tmp_path / "sweep")]) == 0
    assert os.path.getsize(tmp_path / "sweep" / "figures" / "sweep.png") > 2000


def test_colour_map_is_one_colour_per_controller():
    keys = ["H_p", "H_r", "LOS", "SMC", "no-H"]
    colours = [CONTROLLER_COLORS[k] for k in keys]
    assert len(set(colours)) == len(colours)
    assert len(set(CONTROLLER_COLORS.values())) == len(CONTROLLER_COLORS)
    assert color_for("unknown-controller") == CONTROLLER_COLORS["other"]


def test_every_figure_uses_the_controllers_colour(study):
    """The same run has the same colour in each figure it appears in."""
    from matplotlib.colors import to_hex
    runs, _ = load_study(study)
    by_label = {r.label: r for r in runs}
    figs = [figures.top_view(runs), figures.position_errors(runs[:2]),
            figures.attitude(runs[1:4]), figures.thruster_forces(runs)]
    for fig in figs:
        checked = 0
        for ax in fig.axes:
            for line in ax.get_lines():
                run = by_label.get(line.get_label())
                if run is not None:
                    assert to_hex(line.get_color()) == CONTROLLER_COLORS[run.key], \
                        (fig._suptitle, line.get_label())
                    checked += 1
        assert checked >= 2


def test_controller_key_from_metrics_and_scenario():
    assert controller_key({"controller": "handy", "solution": "roll"}, None) == "H_p"
    assert controller_key({"controller": "handy", "solution": "yaw"}, None) == "H_r"
    assert controller_key({"controller": "handy", "solution": "none"}, None) == "no-H"
    assert controller_key({"controller": "los", "solution": "los-none"}, None) == "LOS"
    assert controller_key({"controller": "los", "solution": "los-alos"}, None) == "ALOS"
    assert controller_key({"controller": "los"}, {"controller": {"integral": "ilos"}}) == "ILOS"
    assert controller_key({"controller": "smc"}, None) == "SMC"


def test_failed_run_is_marked_and_diverging_run_goes_off_scale(study, tmp_path):
    runs, _ = load_study(study)
    bad = write_run(str(tmp_path / "bad"), "handy", "none", status="failed")
    with open(os.path.join(bad, "timeseries.csv")) as f:
        lines = f.readlines()
    header = lines[0].strip().split(",")
    rows = [list(map(float, line.split(","))) for line in lines[1:]]
    rows[-1][header.index("F_T1")] = 5000.0  # a diverging thrust at the end
    np.savetxt(os.path.join(bad, "timeseries.csv"), np.array(rows), delimiter=",",
               header=",".join(header), comments="", fmt="%.9g")
    failed = load_run(bad)
    assert failed.failed and "failed at t =" in failed.legend
    fig = figures.thruster_forces(runs[:3] + [failed])
    ax = fig.axes[0]
    assert ax.get_ylim()[1] < 100.0  # scaled to the finite runs
    assert any("off scale" in line.get_label() for line in ax.get_lines())


def test_optional_columns_are_loaded(tmp_path):
    """F_cmd_<name> (a fault or a response), the measured state and `reconfiguration` (written
    after `saturated` only when on) are columns, not thrusters, and the figures still draw."""
    folder = write_run(str(tmp_path / "run"), "handy", "roll")
    path = os.path.join(folder, "timeseries.csv")
    cols = csv_columns(folder)
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    n_f = len(LEADING_COLUMNS) + len(THRUSTERS)
    header = (header[:n_f] + ["F_cmd_" + n for n in THRUSTERS] + header[n_f:]
              + ["x_meas", "reconfiguration"])
    for n in THRUSTERS:
        cols["F_cmd_" + n] = cols["F_" + n] + 1.0
    cols["x_meas"] = cols["x"]
    cols["reconfiguration"] = (cols["t"] > cols["t"][-1] / 2).astype(float)
    np.savetxt(path, np.column_stack([cols[name] for name in header]), delimiter=",",
               header=",".join(header), comments="", fmt="%.9g")
    run = load_run(folder)
    assert run.thrusters == list(THRUSTERS)
    assert run["reconfiguration"][-1] == 1.0 and run["reconfiguration"][0] == 0.0
    assert np.allclose(run["F_cmd_" + THRUSTERS[0]], cols["F_cmd_" + THRUSTERS[0]], rtol=1e-8)
    figures.thruster_forces([run])


def test_reconfiguration_figure_marks_the_failure_and_the_switch(tmp_path):
    from handy_plots.reconfiguration import reconfiguration_figure, switches
    folder = write_run(str(tmp_path / "run"), "handy", "roll")
    metrics_path = os.path.join(folder, "metrics.json")
    with open(metrics_path, encoding="utf-8") as f:
        metrics = json.load(f)
    metrics["reconfigurations"] = [{"t": 12.5, "failed": ["T4"], "fault_at": 12.0,
                                    "to": {"task": "surge, sway", "solution": "yaw"}}]
    with open(metrics_path, "w", encoding="utf-8") as f:
        json.dump(metrics, f)
    run = load_run(folder)
    assert switches(run) == [(12.5, 12.0, "T4 lost: surge, sway (yaw compensating)")]
    fig = reconfiguration_figure([run, load_run(folder, "again")])
    for ax in fig.axes:
        xs = sorted(line.get_xdata()[0] for line in ax.get_lines()
                    if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1])
        assert xs == [12.0, 12.5]
    labels = [line.get_label() for line in fig.axes[0].get_lines()]
    assert "switch at 12.5 s: T4 lost: surge, sway (yaw compensating)" in labels
    assert len(fig.axes[3].get_lines()) == len(THRUSTERS) + 2  # forces of the first run only
    paths = save_figure(fig, str(tmp_path / "fig"), "reconfiguration")
    assert all(os.path.getsize(p) > 0 for p in paths)


def test_bad_run_folder_is_reported(tmp_path):
    with pytest.raises(RunFormatError, match="missing"):
        load_run(str(tmp_path))
    (tmp_path / "timeseries.csv").write_text("t,x\n0,1\n1,2\n")
    with pytest.raises(RunFormatError, match="header"):
        load_run(str(tmp_path))
